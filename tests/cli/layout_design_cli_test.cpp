// End-to-end: satlayout layout design on study L's satellite; outputs,
// `layout check` on its result, reproducibility, exit codes of bad specs.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <functional>

#include "../support/run_command.hpp"

using namespace satlayout::testing;

namespace {

const std::string kExample = source_path("examples/layout/geo-comsat.yaml");

std::string edited_example(const std::string& from, const std::string& to) {
  std::string t = read_text(kExample);
  const auto at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) t.replace(at, from.size(), to);
  return t;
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
  EXPECT_NE(read_text(out / "bus.svg").find("fairing"), std::string::npos);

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
