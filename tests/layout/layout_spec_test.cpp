// validate(LayoutSpec) on specs built in code (as the bus design builds
// them): each rule names its field, the value and the rule.
#include <gtest/gtest.h>

#include "../support/layout_test_problems.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/layout_spec.hpp"

using namespace satlayout;
using namespace satlayout::layout;

namespace {

void expect_invalid(const LayoutSpec& spec, const std::string& key, const std::string& rule_part) {
  try {
    validate(spec);
    ADD_FAILURE() << "accepted; expected " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, key) << e.what();
    EXPECT_NE(e.rule().find(rule_part), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ValidateLayoutSpec, CodeBuiltSpecsAreCheckedLikeFiles) {
  const LayoutSpec good = satlayout::testing::two_symmetric_boxes().spec;
  EXPECT_NO_THROW(validate(good));
  auto s = good;
  s.components[1].mass = 0;
  expect_invalid(s, "components[1].mass", "positive");
  s = good;
  s.components[1].name = "A";
  expect_invalid(s, "components[1].name", "duplicate");
  s = good;
  s.far[0].b = s.far[0].a;
  expect_invalid(s, "constraints.far[0].b", "two different");
  s = good;
  s.near_wall.push_back({0, Wall::outline, 0.1});  // the deck is a rectangle
  expect_invalid(s, "constraints.near_wall[0].wall", "rectangle");
  s = good;
  s.components[0].domain = 3;
  expect_invalid(s, "components[0].face", "no domain");
  s = good;
  s.stability.region = StabilityRegion::a;
  s.stability.include = {true, true, true, true, true};
  expect_invalid(s, "constraints.stability.include", "region B");
  // The two entries of the optimizer block that are the problem's.
  s = good;
  s.circle_accuracy = 0;
  expect_invalid(s, "optimizer.circle_accuracy", "positive");
  s = good;
  s.tolerance = -1e-6;
  expect_invalid(s, "optimizer.tolerance", "negative");
  s = good;
  s.objective = {0, 0};
  expect_invalid(s, "objective", "positive");
}

TEST(ValidateLayoutSpec, TheReaderReportsAModelRuleAtItsLine) {
  const std::string yaml =
      "domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 1}}]\n"
      "components:\n"
      "  - {name: A, shape: box, size: [0.1, 0.1, 0.1], mass: 1, face: f}\n"
      "  - {name: A, shape: box, size: [0.1, 0.1, 0.1], mass: 1, face: f}\n"
      "objective: moments\n";
  try {
    read_layout_spec(load_spec_text(yaml, "dup.yaml"));
    ADD_FAILURE() << "duplicate name accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("dup.yaml:4:"), std::string::npos) << e.what();
    EXPECT_NE(e.rule().find("duplicate component name"), std::string::npos) << e.what();
  }
}

TEST(ValidateLayoutSpec, ReportsEveryBrokenRuleAtOnceAndEachAtItsLine) {
  // Two model rules broken (a duplicate name, a wall the circle does not
  // have) and one of the optimiser's settings: three lines, each located.
  const std::string yaml =
      "domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 1}}]\n"
      "components:\n"
      "  - {name: A, shape: box, size: [0.1, 0.1, 0.1], mass: 1, face: f}\n"
      "  - {name: A, shape: box, size: [0.1, 0.1, 0.1], mass: 1, face: f}\n"
      "constraints:\n"
      "  near_wall: [{part: A, wall: +x, distance: 0.1}]\n"
      "objective: moments\n"
      "optimizer: {penalty_start: 10, penalty_max: 1}\n";
  try {
    read_layout_spec(load_spec_text(yaml, "many.yaml"));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.issues().size(), 3u) << e.what();
    EXPECT_EQ(e.issues()[0].where.line, 4) << e.what();
    EXPECT_NE(e.issues()[0].rule.find("duplicate component name"), std::string::npos);
    EXPECT_EQ(e.issues()[1].where.line, 6) << e.what();
    EXPECT_NE(e.issues()[1].rule.find("only wall is 'outline'"), std::string::npos);
    EXPECT_EQ(e.issues()[2].where.key, "optimizer.penalty_max");
    EXPECT_EQ(e.issues()[2].where.line, 8);
    const std::string what = e.what();
    EXPECT_EQ(what.substr(0, what.find('\n')).rfind("many.yaml:4:", 0), 0u) << what;
  }
}

TEST(ValidateLayoutSpec, ACodeBuiltSpecWithSeveralBrokenRulesNamesThemAll) {
  auto s = satlayout::testing::two_symmetric_boxes().spec;
  s.components[0].mass = 0;
  s.components[1].domain = 7;
  s.near_wall.push_back({5, Wall::outline, -1});  // no such component, negative distance
  s.objective = {0, 0};
  try {
    validate(s);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    std::vector<std::string> keys;
    for (const auto& issue : e.issues()) keys.push_back(issue.where.key);
    EXPECT_EQ(keys, (std::vector<std::string>{"components[0].mass", "components[1].face",
                                              "constraints.near_wall[0].distance", "constraints.near_wall[0].part",
                                              "objective"}))
        << e.what();
  }
}
