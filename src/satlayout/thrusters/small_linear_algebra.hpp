#pragma once
// 3 x 3 kernels for the allocation loops: fixed size, no heap.

#include <Eigen/Dense>

namespace satlayout::thrusters {

// y = G^+ b for a symmetric positive semi-definite 3 x 3 G: the least-squares,
// minimum-norm solution. A Cholesky factorisation is used when every pivot is
// above 1e-9 trace(G); otherwise the eigen-decomposition, with eigenvalues
// below 1e-13 of the largest taken as zero (that rank decision is what makes
// it rank revealing). Returns the rank found.
int psd_pseudo_solve(const Eigen::Matrix3d& G, const Eigen::Vector3d& b, Eigen::Vector3d& y);

}  // namespace satlayout::thrusters
