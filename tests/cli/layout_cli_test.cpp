// End-to-end: satlayout layout optimize / check on files, exit codes, outputs.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <vector>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/run_command.hpp"
#include "satlayout/optimize/layout_algorithm_settings.hpp"

using namespace satlayout::testing;

namespace {

const std::string kExample = source_path("examples/layout/small-deck.yaml");

}  // namespace

TEST(LayoutCli, OptimizeWritesResultAndPlansAndCheckPasses) {
  const auto dir = temp_dir("layout-opt");
  std::filesystem::remove_all(dir / "out");
  const auto out = dir / "out";
  const auto r = run_satlayout("layout optimize '" + kExample + "' --seed 2 --runs 2 --circles --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("success rate 2/2"), std::string::npos) << r.out;
  ASSERT_TRUE(std::filesystem::exists(out / "result.json"));
  ASSERT_TRUE(std::filesystem::exists(out / "deck.svg"));
  EXPECT_NE(read_text(out / "deck.svg").find("<svg"), std::string::npos);

  const auto j = nlohmann::json::parse(read_text(out / "result.json"));
  for (const char* key : {"components", "fixed_parts", "domains", "mass_properties", "objective", "feasible",
                          "constraints", "runs", "statistics"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_EQ(j["runs"].size(), 2u);
  EXPECT_EQ(j["statistics"]["feasible_runs"].get<int>(), 2);
  ASSERT_EQ(j["components"].size(), 6u);
  const auto& c0 = j["components"][0];
  EXPECT_EQ(c0["shape"], "box");
  EXPECT_EQ(c0["size"].size(), 3u);
  EXPECT_EQ(c0["position"].size(), 3u);
  EXPECT_NEAR(c0["position"][2].get<double>(), 0.9 + 0.469 / 2, 1e-12);
  EXPECT_TRUE(c0.contains("rotation_deg"));
  for (const auto& c : j["constraints"]) {
    EXPECT_TRUE(c.contains("name") && c.contains("value") && c.contains("limit") && c.contains("satisfied"));
    EXPECT_TRUE(c["satisfied"].get<bool>()) << c["name"];
  }
  EXPECT_TRUE(j["mass_properties"].contains("inertia"));

  const auto check = run_satlayout("layout check '" + (out / "result.json").string() + "'");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE(check.out.find("feasible ("), std::string::npos) << check.out;
  EXPECT_NE(check.out.find("margin"), std::string::npos);

  // Same seed, same result.
  const auto out2 = dir / "out2";
  const auto r2 = run_satlayout("layout optimize '" + kExample + "' --seed 2 --runs 2 --circles --quiet --out '" +
                                out2.string() + "'");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const auto j2 = nlohmann::json::parse(read_text(out2 / "result.json"));
  EXPECT_EQ(j2["components"], j["components"]);
  EXPECT_TRUE(r2.out.empty());
}

TEST(LayoutCli, SameSeedGivesByteIdenticalFilesExceptTiming) {
  const auto dir = temp_dir("layout-determinism");
  std::filesystem::remove_all(dir);
  for (const char* name : {"a", "b"}) {
    const auto r = run_satlayout("layout optimize '" + kExample + "' --seed 5 --runs 2 --quiet --out '" +
                                 (dir / name).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir / "a")) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{".satlayout-lock", ".satlayout-manifest", "deck.svg", "result.json",
                                             "timing.json"}));
  for (const auto& f : files) {
    ASSERT_TRUE(std::filesystem::exists(dir / "b" / f)) << f;
    if (f != "timing.json") {
      EXPECT_EQ(read_text(dir / "a" / f), read_text(dir / "b" / f)) << f;
    }
  }
  const auto result = read_text(dir / "a" / "result.json");
  EXPECT_EQ(result.find("seconds"), std::string::npos);
  const auto timing = nlohmann::json::parse(read_text(dir / "a" / "timing.json"));
  ASSERT_EQ(timing["runs"].size(), 2u);
  EXPECT_GT(timing["runs"][0]["cpu_seconds"].get<double>(), 0);
  EXPECT_FALSE(nlohmann::json::parse(result)["interrupted"].get<bool>());
}

TEST(LayoutCli, EightRunsOnTwoThreadsWriteTheSameFilesAsOnOne) {
  const auto dir = temp_dir("layout-threads");
  std::filesystem::remove_all(dir);
  for (const char* threads : {"1", "2"}) {
    const auto r = run_satlayout("layout optimize '" + kExample + "' --seed 3 --runs 8 --threads " + threads +
                                 " --quiet --out '" + (dir / threads).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (const char* f : {"deck.svg", "result.json"}) EXPECT_EQ(read_text(dir / "1" / f), read_text(dir / "2" / f)) << f;
  const auto result = nlohmann::json::parse(read_text(dir / "2" / "result.json"));
  ASSERT_EQ(result["runs"].size(), 8u);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(result["runs"][k]["seed"].get<int>(), 3 + static_cast<int>(k));
}

TEST(LayoutCli, BudgetOptionsAreValidatedAndTheStopIsReported) {
  const auto dir = temp_dir("layout-budget");
  const auto r = run_satlayout("layout optimize '" + kExample + "' --max-evaluations 50 --quiet --out '" +
                               (dir / "evals").string() + "'");
  ASSERT_NE(r.exit_code, 2) << r.err;
  const auto result = nlohmann::json::parse(read_text(dir / "evals" / "result.json"));
  EXPECT_EQ(result["runs"][0]["stop"], "evaluation_limit");
  EXPECT_EQ(result["optimizer"]["max_evaluations"], 50);
  const auto bad = run_satlayout("layout optimize '" + kExample + "' --time-limit -1 --out '" + (dir / "bad").string() + "'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("time_limit"), std::string::npos) << bad.err;
  const auto bad_tol = run_satlayout("layout optimize '" + kExample + "' --stall-tolerance 2 --out '" + (dir / "bad").string() + "'");
  EXPECT_EQ(bad_tol.exit_code, 2);
  EXPECT_NE(bad_tol.err.find("stall_tolerance"), std::string::npos) << bad_tol.err;
}

TEST(LayoutCli, CheckFailsOnATamperedResult) {
  const auto dir = temp_dir("layout-tamper");
  const auto out = dir / "out";
  ASSERT_EQ(run_satlayout("layout optimize '" + kExample + "' --quiet --out '" + out.string() + "'").exit_code, 0);
  auto j = nlohmann::json::parse(read_text(out / "result.json"));
  // Move BAT2 onto BAT1.
  j["components"][1]["position"][0] = j["components"][0]["position"][0];
  j["components"][1]["position"][1] = j["components"][0]["position"][1];
  const auto tampered = dir / "tampered.json";
  std::ofstream(tampered) << j.dump(2);
  const auto r = run_satlayout("layout check '" + tampered.string() + "'");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.out.find("NOT feasible"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("separation deck: BAT1 | BAT2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the file says feasible = true"), std::string::npos) << r.out;

  // Only the objective changed: the verdict holds but the file disagrees.
  j = nlohmann::json::parse(read_text(out / "result.json"));
  j["objective"] = j["objective"].get<double>() * 0.5 + 1;
  std::ofstream(tampered) << j.dump(2);
  EXPECT_EQ(run_satlayout("layout check '" + tampered.string() + "'").exit_code, 3);
}

TEST(LayoutCli, CheckRecomputesEveryClaimAndRejectsMalformedTypes) {
  const auto dir = temp_dir("layout-claims");
  const auto out = dir / "out";
  ASSERT_EQ(run_satlayout("layout optimize '" + kExample + "' --quiet --out '" + out.string() + "'").exit_code, 0);
  const auto good = nlohmann::json::parse(read_text(out / "result.json"));
  const auto tampered = dir / "claims.json";
  auto check = [&](const nlohmann::json& j) {
    std::ofstream(tampered) << j.dump(2);
    return run_satlayout("layout check '" + tampered.string() + "'");
  };
  EXPECT_EQ(check(good).exit_code, 0);

  auto j = good;
  j["mass_properties"]["mass"] = 1;
  auto r = check(j);
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("mass_properties.mass: the file says 1"), std::string::npos) << r.out;

  j = good;
  for (auto& c : j["constraints"]) c["satisfied"] = false;
  r = check(j);
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find(".satisfied: the file says false, the check finds true"), std::string::npos) << r.out;

  j = good;
  j["constraints"].erase(j["constraints"].begin());
  EXPECT_EQ(check(j).exit_code, 3);

  j = good;
  j.erase("format");
  r = check(j);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("format"), std::string::npos) << r.err;

  j = good;
  j["feasible"] = "yes";
  r = check(j);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("feasible"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("boolean"), std::string::npos) << r.err;
}

TEST(LayoutCli, BadInputExitsTwoAndNamesTheKey) {
  const auto bad = write_temp_file("bad-layout.yaml",
                                   "domains: [{face: f, z: 0, side: above, outline: {shape: circle, radius: 1}}]\n"
                                   "components: [{name: A, shape: box, size: [1, 1, 1], mass: 1, face: f, colour: red}]\n"
                                   "objective: moments\n");
  const auto r = run_satlayout("layout optimize '" + bad.string() + "' --out '" + temp_dir("layout-bad").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad-layout.yaml:2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("colour"), std::string::npos) << r.err;
  EXPECT_EQ(run_satlayout("layout optimize '" + kExample + "' --runs 0").exit_code, 2);
  EXPECT_EQ(run_satlayout("layout check /nonexistent/result.json").exit_code, 2);
  const auto notjson = write_temp_file("notjson.json", "{\"components\": 3}");
  EXPECT_EQ(run_satlayout("layout check '" + notjson.string() + "'").exit_code, 2);
}

namespace {

// "" when a == b, else the first line where they differ, from both.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(ia, la)), more_b = static_cast<bool>(std::getline(ib, lb));
    if (!more_a && !more_b) return a == b ? "" : "the same lines, other bytes (line ends)";
    if (more_a != more_b || la != lb)
      return "line " + std::to_string(line) + ": '" + (more_a ? la : "<end>") + "' recorded '" + (more_b ? lb : "<end>") + "'";
  }
}

}  // namespace

