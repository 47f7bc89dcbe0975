// Solar-radiation-pressure eccentricity and its control ΔV (docs/propulsion.md).
#include "satlayout/propulsion/eccentricity_control.hpp"

#include "satlayout/propulsion/geo_orbit.hpp"

#include <gtest/gtest.h>

#include <numbers>

using namespace satlayout::propulsion;

TEST(EccentricityControl, NaturalRadiusAndControlRate) {
  // 50 m^2, C_R = 1.3, 2500 kg: f = 4.56e-6 * 1.3 * 50 / 2500 = 1.1856e-7 m/s^2.
  const double f = solar_pressure_acceleration(50, 1.3, 2500);
  EXPECT_NEAR(f, 1.1856e-7, 1e-12);
  const double n_s = 2 * std::numbers::pi / kSiderealYear;
  const double radius = natural_eccentricity_radius(f);
  EXPECT_NEAR(radius, 1.5 * f / (geo_speed() * n_s), 1e-15);
  EXPECT_NEAR(radius, 2.9e-4, 0.1e-4);  // the typical size for a comsat
  // Uncontrolled (e_max = 0): ΔV per year = (v/2) x the circle's length 2π R = π v R.
  EXPECT_NEAR(eccentricity_control_delta_v_rate(f, 0) * kSiderealYear, std::numbers::pi * geo_speed() * radius, 1e-9);
  // Half the natural radius: half the ΔV; the whole radius or more: none.
  EXPECT_NEAR(eccentricity_control_delta_v_rate(f, 0.5 * radius), 0.5 * eccentricity_control_delta_v_rate(f, 0), 1e-20);
  EXPECT_EQ(eccentricity_control_delta_v_rate(f, radius * 1.001), 0);
}
