// Thruster analysis against hand-derived values on study T's reference set.
#include "satlayout/thrusters/thruster_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "satlayout/thrusters/thruster_reader.hpp"

using namespace satlayout::thrusters;

namespace {
ThrusterConfig example(const std::string& f) {
  return read_thruster_config_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/" + f);
}
}  // namespace

TEST(ThrusterAnalysis, ReferenceSetByHand) {
  const auto c = example("reference-6.yaml");
  const auto a = analyze(c);
  ASSERT_EQ(a.size(), 1u);
  const auto& r = a.front();
  // e_min = F_max |a_i| t_min / (t_s K): 10 * sqrt(2) * 0.003 / (0.2 * 600) for T1..T4.
  EXPECT_NEAR(r.e_min[0], 10 * std::sqrt(2.0) * 0.003 / 120, 1e-18);
  EXPECT_NEAR(r.e_min[4], 10 * 1.0 * 0.003 / 120, 1e-18);
  EXPECT_NEAR(r.e_min_worst, r.e_min[0], 0);
  EXPECT_EQ(r.e_min_worst_thruster, "T1");
  EXPECT_NEAR(r.impulse_bit[2], 0.03, 1e-15);
  EXPECT_NEAR(r.torque_impulse_bit[2], 0.03 * std::sqrt(2.0), 1e-15);
  // The AMS is {a(1,0,1) + b(1,0,-1) + c(0,1,0): |a|, |b|, |c| <= 10}: a box.
  EXPECT_TRUE(r.capability.positive_spanning);
  EXPECT_NEAR(r.capability.ams_volume, 16000, 1e-9);  // 20 * 20 * 20 * |det| = 8000 * 2
  for (int k : {0, 1, 4, 5}) EXPECT_NEAR(r.capability.max_torque[k], 20, 1e-9) << kAxisNames[k];
  for (int k : {2, 3}) EXPECT_NEAR(r.capability.max_torque[k], 10, 1e-9);
  EXPECT_NEAR(r.capability.capability_radius, 10, 1e-9);
  // +X at 20 N*m needs T2 and T4 at 10 N, both along +Y: 20 N of parasitic force.
  ASSERT_EQ(r.parasitic.size(), 6u);
  EXPECT_LE((r.parasitic[0].force_B - Eigen::Vector3d(0, 20, 0)).norm(), 1e-6);
  // +Y at 10 N*m: T5 alone, along +X.
  EXPECT_LE((r.parasitic[2].force_B - Eigen::Vector3d(10, 0, 0)).norm(), 1e-6);
  // Without any one thruster a torque direction is lost; half the AMS volume goes.
  ASSERT_EQ(r.single_failure.size(), 6u);
  for (const auto& f : r.single_failure) {
    EXPECT_FALSE(f.capability.positive_spanning) << f.failed;
    EXPECT_EQ(f.capability.capability_radius, 0);
    EXPECT_NEAR(f.capability.ams_volume, 8000, 1e-9);
  }
  EXPECT_NEAR(r.single_failure[4].capability.max_torque[2], 0, 1e-9);  // T5 failed: no +Y
  EXPECT_NEAR(r.single_failure[4].capability.max_torque[3], 10, 1e-9);
}

TEST(ThrusterAnalysis, Geo12IsSingleFailureTolerantAndAnalysedPerCom) {
  const auto c = example("geo-12.yaml");
  const auto a = analyze(c);
  ASSERT_EQ(a.size(), 2u);
  for (const auto& r : a) {
    EXPECT_TRUE(r.capability.positive_spanning);
    EXPECT_GT(r.capability.capability_radius, 0);
    for (const auto& f : r.single_failure) EXPECT_TRUE(f.capability.positive_spanning) << f.failed;
    // Pure torque demands allocate exactly: D F is then the only side effect.
    for (const auto& p : r.parasitic) EXPECT_LE((r.torque_matrix * p.thrust - p.demand).norm(), 1e-6);
  }
  // Moving the CoM changes the arms and so the torque matrix.
  EXPECT_GT((a[0].torque_matrix - a[1].torque_matrix).norm(), 1e-3);
}

TEST(ThrusterAnalysis, TetraIsPositivelySpanningButNotFailureTolerant) {
  const auto r = analyze(example("tetra-4.yaml")).front();
  EXPECT_TRUE(r.capability.positive_spanning);
  for (const auto& f : r.single_failure) EXPECT_FALSE(f.capability.positive_spanning);
}