// The determinism contract across changes of the code: two small layouts
// give the bytes recorded in tests/cli/golden for seed 1 (result.json and
// the plan; small-deck: a products objective, one run of two chains and
// double exchanges; twenty-cylinders: 20 movable parts, two runs with the
// refine stage and the swap descent). A change meant to change results
// records them anew (tests/cli/golden/README.md) and says why.
TEST(LayoutCli, ResultsAreThoseRecorded) {
  const auto dir = temp_dir("layout-golden");
  std::filesystem::remove_all(dir);
  struct Case {
    const char *input, *golden, *plan;
  } const cases[] = {{"examples/layout/small-deck.yaml", "small-deck", "deck.svg"},
                     {"tests/cli/golden/twenty-cylinders.yaml", "twenty-cylinders", "f.svg"}};
  for (const auto& c : cases) {
    const auto out = dir / c.golden;
    // From the source folder: result.json names its input as given.
    const auto r = run_satlayout_in(std::string("cd '") + SATLAYOUT_SOURCE_DIR + "' && ",
                                    std::string("layout optimize ") + c.input + " --seed 1 --quiet --out '" +
                                        out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const std::string f : {"result.json", c.plan}) {
      const std::string recorded = read_text(source_path(std::string("tests/cli/golden/") + c.golden + "/" + f));
      ASSERT_FALSE(recorded.empty()) << c.golden << "/" << f;
      EXPECT_EQ(first_difference(read_text(out / f), recorded), "") << c.golden << "/" << f;
    }
  }
}

// The help of the budget options states the defaults the code has, in the
// words of the one table (describe_default).
TEST(LayoutCli, HelpStatesTheDefaultsOfTheCode) {
  const auto r = run_satlayout("layout optimize --help");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* field : {"runs", "time_limit", "max_evaluations", "stall_window", "stall_tolerance"})
    EXPECT_NE(r.out.find(satlayout::layout::describe_default(field)), std::string::npos) << field << "\n" << r.out;
  EXPECT_EQ(r.out.find("default: max(100, movable parts))"), std::string::npos) << "the old, partial stall window";
}
