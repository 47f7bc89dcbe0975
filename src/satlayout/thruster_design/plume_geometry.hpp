#pragma once
// Exact plume keep-out geometry: the exhaust cone of a thruster (apex at the
// thruster, axis along the exhaust -d, half-angle psi, unbounded) against a
// flat rectangular appendage (centre, two half-edge vectors). The smallest
// angle between the cone axis and any point of the rectangle is found in
// closed form: 0 when the axis ray pierces the rectangle, otherwise the
// smallest over its four edges, where the cosine of the angle along an edge
// has one stationary point (a linear equation). The cone misses the
// rectangle iff that angle exceeds psi. Derivation: docs/thruster-design.md.

#include "satlayout/thrusters/thruster_config.hpp"

#include <Eigen/Dense>

namespace satlayout::thruster_design {

// Smallest angle [rad, 0..pi] between `axis` (unit) and q - apex over the
// points q of the rectangle. If the apex lies on the rectangle the answer is 0.
double smallest_angle_to_rectangle(const Eigen::Vector3d& apex, const Eigen::Vector3d& axis,
                                   const thrusters::Appendage& rectangle);

// True iff the cone (apex, unit axis, half-angle psi) meets the rectangle.
bool plume_hits(const Eigen::Vector3d& apex, const Eigen::Vector3d& axis, double half_angle,
                const thrusters::Appendage& rectangle);

}  // namespace satlayout::thruster_design
