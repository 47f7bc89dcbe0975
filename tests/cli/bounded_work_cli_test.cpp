// Issue 39, item 5, through the CLI: every accepted input is bounded in work
// and memory, and a bound is refused up front with file:line (exit 2); a
// closed loop that diverges is a result whose requirement fails, not an
// error; no accepted value drives an internal number non-finite.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "../support/run_command.hpp"

using namespace satlayout::testing;
namespace fs = std::filesystem;

namespace {

const std::string kConfig = source_path("examples/thrusters/reference-6.yaml");

// slew-5deg.yaml with one text replaced (it must be there).
std::string edited(const std::string& file, const std::string& from, const std::string& to) {
  std::string t = read_text(source_path(file));
  const auto at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) t.replace(at, from.size(), to);
  return t;
}

fs::path written(const std::string& name, const std::string& text) {
  const auto dir = temp_dir("bounded");
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

CommandResult simulate(const fs::path& maneuver, const std::string& extra = "", const std::string& config = kConfig,
                       const std::string& prefix = "timeout 120 ") {
  const auto out = temp_dir("bounded-out") / maneuver.stem();
  return run_satlayout_in(prefix, "thrusters simulate '" + config + "' '" + maneuver.string() + "' --quiet --out '" +
                                      out.string() + "' " + extra);
}

// "FILE:LINE:COL: ..." naming that file.
void expect_at_line(const CommandResult& r, const fs::path& file, const std::string& rule) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(std::regex_replace(file.string(), std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                                                  R"(:\d+:\d+: )")))
      << "no file:line in: " << r.err;
  EXPECT_NE(r.err.find(rule), std::string::npos) << r.err;
}

}  // namespace

// The issue's long hold (inside the old 1e9 s bound): 1e8 s at 0.2 s is 5e8
// control periods, beyond one run's bound: refused before anything runs,
// within 2 GB of address space.
TEST(BoundedWorkCli, AHundredMillionSecondHoldIsRefusedUpFrontInBoundedMemory) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan reserves far more address space than ulimit -v allows";
#endif
  const auto m = written("hold-1e8.yaml", edited("examples/maneuvers/slew-5deg.yaml", "duration: 60 s, label: \"hold",
                                                 "duration: 1e8 s, label: \"hold"));
  const auto r = simulate(m, "", kConfig, "ulimit -v 2097152; timeout 60 ");
  expect_at_line(r, m, "control periods");
}

