// Mission-profile files: the examples read; units (years, deg/yr, N*m*s,
// kg/m^3, m/s, an Isp in s); bad input names file, line, key and rule.
#include "satlayout/propulsion/mission_profile_reader.hpp"

#include "satlayout/propulsion/geo_orbit.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

using namespace satlayout;
using namespace satlayout::propulsion;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

const char* kMinimal = R"(lifetime: 15 years
dry_mass: 1250 kg
station_keeping:
  longitude: 30 deg
  epoch: 2030.0
)";

MissionProfile parse(const std::string& text) { return read_mission_profile(load_spec_text(text, "p.yaml")); }

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(MissionProfileReader, ExamplesRead) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/propulsion")) {
    if (e.path().extension() != ".yaml") continue;
    const auto m = read_mission_profile_file(e.path().string());
    EXPECT_FALSE(m.name.empty()) << e.path();
    ++n;
  }
  EXPECT_GE(n, 2);
}

TEST(MissionProfileReader, ReadsEveryFieldInItsUnits) {
  const auto m = read_mission_profile_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/propulsion/geo-comsat-15y.yaml");
  EXPECT_NEAR(m.lifetime, 15 * 365.25 * 86400, 1e-6);
  EXPECT_EQ(m.dry_mass, 1250);
  EXPECT_NEAR(m.station_keeping.longitude, 30 * kDeg, 1e-15);
  EXPECT_NEAR(m.station_keeping.longitude_box, 0.05 * kDeg, 1e-15);
  EXPECT_EQ(m.station_keeping.inclination_drift.model, InclinationDriftModel::luni_solar);
  EXPECT_EQ(m.station_keeping.inclination_drift.epoch_year, 2030.0);
  EXPECT_EQ(m.station_keeping.srp_area, 45);
  ASSERT_TRUE(m.apogee_raise);
  EXPECT_NEAR(m.apogee_raise->exhaust_velocity, 321 * kStandardGravity, 1e-9);  // "321 s"
  EXPECT_EQ(m.apogee_raise->delta_v, 1500);
  ASSERT_TRUE(m.disposal);
  EXPECT_EQ(m.disposal->raise, 300e3);
  ASSERT_TRUE(m.unloading);
  EXPECT_EQ(m.unloading->momentum_per_day, 1.5);
  EXPECT_EQ(m.unloading->threshold, 10);
  ASSERT_EQ(m.maneuvers.size(), 1u);
  EXPECT_EQ(m.maneuvers[0].direction, BurnDirection::west);
  EXPECT_NEAR(m.maneuvers[0].time, 7 * 365.25 * 86400, 1e-6);
  EXPECT_EQ(m.propellant.oxidiser_density, 1440);
  EXPECT_FALSE(m.center_of_mass);
}

