#include "satlayout/mass/mass_properties.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace satlayout {

Eigen::Matrix3d point_inertia(double mass, const Eigen::Vector3d& d) {
  return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

Products products_of(const Eigen::Matrix3d& I) { return {-I(0, 1), -I(1, 2), -I(0, 2)}; }

MassProperties mass_properties_from(double mass, const Eigen::Vector3d& com_B, const Eigen::Matrix3d& inertia_C) {
  MassProperties mp;
  mp.mass = mass;
  mp.com_B = com_B;
  mp.inertia_C = 0.5 * (inertia_C + inertia_C.transpose());
  mp.products = products_of(mp.inertia_C);

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(mp.inertia_C);
  mp.principal_moments = eig.eigenvalues();
  Eigen::Matrix3d axes = eig.eigenvectors();

  // Match principal axes to body axes one-to-one, maximising the summed
  // |cosine|: a greedy match can pick the same eigenvector twice.
  std::array<int, 3> perm{0, 1, 2}, best{0, 1, 2};
  double best_score = -1;
  do {
    double score = 0;
    for (int k = 0; k < 3; ++k) score += std::abs(axes(k, perm[k]));
    if (score > best_score + 1e-15) {
      best_score = score;
      best = perm;
    }
  } while (std::next_permutation(perm.begin(), perm.end()));

  for (int k = 0; k < 3; ++k) {
    const int col = best[k];
    if (axes(k, col) < 0) axes.col(col) = -axes.col(col);
    mp.principal_of_body_axis[k] = col;
    mp.inertia_angles_rad[k] = std::acos(std::clamp(std::abs(axes(k, col)), 0.0, 1.0));
  }
  // Keep the principal frame right-handed; flipping the column matched to
  // the axis with the smallest cosine disturbs the matching least.
  if (axes.determinant() < 0) {
    int weakest = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(axes(k, best[k])) < std::abs(axes(weakest, best[weakest]))) weakest = k;
    axes.col(best[weakest]) = -axes.col(best[weakest]);
  }
  mp.principal_axes = axes;
  return mp;
}

MassProperties compute_mass_properties(std::span<const Part> parts) {
  double mass = 0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  for (const auto& p : parts) {
    mass += p.mass;
    first_moment += p.mass * p.position_B;
  }
  if (!(mass > 0)) throw std::invalid_argument("the parts have no mass in total");
  const Eigen::Vector3d com = first_moment / mass;

  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (const auto& p : parts) inertia += own_inertia_B(p) + point_inertia(p.mass, p.position_B - com);
  return mass_properties_from(mass, com, inertia);
}

}  // namespace satlayout
