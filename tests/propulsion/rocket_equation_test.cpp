// Tsiolkovsky on hand-computed cases.
#include "satlayout/propulsion/rocket_equation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace satlayout::propulsion;

TEST(RocketEquation, HandCase) {
  // 3000 kg, 50 m/s, c = 2845 m/s: 3000 (1 - exp(-50/2845)) = 52.263 kg.
  EXPECT_NEAR(rocket_propellant(3000, 50, 2845), 52.26347486967, 1e-9);
  // Apogee raise: 1500 m/s at c = 3138.1 m/s (320 s) from 3500 kg: 1329.90 kg.
  EXPECT_NEAR(rocket_propellant(3500, 1500, 320 * 9.80665), 3500 * (1 - std::exp(-1500 / (320 * 9.80665))), 1e-9);
  EXPECT_NEAR(rocket_propellant(3500, 1500, 320 * 9.80665), 1329.905, 0.001);
}

TEST(RocketEquation, InverseAndSplitting) {
  const double m0 = 2500, c = 2900;
  const double mp = rocket_propellant(m0, 40, c);
  EXPECT_NEAR(rocket_delta_v(m0, m0 - mp, c), 40, 1e-10);
  // Two burns of 20 m/s burn what one of 40 m/s does.
  const double first = rocket_propellant(m0, 20, c);
  EXPECT_NEAR(first + rocket_propellant(m0 - first, 20, c), mp, 1e-10);
  // Small burns keep their precision: m0 (x - x²/2 + x³/6) with x = ΔV / c.
  const double x = 0.01 / c;
  EXPECT_NEAR(rocket_propellant(m0, 0.01, c), m0 * (x - x * x / 2 + x * x * x / 6), 1e-15 * m0 * x);
  EXPECT_EQ(rocket_propellant(m0, 0, c), 0);
}
