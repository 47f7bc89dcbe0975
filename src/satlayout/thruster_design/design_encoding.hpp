#pragma once
// The decision vector of the design problem, usable by every algorithm
// (continuous genes only, so DE, SADE, PSO and CMA-ES can use it as well as
// the GA). Per free thruster, in order:
//   face gene  in [0, k) when k > 1 faces are allowed: face = allowed[floor]
//              (k = 1: no gene); the discrete choice by rounding down.
//   u, v       in [-1, 1]: position on the face, scaled to the face's half
//              extent less the edge margin.
//   p, q       in [-1, 1]: exhaust tilt; r = min(1, |(p, q)|), tilt =
//              r * max_exhaust_angle toward (p e_u + q e_v) / |(p, q)|,
//              exhaust = cos(tilt) n + sin(tilt) (...), d = -exhaust.
// With symmetry the mirrored partner of each free thruster is its reflection
// in the plane (position, direction and face). docs/thruster-design.md.

#include "satlayout/thruster_design/design_spec.hpp"

#include <string>
#include <vector>

namespace satlayout::thruster_design {

class DesignEncoding {
 public:
  explicit DesignEncoding(const DesignSpec& spec);

  int dimension() const { return dimension_; }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  // Indices of the face genes (discrete choices), for the polish which holds them.
  const std::vector<int>& face_genes() const { return face_genes_; }

  // The configuration of decision vector x (size dimension()); thrusters
  // named T1..Tn, free thrusters first in each pair.
  thrusters::ThrusterConfig decode(const std::vector<double>& x) const;
  // Fills `out` (reusing its storage) with the configuration of x.
  void decode_into(const std::vector<double>& x, thrusters::ThrusterConfig& out) const;

  // The decision vector nearest to a configuration of `count` thrusters
  // (its first thruster of each pair with symmetry): each thruster's face is
  // the allowed face whose plane it is nearest, its position and exhaust
  // clamped into the bounds. `exact` says whether nothing had to be clamped
  // (the configuration lies in the design space, to 1e-9).
  std::vector<double> encode(const thrusters::ThrusterConfig& config, bool* exact = nullptr) const;

 private:
  struct Slot {
    int face_gene = -1;  //!< index into x, -1 when the face is fixed
    int first_gene = 0;  //!< u, v, p, q start here
    std::vector<Face> allowed;
  };
  Face face_of(const std::vector<double>& x, const Slot& s) const;
  void place(Face f, double u, double v, double p, double q, thrusters::Thruster& t) const;

  const DesignSpec* spec_;
  std::vector<Slot> slots_;
  int dimension_ = 0;
  std::vector<double> lower_, upper_;
  std::vector<int> face_genes_;
};

// Index into `allowed` of the face thruster t is mounted on: the face whose
// plane is nearest; on an edge or a corner (planes within 1e-9 m) the one its
// exhaust leaves most directly. distance: to that plane [m].
std::size_t mounting_face_index(const DesignSpec& spec, const std::vector<Face>& allowed, const thrusters::Thruster& t,
                                double* distance = nullptr);

// The face's two in-plane unit axes (e_u, e_v) in the body frame: the two
// other axes in increasing order (for +-x: y, z; +-y: x, z; +-z: x, y).
void face_axes(Face f, Eigen::Vector3d& e_u, Eigen::Vector3d& e_v);

}  // namespace satlayout::thruster_design
