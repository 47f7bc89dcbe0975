// End-to-end: satlayout design on a small mission (study L's bus with small
// budgets, 8 thrusters): the report renders in headless Chromium with every
// section; the written stage files re-check through `layout check` and
// `thrusters analyze` alone; the CoM path obeys the propellant budget; the
// chain is byte-identical for a seed; the stage cache reuses what has not
// changed and recomputes exactly the changed stage and those after it.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

#include "../support/fired_demands.hpp"
#include "../support/headless_browser.hpp"
#include "../support/run_command.hpp"
#include "../support/small_mission.hpp"

using namespace satlayout::testing;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string mission_text(int generations = 12, const std::string& pointing = "0.2 deg") {
  return small_mission_text("small-mission", 150, generations, "slew-5deg.yaml", pointing);
}

fs::path write_mission(const std::string& name, const std::string& text) { return write_temp_file(name, text); }

CommandResult design(const fs::path& mission, const fs::path& out) {
  return run_satlayout("design '" + mission.string() + "' --out '" + out.string() + "'");
}

std::map<std::string, bool> reused_stages(const fs::path& out) {
  const auto t = json::parse(read_text(out / "timing.json"));
  std::map<std::string, bool> r;
  for (const auto& [stage, v] : t["stages"].items()) r[stage] = v["reused"].get<bool>();
  return r;
}

// Every file under dir, relative, except timing.json.
std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> f;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "timing.json")
      f[fs::relative(e.path(), dir).generic_string()] = read_text(e.path());
  return f;
}

class DesignPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = temp_dir("design-pipeline");
    fs::remove_all(root_);
    fs::create_directories(root_);
    mission_ = write_mission("small-mission.yaml", mission_text());
    first_ = design(mission_, root_ / "a");
  }
  static fs::path root_, mission_;
  static CommandResult first_;
};
fs::path DesignPipeline::root_, DesignPipeline::mission_;
CommandResult DesignPipeline::first_;

}  // namespace

