// The README's main job, `satlayout design examples/geo-comsat.yaml --out
// DIR`, end to end: it succeeds, and its key figures hold when re-checked
// from the written files alone by the other sub-commands and against the
// mission and bus files (not against numbers pasted from an earlier run).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "../support/run_command.hpp"

using namespace satlayout::testing;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A plain-number quantity of the form "5 N*m" or "0.1 deg" (the example's units), in SI.
double quantity(const YAML::Node& n) {
  const std::string text = n.as<std::string>();
  const double v = std::stod(text);
  return text.find("deg") != std::string::npos ? v * std::numbers::pi / 180 : v;
}

// One test, one run of the job (half a minute): ctest runs every test in a process of its own.
void expect_the_report(const fs::path& out, const CommandResult& result) {
  EXPECT_NE(result.out.find("report: " + (out / "report.html").string()), std::string::npos) << result.out;
  const auto d = json::parse(read_text(out / "design.json"));
  EXPECT_EQ(d["failed_requirements"], 0);
  EXPECT_FALSE(d["interrupted"].get<bool>());
  for (const auto& r : d["requirements"]) EXPECT_EQ(r["verdict"], "pass") << r.dump();
  EXPECT_NE(read_text(out / "report.html").find("geo-comsat"), std::string::npos);
}

void expect_the_layoutchecks_out(const fs::path& out) {
  const auto check = run_satlayout("layout check '" + (out / "stages/bus/result.json").string() + "' --quiet");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE(check.out.find(": feasible ("), std::string::npos) << check.out;
  // The launch mass stays within the launcher's capacity in the bus file by
  // its margin, and is the launch condition of the written bus result.
  const YAML::Node launcher = YAML::LoadFile(source_path("examples/layout/geo-comsat.yaml"))["launcher"];
  const double capacity = quantity(launcher["capacity"]), margin = launcher["mass_margin"].as<double>();
  const auto d = json::parse(read_text(out / "design.json"));
  const double launch_mass = d["bus"]["path"][0]["mass"];
  EXPECT_LE(launch_mass, capacity * (1 - margin));
  const auto bus = json::parse(read_text(out / "stages/bus/result.json"));
  EXPECT_NEAR(bus["design"]["conditions"]["launch"]["mass_properties"]["mass"].get<double>(), launch_mass, 1e-9);
}

void expect_the_thrusters_meet_the_demands(const fs::path& out) {
  const YAML::Node mission = YAML::LoadFile(source_path("examples/geo-comsat.yaml"));
  const double demand = quantity(mission["thrusters"]["design"]["demands"]["axes_and_diagonals"]);
  const auto best = YAML::LoadFile((out / "stages/thrusters/best.yaml").string());
  EXPECT_EQ(best["thrusters"].size(), mission["thrusters"]["design"]["thrusters"].as<std::size_t>());
  const auto an = run_satlayout("thrusters analyze '" + (out / "stages/analyze/input.yaml").string() + "'");
  ASSERT_EQ(an.exit_code, 0) << an.err;
  const auto a = json::parse(an.out);
  const auto d = json::parse(read_text(out / "design.json"));
  ASSERT_EQ(a["per_com"].size(), 2u);  // launch and end of life
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& c = a["per_com"][k];
    const auto& end = k == 0 ? d["bus"]["path"].front() : d["bus"]["path"].back();
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(c["com"][i].get<double>(), end["com"][i].get<double>());
    EXPECT_TRUE(c["positive_spanning"].get<bool>()) << k;
    EXPECT_GE(c["capability_radius"].get<double>(), demand * (1 - 1e-12)) << k;
  }
}

void expect_the_pointing_requirement_met(const fs::path& out) {
  const YAML::Node mission = YAML::LoadFile(source_path("examples/geo-comsat.yaml"));
  const double budget = quantity(mission["requirements"]["pointing_after_settling"]);
  int runs = 0;
  for (const auto& e : fs::directory_iterator(out / "stages/simulate"))
    if (e.is_directory()) {
      const auto s = json::parse(read_text(e.path() / "summary.json"));
      ASSERT_FALSE(s["max_error_after_settling"].is_null()) << e.path();
      EXPECT_LE(s["max_error_after_settling"].get<double>(), budget) << e.path();
      EXPECT_GT(s["fuel"].get<double>(), 0) << e.path();
      ++runs;
    }
  EXPECT_EQ(runs, 2 * static_cast<int>(mission["maneuvers"].size()));  // every manoeuvre at both ends
}

}  // namespace

TEST(ReadmeMainJob, SucceedsAndItsFiguresHoldFromItsOwnFiles) {
  const fs::path out = temp_dir("readme-main-job") / "example";
  fs::remove_all(out);
  const auto r = run_satlayout("design '" + source_path("examples/geo-comsat.yaml") + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  {
    SCOPED_TRACE("report and design.json");
    expect_the_report(out, r);
  }
  {
    SCOPED_TRACE("layout check of stages/bus/result.json");
    expect_the_layoutchecks_out(out);
  }
  {
    SCOPED_TRACE("thrusters analyze of stages/analyze/input.yaml");
    expect_the_thrusters_meet_the_demands(out);
  }
  {
    SCOPED_TRACE("the closed-loop summaries");
    expect_the_pointing_requirement_met(out);
  }
}
