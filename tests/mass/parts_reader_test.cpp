#include "satlayout/mass/parts_reader.hpp"

#include <gtest/gtest.h>

#include <numbers>

using namespace satlayout;

namespace {
std::vector<Part> parse(const std::string& yaml) { return read_parts(load_spec_text(yaml, "p.yaml").at("parts")); }
std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PartsReader, ReadsEveryShapeWithUnits) {
  const auto parts = parse(R"(parts:
  - {name: b, shape: box, mass: 2 kg, position: [0, 0, 100 mm], size: [1 m, 50 cm, 200 mm], rotation_deg: 90}
  - {name: c, shape: cylinder, mass: 1, position: [0, 0, 0], radius: 173 mm, height: 125 mm}
  - {name: p, shape: panel, mass: 39.5, position: [0, 2, 1], size: [3, 3.4, 0]}
  - {name: h, shape: hollow_cylinder, mass: 5, position: [0, 0, 0], radius: 0.6, inner_radius: 0.58, height: 2}
  - {name: q, shape: point, mass: 500 g, position: [1, 1, 1]}
  - {name: g, shape: given, mass: 10, position: [0, 0, 0], inertia: {xx: 1, yy: 2, zz: 2.5, xy: 0.1}}
  - {name: r, shape: box, mass: 1, position: [0, 0, 0], size: [1, 1, 1], rotation: {axis: [1, 0, 0], angle: 90 deg}}
)");
  ASSERT_EQ(parts.size(), 7u);
  EXPECT_DOUBLE_EQ(parts[0].position_B.z(), 0.1);
  EXPECT_NEAR(parts[0].dcm_BP(1, 0), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(std::get<SolidCylinder>(parts[1].shape).radius, 0.173);
  EXPECT_DOUBLE_EQ(parts[4].mass, 0.5);
  EXPECT_DOUBLE_EQ(std::get<GivenInertia>(parts[5].shape).inertia_P(0, 1), -0.1);
  EXPECT_NEAR(parts[6].dcm_BP(2, 1), 1.0, 1e-15);
}

TEST(PartsReader, EachClassOfBadInputNamesLineAndRule) {
  EXPECT_EQ(error_of("parts:\n  - {name: a, shape: box, mass: -3, position: [0, 0, 0], size: [1, 1, 1]}\n"),
            "p.yaml:2:33: parts[0].mass = -3: must be positive (kg)");
  EXPECT_EQ(error_of("parts:\n  - {name: a, shape: box, mass: 3, position: [0, 0, 0], size: [1, 0, 1]}\n"),
            "p.yaml:2:63: parts[0].size = [1, 0, 1]: every side must be positive (m)");
  EXPECT_EQ(error_of("parts:\n  - {name: a, shape: hollow_cylinder, mass: 3, position: [0, 0, 0], radius: 0.2, "
                     "inner_radius: 0.3, height: 1}\n"),
            "p.yaml:2:96: parts[0].inner_radius = 0.3: must be smaller than radius (0.2 m)");
  EXPECT_NE(error_of("parts:\n  - {name: a, shape: box, mass: 3, colour: red, position: [0, 0, 0], size: [1, 1, 1]}\n")
                .find("p.yaml:2:36: parts[0].colour: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("parts:\n  - {name: a, shape: cube, mass: 3}\n").find("must be one of"), std::string::npos);
  EXPECT_NE(error_of("parts:\n  - {name: a, shape: point, mass: .nan, position: [0, 0, 0]}\n").find("p.yaml:2:"),
            std::string::npos);
  EXPECT_NE(error_of("parts:\n  - {name: a, shape: point, mass: 1, position: [0, 0, 0]}\n"
                     "  - {name: a, shape: point, mass: 1, position: [1, 0, 0]}\n")
                .find("p.yaml:3:12: parts[1].name = a: duplicate part name"),
            std::string::npos);
  EXPECT_NE(error_of("parts:\n  - {name: a, shape: point, mass: 1 m, position: [0, 0, 0]}\n").find("expected kg"),
            std::string::npos);
  EXPECT_NE(error_of("parts:\n  - {name: a, shape: given, mass: 1, position: [0, 0, 0], "
                     "inertia: {xx: 1, yy: 1, zz: 5}}\n")
                .find("triangle inequality"),
            std::string::npos);
  EXPECT_NE(error_of("parts:\n  - {name: a, shape: box, mass: 1, position: [0, 0, 0], size: [1, 1, 1], "
                     "rotation: {matrix: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}}\n")
                .find("proper rotation"),
            std::string::npos);
  EXPECT_NE(error_of("parts: []\n").find("at least one part"), std::string::npos);
}

TEST(PartsReader, RotationDegAcceptsUnits) {
  const auto parts = parse("parts:\n  - {name: a, shape: box, mass: 1, position: [0, 0, 0], size: [1, 1, 1], "
                           "rotation_deg: 0.5 rad}\n");
  EXPECT_NEAR(std::atan2(parts[0].dcm_BP(1, 0), parts[0].dcm_BP(0, 0)), 0.5, 1e-15);
}
