#include "satlayout/mass/mass_properties.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "../support/reference_mass_properties.hpp"
#include "satlayout/core/rng.hpp"

using namespace satlayout;
using satlayout::testing::make_part;
using satlayout::testing::random_parts;
using satlayout::testing::reference_inertia_about_com;

namespace {


double rel_diff(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(MassProperties, AgreesWithIndependentComputationOnRandomLists) {
  Rng rng(12345);
  for (int trial = 0; trial < 200; ++trial) {
    const auto parts = random_parts(rng, 1 + static_cast<int>(uniform_index(rng, 40)));
    Eigen::Vector3d com_ref;
    const Eigen::Matrix3d I_ref = reference_inertia_about_com(parts, &com_ref);
    const MassProperties mp = compute_mass_properties(parts);
    EXPECT_LE(rel_diff(mp.inertia_C, I_ref), 1e-9) << "trial " << trial;
    EXPECT_LE((mp.com_B - com_ref).norm(), 1e-12 * (1 + com_ref.norm()));
  }
}

TEST(MassProperties, ParallelAxisTheorem) {
  // One part alone: the system inertia about the CoM is its own inertia.
  const Part box = make_part(SolidBox{{0.4, 0.7, 1.1}}, 9, {1.5, -2, 3});
  const MassProperties alone = compute_mass_properties(std::vector<Part>{box});
  EXPECT_LE(rel_diff(alone.inertia_C, own_inertia_B(box)), 1e-14);
  // Two equal parts at ±d: I_C = 2 J + 2 m (|d|² E − d dᵀ).
  const Eigen::Vector3d d(0.3, -0.5, 0.8);
  Part a = box, b = box;
  a.position_B = d;
  b.position_B = -d;
  const MassProperties pair = compute_mass_properties(std::vector<Part>{a, b});
  const Eigen::Matrix3d expected = 2 * own_inertia_B(box) + 2 * box.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  EXPECT_LE(rel_diff(pair.inertia_C, expected), 1e-14);
  EXPECT_LE(pair.com_B.norm(), 1e-15);
}

TEST(MassProperties, InvariantUnderReorderingAndTranslation) {
  Rng rng(99);
  auto parts = random_parts(rng, 25);
  const MassProperties base = compute_mass_properties(parts);
  std::reverse(parts.begin(), parts.end());
  std::rotate(parts.begin(), parts.begin() + 7, parts.end());
  const Eigen::Vector3d shift(10.0, -4.0, 2.5);
  for (auto& p : parts) p.position_B += shift;
  const MassProperties moved = compute_mass_properties(parts);
  EXPECT_NEAR(moved.mass, base.mass, 1e-12 * base.mass);
  EXPECT_LE((moved.com_B - base.com_B - shift).norm(), 1e-12 * shift.norm());
  EXPECT_LE(rel_diff(moved.inertia_C, base.inertia_C), 1e-10);
}

TEST(MassProperties, ProductsFollowPositiveSumConvention) {
  // Two 1 kg points at (1, 1, 0) and (−1, −1, 0): Ixy = Σ m x y = 2.
  const std::vector<Part> parts{make_part(PointMass{}, 1, {1, 1, 0}), make_part(PointMass{}, 1, {-1, -1, 0})};
  const MassProperties mp = compute_mass_properties(parts);
  EXPECT_DOUBLE_EQ(mp.products.xy, 2.0);
  EXPECT_DOUBLE_EQ(mp.inertia_C(0, 1), -2.0);
  EXPECT_DOUBLE_EQ(mp.products.yz, 0.0);
  EXPECT_DOUBLE_EQ(mp.products.xz, 0.0);
}

TEST(MassProperties, RotatedBoxHasKnownPrincipalAxesAndInertiaAngles) {
  // A box rotated by θ about Z: principal axes are its own axes, so the
  // inertia angles are (θ, θ, 0) and the principal moments its own.
  const double theta = 0.3;
  const Part box = make_part(SolidBox{{2.0, 1.0, 0.5}}, 6, {0.2, 0.1, 1.0}, rotation_about_z(theta));
  const Part point = make_part(PointMass{}, 0.0001, {0.2, 0.1, 1.0});  // at the same CoM: no effect on axes
  const MassProperties mp = compute_mass_properties(std::vector<Part>{box, point});
  EXPECT_NEAR(mp.inertia_angles_rad[0], theta, 1e-12);
  EXPECT_NEAR(mp.inertia_angles_rad[1], theta, 1e-12);
  EXPECT_NEAR(mp.inertia_angles_rad[2], 0.0, 1e-7);
  const Eigen::Vector3d own = own_inertia_P(box).diagonal();
  Eigen::Vector3d sorted = own;
  std::sort(sorted.data(), sorted.data() + 3);
  EXPECT_LE((mp.principal_moments - sorted).norm(), 1e-12);
  // Each principal axis is the rotated box axis matched to its body axis.
  const Eigen::Matrix3d R = rotation_about_z(theta);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(std::abs(mp.principal_axes.col(mp.principal_of_body_axis[k]).dot(R.col(k))), 1.0, 1e-12);
  EXPECT_NEAR(mp.principal_axes.determinant(), 1.0, 1e-12);
}

TEST(MassProperties, CompositeWithGeneralRotation) {
  Rng rng(5);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Part cyl = make_part(SolidCylinder{0.3, 2.0}, 10, {0, 0, 0}, R);
  const MassProperties mp = compute_mass_properties(std::vector<Part>{cyl});
  // The cylinder axis is the principal axis of the smallest moment.
  EXPECT_NEAR(std::abs(mp.principal_axes.col(0).dot(R.col(2))), 1.0, 1e-12);
  EXPECT_NEAR(mp.inertia_angles_rad[2], std::acos(std::abs(R(2, 2))), 1e-12);
}

TEST(MassProperties, NoMassIsRejected) {
  EXPECT_THROW(compute_mass_properties(std::vector<Part>{}), std::invalid_argument);
}
