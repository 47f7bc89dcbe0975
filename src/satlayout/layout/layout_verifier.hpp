#pragma once
// Exact verification of a layout (SPEC §3.3: "any overlap claim is checked
// with exact geometry, not with the circles"): every pair of parts on a
// face, containment in the face's outline and exclusion from its keep-outs
// (exact_geometry.hpp), and every other constraint from the actual mass
// properties — CoM box, near/far pairs, near-wall, inertia angles from the
// eigenvectors of the inertia tensor, stability g7-g11.

#include "satlayout/layout/layout_quantities.hpp"  // moment_resolution, stability_terms
#include "satlayout/layout/layout_spec.hpp"
#include "satlayout/mass/mass_properties.hpp"

#include <string>
#include <vector>

namespace satlayout::layout {

struct ConstraintCheck {
  std::string name;
  double value = 0;
  double limit = 0;
  bool at_most = true;  // value <= limit; false: value >= limit
  std::string unit;     // "m", "rad", "" (dimensionless)
  bool satisfied = false;
  std::vector<std::size_t> components;  // the components it concerns (geometric checks)
  // How far inside the limit (> 0) or outside it (< 0), in the unit.
  double margin() const { return at_most ? limit - value : value - limit; }
};

struct VerificationReport {
  std::vector<ConstraintCheck> constraints;
  bool feasible = false;
  MassProperties mass_properties;
  double objective = 0;  //!< [kg*m^2]
  double deepest_overlap = 0;  //!< [m] largest penetration or excess over all geometry checks (0 if none)
};

VerificationReport verify_layout(const LayoutSpec& spec, const Pose& pose);

// The objective f of `spec` for these mass properties [kg*m^2].
double objective_value(const Objective& objective, const MassProperties& mp);

// Angle between each body axis and the principal axis matched to it, where
// principal moments closer than `degenerate` [kg*m^2] count as one
// eigenspace (whose axes are then undefined) and the angle is taken to that
// space. With distinct moments this is the angle to the eigenvector of
// largest |cosine|.
Eigen::Vector3d inertia_angles(const Eigen::Matrix3d& inertia_C, double degenerate);

}  // namespace satlayout::layout
