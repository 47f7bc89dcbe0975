// The station-keeping plan: cycles from the box, the yearly ΔV against the
// drift models, the burn directions in the body frame.
#include "satlayout/propulsion/station_keeping.hpp"

#include "satlayout/propulsion/eccentricity_control.hpp"
#include "satlayout/propulsion/geo_orbit.hpp"
#include "satlayout/propulsion/longitude_drift.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace satlayout::propulsion;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

StationKeepingSpec constant_drift(double lon_deg, double rate_deg_yr) {
  StationKeepingSpec s;
  s.longitude = lon_deg * kDeg;
  s.inclination_drift.model = InclinationDriftModel::constant;
  s.inclination_drift.rate = rate_deg_yr * kDeg / kJulianYear;
  return s;
}

double total(const StationKeepingPlan& p, StationKeepingKind k) {
  double dv = 0;
  for (const auto& e : p.events)
    if (e.kind == k) dv += e.delta_v;
  return dv;
}

}  // namespace

TEST(StationKeeping, BodyDirections) {
  // +X east (velocity), +Y south (-orbit normal), per docs/attitude-simulation.md.
  EXPECT_EQ(burn_direction_B(BurnDirection::east), Eigen::Vector3d::UnitX());
  EXPECT_EQ(burn_direction_B(BurnDirection::west), -Eigen::Vector3d::UnitX());
  EXPECT_EQ(burn_direction_B(BurnDirection::north), -Eigen::Vector3d::UnitY());
  EXPECT_EQ(burn_direction_B(BurnDirection::south), Eigen::Vector3d::UnitY());
  for (const auto d : kAllBurnDirections) {
    EXPECT_EQ(satlayout::find_enum<BurnDirection>(satlayout::enum_name(d)), d);
    EXPECT_EQ(burn_direction_B(opposite(d)), -burn_direction_B(d));
  }
  EXPECT_EQ(satlayout::find_enum<BurnDirection>("up"), std::nullopt);
}

TEST(StationKeeping, NorthSouthCycleFromTheBoxAndYearlyDeltaV) {
  auto s = constant_drift(19.2, 0.85);
  const double life = 10 * kJulianYear;
  const auto plan = plan_station_keeping(s, life);
  // The drift crosses the box (2 x 0.05 deg) in 0.1 / 0.85 yr.
  EXPECT_NEAR(plan.north_south_cycle, 2 * 0.05 / 0.85 * kJulianYear, 1e-6);
  // Each burn cancels one cycle's drift: ΔV = 2 v sin(Δi/2) ≈ v Δi.
  const int burns = static_cast<int>(life / plan.north_south_cycle);
  EXPECT_NEAR(total(plan, StationKeepingKind::north_south), burns * plane_change_delta_v(0.1 * kDeg), 1e-9);
  EXPECT_NEAR(total(plan, StationKeepingKind::north_south) / (burns * plan.north_south_cycle / kJulianYear),
              geo_speed() * 0.85 * kDeg, 1e-3);
  // Alternate: north first, then south.
  int north = 0, south = 0;
  for (const auto& e : plan.events)
    if (e.kind == StationKeepingKind::north_south) (e.direction == BurnDirection::north ? north : south)++;
  EXPECT_EQ(north + south, burns);
  EXPECT_LE(std::abs(north - south), 1);
  for (const auto& e : plan.events)
    if (e.kind == StationKeepingKind::north_south) {
      EXPECT_EQ(e.direction, BurnDirection::north);  // the first
      break;
    }
  // A given cycle is used as given.
  s.north_south_cycle = 14 * kDay;
  EXPECT_NEAR(plan_station_keeping(s, life).north_south_cycle, 14 * kDay, 0);
}

TEST(StationKeeping, EastWestCycleAndDeltaV) {
  const auto s = constant_drift(120, 0.85);
  const auto plan = plan_station_keeping(s, 5 * kJulianYear);
  // Quarter of the box for e (default), the rest for the drift parabola.
  EXPECT_NEAR(plan.eccentricity_max, 0.25 * 0.05 * kDeg, 1e-15);
  EXPECT_NEAR(plan.drift_box, 0.025 * kDeg, 1e-15);
  const double a = std::abs(longitude_acceleration(120 * kDeg));
  EXPECT_NEAR(plan.east_west_cycle, 4 * std::sqrt(plan.drift_box / a), 1e-6);
  // 120°E accelerates west (λ'' < 0): a retrograde (west) burn lowers the orbit and speeds it east.
  for (const auto& e : plan.events) {
    if (e.kind == StationKeepingKind::east_west) {
      EXPECT_EQ(e.direction, BurnDirection::west);
    }
  }
  // Drift ΔV per year: (r/3) |λ''|, about 2.06 m/s/yr at 120°E.
  const int cycles = static_cast<int>(5 * kJulianYear / plan.east_west_cycle);
  EXPECT_NEAR(total(plan, StationKeepingKind::east_west) / (cycles * plan.east_west_cycle) * kJulianYear, 2.056, 0.01);
  // At a stable point the derived cycle is capped.
  EXPECT_NEAR(plan_station_keeping(constant_drift(75.1, 0.85), kJulianYear).east_west_cycle, kMaxEastWestCycle, 0);
  EXPECT_EQ(plan_station_keeping(constant_drift(30, 0.85), kJulianYear).events.back().kind,
            StationKeepingKind::east_west);
}

TEST(StationKeeping, EventsAreChronologicalNorthSouthFirst) {
  auto s = constant_drift(30, 0.85);
  s.north_south_cycle = 14 * kDay;
  s.east_west_cycle = 7 * kDay;
  const auto plan = plan_station_keeping(s, kJulianYear);
  ASSERT_FALSE(plan.events.empty());
  for (std::size_t i = 1; i < plan.events.size(); ++i) {
    EXPECT_LE(plan.events[i - 1].time, plan.events[i].time);
    if (plan.events[i - 1].time == plan.events[i].time) {
      EXPECT_EQ(plan.events[i - 1].kind, StationKeepingKind::north_south);
    }
  }
  EXPECT_EQ(plan.events.size(), static_cast<std::size_t>(26 + 52));
}

TEST(StationKeeping, EccentricityDeltaVPerCycle) {
  auto s = constant_drift(30, 0.85);
  EXPECT_EQ(eccentricity_delta_v(s, 2500, 14 * kDay), 0);  // no area, no control
  s.srp_area = 50;
  s.srp_coefficient = 1.3;
  const double f = solar_pressure_acceleration(50, 1.3, 2500);
  EXPECT_NEAR(eccentricity_delta_v(s, 2500, 14 * kDay),
              eccentricity_control_delta_v_rate(f, 0.25 * 0.05 * kDeg) * 14 * kDay, 1e-12);
  // A lighter satellite has a larger area-to-mass ratio.
  EXPECT_GT(eccentricity_delta_v(s, 2000, 14 * kDay), eccentricity_delta_v(s, 2500, 14 * kDay));
}
