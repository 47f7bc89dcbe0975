#pragma once
// The surfaces a harness runs on (docs/harness.md, "Geometry"): planar
// rectangular faces in the body frame, each with its own axes, and the
// portals through which a harness passes from one face to another — a
// shared edge (a wall meets a floor) or an opening (a floor cut-out, the
// central cylinder's passage), given as a segment on each face crossed at
// the same parameter, plus an extra length. A face is convex: a floor with
// a central hole is four faces around the hole sharing edges.

#include <Eigen/Dense>

#include <stdexcept>
#include <string>
#include <vector>

namespace satlayout::harness {

// Two faces no portals join, or a route that does not fit its geometry.
class HarnessRoutingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RoutingFace {
  std::string name;
  Eigen::Vector3d center_B = Eigen::Vector3d::Zero();  //!< [m]
  Eigen::Vector3d u_B = Eigen::Vector3d::UnitX();      //!< the face's first axis (unit)
  Eigen::Vector3d v_B = Eigen::Vector3d::UnitY();      //!< its second axis (unit, normal to u)
  Eigen::Vector2d size = Eigen::Vector2d::Zero();      //!< [m] |u| <= size.x / 2, |v| <= size.y / 2

  Eigen::Vector2d local(const Eigen::Vector3d& p_B) const;  //!< face coordinates of a point (projected)
  double height(const Eigen::Vector3d& p_B) const;          //!< its distance along u × v
  Eigen::Vector3d point(const Eigen::Vector2d& uv) const;   //!< the body point of face coordinates
};

struct Portal {
  std::string name;
  int face_a = 0, face_b = 0;
  Eigen::Vector3d a0_B = Eigen::Vector3d::Zero(), a1_B = Eigen::Vector3d::Zero();  //!< [m] the segment on face a
  Eigen::Vector3d b0_B = Eigen::Vector3d::Zero(), b1_B = Eigen::Vector3d::Zero();  //!< [m] the segment on face b
  double extra_length = 0;  //!< [m] added to each crossing

  bool touches(int face) const { return face == face_a || face == face_b; }
  int other(int face) const { return face == face_a ? face_b : face_a; }
  //! The crossing point at parameter t in [0, 1] on `face` (one of its two).
  Eigen::Vector3d at(int face, double t) const;
  //! The length of a crossing at t: |a(t) − b(t)| + extra_length.
  double crossing_length(double t) const;
};

// An edge that two faces share (the same segment on both).
Portal shared_edge(std::string name, int face_a, int face_b, const Eigen::Vector3d& p0_B, const Eigen::Vector3d& p1_B);
// An opening from a segment (or a point: p0 = p1) on face a to one on face b.
Portal opening(std::string name, int face_a, const Eigen::Vector3d& a0_B, const Eigen::Vector3d& a1_B, int face_b,
               const Eigen::Vector3d& b0_B, const Eigen::Vector3d& b1_B, double extra_length = 0);

struct HarnessGeometry {
  std::vector<RoutingFace> faces;
  std::vector<Portal> portals;
  //! The index of the face of that name; -1 when there is none.
  int face_index(const std::string& name) const;
};

// Unique names, unit orthogonal axes, positive sizes, portals joining two
// different faces with their segments on their faces (within 1 µm);
// InputError with every broken rule.
void validate(const HarnessGeometry& g);

}  // namespace satlayout::harness
