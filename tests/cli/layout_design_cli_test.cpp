// End-to-end: satlayout layout design on study L's satellite; outputs,
// `layout check` on its result, reproducibility, exit codes of bad specs; the
// three-view drawn to the design's numbers; study L's values only for study
// L's satellite.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>

#include "satlayout/report/bus_reference.hpp"

#include "../support/run_command.hpp"
#include "../support/svg_reading.hpp"

using namespace satlayout::testing;
namespace study_l = satlayout::bus::study_l;

namespace {

const std::string kExample = source_path("examples/layout/geo-comsat.yaml");

std::string edited_example(const std::string& from, const std::string& to) {
  std::string t = read_text(kExample);
  const auto at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) t.replace(at, from.size(), to);
  return t;
}

// x, y, width, height of a <rect>.
struct Rect {
  double x, y, w, h;
};
Rect rect_of(const std::string& element) {
  return {svg_attr(element, "x"), svg_attr(element, "y"), svg_attr(element, "width"), svg_attr(element, "height")};
}

// bus.svg against result.json: the drawing's scale from its 1 m bar; the bus
// box in each view the size of the design's box; each floor plate at its
// height above the box's base line; every floor unit drawn, centred at its
// position in the front and top views, with its footprint's area.
void expect_three_view_draws_the_design(const std::string& svg, const nlohmann::json& result) {
  const auto bar = svg_elements(svg_group(svg, "scale"), "line");
  ASSERT_EQ(bar.size(), 1u);
  const double s = svg_attr(bar[0], "x2") - svg_attr(bar[0], "x1");  // px per m
  ASSERT_GT(s, 10);
  const double px = 0.011 / s;  // [m] two rounded coordinates (0.005 px each) and a bit
  const auto& conf = result["design"]["configuration"];
  const double a = conf["bus_size"][0], b = conf["bus_size"][1], H = conf["bus_size"][2];
  const auto box = svg_elements(svg_group(svg, "bus"), "rect");
  ASSERT_EQ(box.size(), 3u);  // front, side, top
  const Rect front = rect_of(box[0]), side = rect_of(box[1]), top = rect_of(box[2]);
  EXPECT_NEAR(front.w / s, a, px);
  EXPECT_NEAR(front.h / s, H, px);
  EXPECT_NEAR(side.w / s, b, px);
  EXPECT_NEAR(side.h / s, H, px);
  EXPECT_NEAR(top.w / s, a, px);
  EXPECT_NEAR(top.h / s, b, px);
  // The views' origins: the box's centre line and base (z = 0) in front and
  // side, the box's centre on top (Y up).
  const double front_x0 = front.x + front.w / 2, base = front.y + front.h;
  const double top_x0 = top.x + top.w / 2, top_y0 = top.y + top.h / 2;
  EXPECT_NEAR(side.y + side.h, base, 0.011);

  ASSERT_EQ(conf["floors"].size(), 3u);
  for (const auto& f : conf["floors"]) {
    const std::string id = "floor" + std::to_string(f["floor"].get<int>());
    const auto plates = svg_elements(svg_group(svg, id), "rect");
    ASSERT_EQ(plates.size(), 2u) << id;  // front and side
    for (const auto& p : plates) {
      const Rect r = rect_of(p);
      EXPECT_NEAR((base - (r.y + r.h)) / s, f["plate_z"].get<double>(), px) << id;
    }
  }

  int drawn = 0;
  for (const auto& c : result["components"]) {
    const std::string name = c["name"];
    const std::string g = svg_group(svg, "unit-" + name);
    ASSERT_FALSE(g.empty()) << name << " is not drawn";
    ++drawn;
    const double x = c["position"][0], y = c["position"][1], z = c["position"][2];
    const auto rects = svg_elements(g, "rect");
    ASSERT_GE(rects.size(), 2u) << name;  // front and side
    const Rect fr = rect_of(rects[0]);
    EXPECT_NEAR((fr.x + fr.w / 2 - front_x0) / s, x, px) << name;
    EXPECT_NEAR((base - (fr.y + fr.h / 2)) / s, z, px) << name;
    if (c["shape"] == "box") {
      const auto corners = svg_numbers(svg_elements(g, "polygon").at(0), "points");
      ASSERT_EQ(corners.size(), 8u) << name;
      double cx = 0, cy = 0, area2 = 0;
      for (int k = 0; k < 4; ++k) {
        cx += corners[2 * k] / 4;
        cy += corners[2 * k + 1] / 4;
        const int n = (k + 1) % 4;
        area2 += corners[2 * k] * corners[2 * n + 1] - corners[2 * n] * corners[2 * k + 1];
      }
      EXPECT_NEAR((cx - top_x0) / s, x, px) << name;
      EXPECT_NEAR((top_y0 - cy) / s, y, px) << name;
      const double footprint = c["size"][0].get<double>() * c["size"][1].get<double>();
      EXPECT_NEAR(std::abs(area2) / 2 / (s * s), footprint, 1e-3 * footprint) << name;
    } else {
      const auto circle = svg_elements(g, "circle").at(0);
      EXPECT_NEAR((svg_attr(circle, "cx") - top_x0) / s, x, px) << name;
      EXPECT_NEAR((top_y0 - svg_attr(circle, "cy")) / s, y, px) << name;
      EXPECT_NEAR(svg_attr(circle, "r") / s, c["radius"].get<double>(), px) << name;
    }
  }
  EXPECT_EQ(drawn, 17);  // study L's Table 4: 17 floor units
  int groups = 0;
  for (auto at = svg.find("<g id=\"unit-"); at != std::string::npos; at = svg.find("<g id=\"unit-", at + 1)) ++groups;
  EXPECT_EQ(groups, drawn) << "a unit drawn that the result does not hold";
}

