// The GEO orbit's speed and the ΔV of its plane changes and raises (SPEC §5.1).
#include "satlayout/propulsion/geo_orbit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace satlayout::propulsion;

namespace {
constexpr double kDeg = std::numbers::pi / 180;
}

TEST(GeoOrbit, SpeedAndMeanMotion) {
  EXPECT_NEAR(geo_speed(), 3074.7, 0.05);  // SPEC §5.1
  // One revolution a sidereal day (86 164.1 s).
  EXPECT_NEAR(2 * std::numbers::pi / geo_mean_motion(), 86164.1, 0.5);
  EXPECT_NEAR(geo_speed(), geo_mean_motion() * kGeoRadius, 1e-9);
}

TEST(GeoOrbit, NorthSouthDeltaVIsSpeedTimesInclination) {
  // ΔV = v Δi: 53.7 m/s per degree (SPEC §5.1). The exact plane change
  // 2 v sin(Δi/2) is below v Δi by Δi²/24 relative.
  EXPECT_NEAR(plane_change_delta_v(1 * kDeg), 53.7, 0.05);
  for (const double di : {0.01 * kDeg, 0.1 * kDeg, 0.9 * kDeg}) {
    const double v_di = geo_speed() * di;
    EXPECT_NEAR(plane_change_delta_v(di), v_di, v_di * di * di / 24 * 1.001) << di;
    EXPECT_LE(plane_change_delta_v(di), v_di);
  }
  // 0.75 to 0.95 deg a year: about 40 to 51 m/s a year.
  EXPECT_NEAR(plane_change_delta_v(0.75 * kDeg), 40.2, 0.1);
  EXPECT_NEAR(plane_change_delta_v(0.95 * kDeg), 51.0, 0.1);
}

TEST(GeoOrbit, DisposalRaise) {
  // +300 km: ≈ 11 m/s (SPEC §5.1), v Δa / (2 r).
  EXPECT_NEAR(orbit_raise_delta_v(300e3), geo_speed() * 300e3 / (2 * kGeoRadius), 1e-12);
  EXPECT_NEAR(orbit_raise_delta_v(300e3), 10.94, 0.01);
}
