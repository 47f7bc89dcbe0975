#pragma once
// An independent route to the attainable moment set's volume and capability
// radius, for the capability tests only: the convex hull of the zonotope's
// vertices (Qhull), built one generator at a time as a Minkowski sum. It
// shares nothing with thrusters/capability.cpp but the inputs.

#include <Eigen/Dense>

namespace satlayout::test {

// Volume of {A F : 0 <= F <= f_max} [(N*m)^3]; 0 when the set is flat.
// Throws std::runtime_error if Qhull fails for another reason.
double ams_volume_by_hull(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max);

// Distance from the origin to the nearest facet plane of that hull [N*m]; 0
// when the origin is on the boundary or outside (up to Qhull's round-off).
double capability_radius_by_hull(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max);

}  // namespace satlayout::test