TEST_F(DesignPipeline, WritesTheReportDesignJsonAndEveryStageInput) {
  ASSERT_TRUE(first_.exit_code == 0 || first_.exit_code == 3) << first_.out << first_.err;
  EXPECT_NE(first_.out.find("report: "), std::string::npos) << first_.out;
  const auto out = root_ / "a";
  for (const char* f : {"report.html", "design.json", "timing.json", "stages/bus/input.yaml", "stages/bus/result.json",
                        "stages/thrusters/input.yaml", "stages/thrusters/best.yaml", "stages/analyze/input.yaml",
                        "stages/simulate/input.yaml", "stages/simulate/launch.yaml", "stages/simulate/end-of-life.yaml"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto d = json::parse(read_text(out / "design.json"));
  EXPECT_EQ(d["failed_requirements"].get<int>() == 0, first_.exit_code == 0);
  for (const auto& r : d["requirements"]) {
    EXPECT_TRUE(r.contains("value") && r.contains("limit") && r.contains("margin")) << r.dump();
    EXPECT_TRUE(r["verdict"] == "pass" || r["verdict"] == "fail");
  }
}

TEST_F(DesignPipeline, ReportOpensInChromiumWithoutConsoleMessagesAndShowsEverySection) {
  ASSERT_FALSE(chromium_path().empty()) << "chromium is not installed (scripts/setup.sh installs it)";
  const auto page = open_in_browser(root_ / "a" / "report.html", root_ / "first-screen.png");
  ASSERT_EQ(page.exit_code, 0) << page.log;
  EXPECT_TRUE(page.console.empty()) << page.log;
  EXPECT_TRUE(fs::exists(root_ / "first-screen.png"));
  for (const char* id : {"summary", "requirements", "stages", "bus", "mass", "thrusters", "capability", "simulation"})
    EXPECT_NE(page.dom.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  // The figures are inline SVG: floor plans, three-views, convergence, simulation plots.
  std::size_t svgs = 0;
  for (auto at = page.dom.find("<svg"); at != std::string::npos; at = page.dom.find("<svg", at + 1)) ++svgs;
  EXPECT_GE(svgs, 3u + 1u + 2u + 1u + 2u * 2u);
}

TEST_F(DesignPipeline, WrittenFilesAloneConfirmLayoutAndCapabilityAtBothCoMEnds) {
  const auto out = root_ / "a";
  const auto check = run_satlayout("layout check '" + (out / "stages/bus/result.json").string() + "' --quiet");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  const auto an = run_satlayout("thrusters analyze '" + (out / "stages/analyze/input.yaml").string() + "'");
  ASSERT_EQ(an.exit_code, 0) << an.err;
  const auto a = json::parse(an.out);
  const auto d = json::parse(read_text(out / "design.json"));
  const auto& path = d["bus"]["path"];
  ASSERT_EQ(a["per_com"].size(), 2u) << an.out.substr(0, 2000);
  const json* ends[] = {&path.front(), &path.back()};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& c = a["per_com"][k];
    for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(c["com"][i].get<double>(), (*ends[k])["com"][i].get<double>());
    EXPECT_TRUE(c["positive_spanning"].get<bool>()) << k;
    EXPECT_GE(c["capability_radius"].get<double>(), d["thrusters"]["max_demand"].get<double>()) << k;
    EXPECT_DOUBLE_EQ(c["capability_radius"].get<double>(), d["analyze"]["ends"][k]["capability_radius"].get<double>());
  }
}

TEST_F(DesignPipeline, ThrusterStageMeetsEveryDemandAfterFiringAtEveryCoMByAllocate) {
  // The written stages/thrusters/best.yaml, every demand of the mission
  // (axes_and_diagonals: 2 N*m) at every CoM of the path, through `thrusters
  // allocate` with the stage's allocation and minimum-on-time policy.
  const auto out = root_ / "a";
  const auto d = json::parse(read_text(out / "design.json"));
  const std::string input = read_text(out / "stages/thrusters/input.yaml");
  const int coms = static_cast<int>(d["bus"]["path"].size());
  ASSERT_TRUE(d["thrusters"]["feasible"].get<bool>()) << d["thrusters"].dump();
  const auto check = check_fired_demands(out / "stages/thrusters/best.yaml", axes_and_diagonals(2),
                                         design_choice(input, "allocation", "redistributed"),
                                         design_choice(input, "min_on_time", "drop"), coms, 1e-6);
  EXPECT_EQ(check.calls, 14 * coms);
  EXPECT_EQ(check.missed, 0) << "worst " << check.worst << "\n" << check.failures;
  // The requirement table judges the same fired error, demand by demand.
  int judged = 0;
  for (const auto& r : d["requirements"]) {
    int k = 0, com = 0;
    if (std::sscanf(r["name"].get<std::string>().c_str(), "demand %d attained (fired error) (CoM %d", &k, &com) != 2) continue;
    ++judged;
    EXPECT_NEAR(r["value"].get<double>(), check.fired_error[static_cast<std::size_t>(com * 14 + k - 1)], 1e-12) << r.dump();
    EXPECT_EQ(r["verdict"], "pass") << r.dump();
    // The commanded error beside it: an exact allocation's.
    ASSERT_TRUE(r.contains("commanded_value")) << r.dump();
    EXPECT_LE(r["commanded_value"].get<double>(), 1e-9) << r.dump();
  }
  EXPECT_EQ(judged, 14 * coms);
  // The report's requirement table shows it too.
  const std::string report = read_text(out / "report.html");
  EXPECT_NE(report.find("demand 1 attained (fired error)"), std::string::npos);
  EXPECT_NE(report.find(" (commanded "), std::string::npos);
}

TEST_F(DesignPipeline, CoMPathFollowsThePropellantBudget) {
  const auto d = json::parse(read_text(root_ / "a" / "design.json"));
  const auto& path = d["bus"]["path"];
  ASSERT_EQ(path.size(), 4u);  // launch + 3 orbit points
  const auto bus = json::parse(read_text(root_ / "a" / "stages/bus/result.json"));
  const auto& cond = bus["design"]["conditions"];
  // The launch point is the bus's launch condition; the last the nominal (empty, deployed) one.
  EXPECT_NEAR(path.front()["mass"].get<double>(), cond["launch"]["mass_properties"]["mass"].get<double>(), 1e-9);
  EXPECT_NEAR(path.back()["mass"].get<double>(), cond["nominal"]["mass_properties"]["mass"].get<double>(), 1e-9);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(path.front()["com"][i].get<double>(), cond["launch"]["mass_properties"]["com"][i].get<double>(), 1e-12);
    EXPECT_NEAR(path.back()["com"][i].get<double>(), cond["nominal"]["mass_properties"]["com"][i].get<double>(), 1e-12);
  }
  // Mass falls linearly with the fill: 970 + 525 kg of propellant (SPEC §3.5).
  const double dry = path.back()["mass"].get<double>();
  for (std::size_t k = 1; k < path.size(); ++k)
    EXPECT_NEAR(path[k]["mass"].get<double>(), dry + path[k]["fill"].get<double>() * 1495.0, 1e-9) << k;
  EXPECT_EQ(path.front()["arrays"], "stowed");
  EXPECT_EQ(path[1]["arrays"], "deployed");
}

TEST_F(DesignPipeline, SameSeedGivesByteIdenticalFilesButTiming) {
  const auto r = design(mission_, root_ / "b");
  ASSERT_EQ(r.exit_code, first_.exit_code) << r.err;
  const auto a = files_of(root_ / "a"), b = files_of(root_ / "b");
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, text] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(text == b.at(name)) << name << " differs";
  }
}

