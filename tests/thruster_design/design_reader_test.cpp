// The design file reader: the examples, and errors naming key, value and rule.
#include <gtest/gtest.h>

#include "design_test_support.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/thruster_design/design_reader.hpp"

using namespace satlayout;
using namespace satlayout::thruster_design;

namespace {
const char* kBase = R"(name: t
body: {size: [2, 2, 2], frame_origin: body_centre}
com: [0, 0, 0]
thruster_defaults: {max_thrust: 10 N, mass_flow: 3.5 g/s, min_on_time: 3 ms}
)";

std::string error_of(const std::string& design) {
  try {
    (void)read_design_spec(load_spec_text(std::string(kBase) + design, "d.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(DesignReader, StudyTExample) {
  const auto s = satlayout::testing::study_t_spec();
  EXPECT_EQ(s.count, 6);
  EXPECT_EQ(s.demands.size(), 14u);
  EXPECT_NEAR(s.demands[6].norm(), 5, 1e-12);
  EXPECT_EQ(s.objective, Objective::study);
  EXPECT_EQ(s.weights.k2, -99);
  EXPECT_NEAR(s.max_exhaust_angle, M_PI / 2, 1e-15);
  ASSERT_EQ(s.initial.size(), 1u);
  EXPECT_TRUE(s.has_reference());
  EXPECT_EQ(s.faces[0].size(), 6u);
  EXPECT_NEAR(s.thruster_template.isp, 10 / 3.5e-3, 1e-9);
}

TEST(DesignReader, Geo12Example) {
  const auto s = read_design_spec_file(satlayout::testing::example_path("geo-12-design.yaml"));
  EXPECT_EQ(s.count, 12);
  EXPECT_EQ(s.base.com_B.size(), 2u);
  EXPECT_NEAR((s.base.com_B[1] - s.base.com_B[0]).norm(), 0.06, 1e-15);
  EXPECT_TRUE(s.constraints.single_failure_tolerant);
  EXPECT_EQ(s.faces[0].size(), 4u);
  EXPECT_EQ(s.base.appendages.size(), 2u);
}

TEST(DesignReader, Errors) {
  const std::string demands = "  demands: {axes_and_diagonals: 5 N*m}\n";
  EXPECT_NE(error_of("design:\n  thrusters: 6\n  colour: red\n" + demands).find("colour"), std::string::npos);
  EXPECT_NE(error_of("design:\n  thrusters: 5\n  symmetry: x\n" + demands).find("even"), std::string::npos);
  EXPECT_NE(error_of("design:\n  thrusters: 4\n  thruster_faces: [any, any]\n" + demands).find("4 entries"),
            std::string::npos);
  EXPECT_NE(error_of("design:\n  thrusters: 4\n  faces: [+x, +w]\n" + demands).find("+w"), std::string::npos);
  EXPECT_NE(error_of("design:\n  thrusters: 4\n  max_exhaust_angle: 100 deg\n" + demands).find("90"), std::string::npos);
  EXPECT_NE(error_of("design:\n  thrusters: 4\n  demands: {torques: [[0, 0, 0]]}\n").find("zero"), std::string::npos);
  EXPECT_NE(error_of("design:\n  thrusters: 4\n  objective: pareto\n  optimizer: {algorithm: de}\n" + demands).find("nsga2"),
            std::string::npos);
  EXPECT_NE(error_of("design:\n  thrusters: 4\n  edge_margin: 1.5 m\n" + demands).find("edge_margin"), std::string::npos);
  EXPECT_NE(error_of("design:\n  thrusters: 40\n" + demands).find("1..32"), std::string::npos);
  const std::string msg = error_of("design:\n  thrusters: 4\n  demands: {axes_and_diagonals: 5 m}\n");
  EXPECT_NE(msg.find("d.yaml:"), std::string::npos) << msg;
}

TEST(DesignSpec, ValidateNamesFieldValueAndRule) {
  auto s = satlayout::testing::study_t_spec();
  s.optimizer.population = 2;
  try {
    validate(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("design.optimizer.population"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("5..100000"), std::string::npos);
  }
}

TEST(DesignReader, SeveralModelRulesAtOnce) {
  DesignSpec s = satlayout::testing::study_t_spec();
  s.optimizer.population = 2;
  s.optimizer.threads = 0;
  s.constraints.pointing_budget = 0;
  try {
    validate(s);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 3u) << e.what();
    EXPECT_EQ(e.issues()[0].where.key, "design.constraints.pointing_budget");
    EXPECT_EQ(e.issues()[1].where.key, "design.optimizer.population");
    EXPECT_EQ(e.issues()[2].where.key, "design.optimizer.threads");
    EXPECT_EQ(e.issues()[2].where.file, s.file);
  }
}
