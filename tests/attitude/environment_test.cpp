// GEO environment: gravity gradient and solar pressure against hand-derived cases.
#include "satlayout/attitude/environment.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "attitude_test_support.hpp"

using namespace satlayout;
using namespace satlayout::attitude;

TEST(Environment, OrbitRateIsOnceASiderealDay) {
  EXPECT_NEAR(2 * std::numbers::pi / geo_orbit_rate(), 86164.1, 5.0);
  // Nadir a quarter of a sidereal day later: -X_N (the satellite moved along +X_N).
  const double quarter = 0.5 * std::numbers::pi / geo_orbit_rate();
  EXPECT_LE((nadir_N(0) - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LE((nadir_N(quarter) + Eigen::Vector3d::UnitX()).norm(), 1e-12);
}

TEST(Environment, GravityGradientOnAnInertiallyHeldBody) {
  // ô = (-sin a, 0, cos a) in body axes: torque about Y = 3 n² (Izz - Ixx) sin a cos a, zero on X and Z.
  const Eigen::Matrix3d I = Eigen::Vector3d(1218.6, 442.2, 1429.4).asDiagonal();
  const double a = 0.3, n = geo_orbit_rate();
  const Eigen::Vector3d o(-std::sin(a), 0, std::cos(a));
  const Eigen::Vector3d tq = gravity_gradient_torque(I, o);
  EXPECT_NEAR(tq.y(), 3 * n * n * (1429.4 - 1218.6) * std::sin(a) * std::cos(a), 1e-20);
  EXPECT_NEAR(tq.x(), 0, 1e-22);
  EXPECT_NEAR(tq.z(), 0, 1e-22);
  // Nadir along a principal axis: no torque.
  EXPECT_LE(gravity_gradient_torque(I, Eigen::Vector3d::UnitZ()).norm(), 1e-22);
}

TEST(Environment, SolarPressureOnOnePlate) {
  // A 10 m^2 absorbing plate facing the Sun along +X, 3.5 m out on +Y: F = -P A x̂, torque = r × F.
  const std::vector<SolarPlate> plates{{10, Eigen::Vector3d::UnitX(), Eigen::Vector3d(0, 3.5, 0)}};
  const Eigen::Vector3d tq = solar_pressure_torque(plates, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0);
  EXPECT_LE((tq - Eigen::Vector3d(0, 3.5, 0).cross(Eigen::Vector3d(-kSolarPressure * 10, 0, 0))).norm(), 1e-20);
  // The back face lit gives the same push away from the Sun; edge-on gives nothing.
  const Eigen::Vector3d back = solar_pressure_torque(plates, Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX(), 0);
  EXPECT_LE((back + tq).norm(), 1e-20);
  EXPECT_LE(solar_pressure_torque(plates, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0).norm(), 1e-22);
  // A perfect mirror at normal incidence doubles the force.
  const Eigen::Vector3d mirror = solar_pressure_torque(plates, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1);
  EXPECT_LE((mirror - 2 * tq).norm(), 1e-20);
}

TEST(Environment, SymmetricArraysBalanceAboutTheCentreNotAboutAnOffsetCom) {
  const auto plates = solar_plates(attitude_testing::study_t_reference());
  ASSERT_EQ(plates.size(), 2u);
  EXPECT_NEAR(plates[0].area, 10.0, 1e-12);  // 4 |u x v| = 4 * 2.5 * 1
  const Eigen::Vector3d sun = Eigen::Vector3d(1, 0, 1).normalized();
  EXPECT_LE(solar_pressure_torque(plates, Eigen::Vector3d::Zero(), sun, 0.2).norm(), 1e-20);
  // CoM 1 cm toward +Z: the total force -2 P A cosθ ŝ acts 1 cm below it.
  const Eigen::Vector3d com(0, 0, 0.01);
  const Eigen::Vector3d force = -2 * kSolarPressure * 10 * std::sqrt(0.5) * sun;
  EXPECT_LE((solar_pressure_torque(plates, com, sun, 0) - (-com).cross(force)).norm(), 1e-18);
}

TEST(Environment, SunTurnsOnceAYearInertially) {
  SunGeometry s;
  s.declination = 23.44 * std::numbers::pi / 180;
  EXPECT_NEAR(sun_N(s, 0).norm(), 1, 1e-15);
  EXPECT_NEAR(sun_N(s, 0).y(), -std::sin(s.declination), 1e-15);  // north = -Y_N
  const Eigen::Vector3d half_year = sun_N(s, 0.5 * kTropicalYear);
  EXPECT_NEAR(half_year.z(), -sun_N(s, 0).z(), 1e-12);
}