TEST_F(DesignPipeline, SecondRunReusesEveryStageAndAChangedStageRecomputesItAndLaterOnes) {
  const auto out = root_ / "c";
  ASSERT_EQ(design(mission_, out).exit_code, first_.exit_code);
  for (const auto& [stage, reused] : reused_stages(out)) EXPECT_FALSE(reused) << stage;
  const auto again = design(mission_, out);
  ASSERT_EQ(again.exit_code, first_.exit_code) << again.err;
  const auto r = reused_stages(out);
  ASSERT_EQ(r.size(), 4u);
  for (const auto& [stage, reused] : r) EXPECT_TRUE(reused) << stage;
  EXPECT_NE(read_text(out / "report.html").find("4 of 4 stages reused"), std::string::npos);
  EXPECT_NE(again.out.find("4 of 4 stages reused"), std::string::npos) << again.out;

  // A changed thruster block: the bus is reused, the thrusters and everything after recomputed.
  const auto changed = write_mission("changed-mission.yaml", mission_text(13));
  ASSERT_EQ(design(changed, out).exit_code == 2, false);
  const auto c = reused_stages(out);
  EXPECT_TRUE(c.at("bus"));
  EXPECT_FALSE(c.at("thrusters"));
  EXPECT_FALSE(c.at("analyze"));
  EXPECT_FALSE(c.at("simulate"));
  // And the result equals a fresh run of the changed mission.
  design(changed, root_ / "d");
  const auto x = files_of(out), y = files_of(root_ / "d");
  for (const auto& [name, text] : y)
    if (name != "report.html") {
      EXPECT_TRUE(x.count(name) && x.at(name) == text) << name;
    }
}

TEST_F(DesignPipeline, AFailedRequirementIsAResultNotACrash) {
  const auto strict = write_mission("strict-mission.yaml", mission_text(12, "1e-9 deg"));
  const auto r = design(strict, root_ / "strict");
  ASSERT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("not met: [simulate]"), std::string::npos) << r.out;
  const auto html = read_text(root_ / "strict" / "report.html");
  EXPECT_NE(html.find("requirements not met"), std::string::npos);
}

TEST(DesignPipelineInput, ErrorsNameTheFileTheKeyAndTheStage) {
  const auto unknown = write_temp_file("unknown-key.yaml", mission_text() + "colour: blue\n");
  auto r = run_satlayout("design '" + unknown.string() + "' --out '" + (temp_dir("design-bad") / "u").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown-key.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("colour"), std::string::npos) << r.err;

  std::string text = mission_text();
  text.replace(text.find("thrusters: 8"), 12, "thrusters: 0");
  const auto bad_stage = write_temp_file("bad-stage.yaml", text);
  r = run_satlayout("design '" + bad_stage.string() + "' --out '" + (temp_dir("design-bad") / "s").string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("stage thrusters"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("stages/thrusters/input.yaml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(temp_dir("design-bad") / "s" / "report.html"));
}
