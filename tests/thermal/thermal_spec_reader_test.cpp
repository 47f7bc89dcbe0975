#include "satlayout/thermal/thermal_spec_reader.hpp"

#include "satlayout/thermal/thermal_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace satlayout;
using namespace satlayout::thermal;

namespace {

std::string example() { return std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thermal/two-radiators.yaml"; }

// The error of reading `text`, "" when it reads.
std::string error_of(const std::string& text) {
  try {
    read_thermal(load_spec_text(text, "t.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = R"(radiators:
  - name: north
    face: north
    size: [1 m, 1 m]
    surface: {emissivity: 0.8, absorptivity_bol: 0.08, absorptivity_eol: 0.22}
    max_temperature: 45 degC
units:
  - name: U1
    mount: north
    interface_conductance: 2 W/K
    dissipation: {nominal: 50 W}
    operating_temperature: {min: -10 degC, max: 50 degC}
)";

}  // namespace

TEST(ThermalSpecReader, TheExampleReadsWithItsUnitsAndDefaults) {
  const ThermalSpec s = read_thermal_file(example());
  ASSERT_EQ(s.radiators.size(), 2u);
  const Radiator& north = s.radiators[0];
  EXPECT_EQ(north.face, BodyFace::north);
  EXPECT_DOUBLE_EQ(north.area, 2.8);
  EXPECT_NEAR(north.max_temperature, 318.15, 1e-12);  // 45 degC
  EXPECT_DOUBLE_EQ(north.spreading_radius, 0.15);
  EXPECT_EQ(north.max_flux_density, 2500);
  const Radiator& south = s.radiators[1];
  EXPECT_DOUBLE_EQ(south.area, 3.0);  // the rectangle's
  EXPECT_EQ(south.cells, Eigen::Vector2i(4, 3));
  EXPECT_NEAR(south.spreading_radius, fin_length(0.17, 0.8, 318.15), 1e-15);  // from k t
  EXPECT_DOUBLE_EQ(south.inner_emissivity, 0.85);
  ASSERT_EQ(s.units.size(), 4u);
  const ThermalUnit& pcu = s.units[2];
  ASSERT_EQ(pcu.thermal.dissipation.size(), 3u);  // in file order
  EXPECT_EQ(pcu.thermal.dissipation[2].first, "launch");
  EXPECT_DOUBLE_EQ(pcu.thermal.dissipation[2].second, 40);
  EXPECT_NEAR(pcu.thermal.operating.min, 253.15, 1e-12);
  EXPECT_DOUBLE_EQ(pcu.thermal.interface_conductance, 8);
  ASSERT_TRUE(s.units[1].footprint.has_value());
  EXPECT_NEAR(s.units[1].footprint->angle, std::numbers::pi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(s.units[1].footprint->size.x(), 0.35);
  EXPECT_FALSE(s.units[3].footprint.has_value());
  EXPECT_DOUBLE_EQ(s.units[3].thermal.radiating_area, 0.3);
  ASSERT_EQ(s.cases.size(), 3u);
  EXPECT_EQ(s.cases[2].dissipation.rule, DissipationChoice::Rule::mode);
  EXPECT_EQ(s.cases[2].dissipation.mode, "safe");
  EXPECT_EQ(s.cases[1].sun, SunCase::none);
  EXPECT_DOUBLE_EQ(s.space_temperature, 3);
  EXPECT_DOUBLE_EQ(s.solar.earth_infrared, 237);
  EXPECT_DOUBLE_EQ(s.solar.albedo, 0.30);
  // And it solves, every case balanced.
  const ThermalCheck c = check_thermal(s);
  for (const auto& r : c.cases) EXPECT_LT(r.balance_error, 1e-9) << r.load_case.name;
}

TEST(ThermalSpecReader, DefaultsOfAMinimalFile) {
  const ThermalSpec s = read_thermal(load_spec_text(kMinimal, "t.yaml"));
  EXPECT_TRUE(s.cavity);
  EXPECT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases[0].name, "hot");
  EXPECT_EQ(s.radiators[0].spreading, Spreading::heat_pipes);
  EXPECT_DOUBLE_EQ(s.radiators[0].spreading_radius, 0);
  EXPECT_DOUBLE_EQ(s.solar.solar_constant, 1367);
  EXPECT_DOUBLE_EQ(s.solar.earth_infrared, 237);
  EXPECT_DOUBLE_EQ(s.solar.albedo, 0.30);
}

// Each error names the file, line, column and key, the value and the rule.
TEST(ThermalSpecReader, BadInputIsNamedAtItsLine) {
  const std::string base = kMinimal;
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string text = base;
    text.replace(text.find(from), from.size(), to);
    return error_of(text);
  };
  EXPECT_EQ(with("{nominal: 50 W}", "{nominal: 50 kg}"),
            "t.yaml:11:28: units[0].dissipation.nominal = 50 kg: unit 'kg' has dimension kg, expected W (m^2*kg*s^-3)");
  EXPECT_EQ(with("2 W/K", "2 W/degC"),
            "t.yaml:10:28: units[0].interface_conductance = 2 W/degC: 'degC' is a scale with an offset and must stand "
            "alone (a temperature such as \"20 degC\"); in a product, a quotient or a power write K (expected a unit of "
            "W/K)");
  EXPECT_EQ(with("max: 50 degC", "max: -20 degC"),
            "t.yaml:12:49: units[0].operating_temperature.max = -20 degC: must exceed the minimum (263.15 K)");
  EXPECT_EQ(with("max_temperature: 45 degC", "max_temperature: -300 degC"),
            "t.yaml:6:22: radiators[0].max_temperature = -300 degC: must be positive (K)");
  EXPECT_EQ(with("mount: north", "mount: nadir"), "t.yaml:9:12: units[0].mount = nadir: must name a radiator or a plate");
  EXPECT_EQ(with("face: north", "face: top"),
            "t.yaml:3:11: radiators[0].face = top: must be one of: north, south, east, west, earth, anti_earth");
  EXPECT_EQ(with("{nominal: 50 W}", "{}"),
            "t.yaml:11:18: units[0].dissipation = {...}: must give the dissipation of at least one mode");
  EXPECT_NE(with("    mount: north\n", "    mount: north\n    position: [0, 0]\n").find("position and footprint go together"),
            std::string::npos);
  EXPECT_NE(with("units:", "colour: red\nunits:").find("colour: unknown key"), std::string::npos);
  EXPECT_EQ(with("units:", "earth: {albedo: 1.3}\nunits:"), "t.yaml:7:17: earth.albedo = 1.3: must lie in [0, 1]");
}
