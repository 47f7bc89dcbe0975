#pragma once
// The routed length of a harness between two connector points
// (docs/harness.md, "Routing"): on each face the run is rectilinear in the
// face's axes (Manhattan: |Δu| + |Δv|), a connector above its face first
// drops to it, and a run passes from face to face through portals (a
// shared edge, or an opening with its crossing length), crossing each at
// the point that makes the whole run shortest.
//
// The crossing points are chosen among candidates: each portal's ends and
// the parameters where its coordinates on a face meet those of the
// connectors and of the other portals' ends on that face, propagated along
// the chain once per portal. shortest_route searches every sequence of
// portals (Dijkstra over the candidates); route_length evaluates one given
// sequence (a dynamic programme over the candidates) with the derivative
// of the length in both connector points; smooth_route_length replaces
// |x| by sqrt(x² + δ²) − δ and minimises over the crossings exactly, so its
// derivative is the gradient of a smooth function.

#include "satlayout/harness/harness_geometry.hpp"

#include <Eigen/Dense>

#include <vector>

namespace satlayout::harness {

// A connector: a point on or above a face (it drops to the face).
struct ConnectorPoint {
  int face = 0;
  Eigen::Vector3d point_B = Eigen::Vector3d::Zero();  //!< [m]
};

struct Route {
  double length = 0;                          //!< [m] geometric (before the routing factor)
  std::vector<int> portals;                   //!< crossed, in order
  std::vector<double> crossing;               //!< the parameter t of each crossing
  std::vector<Eigen::Vector3d> polyline_B;    //!< connector, drop, Manhattan corners, crossings, connector
};

// The shortest run over every sequence of portals. Throws HarnessRoutingError
// when no sequence of portals joins the two faces.
Route shortest_route(const HarnessGeometry& g, const ConnectorPoint& from, const ConnectorPoint& to);

struct RouteLength {
  double length = 0;                                    //!< [m]
  Eigen::Vector3d d_from = Eigen::Vector3d::Zero();     //!< ∂length/∂from.point_B
  Eigen::Vector3d d_to = Eigen::Vector3d::Zero();       //!< ∂length/∂to.point_B
  std::vector<double> crossing;                         //!< the parameters of the crossings
};

// The run through `portals` in that order (each must touch the face the run
// is on; the last leaves it on to.face), shortest over the crossings. The
// derivatives are the gradient where the length is differentiable (a.e.)
// and one-sided slopes at a kink.
RouteLength route_length(const HarnessGeometry& g, const ConnectorPoint& from, const ConnectorPoint& to,
                         const std::vector<int>& portals);

// The same with |x| smoothed by δ = `smoothing` [m] (> 0), minimised over
// the crossings to 1e-13 by coordinate descent from the exact crossings.
RouteLength smooth_route_length(const HarnessGeometry& g, const ConnectorPoint& from, const ConnectorPoint& to,
                                const std::vector<int>& portals, double smoothing);

// The run as a polyline (its length is the route's).
std::vector<Eigen::Vector3d> route_polyline(const HarnessGeometry& g, const ConnectorPoint& from,
                                            const ConnectorPoint& to, const std::vector<int>& portals,
                                            const std::vector<double>& crossing);

}  // namespace satlayout::harness