// A long run that is accepted keeps its memory whatever its duration: the
// statistics are streamed, the timeseries is decimated (about 20 000 rows).
TEST(BoundedWorkCli, ALongAcceptedHoldRunsWithin2GB) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan reserves far more address space than ulimit -v allows";
#endif
  const auto m = written("hold-long.yaml",
                         "name: long-hold\n"
                         "controller: {preset: study_t, damping_ratio: 0.7, dead_band: 0.05 deg, period: 1 s}\n"
                         "sequence:\n  - {type: hold, duration: 1e6 s, label: \"long hold\"}\n");
  const auto out = temp_dir("bounded-out") / "hold-long";
  const auto r = run_satlayout_in("ulimit -v 2097152; timeout 300 ", "thrusters simulate '" + kConfig + "' '" +
                                                                         m.string() + "' --quiet --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_DOUBLE_EQ(j["simulated_time"].get<double>(), 1e6);
  EXPECT_FALSE(j.contains("diverged"));
  std::size_t rows = 0;
  for (char c : read_text(out / "timeseries.csv")) rows += c == '\n';
  EXPECT_LE(rows, 20'003u);  // about 20 000 rows and the header
}

TEST(BoundedWorkCli, ValuesThatWouldGoNonFiniteAreRefusedAtTheirLine) {
  struct Case {
    std::string name, from, to, rule;
  } cases[] = {
      {"rates-1e12", "rates: [0, 0, 0]", "rates: [\"1e12 deg/s\", 0, 0]", "|rates| must be at most"},
      {"rates-2e9", "rates: [0, 0, 0]", "rates: [0, \"2e9 deg/s\", 0]", "|rates| must be at most"},
      {"gain-1e-308", "preset: study_t", "proportional_gain: 1e-308", "must lie in"},
      {"period-5e-324", "  damping_ratio: 0.7\n", "  damping_ratio: 0.7\n  period: 5e-324 s\n", "1 kHz"},
      {"period-1e-6", "  damping_ratio: 0.7\n", "  damping_ratio: 0.7\n  period: 1e-6 s\n", "1 kHz"},
      {"step-1e-9", "settling_band: 0.1 deg", "settling_band: 0.1 deg\nintegration_step: 1e-9 s", "must be at least"},
      {"thrust-error-1e9", "\nsequence:\n",
       "\ndisturbances:\n  thruster_errors: [{name: T1, thrust_error: 1e9}]\nsequence:\n", "must be at most 1"},
      {"mc-com-1km", "settling_band: 0.1 deg", "settling_band: 0.1 deg\nmonte_carlo: {com: 1 km}", "must be at most 1 m"},
      {"sample-rows", "settling_band: 0.1 deg",
       "settling_band: 0.1 deg\nsample_interval: 0.2 s\n", ""},  // accepted: 600 rows
  };
  for (const auto& c : cases) {
    const auto m = written(c.name + ".yaml", edited("examples/maneuvers/slew-5deg.yaml", c.from, c.to));
    const auto r = simulate(m, c.name.rfind("mc-", 0) == 0 ? "--monte-carlo 2" : "");
    SCOPED_TRACE(c.name);
    if (c.rule.empty()) {
      EXPECT_EQ(r.exit_code, 0) << r.err;
      continue;
    }
    expect_at_line(r, m, c.rule);
  }
}

TEST(BoundedWorkCli, MonteCarloCasesTimesPeriodsAreBoundedUpFront) {
  const auto m = written("mc-work.yaml", edited("examples/maneuvers/slew-5deg.yaml", "duration: 60 s, label: \"hold",
                                                "duration: 1e7 s, label: \"hold"));
  // 5e7 periods alone are accepted; 1000 cases of them are not, before the first run.
  const auto r = simulate(m, "--monte-carlo 1000", kConfig, "timeout 20 ");
  expect_at_line(r, m, "Monte Carlo cases");
}

// The issue's "legal control period of 7 s" (RK4 at the default step, the
// period, is unstable once the rates grow): the loop diverges. That is a
// result (the run ends where the rates leave the physical range, nothing
// settles), not an exit from a non-finite torque demand (before: exit 1
// "allocator: the torque demand must be finite").
TEST(BoundedWorkCli, ADivergingLoopIsAFiniteFailingResult) {
  const auto m = written("period-7s.yaml", "name: period-7s\ninitial: {rates: [0.5, 0.2, 0.1]}\n"
                                           "controller: {preset: study_t, damping_ratio: 0.7, period: 7 s}\n"
                                           "sequence:\n  - {type: hold, duration: 600 s}\n");
  const auto out = temp_dir("bounded-out") / "period-7s";
  const auto r = run_satlayout("thrusters simulate '" + kConfig + "' '" + m.string() + "' --quiet --out '" +
                               out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(read_text(out / "summary.json"));
  ASSERT_TRUE(j.value("diverged", false));
  const double at = j["diverged_at"].get<double>();
  EXPECT_GT(at, 0);
  EXPECT_LT(at, 600);
  EXPECT_DOUBLE_EQ(j["simulated_time"].get<double>(), at);
  EXPECT_TRUE(j["settling_time"].is_null());
  EXPECT_TRUE(j["max_error_after_settling"].is_null());
  EXPECT_FALSE(j["segments"][0]["settled"].get<bool>());
  double rate2 = 0;
  for (const auto& w : j["final_rates"]) rate2 += w.get<double>() * w.get<double>();
  EXPECT_LE(std::sqrt(rate2), 10.0) << "the last state kept is inside the physical range";
}

// A flow list far beyond the node bound (57 MiB in the issue took 5.9 GB):
// refused from the parser's events, before a tree is built, within 2 GB.
TEST(BoundedWorkCli, AHugeFlowListIsRefusedBeforeATreeIsBuilt) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan reserves far more address space than ulimit -v allows";
#endif
  std::string text = edited("examples/maneuvers/slew-5deg.yaml", "sequence:\n", "sequence: [");
  text = text.substr(0, text.find("sequence: [") + 11);
  std::string item = "{type: hold, duration: 1 s},";
  std::string items;
  items.reserve(600'000 * item.size());
  for (int k = 0; k < 600'000; ++k) items += item;  // 3.6 M nodes, 17 MB
  text += items + "{type: hold, duration: 1 s}]\nsettling_band: 0.1 deg\n";
  const auto m = written("flow-list.yaml", text);
  const auto r = simulate(m, "", kConfig, "ulimit -v 2097152; timeout 120 ");
  expect_at_line(r, m, "YAML nodes");
}
