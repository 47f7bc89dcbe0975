// Manoeuvre files: every example reads and validates; bad input names file, line, key and rule.
#include "satlayout/attitude/maneuver_reader.hpp"

#include "satlayout/attitude/attitude_error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "attitude_test_support.hpp"

using namespace satlayout;
using namespace satlayout::attitude;

namespace {
constexpr double kDeg = std::numbers::pi / 180;

Maneuver parse(const std::string& text) { return read_maneuver(load_spec_text(text, "m.yaml")); }

std::string error_of(const std::string& text) {
  try {
    const auto m = parse(text);
    m.validate(attitude_testing::study_t_reference());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(ManeuverReader, EveryExampleReadsAndValidates) {
  const auto config = attitude_testing::study_t_reference();
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/maneuvers")) {
    if (e.path().extension() != ".yaml") continue;
    const auto m = read_maneuver_file(e.path().string());
    EXPECT_NO_THROW(m.validate(config)) << e.path();
    EXPECT_FALSE(m.segments.empty());
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(ManeuverReader, ReadsEveryField) {
  const auto m = parse(R"(
name: t
initial: {attitude: {quaternion: [1, 0, 0, 0]}, rates: [2 deg/s, -2 deg/s, 0]}
controller: {preset: study_t, damping_ratio: 0.8, dead_band: 0.05 deg, allocation: lp, min_on_time: carry, period: 0.1 s}
disturbances:
  gravity_gradient: true
  solar_pressure: {reflectivity: 0.3, sun_declination: 23.44 deg, sun_angle: 90 deg}
  constant_torque: [0, 0, 1e-4]
  thruster_errors: [{name: T1, tilt: [0, 0.5 deg, 0], thrust_error: -0.03}]
sequence:
  - {type: slew, duration: 2 min, target: {euler_deg: [5, 0, 0], sequence: XYZ}}
  - {type: hold, duration: 1 h}
settling_band: 0.05 deg
monte_carlo: {inertia: 0.1, com: 2 cm, misalignment: 1 deg, thrust: 0.05}
)");
  EXPECT_NEAR(m.initial_rates_B.x(), 2 * kDeg, 1e-15);
  EXPECT_EQ(m.controller.gain_mode, GainMode::proportional_gain);
  EXPECT_EQ(m.controller.proportional_gain, Eigen::Vector3d::Constant(600));
  EXPECT_EQ(m.controller.allocation, thrusters::AllocationMethod::lp);
  EXPECT_EQ(m.controller.min_on_time_policy, thrusters::MinOnTimePolicy::carry);
  EXPECT_NEAR(*m.controller.period, 0.1, 1e-15);
  EXPECT_NEAR(m.controller.dead_band, 0.05 * kDeg, 1e-15);
  EXPECT_TRUE(m.disturbances.gravity_gradient);
  EXPECT_TRUE(m.disturbances.solar_pressure);
  EXPECT_NEAR(m.disturbances.sun.initial_angle, 90 * kDeg, 1e-15);
  EXPECT_NEAR(m.disturbances.thruster_errors.at(0).tilt.y(), 0.5 * kDeg, 1e-15);
  EXPECT_NEAR(m.duration(), 120 + 3600, 1e-9);
  EXPECT_NEAR(error_angle(identity_quaternion(), *m.segments[0].target), 5 * kDeg, 1e-14);
  EXPECT_NEAR(m.monte_carlo.com, 0.02, 1e-15);
}

TEST(ManeuverReader, BadInputNamesKeyAndRule) {
  const std::string head = "controller: {natural_frequency: 0.1}\n";
  EXPECT_NE(error_of(head + "sequence: [{type: slew, duration: 10 s}]").find("sequence[0].target"), std::string::npos);
  EXPECT_NE(error_of(head + "sequence: [{type: hold, duration: 10 s, wobble: 1}]").find("wobble"), std::string::npos);
  EXPECT_NE(error_of(head + "sequence: [{type: hold, duration: -1 s}]").find("must be positive"), std::string::npos);
  EXPECT_NE(error_of(head + "sequence: [{type: hold, duration: 3 m}]").find("duration"), std::string::npos);
  EXPECT_NE(error_of("controller: none\nsequence: [{type: hold, duration: 1 s}]").find("coast"), std::string::npos);
  EXPECT_NE(error_of("controller: {preset: study_t, natural_frequency: 0.1}\nsequence: [{type: hold, duration: 1 s}]")
                .find("exactly one"),
            std::string::npos);
  const auto e = error_of(head + "disturbances: {thruster_errors: [{name: T9}]}\nsequence: [{type: hold, duration: 1 s}]");
  EXPECT_NE(e.find("T9"), std::string::npos) << e;
  const auto seq = error_of(head + "sequence: [{type: slew, duration: 1 s, target: {euler_deg: [1, 2, 3], sequence: XXY}}]");
  EXPECT_NE(seq.find("m.yaml:"), std::string::npos) << seq;
  EXPECT_NE(seq.find("sequence"), std::string::npos) << seq;
}

TEST(ManeuverValidate, ReportsEveryInconsistencyAtOnce) {
  // Read from a file the form is right; against the configuration three
  // rules break: two unknown thruster names and a sample interval below the
  // control period.
  const auto m = parse(
      "controller: {natural_frequency: 0.1}\n"
      "disturbances: {thruster_errors: [{name: T9}, {name: T8}]}\n"
      "sample_interval: 0.01 s\n"
      "sequence: [{type: hold, duration: 1 s}]\n");
  try {
    m.validate(attitude_testing::study_t_reference());
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 3u) << e.what();
    EXPECT_EQ(e.issues()[0].where.key, "sample_interval");
    EXPECT_EQ(e.issues()[1].where.key, "disturbances.thruster_errors[0].name");
    EXPECT_EQ(e.issues()[2].value, "T8");
    EXPECT_EQ(e.issues()[2].where.file, "m.yaml");
  }
}