// Study L's published values as summary.md prints them (bus_summary_md.cpp),
// each a whole cell. Its box and floor heights are left out: this example
// reproduces them, so they are also the design's own numbers.
std::vector<std::string> study_l_cells() {
  auto g = [](double v) { return fmt::format("{:.6g}", v); };
  std::vector<std::string> cells{fmt::format("{:.3f}", study_l::kFairingSquareSide), g(study_l::kFirstModeHz), "~1e-6",
                                 fmt::format("{:.2f}", 1e3 * study_l::kComMigrationZ),
                                 fmt::format("{:.2f}", study_l::kMeanRunSeconds)};
  for (int k = 0; k < 3; ++k) {
    for (double v : {study_l::kNominalMoments[k], study_l::kLaunchMoments[k], study_l::kLaunchProducts[k]})
      cells.push_back(g(v));
    for (double v : {study_l::kNominalCom[k], study_l::kLaunchCom[k]}) cells.push_back(fmt::format("{:.3f}", 1e3 * v));
  }
  for (double v : study_l::kStability) cells.push_back(fmt::format("{:.4f}", v));
  for (const auto& d : study_l::kTables13And14) cells.push_back(g(d.mm));
  for (const auto& p : study_l::kTable10) cells.push_back(fmt::format("{:.2f}, {:.2f}, {:.1f}", p.x_mm, p.y_mm, p.angle_deg));
  return cells;
}

// Whether `cell` is a whole table cell or a whole parenthesised or
// space-separated number in the text.
bool holds_cell(const std::string& text, const std::string& cell) {
  for (std::size_t at = text.find(cell); at != std::string::npos; at = text.find(cell, at + 1)) {
    const char before = at == 0 ? ' ' : text[at - 1];
    const char after = at + cell.size() < text.size() ? text[at + cell.size()] : ' ';
    if ((before == ' ' || before == '(') && (after == ' ' || after == ')' || after == '\n')) return true;
  }
  return false;
}

