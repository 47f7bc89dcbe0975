#include "satlayout/mass/part.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "satlayout/mass/mass_properties.hpp"

using namespace satlayout;

namespace {
Part make(Shape shape, double mass, Eigen::Vector3d pos = Eigen::Vector3d::Zero()) {
  Part p;
  p.name = "p";
  p.shape = shape;
  p.mass = mass;
  p.position_B = pos;
  return p;
}
void expect_matrix_near(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double rel) {
  const double scale = std::max(1.0, b.cwiseAbs().maxCoeff());
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), rel * scale) << "a =\n" << a << "\nb =\n" << b;
}
}  // namespace

TEST(OwnInertia, BoxTextbookValues) {
  // 12 kg, 1 x 2 x 3 m: Jx = m(b²+h²)/12 = 13, Jy = 10, Jz = 5.
  const Eigen::Matrix3d J = own_inertia_P(make(SolidBox{{1, 2, 3}}, 12));
  expect_matrix_near(J, Eigen::Vector3d(13, 10, 5).asDiagonal(), 1e-15);
}

TEST(OwnInertia, BoxEqualsItsEightOctants) {
  // Splitting a box into 8 half-size boxes and adding them with the
  // parallel-axis theorem must give the same tensor.
  const Eigen::Vector3d size(0.6, 0.25, 1.4);
  const double m = 8.0;
  std::vector<Part> octants;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1);
    octants.push_back(make(SolidBox{size / 2}, m / 8, s.cwiseProduct(size / 4)));
  }
  expect_matrix_near(compute_mass_properties(octants).inertia_C, own_inertia_P(make(SolidBox{size}, m)), 1e-14);
}

TEST(OwnInertia, CylinderTextbookValues) {
  // 12 kg, r = 1, h = 2: Jx = Jy = m(3r²+h²)/12 = 7, Jz = m r²/2 = 6.
  const Eigen::Matrix3d J = own_inertia_P(make(SolidCylinder{1, 2}, 12));
  expect_matrix_near(J, Eigen::Vector3d(7, 7, 6).asDiagonal(), 1e-15);
}

TEST(OwnInertia, CylinderMatchesStackOfRings) {
  // Numerical integration: thin rings (radius r, width dr) stacked in thin
  // slices along z. Midpoint rule, second order: 1e-6 at this resolution.
  const double R = 0.4, H = 1.1, m = 5.0, rho = m / (std::numbers::pi * R * R * H);
  const int nr = 2000, nz = 2000;
  double jz = 0, jx = 0;
  for (int i = 0; i < nr; ++i) {
    const double r = (i + 0.5) * R / nr;
    const double ring_mass_per_len = rho * 2 * std::numbers::pi * r * (R / nr);
    jz += ring_mass_per_len * H * r * r;
    for (int k = 0; k < nz; ++k) {
      const double z = -H / 2 + (k + 0.5) * H / nz;
      // ring about a diameter: (m r²/2) + m z²
      jx += ring_mass_per_len * (H / nz) * (r * r / 2 + z * z);
    }
  }
  const Eigen::Matrix3d J = own_inertia_P(make(SolidCylinder{R, H}, m));
  EXPECT_NEAR(J(2, 2), jz, 1e-6 * jz);
  EXPECT_NEAR(J(0, 0), jx, 1e-6 * jx);
  EXPECT_NEAR(J(1, 1), jx, 1e-6 * jx);
}

TEST(OwnInertia, HollowCylinderIsOuterMinusInner) {
  const double ro = 0.5, ri = 0.3, h = 0.8, density = 100;
  const double mo = density * std::numbers::pi * ro * ro * h, mi = density * std::numbers::pi * ri * ri * h;
  const Eigen::Matrix3d expected =
      own_inertia_P(make(SolidCylinder{ro, h}, mo)) - own_inertia_P(make(SolidCylinder{ri, h}, mi));
  expect_matrix_near(own_inertia_P(make(HollowCylinder{ro, ri, h}, mo - mi)), expected, 1e-13);
}

TEST(OwnInertia, ThinPanelIsBoxOfZeroThickness) {
  const Eigen::Matrix3d panel = own_inertia_P(make(ThinPanel{{3.0, 3.4, 0.04}}, 39.5));
  const Eigen::Matrix3d box = own_inertia_P(make(SolidBox{{3.0, 3.4, 0.0}}, 39.5));
  expect_matrix_near(panel, box, 1e-15);
  EXPECT_NEAR(panel(2, 2), panel(0, 0) + panel(1, 1), 1e-12);  // perpendicular-axis theorem
}

TEST(OwnInertia, PointAndGiven) {
  EXPECT_EQ(own_inertia_P(make(PointMass{}, 3)), Eigen::Matrix3d::Zero());
  Eigen::Matrix3d G;
  G << 4, -0.1, 0, -0.1, 5, 0.2, 0, 0.2, 6;
  expect_matrix_near(own_inertia_P(make(GivenInertia{G}, 2)), G, 0);
}

TEST(OwnInertia, RotationAboutZSwapsAxesAt90Degrees) {
  Part p = make(SolidBox{{1, 2, 3}}, 12);
  p.dcm_BP = rotation_about_z(std::numbers::pi / 2);
  expect_matrix_near(own_inertia_B(p), Eigen::Vector3d(10, 13, 5).asDiagonal(), 1e-14);
  EXPECT_STREQ(shape_name(p.shape), "box");
}
