// SIGINT/SIGTERM during the long commands other than `layout optimize`
// (issue 11 item 4): `thrusters optimize`, `thrusters study`, `thrusters
// simulate` (one run and --monte-carlo) and `design`. The first signal stops
// at the next safe point, writes what finished as one complete output set
// marked "interrupted": true, and exits 130; a second signal exits 130 at
// once, writing nothing. Budgets are far beyond what the test waits for, so
// the signal always lands mid-run.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_command.hpp"
#include "../support/small_mission.hpp"
#include "../support/signal_child.hpp"

using namespace satlayout::testing;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string example(const std::string& f) { return source_path("examples/" + f); }

json read_json(const fs::path& p) { return json::parse(read_text(p)); }

bool in_staging(const std::string& relative) { return relative.find(".satlayout-staging-") != std::string::npos; }

// The regular files under dir (relative, generic form), hidden ones included,
// except in staging folders.
std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) {
      const auto rel = fs::relative(e.path(), dir).generic_string();
      if (!in_staging(rel)) names.insert(rel);
    }
  return names;
}

// The set in dir is complete: its manifest lists exactly the files there
// (besides itself) and, after a clean stop, no staging folder is left (a
// process killed by a second signal leaves its staging folder, empty or not,
// for the next run to remove: `killed`).
void expect_complete_set(const fs::path& dir, const std::set<std::string>& ignore = {}, bool killed = false) {
  std::set<std::string> listed;
  std::istringstream manifest(read_text(dir / ".satlayout-manifest"));
  for (std::string line; std::getline(manifest, line);)
    if (!line.empty() && line[0] != '#') listed.insert(line);
  std::set<std::string> present;
  for (const auto& f : files_under(dir))
    if (f != ".satlayout-manifest" && f != ".satlayout-lock" && !ignore.count(f.substr(0, f.find('/'))))
      present.insert(f);
  EXPECT_EQ(listed, present) << dir;
  if (killed) return;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().rfind(".satlayout-staging-", 0), std::string::npos) << e.path();
}

fs::path fresh_dir(const std::string& tag) {
  const auto d = temp_dir(tag) / "out";
  fs::remove_all(d);
  return d;
}

const std::vector<std::string> kOptimize = {"thrusters", "optimize", example("thrusters/study-t.yaml"), "--generations",
                                            "1000000", "--population", "12", "--seed", "3", "--quiet", "--out"};

}  // namespace