// Every key of a JSON document, at any depth.
void collect_keys(const nlohmann::json& j, std::vector<std::string>& keys) {
  if (j.is_object())
    for (const auto& [k, v] : j.items()) {
      keys.push_back(k);
      collect_keys(v, keys);
    }
  else if (j.is_array())
    for (const auto& v : j) collect_keys(v, keys);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

TEST(LayoutDesignCli, DesignsStudyLsSatelliteAndLayoutCheckAgrees) {
  const auto dir = temp_dir("design");
  std::filesystem::remove_all(dir);
  const auto out = dir / "a", out2 = dir / "b";
  const auto r = run_satlayout("layout design '" + kExample + "' --seed 3 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("proven optimum"), std::string::npos) << r.out;
  for (const char* f : {"result.json", "timing.json", "bus.svg", "summary.md", "floor1.svg", "floor2.svg", "floor3.svg"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;

  const auto j = nlohmann::json::parse(read_text(out / "result.json"));
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_FALSE(j.contains("runs")) << "timings belong in timing.json";
  const auto& d = j["design"];
  for (const char* key : {"configuration", "mass_budget", "modal_estimate", "primary_layout", "attempts", "conditions"})
    EXPECT_TRUE(d.contains(key)) << key;
  EXPECT_TRUE(d["primary_layout"]["proven_optimal"].get<bool>());
  EXPECT_EQ(d["conditions"]["stability"].size(), 5u);
  const auto& p = d["conditions"]["nominal"]["mass_properties"]["products"];
  EXPECT_LE(std::abs(p["Ixy"].get<double>()) + std::abs(p["Iyz"].get<double>()) + std::abs(p["Ixz"].get<double>()), 1e-3);
  // Pins: communication units and OBDH on floor 3, payload and power on floor 2.
  for (const auto& u : d["primary_layout"]["units"]) {
    const std::string n = u["unit"];
    if (n == "TCRT" || n == "TCRR" || n == "TCI" || n == "OBDH") {
      EXPECT_EQ(u["floor"], 3) << n;
    }
    if (n == "PLR" || n == "PLT" || n == "PWB1" || n == "PWB2" || n == "PWC") {
      EXPECT_EQ(u["floor"], 2) << n;
    }
  }
  const std::string summary = read_text(out / "summary.md");
  for (const char* s : {"Table 8", "Table 10", "Table 11", "Table 12", "Tables 13 and 14", "Table 15", "study L"})
    EXPECT_NE(summary.find(s), std::string::npos) << s;
  // Study L's satellite (`reference: study_l`): each published value beside the design's.
  for (const auto& cell : study_l_cells()) EXPECT_TRUE(holds_cell(summary, cell)) << cell;
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_EQ(d["conditions"]["stability"][i]["study_l"].get<double>(), study_l::kStability[i]) << i;
  expect_three_view_draws_the_design(read_text(out / "bus.svg"), j);

  const auto check = run_satlayout("layout check '" + (out / "result.json").string() + "'");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  // Issue 39: the design section's claims are recomputed from its input; a
  // tampered one is exit 3 naming the claim, the stored and the recomputed value.
  const struct {
    const char* claim;
    std::function<void(nlohmann::json&)> tamper;
  } tamperings[] = {
      {"design.mass_budget.wet", [](nlohmann::json& t) { t["design"]["mass_budget"]["wet"] = 100.0; }},
      {"design.modal_estimate.lateral.frequency",
       [](nlohmann::json& t) { t["design"]["modal_estimate"]["lateral"]["frequency"] = 1.0; }},
      {"design.conditions.launch.mass_properties.com[2]",
       [](nlohmann::json& t) { t["design"]["conditions"]["launch"]["mass_properties"]["com"][2] = 5.0; }},
      {"design.configuration.bus_size[0]",
       [](nlohmann::json& t) { t["design"]["configuration"]["bus_size"] = {0.5, 0.5, 0.5}; }},
  };
  for (const auto& t : tamperings) {
    nlohmann::json tampered = j;
    t.tamper(tampered);
    const auto file = dir / "tampered.json";
    std::ofstream(file) << tampered.dump(1);
    const auto c = run_satlayout("layout check --quiet '" + file.string() + "'");
    EXPECT_EQ(c.exit_code, 3) << t.claim << "\n" << c.out << c.err;
    EXPECT_NE(c.out.find(std::string(t.claim) + ": the file says"), std::string::npos) << c.out;
    EXPECT_NE(c.out.find("the check finds"), std::string::npos) << c.out;
  }

  const auto r2 = run_satlayout("layout design '" + kExample + "' --seed 3 --quiet --out '" + out2.string() + "'");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  for (const char* f : {"result.json", "bus.svg", "summary.md", "floor2.svg"})
    EXPECT_EQ(read_text(out / f), read_text(out2 / f)) << f << " differs between two runs with the same seed";
}

TEST(LayoutDesignCli, BadSpecificationsExitTwoNamingTheRule) {
  const auto out = temp_dir("design-bad");
  struct Case {
    std::string from, to, rule;
  } cases[] = {
      {"size: [230 mm, 179 mm, 149 mm]", "size: [230 mm, 179 mm, 1500 mm]", "taller than every floor spacing"},
      {"shell_mass: 30 kg, radius: 490 mm", "shell_mass: 30 kg, radius: 700 mm", "tanks do not fit the fairing"},
      {"capacity: 2600 kg", "capacity: 2200 kg", "mass over the launcher's capacity"},
      {"positions: [[300 mm, 0, 2902.5 mm]", "positions: [[300 m, 0, 2902.5 mm]", "inside the fairing's static envelope"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const auto file = write_temp_file("bad-" + std::to_string(k++) + ".yaml", edited_example(c.from, c.to));
    const auto r = run_satlayout("layout design '" + file.string() + "' --out '" + (out / "x").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << c.rule << ": " << r.err;
    EXPECT_NE(r.err.find(c.rule), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(file.filename().string() + ":"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out / "x" / "result.json"));
  }
}

TEST(LayoutDesignCli, NoAdmissibleAssignmentExitsThree) {
  // γ0 + 0.2 = 0.21: floor 2's pinned units alone need more than 0.21 S_floor.
  const auto file = write_temp_file("tight.yaml", edited_example("gamma0: 0.25", "gamma0: 0.01"));
  const auto r = run_satlayout("layout design '" + file.string() + "' --quiet --out '" + temp_dir("tight").string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("admission"), std::string::npos) << r.err;
}

TEST(LayoutDesignCli, ABusFileWithoutAReferenceWritesNoStudyLValue) {
  // Study L's satellite renamed and without `reference`: another satellite, as far as the tool can tell.
  std::string text = edited_example("reference: study_l", "");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"study L GEO comsat (Table 4)", "a GEO comsat"},
                                 {"study L's launcher", "a launcher"}})
    text.replace(text.find(from), from.size(), to);
  const auto file = write_temp_file("no-reference.yaml", text);
  const auto out = temp_dir("design-no-reference") / "a";
  std::filesystem::remove_all(out);
  const auto r = run_satlayout("layout design '" + file.string() + "' --seed 3 --runs 1 --quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(out / "result.json"));
  std::vector<std::string> keys;
  collect_keys(j, keys);
  for (const auto& k : keys) EXPECT_EQ(lower(k).find("study"), std::string::npos) << k;
  EXPECT_EQ(j["design"]["conditions"]["stability"].size(), 5u);  // the terms are there, without study L's values

  const std::string summary = read_text(out / "summary.md");
  EXPECT_NE(summary.find("## Primary layout\n"), std::string::npos) << "the design's own tables are still written";
  EXPECT_EQ(lower(summary).find("study l"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("Table "), std::string::npos) << "study L's table numbers";
  for (const auto& cell : study_l_cells()) EXPECT_FALSE(holds_cell(summary, cell)) << cell;
  for (const char* f : {"bus.svg", "floor1.svg", "floor2.svg", "floor3.svg"})
    EXPECT_EQ(lower(read_text(out / f)).find("study"), std::string::npos) << f;
}
