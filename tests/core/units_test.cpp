#include "satlayout/core/units.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

using namespace satlayout;

TEST(Units, BareNumberIsSi) { EXPECT_DOUBLE_EQ(parse_quantity("2.5", dim::length), 2.5); }

TEST(Units, SpecExamplesConvertToSi) {
  EXPECT_DOUBLE_EQ(parse_quantity("1700 mm", dim::length), 1.7);
  EXPECT_DOUBLE_EQ(parse_quantity("10 N", dim::force), 10.0);
  EXPECT_DOUBLE_EQ(parse_quantity("3 ms", dim::time), 0.003);
  EXPECT_DOUBLE_EQ(parse_quantity("90 deg", dim::angle), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(parse_quantity("3.5 g/s", dim::mass_flow), 0.0035);
  EXPECT_DOUBLE_EQ(parse_quantity("749 L", dim::volume), 0.749);
  EXPECT_DOUBLE_EQ(parse_quantity("2845 N*s/kg", dim::specific_impulse), 2845.0);
  EXPECT_DOUBLE_EQ(parse_quantity("11 m^2", dim::area), 11.0);
  EXPECT_DOUBLE_EQ(parse_quantity("600 N*m/rad", dim::torque_per_angle), 600.0);
}

TEST(Units, PowersPrefixesAndCompoundUnits) {
  EXPECT_DOUBLE_EQ(parse_quantity("1 kg*m^2", dim::inertia), 1.0);
  EXPECT_DOUBLE_EQ(parse_quantity("1e6 g*mm^2", dim::inertia), 1e-3);
  EXPECT_DOUBLE_EQ(parse_quantity("2 min", dim::time), 120.0);
  EXPECT_DOUBLE_EQ(parse_quantity("1 km", dim::length), 1000.0);
  EXPECT_DOUBLE_EQ(parse_quantity("5 cm", dim::length), 0.05);
  EXPECT_DOUBLE_EQ(parse_quantity("9.81 m/s^2", Dimension{1, 0, -2, 0}), 9.81);
  EXPECT_DOUBLE_EQ(parse_quantity("1 m*s^-2", Dimension{1, 0, -2, 0}), 1.0);
  EXPECT_DOUBLE_EQ(parse_quantity("-3 mm", dim::length), -0.003);
  EXPECT_DOUBLE_EQ(parse_quantity("1.5e3mm", dim::length), 1.5);
  EXPECT_NEAR(parse_quantity("1 deg/s", dim::angular_rate), std::numbers::pi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(parse_quantity("1 N*m*s/rad", dim::torque_per_rate), 1.0);
}

TEST(Units, WrongDimensionNamesExpected) {
  try {
    parse_quantity("90 deg", dim::length);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected m"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_quantity("10 N", dim::mass), std::invalid_argument);
  EXPECT_THROW(parse_quantity("3 s", dim::length), std::invalid_argument);
}

TEST(Units, UnknownUnitAndMalformedText) {
  try {
    parse_quantity("3 furlong", dim::length);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown unit 'furlong'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_quantity("abc", dim::length), std::invalid_argument);
  EXPECT_THROW(parse_quantity("3 m*", dim::area), std::invalid_argument);
  EXPECT_THROW(parse_quantity("3 m^x", dim::area), std::invalid_argument);
  EXPECT_THROW(parse_quantity("nan m", dim::length), std::invalid_argument);
  EXPECT_THROW(parse_quantity("inf", dim::length), std::invalid_argument);
}

// degC is an absolute scale: its offset is added, and it cannot enter a
// product, a quotient or a power (where only differences make sense: K).
TEST(Units, CelsiusIsAnAbsoluteTemperature) {
  EXPECT_DOUBLE_EQ(parse_quantity("20 degC", dim::temperature), 293.15);
  EXPECT_DOUBLE_EQ(parse_quantity("-273.15 degC", dim::temperature), 0.0);
  EXPECT_DOUBLE_EQ(parse_quantity("-10 degC", dim::temperature), 263.15);
  EXPECT_DOUBLE_EQ(parse_quantity("0 degC", dim::temperature), 273.15);
  EXPECT_DOUBLE_EQ(parse_quantity("300 K", dim::temperature), 300.0);
  EXPECT_DOUBLE_EQ(parse_quantity("300", dim::temperature), 300.0);  // bare number: kelvin
  EXPECT_DOUBLE_EQ(parse_quantity("1500 mK", dim::temperature), 1.5);
  EXPECT_DOUBLE_EQ(parse_quantity("5 W/K", dim::thermal_conductance), 5.0);
  EXPECT_DOUBLE_EQ(parse_quantity("2.5 kW/m^2", dim::heat_flux), 2500.0);
  EXPECT_DOUBLE_EQ(parse_quantity("120 W", dim::power), 120.0);
  EXPECT_DOUBLE_EQ(parse_quantity("35 g/m", dim::linear_density), 0.035);
  for (const char* bad : {"5 W/degC", "1 degC*m", "1 degC^2", "1 m*degC"}) {
    try {
      parse_quantity(bad, dim::thermal_conductance);
      ADD_FAILURE() << bad << ": no error";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("must stand alone"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse_quantity("20 degC", dim::length), std::invalid_argument);
  EXPECT_THROW(parse_quantity("20 kdegC", dim::temperature), std::invalid_argument);  // takes no prefix
}

TEST(Units, SiNames) {
  EXPECT_EQ(si_unit_name(dim::temperature), "K");
  EXPECT_EQ(si_unit_name(dim::power), "W");
  EXPECT_EQ(si_unit_name(dim::heat_flux), "W/m^2");
  EXPECT_EQ(si_unit_name(dim::thermal_conductance), "W/K");
  EXPECT_EQ(si_unit_name(dim::linear_density), "kg/m");
  EXPECT_EQ(to_string(dim::thermal_conductance), "m^2*kg*s^-3*K^-1");
  EXPECT_EQ(si_unit_name(dim::torque_per_angle), "N*m/rad");
  EXPECT_EQ(si_unit_name(dim::inertia), "kg*m^2");
  EXPECT_EQ(to_string(Dimension{1, 0, -2, 0}), "m*s^-2");
}

TEST(Units, YearsDaysAndMomentum) {
  // The Julian year: lifetimes and yearly rates (docs/propulsion.md).
  EXPECT_DOUBLE_EQ(parse_quantity("15 years", dim::time), 15 * 365.25 * 86400);
  EXPECT_DOUBLE_EQ(parse_quantity("1 yr", dim::time), parse_quantity("1 year", dim::time));
  EXPECT_DOUBLE_EQ(parse_quantity("14 days", dim::time), 14 * 86400.0);
  EXPECT_NEAR(parse_quantity("0.85 deg/yr", dim::angular_rate), 0.85 * std::numbers::pi / 180 / (365.25 * 86400), 1e-24);
  EXPECT_DOUBLE_EQ(parse_quantity("1.5 N*m*s", dim::angular_momentum), 1.5);
  EXPECT_DOUBLE_EQ(parse_quantity("1500 m/s", dim::velocity), 1500.0);
  EXPECT_DOUBLE_EQ(parse_quantity("1440 kg/m^3", dim::density), 1440.0);
  EXPECT_THROW(parse_quantity("1.5 N*m", dim::angular_momentum), std::invalid_argument);
  EXPECT_EQ(si_unit_name(dim::angular_momentum), "N*m*s");
}
