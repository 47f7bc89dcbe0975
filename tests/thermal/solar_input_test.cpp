#include "satlayout/thermal/solar_input.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace satlayout;
using namespace satlayout::thermal;

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr BodyFace kFaces[] = {BodyFace::north, BodyFace::south, BodyFace::east,
                               BodyFace::west,  BodyFace::earth, BodyFace::anti_earth};

// An independent route: the Sun's direction in the orbit frame (x along the
// velocity, y south, z nadir) at orbit phase phi (0 at local midnight),
// dotted with the face normal, lit unless the Sun is within the Earth's disc.
DailyFaceFlux sampled(BodyFace face, double declination, double flux, double rho) {
  const Eigen::Vector3d n = outward_normal_B(face);
  const int steps = 200000;
  DailyFaceFlux f;
  for (int k = 0; k < steps; ++k) {
    const double phi = 2 * std::numbers::pi * (k + 0.5) / steps;
    const Eigen::Vector3d sun(std::cos(declination) * std::sin(phi), -std::sin(declination),
                              std::cos(declination) * std::cos(phi));
    const bool eclipsed = sun.z() > std::cos(rho);
    const double q = eclipsed ? 0 : flux * std::max(0.0, n.dot(sun));
    f.peak = std::max(f.peak, q);
    f.average += q / steps;
  }
  return f;
}

}  // namespace

// docs/attitude-simulation.md: +Z_B nadir, +X_B along the velocity, +Y_B = -orbit normal.
TEST(SolarInput, TheFacesMapOntoTheBodyAxesOfTheNormalAttitude) {
  EXPECT_EQ(outward_normal_B(BodyFace::north), Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(outward_normal_B(BodyFace::south), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(outward_normal_B(BodyFace::east), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(outward_normal_B(BodyFace::west), Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(outward_normal_B(BodyFace::earth), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(outward_normal_B(BodyFace::anti_earth), Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(enum_name(BodyFace::anti_earth), "anti_earth");
}

TEST(SolarInput, TheSunOverTheYearSpansTheSolarConstantsRangeAndTheObliquity) {
  const SolarEnvironment env;
  double lo = 1e9, hi = 0, dmin = 1, dmax = -1, perihelion = 0;
  for (double day = 0; day < 365.25; day += 0.05) {
    const SunOfDay s = sun_of_day(day, env);
    if (s.flux > hi) hi = s.flux, perihelion = day;
    lo = std::min(lo, s.flux);
    dmin = std::min(dmin, s.declination), dmax = std::max(dmax, s.declination);
  }
  EXPECT_NEAR(lo, 1322, 1.0);  // docs/physics.md §5.4: 1322 to 1414 W/m^2
  EXPECT_NEAR(hi, 1414, 1.0);
  EXPECT_NEAR(dmax, 23.44 * kDeg, 0.01 * kDeg);
  EXPECT_NEAR(dmin, -23.44 * kDeg, 0.01 * kDeg);
  EXPECT_GT(perihelion, 0.5);  // early January (J2000.0 is 1 January 2000, 12:00)
  EXPECT_LT(perihelion, 5.5);
  EXPECT_NEAR(SolarEnvironment{}.earth_angular_radius(), 8.70 * kDeg, 0.01 * kDeg);
}

TEST(SolarInput, TheDailyPeakAndAverageMatchASampledSunForEveryFace) {
  const double rho = SolarEnvironment{}.earth_angular_radius();
  for (const double dec_deg : {0.0, 3.0, -6.0, 8.0, 12.0, 23.44, -23.44})
    for (const BodyFace face : kFaces) {
      const DailyFaceFlux exact = daily_face_flux(face, dec_deg * kDeg, 1361, rho);
      const DailyFaceFlux ref = sampled(face, dec_deg * kDeg, 1361, rho);
      EXPECT_NEAR(exact.peak, ref.peak, 0.05) << enum_name(face) << " " << dec_deg;
      EXPECT_NEAR(exact.average, ref.average, 0.05) << enum_name(face) << " " << dec_deg;
    }
  // Closed forms: at the equinox the north panel sees nothing and the east panel S/π on average less the eclipse.
  const DailyFaceFlux east = daily_face_flux(BodyFace::east, 0, 1361, rho);
  EXPECT_DOUBLE_EQ(east.peak, 1361);
  EXPECT_NEAR(east.average, 1361 * (1 + std::cos(rho)) / (2 * std::numbers::pi), 1e-9);
  EXPECT_DOUBLE_EQ(daily_face_flux(BodyFace::north, 0, 1361, rho).peak, 0);
  EXPECT_NEAR(daily_face_flux(BodyFace::south, -23.44 * kDeg, 1400, rho).peak, 1400 * std::sin(23.44 * kDeg), 1e-9);
  EXPECT_NEAR(daily_face_flux(BodyFace::earth, 2 * kDeg, 1400, rho).peak, 1400 * std::cos(rho), 1e-9);  // eclipse edge
}

// One panel at a time: the north panel at the summer solstice (the Sun far),
// the south one at the winter solstice (near perihelion): the south panel's
// worst case is the larger.
TEST(SolarInput, TheWorstCaseOfTheNorthAndSouthPanelsIsAtTheirSolstice) {
  const SolarEnvironment env;
  const double s = std::sin(23.44 * kDeg);
  const WorstSolarInput north = worst_solar_input(BodyFace::north, env);
  EXPECT_GT(north.flux, 1322 * s);
  EXPECT_LT(north.flux, 1330 * s);
  EXPECT_NEAR(north.day, 171.5, 4.0);  // 21 June 2000
  const WorstSolarInput south = worst_solar_input(BodyFace::south, env);
  EXPECT_GT(south.flux, 1405 * s);
  EXPECT_LT(south.flux, 1414 * s);
  EXPECT_TRUE(south.day > 350 || south.day < 3) << south.day;  // 21 December to 3 January
  EXPECT_GT(south.flux, north.flux + 25);
  EXPECT_NEAR(south.flux, south.solar_flux * -std::sin(south.declination), 1e-9);
  // East/west: the full Sun once a day, largest near the spring equinox (the
  // Sun nearer than in autumn); the orbit average is about 1/π of it.
  const WorstSolarInput east = worst_solar_input(BodyFace::east, env);
  EXPECT_GT(east.flux, 1370);
  EXPECT_LT(east.flux, 1400);
  SolarEnvironment averaged = env;
  averaged.model = SolarInputModel::orbit_average;
  const WorstSolarInput east_average = worst_solar_input(BodyFace::east, averaged);
  EXPECT_GT(east_average.flux, 0.99 * east.flux / std::numbers::pi);
  EXPECT_LT(east_average.flux, 1.0 * east.flux / std::numbers::pi + 1e-9);
  // North and south see the Sun all day at the solstice: the average is the peak.
  averaged.model = SolarInputModel::orbit_average;
  EXPECT_NEAR(worst_solar_input(BodyFace::north, averaged).flux, north.flux, 1e-9);
}
