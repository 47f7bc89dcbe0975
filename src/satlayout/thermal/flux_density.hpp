#pragma once
// The local heat-flux density on a panel (docs/thermal.md, "Heat-flux
// density"). Kernel: a unit's dissipation spreads uniformly over its
// footprint grown by the spreading radius R on each side (in the unit's own
// axes, square corners) and clipped to the panel; the density at a point is
// the sum over the units whose grown footprint holds it. Its maximum over the
// panel is computed exactly: the regions where a set of convex polygons
// overlap have a vertex that is a polygon corner or a crossing of two edges,
// and the directions around each such point are swept for the largest sum.

#include <Eigen/Dense>

#include <vector>

namespace satlayout::thermal {

// A unit's footprint on a panel, in the panel's centred (u, v) frame.
struct FluxSource {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  //!< [m]
  Eigen::Vector2d size = Eigen::Vector2d::Zero();    //!< [m] footprint along the unit's own axes
  double angle = 0;                                  //!< [rad] the unit's rotation about the panel normal
  double power = 0;                                  //!< [W] dissipated into the panel
};

// The panel: the rectangle |u| <= size.x / 2, |v| <= size.y / 2.
struct FluxPanel {
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  //!< [m]
  double spreading_radius = 0;                     //!< [m] R
};

// The grown footprint of a source clipped to the panel, counter-clockwise
// (empty when the source lies outside the panel).
std::vector<Eigen::Vector2d> spread_polygon(const FluxPanel& panel, const FluxSource& s);
double polygon_area(const std::vector<Eigen::Vector2d>& polygon);

// power / area of the footprint itself [W/m^2] (the interface flux).
double footprint_flux_density(const FluxSource& s);

// The smeared density [W/m^2] at a point (a point on a grown footprint's
// edge counts as inside).
double flux_density_at(const FluxPanel& panel, const std::vector<FluxSource>& sources, const Eigen::Vector2d& point);

struct FluxPeak {
  double density = 0;                                //!< [W/m^2] the largest over the panel
  Eigen::Vector2d where = Eigen::Vector2d::Zero();   //!< a point of the region where it is reached
  std::vector<int> sources;                          //!< the sources whose spread covers that region
};
FluxPeak max_flux_density(const FluxPanel& panel, const std::vector<FluxSource>& sources);

}  // namespace satlayout::thermal
