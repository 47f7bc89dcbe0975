// Reading thruster-configuration files: the examples, every input rule, and
// study T's angle convention.
#include "satlayout/thrusters/thruster_reader.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "satlayout/core/error.hpp"

using namespace satlayout;
using namespace satlayout::thrusters;

namespace {

std::string example(const std::string& f) { return std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/" + f; }

const char* kHead =
    "body: {size: [2, 2, 2], frame_origin: body_centre}\n"
    "com: [0, 0, 0]\n"
    "thruster_defaults: {max_thrust: 10 N, isp: 2845 N*s/kg, min_on_time: 3 ms}\n";

ThrusterConfig read_text(const std::string& body) {
  return read_thruster_config(load_spec_text(std::string(kHead) + body, "case.yaml"));
}

// Reads and expects an InputError whose message contains `where` and `what`.
void expect_error(const std::string& yaml, const std::string& where, const std::string& what, bool with_head = true) {
  try {
    read_thruster_config(load_spec_text(with_head ? std::string(kHead) + yaml : yaml, "case.yaml"));
    ADD_FAILURE() << "no error for:\n" << yaml;
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(where), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

}  // namespace

TEST(ThrusterReader, ReferenceExampleReproducesArefExactly) {
  const auto c = read_thruster_config_file(example("reference-6.yaml"));
  Eigen::Matrix<double, 3, 6> A_ref;
  A_ref << -1, 1, -1, 1, 0, 0,  //
      0, 0, 0, 0, 1, -1,        //
      -1, 1, 1, -1, 0, 0;
  EXPECT_EQ(torque_matrix(c, c.com_B.front()), A_ref);
  EXPECT_EQ(c.thrusters.size(), 6u);
  EXPECT_DOUBLE_EQ(c.thrusters[0].max_thrust, 10);
  EXPECT_NEAR(c.thrusters[0].mass_flow(), 3.5e-3, 1e-15);
  EXPECT_DOUBLE_EQ(c.thrusters[0].min_on_time, 0.003);
  EXPECT_DOUBLE_EQ(c.control_period, 0.2);
  EXPECT_DOUBLE_EQ(c.gain, 600);
  EXPECT_EQ(c.frame_origin, FrameOrigin::body_centre);
  EXPECT_EQ(c.appendages.size(), 2u);
  EXPECT_NEAR(c.plume_half_angle, 15 * std::numbers::pi / 180, 1e-15);
}

TEST(ThrusterReader, OtherExamplesRead) {
  const auto g = read_thruster_config_file(example("geo-12.yaml"));
  EXPECT_EQ(g.thrusters.size(), 12u);
  EXPECT_EQ(g.com_B.size(), 2u);
  // A5: alpha = 0, beta = 170 deg -> d = (cos 170, 0, sin 170).
  EXPECT_LE((g.thrusters[4].direction_B - Eigen::Vector3d(-std::cos(0.1745329251994330), 0,
                                                           std::sin(0.1745329251994330)))
                .norm(),
            1e-15);
  const auto t = read_thruster_config_file(example("tetra-4.yaml"));
  EXPECT_EQ(t.thrusters.size(), 4u);
  for (const auto& th : t.thrusters) EXPECT_NEAR(th.direction_B.norm(), 1, 1e-15);
  // The four torque vectors sum to zero (a tetrahedron around the origin).
  EXPECT_LE(torque_matrix(t, t.com_B.front()).rowwise().sum().norm(), 1e-7);
}

TEST(ThrusterReader, StudyTAngleConvention) {
  const double d = std::numbers::pi / 180;
  EXPECT_LE((direction_from_angles(0, 0) - Eigen::Vector3d::UnitX()).norm(), 1e-15);
  EXPECT_LE((direction_from_angles(90 * d, 0) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LE((direction_from_angles(0, 90 * d) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  const auto c = read_text("thrusters:\n  - {name: a, position: [1, 0, 0], alpha: 30 deg, beta: 45 deg}\n");
  EXPECT_LE((c.thrusters[0].direction_B - direction_from_angles(30 * d, 45 * d)).norm(), 1e-15);
}

TEST(ThrusterReader, NonUnitDirectionIsNormalisedAndMassFlowGivesIsp) {
  const auto c = read_text(
      "thrusters:\n  - {name: a, position: [1, 0, 0], direction: [0, 3, 4], mass_flow: 2 g/s}\n");
  EXPECT_LE((c.thrusters[0].direction_B - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 1e-15);
  EXPECT_NEAR(c.thrusters[0].isp, 10 / 2e-3, 1e-9);
}

TEST(ThrusterReader, SeveralComsAndInterfaceOrigin) {
  const auto c = read_thruster_config(load_spec_text(
      "body: {size: [2, 2, 3], frame_origin: interface_centre}\n"
      "com: [[0, 0, 1.5], [0.1, 0, 1.4]]\n"
      "thrusters:\n  - {name: a, position: [1, 0, 3], direction: [0, 1, 0], max_thrust: 1, isp: 2000, "
      "min_on_time: 0}\n",
      "case.yaml"));
  EXPECT_EQ(c.com_B.size(), 2u);
  EXPECT_EQ(c.body_center_B, Eigen::Vector3d(0, 0, 1.5));
}

TEST(ThrusterReader, BadInputIsAnInputErrorWithLineAndRule) {
  const std::string t = "thrusters:\n  - {name: a, position: [1, 0, 0], direction: [0, 1, 0]";
  expect_error(t + ", direction2: 1}\n", "case.yaml:5:", "direction2");                  // unknown key
  expect_error("thrusters:\n  - {name: a, position: [1, 0, 0], direction: [0, 0, 0]}\n", "case.yaml:5:",
               "zero-length");
  expect_error(t + ", max_thrust: 0}\n", "case.yaml:5:", "must be positive");
  expect_error(t + ", max_thrust: -3 N}\n", "case.yaml:5:", "must be positive");
  expect_error(t + ", max_thrust: .nan}\n", "case.yaml:5:", "not a number");
  expect_error("thrusters:\n  - {name: a, position: [1, .nan, 0], direction: [0, 1, 0]}\n", "case.yaml:5:",
               "not a number");
  expect_error(t + "}\n  - {name: a, position: [-1, 0, 0], direction: [0, 1, 0]}\n", "case.yaml:6:", "duplicate");
  expect_error("thrusters:\n  - {name: a, position: [1.02, 0, 0], direction: [0, 1, 0]}\n", "case.yaml:5:",
               "outside");
  // A time where a force belongs: the message names the key, the unit's dimension and the one expected.
  expect_error(t + ", max_thrust: 10 s}\n", "case.yaml:5:", "max_thrust");
  expect_error(t + ", max_thrust: 10 s}\n", "case.yaml:5:", "unit 's' has dimension s, expected N (m*kg*s^-2)");
  expect_error("thrusters:\n  - {name: a, position: [1 m, 0 N, 0], direction: [0, 1, 0]}\n", "case.yaml:5:",
               "unit 'N' has dimension m*kg*s^-2, expected m");
  expect_error(t + ", alpha: 10 deg}\n", "case.yaml:5:", "not both");
  expect_error("thrusters:\n  - {name: a, position: [1, 0, 0], alpha: 10 deg}\n", "case.yaml:5:", "together");
  expect_error(t + ", mass_flow: 3 g/s, isp: 2000}\n", "case.yaml:5:", "not both");
  expect_error("thrusters: []\n", "case.yaml:4:", "non-empty");
  expect_error("thrusters:\n  - {name: a, position: [1, 0, 0], direction: [0, 1, 0]}\nextra: 1\n", "case.yaml:6:",
               "extra");
  expect_error("body: {size: [2, 2, 2]}\ncom: [0, 0, 0]\nthrusters: []\n", "case.yaml:1:", "frame_origin", false);
  expect_error("body: {size: [2, 0, 2], frame_origin: body_centre}\ncom: [0,0,0]\nthrusters: []\n", "case.yaml:1:",
               "positive", false);
  expect_error("body: {size: [2, 2, 2], frame_origin: middle}\ncom: [0,0,0]\nthrusters: []\n", "case.yaml:1:",
               "body_centre", false);
  expect_error(t + "}\ncontrol: {period: 0}\n", "case.yaml:6:", "positive");
  expect_error(t + "}\nplume_half_angle: 95 deg\n", "case.yaml:6:", "[0, 90)");
  expect_error(t + "}\nappendages:\n  - {name: p, center: [0, 3, 0], half_edge_u: [1, 0, 0], half_edge_v: [2, 0, 0]}\n",
               "case.yaml:7:", "parallel");
}

TEST(ThrusterReader, TooManyThrustersIsAnError) {
  std::string yaml = "thrusters:\n";
  for (int i = 0; i <= kMaxThrusters; ++i)
    yaml += "  - {name: t" + std::to_string(i) + ", position: [1, 0, 0], direction: [0, 1, 0]}\n";
  expect_error(yaml, "case.yaml:5:", "at most");
}

TEST(ThrusterReader, EveryModelRuleBrokenIsReportedAtItsOwnLine) {
  const std::string yaml =
      "thrusters:\n"
      "  - {name: T1, position: [5, 0, 0], direction: [1, 0, 0]}\n"
      "  - {name: T1, position: [0, 0, 1], direction: [0, 1, 0]}\n"
      "  - {name: T3, position: [0, 0, -9], direction: [0, 0, 1]}\n"
      "appendages: [{name: A, center: [0, 3, 0], half_edge_u: [0, 0, 0], half_edge_v: [0, 0, 1]}]\n";
  try {
    read_text(yaml);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    ASSERT_EQ(e.issues().size(), 4u) << what;
    EXPECT_EQ(what,
              "case.yaml:5:26: thrusters[0].position = [5, 0, 0]: the thruster lies outside the 2 x 2 x 2 m body box "
              "by more than 0.01 m\n"
              "case.yaml:6:12: thrusters[1].name = T1: duplicate thruster name\n"
              "case.yaml:7:26: thrusters[2].position = [0, 0, -9]: the thruster lies outside the 2 x 2 x 2 m body box "
              "by more than 0.01 m\n"
              "case.yaml:8:56: appendages[0].half_edge_u = [0, 0, 0]: must not be a zero-length vector");
  }
}
