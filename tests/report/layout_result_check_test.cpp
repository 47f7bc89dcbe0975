// `layout check`'s recomputation of the claims of a `layout design` result's
// design section (issue 39, item 4): an untouched result agrees; each
// tampered claim (a wet mass of 100 kg, a lateral mode of 1 Hz, a launch CoM
// 5 m up, a 0.5 m bus box, a unit's mass in the layout, a unit moved to
// another floor) is one line naming the claim, the stored and the
// recomputed value; a section without its input cannot be checked (exit 2).
#include "satlayout/report/layout_result_check.hpp"

#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/optimize/bus_design.hpp"
#include "satlayout/report/bus_result_json.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

using namespace satlayout;
using nlohmann::json;

namespace {

// Study L's bus with no annealing and no retry: quick, and every claim of
// the design section is there (the layout need not be feasible for them).
const json& design_result() {
  static const json result = [] {
    std::ifstream in(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/layout/geo-comsat.yaml");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"iterations: 1000", "iterations: 0"},
                                   {"retries: 4", "retries: 0"}}) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    const bus::BusSpec spec = bus::read_bus_spec_text(text, "geo-comsat.yaml");
    bus::BusDesignOptions opt;
    opt.seed = 1;
    return bus::bus_result_json(spec, bus::design_bus(spec, opt));
  }();
  return result;
}

// The design section's disagreements of `file`, read back as `layout check` reads it.
std::vector<std::string> check(const json& file) {
  const SpecNode root = load_spec_text(file.dump(1), "result.json");
  const layout::LayoutSpec spec = layout::read_layout_spec(root, layout::SpecForm::result);
  return layout::design_disagreements(file, root, layout::spec_pose(spec));
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

// Tampers one claim and expects exactly the lines that name it, with the
// stored and the recomputed value.
void expect_caught(const std::function<void(json&)>& tamper, const std::string& claim, const std::string& stored,
                   const json& truth) {
  json file = design_result();
  tamper(file);
  const auto lines = check(file);
  ASSERT_FALSE(lines.empty()) << claim << " tampered, yet no disagreement";
  bool named = false;
  for (const auto& l : lines)
    if (l.rfind(claim + ":", 0) == 0) {
      named = true;
      EXPECT_NE(l.find("the file says " + stored), std::string::npos) << l;
      EXPECT_NE(l.find("the check finds " + truth.dump()), std::string::npos) << l;
    }
  EXPECT_TRUE(named) << claim << " not named in:\n" << joined(lines);
}

}  // namespace

TEST(LayoutResultCheck, AnUntouchedDesignSectionAgrees) {
  const json& file = design_result();
  ASSERT_TRUE(file.contains("design"));
  EXPECT_TRUE(file["design"]["input"].is_array());
  EXPECT_EQ(check(file), std::vector<std::string>{});
}

TEST(LayoutResultCheck, AWetMassOf100KgIsCaught) {
  const json truth = design_result()["design"]["mass_budget"]["wet"];
  expect_caught([](json& f) { f["design"]["mass_budget"]["wet"] = 100.0; }, "design.mass_budget.wet", "100.0", truth);
}

TEST(LayoutResultCheck, ALateralModeOf1HzIsCaught) {
  const json truth = design_result()["design"]["modal_estimate"]["lateral"]["frequency"];
  expect_caught([](json& f) { f["design"]["modal_estimate"]["lateral"]["frequency"] = 1.0; },
                "design.modal_estimate.lateral.frequency", "1.0", truth);
}

TEST(LayoutResultCheck, ALaunchCoM5MUpIsCaught) {
  const json truth = design_result()["design"]["conditions"]["launch"]["mass_properties"]["com"][2];
  expect_caught(
      [&](json& f) {
        f["design"]["conditions"]["launch"]["mass_properties"]["com"][2] = truth.get<double>() + 5;
      },
      "design.conditions.launch.mass_properties.com[2]", json(truth.get<double>() + 5).dump(), truth);
}

TEST(LayoutResultCheck, AHalfMetreBusBoxIsCaught) {
  const json truth = design_result()["design"]["configuration"]["bus_size"];
  expect_caught([](json& f) { f["design"]["configuration"]["bus_size"] = json::array({0.5, 0.5, 0.5}); },
                "design.configuration.bus_size[0]", "0.5", truth[0]);
}

TEST(LayoutResultCheck, AUnitsMassInTheLayoutDisagreesWithTheInput) {
  const json truth = design_result()["components"][0]["mass"];
  expect_caught([](json& f) { f["components"][0]["mass"] = 1600.0; }, "components[0].mass", "1600.0", truth);
}

TEST(LayoutResultCheck, AUnitMovedToAnotherFloorIsCaught) {
  json file = design_result();
  auto& unit = file["design"]["primary_layout"]["units"][0];
  const int floor = unit["floor"].get<int>();
  unit["floor"] = floor == 1 ? 2 : 1;
  const std::string lines = joined(check(file));
  // The layout then differs from the one these floors imply (the unit's face),
  // and so do the areas of the floors it left and joined.
  EXPECT_NE(lines.find("components[0].face"), std::string::npos) << lines;
  EXPECT_NE(lines.find("design.primary_layout.floors"), std::string::npos) << lines;
}

TEST(LayoutResultCheck, ADesignSectionWithoutItsInputCannotBeChecked) {
  json file = design_result();
  file["design"].erase("input");
  EXPECT_THROW(check(file), InputError);
  file = design_result();
  file["design"]["primary_layout"]["units"][0]["floor"] = "two";
  EXPECT_THROW(check(file), InputError);
  file = design_result();
  file["design"]["primary_layout"]["floors"][0]["gamma"] = 0.0;
  EXPECT_THROW(check(file), InputError);
}

TEST(LayoutResultCheck, TheInputIsStoredAsLinesThatJoinToTheText) {
  std::string long_line = "a";
  for (int k = 0; k < 5000; ++k) long_line += "\u00e9";  // two bytes each: a cut at byte 4000 would split one
  const std::string text = "a: 1\nb: [2, 3]\n" + long_line + "\nlast";
  const json lines = bus::input_json(text);
  EXPECT_EQ(lines[0], "a: 1\n");
  EXPECT_GE(lines.size(), 5u);
  for (const auto& l : lines) {
    const std::string piece = l.get<std::string>();
    EXPECT_LE(piece.size(), 4000u);
    EXPECT_NE(static_cast<unsigned char>(piece.front()) & 0xc0, 0x80) << "a piece starts inside a character";
  }
  EXPECT_EQ(lines.back(), "last");
  EXPECT_EQ(bus::input_text(lines), text);
  EXPECT_FALSE(bus::input_text(json("a: 1")).has_value());
}

TEST(LayoutResultCheck, AResultWithoutADesignSectionHasNothingToCheck) {
  json file = design_result();
  file.erase("design");
  EXPECT_EQ(check(file), std::vector<std::string>{});
}
