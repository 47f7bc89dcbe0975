// The inclination drift: the luni-solar model against its scalar textbook
// form and the published range (SPEC §5.1: 0.75 to 0.95 deg a year over the
// 18.6-year cycle of the Moon's node); the constant model.
#include "satlayout/propulsion/inclination_drift.hpp"

#include "satlayout/propulsion/geo_orbit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace satlayout::propulsion;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
double deg_per_year(double rad_per_s) { return rad_per_s * kJulianYear / kDeg; }
// The year the Moon's ascending node passes the vernal equinox (its orbit then
// leans 23.44 + 5.145 deg on the equator): 2000 + 125.04452 / 19.34136261.
constexpr double kNodeAtEquinox = 2000 + 125.04452 / 19.34136261;

}  // namespace

TEST(InclinationDrift, RangeOverTheNodeCycleIsPointSevenFiveToPointNineFive) {
  double lo = 1e9, hi = 0, year_of_max = 0;
  for (double y = 2000; y < 2000 + 18.61; y += 0.01) {
    const double r = deg_per_year(luni_solar_inclination_rate(y).norm());
    lo = std::min(lo, r);
    if (r > hi) {
      hi = r;
      year_of_max = y;
    }
  }
  EXPECT_NEAR(lo, 0.75, 0.01);
  EXPECT_NEAR(hi, 0.945, 0.01);
  EXPECT_NEAR(year_of_max, kNodeAtEquinox, 0.05);
  // One node period (360 deg / 19.341 deg per year = 18.61 years) on, the same rate.
  const double period = 36000 / 1934.136261;
  EXPECT_NEAR(period, 18.61, 0.01);
  EXPECT_NEAR(luni_solar_inclination_rate(2003.3).norm(), luni_solar_inclination_rate(2003.3 + period).norm(),
              1e-12 * luni_solar_inclination_rate(2003.3).norm());
}

TEST(InclinationDrift, MoonInclinationSwingsBetweenEighteenAndTwentyNineDegrees) {
  EXPECT_NEAR(moon_orbit_inclination(kNodeAtEquinox) / kDeg, 23.439291 + 5.145, 1e-6);
  EXPECT_NEAR(moon_orbit_inclination(kNodeAtEquinox + 0.5 * 36000 / 1934.136261) / kDeg, 23.439291 - 5.145, 1e-9);
  EXPECT_NEAR(moon_node_longitude(kNodeAtEquinox), 0, 1e-12);
}

TEST(InclinationDrift, AlignedRingsAddAsTheScalarFormula) {
  // With the Moon's node at the equinox both rings' nodes lie on the x axis,
  // so the rates add as scalars: (3/8) (μ / <r³>) / n sin 2i for each body,
  // and the vector points along +y (the drift toward right ascension 90°).
  const double n = geo_mean_motion();
  const auto ring = [n](double mu, double a, double e, double i) {
    return 0.375 * mu / (a * a * a * std::pow(1 - e * e, 1.5)) / n * std::sin(2 * i);
  };
  const double sun = ring(1.32712440018e20, 1.495978707e11, 0.0167086, 23.439291 * kDeg);
  const double moon = ring(4.9028000661e12, 384'399'000.0, 0.0549, (23.439291 + 5.145) * kDeg);
  EXPECT_NEAR(deg_per_year(sun), 0.269, 0.001);  // the Sun's share
  const Eigen::Vector2d r = luni_solar_inclination_rate(kNodeAtEquinox);
  EXPECT_NEAR(r.norm(), sun + moon, 1e-12 * (sun + moon));
  EXPECT_NEAR(r.x(), 0, 1e-9 * r.norm());
  EXPECT_GT(r.y(), 0);
}

TEST(InclinationDrift, ConstantModelAndIntervals) {
  InclinationDrift d;
  d.model = InclinationDriftModel::constant;
  d.rate = 0.85 * kDeg / kJulianYear;
  EXPECT_DOUBLE_EQ(inclination_drift_rate(d, 1e8), d.rate);
  EXPECT_NEAR(inclination_drift(d, 0, kJulianYear), 0.85 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(max_inclination_drift_rate(d, 15 * kJulianYear), d.rate);
  // Luni-solar: the epoch sets the phase; time 0 is the epoch.
  InclinationDrift l;
  l.epoch_year = kNodeAtEquinox;
  EXPECT_DOUBLE_EQ(inclination_drift_rate(l, 0), luni_solar_inclination_rate(kNodeAtEquinox).norm());
  EXPECT_NEAR(max_inclination_drift_rate(l, 15 * kJulianYear), luni_solar_inclination_rate(kNodeAtEquinox).norm(),
              1e-6 * luni_solar_inclination_rate(kNodeAtEquinox).norm());
  // Over 14 days: rate at the middle times the interval, within 0.1 % of a fine sum.
  double fine = 0;
  for (int k = 0; k < 1400; ++k) fine += inclination_drift_rate(l, (k + 0.5) * 864) * 864;
  EXPECT_NEAR(inclination_drift(l, 0, 14 * kDay), fine, 1e-3 * fine);
}
