#include "satlayout/thrusters/small_linear_algebra.hpp"

#include <cmath>

namespace satlayout::thrusters {

int psd_pseudo_solve(const Eigen::Matrix3d& G, const Eigen::Vector3d& b, Eigen::Vector3d& y) {
  const double trace = G(0, 0) + G(1, 1) + G(2, 2);
  if (!(trace > 0)) {
    y.setZero();
    return 0;
  }
  const double pivot_min = 1e-9 * trace;
  // Unpivoted Cholesky G = L L^T, written out for 3 x 3.
  const double d0 = G(0, 0);
  if (d0 > pivot_min) {
    const double l00 = std::sqrt(d0);
    const double l10 = G(1, 0) / l00, l20 = G(2, 0) / l00;
    const double d1 = G(1, 1) - l10 * l10;
    if (d1 > pivot_min) {
      const double l11 = std::sqrt(d1);
      const double l21 = (G(2, 1) - l20 * l10) / l11;
      const double d2 = G(2, 2) - l20 * l20 - l21 * l21;
      if (d2 > pivot_min) {
        const double l22 = std::sqrt(d2);
        const double z0 = b[0] / l00;
        const double z1 = (b[1] - l10 * z0) / l11;
        const double z2 = (b[2] - l20 * z0 - l21 * z1) / l22;
        y[2] = z2 / l22;
        y[1] = (z1 - l21 * y[2]) / l11;
        y[0] = (z0 - l10 * y[1] - l20 * y[2]) / l00;
        return 3;
      }
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(G);
  const Eigen::Vector3d& lambda = es.eigenvalues();  // ascending
  const double cut = 1e-13 * lambda[2];
  const Eigen::Vector3d c = es.eigenvectors().transpose() * b;
  y.setZero();
  int rank = 0;
  for (int k = 0; k < 3; ++k) {
    if (lambda[k] > cut) {
      y += (c[k] / lambda[k]) * es.eigenvectors().col(k);
      ++rank;
    }
  }
  return rank;
}

}  // namespace satlayout::thrusters
