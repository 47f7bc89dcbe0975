#pragma once
// Capability of a thruster set (SPEC §2.4), from its torque matrix A (3 x n,
// N*m per N) and thrust bounds 0 <= F_i <= f_max_i. A thruster with
// f_max_i = 0 is failed and contributes nothing. The attainable moment set
// (AMS) is the zonotope {A F : 0 <= F <= f_max}. A column with
// |a_i| <= 1e-12 max_k |a_k| (a thrust line through the CoM) is unusable too.
// All functions throw std::invalid_argument if A.cols() != f_max.size(), an
// entry is not finite, or an f_max_i < 0. Tolerances are relative (angles
// between unit vectors), so the answers do not depend on the scale of A;
// the rules for degenerate sets are in docs/thruster-capability.md.

#include <Eigen/Dense>

namespace satlayout::thrusters {

// True iff the usable columns positively span R^3 (rank 3 and the origin
// strictly inside their convex hull), i.e. every torque direction is reachable
// with unilateral thrust. Exact facet test: some column must lie more than
// 1e-9 rad beyond each plane through two columns, on each side.
bool positively_spans(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max);

// AMS volume by the zonotope formula sum_{i<j<k} |det(f_i a_i, f_j a_j, f_k a_k)|;
// 0 when the usable columns have rank < 3. [(N*m)^3]
double ams_volume(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max);

// Largest t >= 0 such that t * u / |u| is in the AMS: the maximum pure torque
// along direction u (u != 0, else std::invalid_argument). [N*m]
// Flat AMS (rank 2): the in-plane answer for u within 1e-9 rad of its plane,
// 0 otherwise; rank 1 likewise along its line; no usable thruster: 0.
double max_torque_along(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max, const Eigen::Vector3d& u);

// Control-capability radius (Wang & Xie 2010): distance from the origin to
// the AMS boundary, the largest torque magnitude attainable in every
// direction; 0 when the origin is not inside the AMS. [N*m]
double capability_radius(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max);

}  // namespace satlayout::thrusters