TEST(LongCommandInterrupt, ThrustersOptimizeKeepsTheBestOfTheFinishedGenerations) {
  const auto out = fresh_dir("int-optimize");
  auto args = kOptimize;
  args.push_back(out.string());
  const pid_t pid = start_satlayout(args);
  ASSERT_TRUE(wait_cpu(pid, 0.5));
  kill(pid, SIGINT);
  ASSERT_EQ(wait_exit_code(pid), 130);
  const auto j = read_json(out / "result.json");
  EXPECT_TRUE(j["interrupted"].get<bool>());
  const int done = j["generations_completed"].get<int>();
  EXPECT_GE(done, 1);
  EXPECT_LT(done, 1000000);
  EXPECT_EQ(j["history"]["best"].size(), static_cast<std::size_t>(done) + 1);
  EXPECT_TRUE(j["recheck_from_file"]["feasible"].is_boolean());
  expect_complete_set(out);
  for (const char* f : {"best.yaml", "convergence.svg", "config.svg", "timing.json", "compare.json", "fig5-on-time.svg"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // The best so far is a thruster file the other commands read.
  const auto a = run_satlayout("thrusters analyze '" + (out / "best.yaml").string() + "'");
  EXPECT_EQ(a.exit_code, 0) << a.err;
}

TEST(LongCommandInterrupt, ThrustersOptimizeSecondSignalExitsAtOnceWithoutWriting) {
  const auto out = fresh_dir("int-optimize2");
  auto args = kOptimize;
  args.push_back(out.string());
  const pid_t pid = start_satlayout(args);
  ASSERT_TRUE(wait_cpu(pid, 0.3));
  signal_twice(pid);
  EXPECT_EQ(wait_exit_code(pid), 130);
  EXPECT_FALSE(fs::exists(out / "result.json"));
  EXPECT_FALSE(fs::exists(out / "best.yaml"));
}

TEST(LongCommandInterrupt, ThrustersStudyKeepsTheFinishedRuns) {
  fs::path out;
  // 2 counts x 2 algorithms x 40 runs of 200 generations: a run takes some
  // 0.05-0.2 s of processor time, so after 3 s some have finished, and most
  // not (160 runs take 8 s or more). In a slower build (the sanitizers, a
  // loaded machine) none may have finished by then, and the command then
  // writes nothing on purpose: the wait doubles until a run had finished.
  for (double wait = 3.0;; wait *= 2) {
    out = fresh_dir("int-study");
    const pid_t pid = start_satlayout({"thrusters", "study", example("thrusters/study-t.yaml"), "--counts", "6,8",
                                       "--algorithms", "de,ga", "--runs", "40", "--generations", "200",
                                       "--population", "12", "--threads", "1", "--quiet", "--out", out.string()});
    ASSERT_TRUE(wait_cpu(pid, wait));
    kill(pid, SIGINT);
    ASSERT_EQ(wait_exit_code(pid), 130);
    if (fs::exists(out / "study.json")) break;
    ASSERT_LT(wait, 100.0) << "no run finished in " << wait << " s of processor time";
  }
  const auto j = read_json(out / "study.json");
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_EQ(j["runs_requested"].get<int>(), 160);
  const int done = j["runs_completed"].get<int>();
  EXPECT_GE(done, 1);
  EXPECT_LT(done, 160);
  // Runs go cell by cell, seed by seed: the finished ones are the first.
  int counted = 0;
  for (const auto& c : j["cells"]) {
    std::uint64_t seed = j["seed"].get<std::uint64_t>();
    for (const auto& r : c["runs"]) {
      EXPECT_EQ(r["seed"].get<std::uint64_t>(), seed++);
      EXPECT_GT(r["evaluations"].get<long long>(), 0);
      ++counted;
    }
  }
  EXPECT_EQ(counted, done);
  EXPECT_NE(read_text(out / "study.md").find("Interrupted"), std::string::npos);
  expect_complete_set(out);
}

TEST(LongCommandInterrupt, ThrustersSimulateKeepsTheSimulatedTimeReached) {
  const auto out = fresh_dir("int-simulate");
  // A 10-day hold: about a minute of processor time, far beyond the wait
  // (which must pass its set-up, so that some time is simulated).
  std::string hold = read_text(example("maneuvers/hold-24h.yaml"));
  ASSERT_NE(hold.find("duration: 24 h"), std::string::npos);
  hold.replace(hold.find("duration: 24 h"), 14, "duration: 240 h");
  const auto maneuver = write_temp_file("hold-10d.yaml", hold);
  const pid_t pid = start_satlayout({"thrusters", "simulate", example("thrusters/reference-6.yaml"), maneuver.string(),
                                     "--quiet", "--out", out.string()});
  ASSERT_TRUE(wait_cpu(pid, 1.0));
  kill(pid, SIGINT);
  ASSERT_EQ(wait_exit_code(pid), 130);
  const auto j = read_json(out / "summary.json");
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_TRUE(j["stopped"].get<bool>());
  const double t = j["simulated_time"].get<double>();
  EXPECT_GT(t, 0);
  EXPECT_LT(t, 240 * 3600.0);
  // The time series ends where the run stopped.
  const std::string csv = read_text(out / "timeseries.csv");
  ASSERT_GT(csv.size(), 2u);
  const auto last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), t, j["period"].get<double>() + 1e-9) << last;
  expect_complete_set(out);
}

TEST(LongCommandInterrupt, MonteCarloKeepsTheFinishedCasesAndSecondSignalWritesNothing) {
  const auto out = fresh_dir("int-mc");
  const std::vector<std::string> args{"thrusters", "simulate", example("thrusters/reference-6.yaml"),
                                      example("maneuvers/hold-1h.yaml"), "--monte-carlo", "5000", "--threads", "1",
                                      "--seed", "4", "--quiet", "--out", out.string()};
  pid_t pid = start_satlayout(args);
  ASSERT_TRUE(wait_cpu(pid, 1.0));
  kill(pid, SIGINT);
  ASSERT_EQ(wait_exit_code(pid), 130);
  const auto mc = read_json(out / "monte_carlo.json");
  EXPECT_TRUE(mc["interrupted"].get<bool>());
  const int cases = mc["cases_run"].get<int>();
  EXPECT_GE(cases, 1);
  EXPECT_LT(cases, 5000);
  EXPECT_EQ(mc["fuel"]["count"].get<int>(), cases);
  const std::string csv = read_text(out / "monte_carlo.csv");
  EXPECT_EQ(static_cast<int>(std::count(csv.begin(), csv.end(), '\n')), cases + 1);  // header + one line a case
  const auto summary = read_json(out / "summary.json");
  EXPECT_TRUE(summary["interrupted"].get<bool>());
  EXPECT_FALSE(summary["stopped"].get<bool>());  // the nominal run had finished
  expect_complete_set(out);

  // A second signal: exits at once; the folder keeps the complete set above.
  const std::string before = read_text(out / "monte_carlo.csv");
  pid = start_satlayout(args);
  ASSERT_TRUE(wait_cpu(pid, 0.5));
  signal_twice(pid);
  EXPECT_EQ(wait_exit_code(pid), 130);
  EXPECT_EQ(read_text(out / "monte_carlo.csv"), before);
  expect_complete_set(out, {}, true);
}

