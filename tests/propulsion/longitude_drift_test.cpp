// East-west drift from the Earth's triaxiality against Soop's values (SPEC
// §5.1: about 2.06 m/s/yr at 120°E, 1.84 at 30°E, 1.47 at 60°W, ≈ 0 at the
// stable points 75°E and 105°W) and against the J22 term alone.
#include "satlayout/propulsion/longitude_drift.hpp"

#include "satlayout/propulsion/geo_orbit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace satlayout::propulsion;

namespace {
constexpr double kDeg = std::numbers::pi / 180;
double per_year(double lon_deg) { return east_west_delta_v_rate(lon_deg * kDeg) * kJulianYear; }
}  // namespace

TEST(LongitudeDrift, SoopsValuesWithinOnePercent) {
  EXPECT_NEAR(per_year(120), 2.06, 0.01 * 2.06);
  EXPECT_NEAR(per_year(30), 1.84, 0.01 * 1.84);
  EXPECT_NEAR(per_year(-60), 1.47, 0.01 * 1.47);
  // Near zero at the stable points: below 0.5 % of the largest value.
  EXPECT_LT(per_year(75), 0.01);
  EXPECT_LT(per_year(-105), 0.01);
}

TEST(LongitudeDrift, AcceleratesTowardTheStablePoints) {
  // East of a stable point the longitude accelerates west, west of it east.
  EXPECT_GT(longitude_acceleration(30 * kDeg), 0);
  EXPECT_LT(longitude_acceleration(120 * kDeg), 0);
  EXPECT_GT(longitude_acceleration(-150 * kDeg), 0);
  EXPECT_LT(longitude_acceleration(-60 * kDeg), 0);
  // Largest near 0.0017-0.0020 deg/day^2 (Soop).
  const double deg_day2 = std::abs(longitude_acceleration(120 * kDeg)) * kDay * kDay / kDeg;
  EXPECT_NEAR(deg_day2, 0.00198, 0.00005);
}

TEST(LongitudeDrift, DominatedByJ22) {
  // J22 alone: λ'' = 18 n² J22 (R/r)² sin 2(λ - λ22), J22 = 1.8155e-6, λ22 = -14.93 deg.
  // The degree-3 and 4 terms move it by up to about 17 %.
  const double n = geo_mean_motion(), ratio = kEarthRadius / kGeoRadius;
  const double c22 = 2.43914352398e-6 * std::sqrt(10.0 / 24), s22 = -1.40016683654e-6 * std::sqrt(10.0 / 24);
  const double j22 = std::hypot(c22, s22), l22 = 0.5 * std::atan2(s22, c22);
  for (int d = -180; d < 180; d += 10) {
    const double lon = d * kDeg;
    const double j22_only = 18 * n * n * j22 * ratio * ratio * std::sin(2 * (lon - l22));
    EXPECT_NEAR(longitude_acceleration(lon), j22_only, 0.2 * 18 * n * n * j22 * ratio * ratio) << d;
  }
  EXPECT_NEAR(l22 / kDeg, -14.93, 0.01);
}