TEST(MissionProfileReader, ConstantDriftAndAutoArm) {
  const auto m = parse(std::string(R"(lifetime: 12 yr
dry_mass: 1.4 t
station_keeping:
  longitude: -1.0471975511965976
  inclination_drift: 0.85 deg/yr
  north_south: {thrust: south, cycle: 2 days}
burns: {min_on_time: carry, samples: 9}
unloading: {momentum_per_day: 2000 N*mm*s, lever_arm: auto, axis: [0, 2, 0], isp: 2845 m/s}
center_of_mass: {dry: [0, 0, 100 mm], tanks: [{name: ox, position: [0, 0, 0.3], load: 900 kg}]}
)"));
  EXPECT_EQ(m.station_keeping.inclination_drift.model, InclinationDriftModel::constant);
  EXPECT_NEAR(m.station_keeping.inclination_drift.rate, 0.85 * kDeg / (365.25 * 86400), 1e-20);
  EXPECT_EQ(m.station_keeping.north_south_thrust, NorthSouthThrust::south);
  EXPECT_EQ(m.station_keeping.north_south_cycle, 2 * 86400);
  EXPECT_EQ(m.min_on_time, thrusters::MinOnTimePolicy::carry);
  EXPECT_EQ(m.allocation_samples, 9);
  ASSERT_TRUE(m.unloading);
  EXPECT_EQ(m.unloading->lever_arm, 0);
  EXPECT_EQ(m.unloading->axis_B, Eigen::Vector3d::UnitY());
  EXPECT_NEAR(m.unloading->momentum_per_day, 2, 1e-12);
  EXPECT_EQ(m.unloading->exhaust_velocity, 2845);
  ASSERT_TRUE(m.center_of_mass);
  EXPECT_NEAR(m.center_of_mass->dry_com_B.z(), 0.1, 1e-15);
  EXPECT_EQ(m.dry_mass, 1400);
}

TEST(MissionProfileReader, BadInputNamesFileLineKeyAndRule) {
  const std::string base = kMinimal;
  EXPECT_EQ(error_of(base), "no error");
  // Unknown key.
  EXPECT_NE(error_of(base + "lifetimes: 3 years\n").find("p.yaml:6"), std::string::npos) << error_of(base + "lifetimes: 3 years\n");
  // A unit of the wrong dimension.
  const std::string bad_unit = error_of("lifetime: 15 m\ndry_mass: 1 kg\nstation_keeping: {longitude: 0, epoch: 2030}\n");
  EXPECT_NE(bad_unit.find("p.yaml:1"), std::string::npos) << bad_unit;
  EXPECT_NE(bad_unit.find("lifetime"), std::string::npos) << bad_unit;
  // A physical bound (validate), reported at the key's line.
  const std::string long_life = error_of("lifetime: 31 years\ndry_mass: 1 kg\nstation_keeping: {longitude: 0, epoch: 2030}\n");
  EXPECT_NE(long_life.find("p.yaml:1"), std::string::npos) << long_life;
  EXPECT_NE(long_life.find("30] yr"), std::string::npos) << long_life;
  const std::string density = error_of(base + "propellant: {density: {oxidiser: 14400 kg/m^3}}\n");
  EXPECT_NE(density.find("p.yaml:6"), std::string::npos) << density;
  EXPECT_NE(density.find("propellant.density.oxidiser"), std::string::npos) << density;
  // The luni-solar model needs its epoch; a constant rate takes none.
  EXPECT_NE(error_of("lifetime: 1 yr\ndry_mass: 1 kg\nstation_keeping: {longitude: 0}\n").find("epoch"), std::string::npos);
  EXPECT_NE(error_of("lifetime: 1 yr\ndry_mass: 1 kg\nstation_keeping: {longitude: 0, inclination_drift: 1 deg/yr, epoch: 2030}\n")
                .find("only the luni_solar"),
            std::string::npos);
  // An Isp that is neither a time nor a velocity.
  EXPECT_NE(error_of(base + "apogee_raise: {delta_v: 1500 m/s, isp: 3 kg}\n").find("Isp in s"), std::string::npos);
  // A cycle that lets the satellite leave its box.
  const std::string cycle = error_of(base.substr(0, base.size() - 1) + "\n  north_south: {cycle: 90 day}\n");
  EXPECT_NE(cycle.find("p.yaml:6"), std::string::npos) << cycle;
  EXPECT_NE(cycle.find("more than the box allows"), std::string::npos) << cycle;
  // lever_arm auto needs an axis.
  EXPECT_NE(error_of(base + "unloading: {momentum_per_day: 1 N*m*s, lever_arm: auto}\n").find("axis"), std::string::npos);
  EXPECT_NE(error_of(base + "maneuvers: [{name: m, delta_v: 1 m/s, direction: up, at: 1 yr}]\n").find("east"),
            std::string::npos);
  // `reallocate` re-allocates a torque demand; the burns' 6-row allocation has no such step.
  const std::string policy = error_of(base + "burns: {min_on_time: reallocate}\n");
  EXPECT_NE(policy.find("p.yaml:6"), std::string::npos) << policy;
  EXPECT_NE(policy.find("min_on_time"), std::string::npos) << policy;
  EXPECT_NE(policy.find("drop, round_up, carry"), std::string::npos) << policy;
  EXPECT_EQ(parse(base + "burns: {min_on_time: carry}\n").min_on_time, thrusters::MinOnTimePolicy::carry);
}