// --- design: stage folders are output sets; design.json is the main file of the whole.
namespace {

std::string mission_text(const std::string& maneuver, int generations) {
  return small_mission_text("interrupt-mission", 100, generations, maneuver);
}

void expect_complete_design(const fs::path& out, bool killed = false) {
  expect_complete_set(out, {"stages"}, killed);
  for (const auto& e : fs::directory_iterator(out / "stages")) {
    expect_complete_set(e.path(), {}, killed);
    const auto record = read_json(e.path() / "stage.json");
    for (const auto& f : record["files"]) EXPECT_TRUE(fs::exists(e.path() / f.get<std::string>())) << f;
  }
}

class DesignInterrupt : public ::testing::Test {
 protected:
  // One complete design (spec A) that each test copies as "the previous run".
  static void SetUpTestSuite() {
    root_ = temp_dir("int-design");
    fs::remove_all(root_);
    fs::create_directories(root_);
    mission_a_ = write_temp_file("int-mission-a.yaml", mission_text("slew-5deg.yaml", 8));
    const auto r = run_satlayout("design '" + mission_a_.string() + "' --quiet --out '" + (root_ / "a").string() + "'");
    first_exit_ = r.exit_code;
  }
  fs::path previous(const std::string& name) const {
    const auto d = root_ / name;
    fs::remove_all(d);
    fs::copy(root_ / "a", d, fs::copy_options::recursive);
    return d;
  }
  static inline fs::path root_, mission_a_;
  static inline int first_exit_ = -1;
};

}  // namespace

TEST_F(DesignInterrupt, ASecondSpecLeavesNoFileOfTheFirst) {
  ASSERT_TRUE(first_exit_ == 0 || first_exit_ == 3);
  const auto out = previous("mixed");
  ASSERT_TRUE(fs::exists(out / "stages/simulate/launch-slew-5deg/summary.json"));
  const auto b = write_temp_file("int-mission-b.yaml", mission_text("rate-damping.yaml", 8));
  const auto r = run_satlayout("design '" + b.string() + "' --quiet --out '" + out.string() + "'");
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;
  // Spec B shares the bus and thruster stages (reused) and changes the runs.
  EXPECT_FALSE(fs::exists(out / "stages/simulate/launch-slew-5deg"));
  EXPECT_FALSE(fs::exists(out / "stages/simulate/maneuver-slew-5deg.yaml"));
  EXPECT_TRUE(fs::exists(out / "stages/simulate/launch-rate-damping/summary.json"));
  EXPECT_FALSE(read_json(out / "design.json")["interrupted"].get<bool>());
  expect_complete_design(out);
  // The same as B run into an empty folder, file for file.
  const auto clean = root_ / "b-clean";
  fs::remove_all(clean);
  ASSERT_EQ(run_satlayout("design '" + b.string() + "' --quiet --out '" + clean.string() + "'").exit_code, r.exit_code);
  EXPECT_EQ(files_under(out), files_under(clean));
}

TEST_F(DesignInterrupt, SigintKeepsTheFinishedStagesAndMarksDesignJson) {
  ASSERT_TRUE(first_exit_ == 0 || first_exit_ == 3);
  const auto out = previous("interrupted");
  // Same bus (reused at once), a thruster stage far too long to finish.
  const auto longer = write_temp_file("int-mission-long.yaml", mission_text("slew-5deg.yaml", 1000000));
  const pid_t pid = start_satlayout({"design", longer.string(), "--quiet", "--out", out.string()});
  ASSERT_TRUE(wait_cpu(pid, 0.8));
  kill(pid, SIGINT);
  ASSERT_EQ(wait_exit_code(pid), 130);
  const auto d = read_json(out / "design.json");
  EXPECT_TRUE(d["interrupted"].get<bool>());
  ASSERT_EQ(d["stages"].size(), 1u);
  EXPECT_EQ(d["stages"][0]["name"], "bus");
  EXPECT_TRUE(d["thrusters"].is_null());
  EXPECT_TRUE(d["failed_requirements"].is_null());
  // The old run's later stages and report do not sit beside the new design.json.
  EXPECT_FALSE(fs::exists(out / "report.html"));
  for (const char* stage : {"thrusters", "analyze", "simulate"}) EXPECT_FALSE(fs::exists(out / "stages" / stage)) << stage;
  expect_complete_design(out);
}

TEST_F(DesignInterrupt, SecondSignalExitsAtOnceAndLeavesThePreviousSet) {
  ASSERT_TRUE(first_exit_ == 0 || first_exit_ == 3);
  const auto out = previous("second");
  const std::string before = read_text(out / "design.json");
  const auto longer = write_temp_file("int-mission-long.yaml", mission_text("slew-5deg.yaml", 1000000));
  const pid_t pid = start_satlayout({"design", longer.string(), "--quiet", "--out", out.string()});
  ASSERT_TRUE(wait_cpu(pid, 0.5));
  signal_twice(pid);
  EXPECT_EQ(wait_exit_code(pid), 130);
  EXPECT_EQ(read_text(out / "design.json"), before);
  expect_complete_design(out, true);
}
