#include "satlayout/thrusters/thruster_config.hpp"

#include <gtest/gtest.h>

using namespace satlayout::thrusters;

TEST(TorqueMatrix, ReferenceGeometryGivesAref) {
  // SPEC §2.6: corners of the -Y face with d = +Y, and (0, 0, ±1) with d = +X.
  ThrusterConfig c;
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> t{
      {{-1, -1, 1}, {0, 1, 0}}, {{1, -1, -1}, {0, 1, 0}}, {{1, -1, 1}, {0, 1, 0}},
      {{-1, -1, -1}, {0, 1, 0}}, {{0, 0, 1}, {1, 0, 0}}, {{0, 0, -1}, {1, 0, 0}}};
  for (std::size_t i = 0; i < t.size(); ++i)
    c.thrusters.push_back({"T" + std::to_string(i + 1), t[i].first, t[i].second, 10, 2845, 0.003});
  Eigen::Matrix<double, 3, 6> A_ref;
  A_ref << -1, 1, -1, 1, 0, 0,  //
      0, 0, 0, 0, 1, -1,        //
      -1, 1, 1, -1, 0, 0;
  EXPECT_EQ(torque_matrix(c, Eigen::Vector3d::Zero()), A_ref);
  // Moving the CoM by dc changes each column by -dc x d.
  const Eigen::Vector3d dc(0.1, -0.2, 0.05);
  const Eigen::Matrix3Xd moved = torque_matrix(c, dc);
  for (int i = 0; i < 6; ++i) EXPECT_LE((moved.col(i) - (A_ref.col(i) - dc.cross(t[i].second))).norm(), 1e-15);
  EXPECT_EQ(force_matrix(c).col(4), Eigen::Vector3d(1, 0, 0));
  EXPECT_DOUBLE_EQ(max_thrusts(c).sum(), 60.0);
  EXPECT_NEAR(c.thrusters[0].mass_flow(), 10.0 / 2845, 1e-15);
}

TEST(ThrusterConfig, ComRuleAcceptsTheBodyAndAStatedMarginOnly) {
  ThrusterConfig c;  // 2 m cube about the origin
  EXPECT_EQ(distance_outside_body(c, Eigen::Vector3d(0.5, -0.9, 1.0)), 0);
  EXPECT_DOUBLE_EQ(distance_outside_body(c, Eigen::Vector3d(4, 1, 0)), 3);
  EXPECT_FALSE(com_rule_violation(c, Eigen::Vector3d(1 + kMaxComOutsideBody, 0, 0)));
  const auto rule = com_rule_violation(c, Eigen::Vector3d(101, 0, 0));
  ASSERT_TRUE(rule);
  EXPECT_NE(rule->find("100 m outside the 2 x 2 x 2 m body box"), std::string::npos) << *rule;
  c.body_center_B = Eigen::Vector3d(0, 0, 1);  // interface-centre origin
  EXPECT_EQ(distance_outside_body(c, Eigen::Vector3d(0, 0, 1.9)), 0);
}
