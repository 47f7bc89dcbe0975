#include "satlayout/thrusters/thruster_config.hpp"

#include "satlayout/core/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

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

namespace {

ThrusterConfig two_thrusters() {
  ThrusterConfig c;
  c.thrusters.push_back({"A", {1, 0, 0}, {0, 1, 0}, 10, 2845, 0.003});
  c.thrusters.push_back({"B", {-1, 0, 0}, {0, -1, 0}, 10, 2845, 0.003});
  return c;
}

// validate() must reject `c` with an InputError whose key and rule are these.
void expect_invalid(const ThrusterConfig& c, const std::string& key, const std::string& rule_part) {
  try {
    validate(c);
    ADD_FAILURE() << "accepted; expected " << key << ": " << rule_part;
  } catch (const satlayout::InputError& e) {
    EXPECT_EQ(e.where().key, key) << e.what();
    EXPECT_NE(e.rule().find(rule_part), std::string::npos) << e.what();
    EXPECT_FALSE(e.value().empty()) << e.what();
  }
}

}  // namespace

TEST(ValidateThrusterConfig, AcceptsAGoodConfigAndNamesTheBrokenField) {
  EXPECT_NO_THROW(validate(two_thrusters()));
  auto c = two_thrusters();
  c.thrusters[1].max_thrust = 0;
  expect_invalid(c, "thrusters[1].max_thrust", "positive");
  c = two_thrusters();
  c.thrusters[0].isp = -1;
  expect_invalid(c, "thrusters[0].isp", "positive");
  c = two_thrusters();
  c.thrusters[1].name = "A";
  expect_invalid(c, "thrusters[1].name", "duplicate");
  c = two_thrusters();
  c.thrusters[0].position_B = {1.02, 0, 0};  // body box is 2 m, tolerance 0.01 m
  expect_invalid(c, "thrusters[0].position", "outside");
  c.thrusters[0].position_B = {1.0 + 0.5 * kBoxTolerance, 0, 0};
  EXPECT_NO_THROW(validate(c));
  c = two_thrusters();
  c.thrusters[0].direction_B = {0, 2, 0};
  expect_invalid(c, "thrusters[0].direction", "unit");
  c = two_thrusters();
  c.thrusters[0].min_on_time = -0.1;
  expect_invalid(c, "thrusters[0].min_on_time", "negative");
  c = two_thrusters();
  c.body_size.y() = 0;
  expect_invalid(c, "body.size", "positive");
  c = two_thrusters();
  c.com_B.clear();
  expect_invalid(c, "com", "non-empty");
  c = two_thrusters();
  c.plume_half_angle = 2;
  expect_invalid(c, "plume_half_angle", "90");
  c = two_thrusters();
  c.gain = 0;
  expect_invalid(c, "control.gain", "positive");
  c = two_thrusters();
  c.thrusters.clear();
  expect_invalid(c, "thrusters", "non-empty");
  c = two_thrusters();
  c.appendages.push_back({"wing", {0, 3, 0}, {1, 0, 0}, {2, 0, 0}});
  expect_invalid(c, "appendages[0].half_edge_v", "parallel");
  c = two_thrusters();
  c.com_B = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(50, 0, 0)};
  expect_invalid(c, "com[1]", "outside");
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

TEST(ValidateThrusterConfig, ReportsEveryBrokenRuleAtOnce) {
  auto c = two_thrusters();
  c.thrusters[0].isp = -1;
  c.thrusters[1].max_thrust = 0;
  c.thrusters[1].name = "A";
  c.control_period = 0;
  try {
    validate(c);
    FAIL() << "accepted";
  } catch (const satlayout::InputError& e) {
    std::vector<std::string> keys;
    for (const auto& issue : e.issues()) keys.push_back(issue.where.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"control.period", "thrusters[0].isp", "thrusters[1].name",
                                              "thrusters[1].max_thrust"}));
    // One line per issue; the first line is what the first rule alone says.
    const std::string what = e.what();
    EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 3);
    EXPECT_EQ(what.substr(0, what.find('\n')), "control.period = 0: must be positive (s)");
  }
}
