// Exact verification: Teng's packing is feasible at f = 111.70; a moved part
// is caught and named; stability terms match study L's Table 15; inertia
// angles with degenerate moments.
#include <gtest/gtest.h>

#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/layout/layout_verifier.hpp"

#include <cmath>

using namespace satlayout;
using namespace satlayout::layout;

namespace {

std::string teng_file() { return std::string(SATLAYOUT_SOURCE_DIR) + "/examples/layout/teng-2010.yaml"; }

// The perfect packing on both faces, the top one turned by `turn`.
Pose teng_packing(double turn) {
  const double R = 0.5, rb = (std::sqrt(2.0) - 1) * R, rs = (3 - 2 * std::sqrt(2.0)) * R;
  Pose q;
  for (int face = 0; face < 2; ++face) {
    const double t0 = face == 0 ? turn : 0.0;
    for (int k = 0; k < 4; ++k) {
      const double t = t0 + M_PI / 4 + k * M_PI / 2;
      q.insert(q.end(), {(R - rb) * std::cos(t), (R - rb) * std::sin(t), 0});
    }
    q.insert(q.end(), {0, 0, 0});
    for (int k = 0; k < 4; ++k) {
      const double t = t0 + k * M_PI / 2;
      q.insert(q.end(), {(R - rs) * std::cos(t), (R - rs) * std::sin(t), 0});
    }
  }
  return q;
}

const ConstraintCheck* find(const VerificationReport& r, const std::string& name) {
  for (const auto& c : r.constraints)
    if (c.name == name) return &c;
  return nullptr;
}

}  // namespace

TEST(LayoutVerifier, TengPerfectPackingIsFeasibleAt111_70) {
  const LayoutSpec spec = read_layout_spec_file(teng_file());
  for (double turn : {0.0, 0.3}) {
    const auto rep = verify_layout(spec, teng_packing(turn));
    EXPECT_TRUE(rep.feasible) << turn;
    EXPECT_NEAR(rep.objective, 111.70, 0.005);
    EXPECT_LT(rep.deepest_overlap, 1e-12);
    // 36 pairs per face minus the ones whose boxes are apart, 9 containments per face, 2 CoM, 3 angles.
    ASSERT_NE(find(rep, "com x error |x_m - x_e|"), nullptr);
    EXPECT_LT(find(rep, "com x error |x_m - x_e|")->value, 1e-12);
    ASSERT_NE(find(rep, "inertia angle z"), nullptr);
    EXPECT_TRUE(find(rep, "inertia angle x")->satisfied);
  }
}

TEST(LayoutVerifier, OverlapContainmentAndComViolationsAreNamed) {
  const LayoutSpec spec = read_layout_spec_file(teng_file());
  Pose q = teng_packing(0);
  q[3 * 4] += 2e-6;  // the centre small cylinder C5 pushed 2 um into its neighbours
  auto rep = verify_layout(spec, q);
  EXPECT_FALSE(rep.feasible);
  bool named = false;
  for (const auto& c : rep.constraints)
    if (!c.satisfied) {
      EXPECT_NE(c.name.find("C5"), std::string::npos) << c.name;
      EXPECT_EQ(c.unit, "m");
      EXPECT_LT(c.margin(), 0);
      named = true;
    }
  EXPECT_TRUE(named);
  EXPECT_NEAR(rep.deepest_overlap, 2e-6 / std::sqrt(2.0), 1e-9);  // the big ones sit at 45 deg

  q = teng_packing(0);
  q[3 * 5] *= 1.01;  // a wall-gap cylinder pushed out of the container
  rep = verify_layout(spec, q);
  ASSERT_NE(find(rep, "inside top: C6"), nullptr);
  EXPECT_FALSE(find(rep, "inside top: C6")->satisfied);

  q = teng_packing(0);
  for (int i = 0; i < 9; ++i) q[3 * i] += 0.01;  // whole top face shifted by 10 mm: CoM off by 5 mm
  rep = verify_layout(spec, q);
  const auto* com = find(rep, "com x error |x_m - x_e|");
  ASSERT_NE(com, nullptr);
  EXPECT_NEAR(com->value, 0.005, 1e-9);
  EXPECT_FALSE(com->satisfied);
  EXPECT_TRUE(find(rep, "com y error |y_m - y_e|")->satisfied);
}

TEST(LayoutVerifier, StabilityTermsMatchStudyLTable15) {
  // Nominal mode (Table 11): Ix, Iy, Iz = 769.909, 271.19, 644.75 kg m^2.
  const auto g = stability_terms(StabilityRegion::b, 769.909, 271.19, 644.75);
  ASSERT_EQ(g.size(), 5u);
  EXPECT_NEAR(g[0], -0.1626, 1e-4);  // Table 15 prints +0.1626: the sign of (Ixx - Izz)/Ixx
  EXPECT_NEAR(g[1], -0.5794, 1e-4);
  EXPECT_NEAR(g[2], -0.6478, 1e-4);
  EXPECT_NEAR(g[3], -0.1594, 1e-4);
  EXPECT_NEAR(g[4], 5.9984, 2e-3);
  EXPECT_EQ(stability_terms(StabilityRegion::a, 3, 2, 1).size(), 4u);
}

TEST(LayoutVerifier, InertiaAnglesFromEigenvectors) {
  // A tensor turned by 0.1 rad about Z: x and y axes 0.1 rad off, z on.
  Eigen::Matrix3d D = Eigen::Vector3d(10, 20, 25).asDiagonal();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d a = inertia_angles(R * D * R.transpose(), 1e-9);
  EXPECT_NEAR(a[0], 0.1, 1e-9);
  EXPECT_NEAR(a[1], 0.1, 1e-9);
  EXPECT_NEAR(a[2], 0.0, 1e-7);
  // Ixx = Iyy: any axis in the plane is principal, the angle is 0 within the resolution...
  Eigen::Matrix3d I = Eigen::Vector3d(10, 10, 25).asDiagonal();
  I(0, 1) = I(1, 0) = -1e-7;
  EXPECT_NEAR(inertia_angles(I, 1e-6).maxCoeff(), 0.0, 1e-7);
  // ...but a resolution below the split shows the 45 deg turn of the axes.
  EXPECT_NEAR(inertia_angles(I, 1e-9)[0], M_PI / 4, 1e-6);
}
