// The mission profile's own rules (validate): each broken rule names the
// field as a key path of the input form, the value and the rule.
#include "satlayout/propulsion/mission_profile.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/propulsion/geo_orbit.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <numbers>

using namespace satlayout;
using namespace satlayout::propulsion;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

MissionProfile valid() {
  MissionProfile m;
  m.lifetime = 15 * kJulianYear;
  m.dry_mass = 1250;
  m.station_keeping.longitude = 30 * kDeg;
  m.station_keeping.inclination_drift.epoch_year = 2030;
  return m;
}

// The key path of the error validate() throws for a profile broken by `edit`.
std::string broken_key(const std::function<void(MissionProfile&)>& edit) {
  MissionProfile m = valid();
  edit(m);
  try {
    validate(m);
  } catch (const InputError& e) {
    return e.where().key;
  }
  return "no error";
}

}  // namespace

TEST(MissionProfile, DefaultsAreValid) { EXPECT_NO_THROW(validate(valid())); }

TEST(MissionProfile, PhysicalBounds) {
  EXPECT_EQ(broken_key([](auto& m) { m.lifetime = 31 * kJulianYear; }), "lifetime");
  EXPECT_EQ(broken_key([](auto& m) { m.dry_mass = 0; }), "dry_mass");
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.longitude = 7; }), "station_keeping.longitude");
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.longitude_box = 0; }), "station_keeping.box.longitude");
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.inclination_box = 6 * kDeg; }),
            "station_keeping.box.inclination");
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.inclination_drift.epoch_year = 1800; }),
            "station_keeping.epoch");
  EXPECT_EQ(broken_key([](auto& m) {
              m.station_keeping.inclination_drift.model = InclinationDriftModel::constant;
              m.station_keeping.inclination_drift.rate = -1e-9;
            }),
            "station_keeping.inclination_drift");
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.srp_coefficient = 2.5; }),
            "station_keeping.solar_pressure.coefficient");
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.north_south_margin = 1.5; }),
            "station_keeping.north_south.margin");
  EXPECT_EQ(broken_key([](auto& m) { m.max_parasitic_ratio = -0.1; }), "burns.max_parasitic_ratio");
  EXPECT_EQ(broken_key([](auto& m) { m.apogee_raise = ApogeeRaise{1500, 0, 1, 0}; }), "apogee_raise.isp");
  EXPECT_EQ(broken_key([](auto& m) { m.apogee_raise = ApogeeRaise{9000, 3100, 1, 0}; }), "apogee_raise.delta_v");
  EXPECT_EQ(broken_key([](auto& m) { m.disposal = Disposal{-1, 0}; }), "disposal.raise");
  EXPECT_EQ(broken_key([](auto& m) {
              m.unloading = TorqueLine{};
              m.unloading->lever_arm = 1;
              m.unloading->efficiency = 0;
            }),
            "unloading.efficiency");
  EXPECT_EQ(broken_key([](auto& m) { m.propellant.oxidiser_density = 50; }), "propellant.density.oxidiser");
  EXPECT_EQ(broken_key([](auto& m) { m.propellant.ullage = 0.5; }), "propellant.ullage");
  EXPECT_EQ(broken_key([](auto& m) { m.propellant.fuel_tanks = 0; }), "propellant.tanks.fuel");
}

TEST(MissionProfile, CyclesMustKeepTheSatelliteInItsBox) {
  // 0.95 deg/yr at most: a 60-day cycle drifts 0.156 deg, beyond 2 x 0.05.
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.north_south_cycle = 60 * kDay; }),
            "station_keeping.north_south.cycle");
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.north_south_cycle = 14 * kDay; }), "no error");
  // At 30°E (0.0018 deg/day^2) a 30-day cycle spans 0.1 deg; the drift share is 0.025.
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.east_west_cycle = 30 * kDay; }),
            "station_keeping.east_west.cycle");
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.east_west_cycle = 14 * kDay; }), "no error");
  // The eccentricity's swing must leave room for the drift.
  EXPECT_EQ(broken_key([](auto& m) { m.station_keeping.eccentricity_max = 0.5 * 0.05 * kDeg; }),
            "station_keeping.eccentricity_max");
}

TEST(MissionProfile, ManeuversAndTanks) {
  EXPECT_EQ(broken_key([](auto& m) { m.maneuvers.push_back({"move", 5, BurnDirection::east, 16 * kJulianYear, 0}); }),
            "maneuvers[0].at");
  EXPECT_EQ(broken_key([](auto& m) {
              m.maneuvers.push_back({"move", 5, BurnDirection::east, kJulianYear, 0});
              m.maneuvers.push_back({"move", 5, BurnDirection::west, kJulianYear, 0});
            }),
            "maneuvers[1].name");
  EXPECT_EQ(broken_key([](auto& m) {
              m.center_of_mass = TankComModel{};
            }),
            "center_of_mass.tanks");
  EXPECT_EQ(broken_key([](auto& m) {
              m.unloading = TorqueLine{};
              m.unloading->axis_B = Eigen::Vector3d(1, 1, 0);
            }),
            "unloading.axis");
}
