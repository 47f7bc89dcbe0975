// End-to-end: `satlayout thrusters simulate` on the example configurations and manoeuvres.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/run_command.hpp"

using namespace satlayout;
using namespace satlayout::testing;

namespace {
std::string quoted(const std::string& rel) { return "'" + source_path(rel) + "'"; }
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(ThrustersSimulateCli, SlewWritesSummaryTimeseriesAndPlotsReproducibly) {
  const auto dir = temp_dir("simulate-cli");
  const std::string cmd = "thrusters simulate " + quoted("examples/thrusters/reference-6.yaml") + " " +
                          quoted("examples/maneuvers/slew-5deg.yaml") + " --quiet --out '";
  const auto r = run_satlayout(cmd + (dir / "a").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"summary.json", "timeseries.csv", "error.svg", "rates.svg", "firing.svg", "timing.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / "a" / f)) << f;
  const auto j = nlohmann::json::parse(slurp(dir / "a" / "summary.json"));
  for (const char* key : {"fuel", "total_on_time", "pulses", "max_error_after_settling", "rms_error_after_settling",
                          "settling_time", "final_error", "thrusters", "segments", "units"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["thrusters"].size(), 6u);
  EXPECT_GT(j["fuel"].get<double>(), 0);
  EXPECT_NEAR(j["fuel"].get<double>(), 3.5e-3 * j["total_on_time"].get<double>(), 1e-12);
  EXPECT_LT(j["final_error"].get<double>(), 0.1 * 3.14159265 / 180);
  const std::string csv = slurp(dir / "a" / "timeseries.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "t,qw,qx,qy,qz,wx,wy,wz,error,on_T1,on_T2,on_T3,on_T4,on_T5,on_T6");
  // Same input, same bytes.
  ASSERT_EQ(run_satlayout(cmd + (dir / "b").string() + "'").exit_code, 0);
  for (const char* f : {"summary.json", "timeseries.csv", "error.svg", "firing.svg"})
    EXPECT_EQ(slurp(dir / "a" / f), slurp(dir / "b" / f)) << f;
}

TEST(ThrustersSimulateCli, CompareAndMonteCarloAreThreadCountIndependent) {
  const auto dir = temp_dir("simulate-cli-mc");
  const std::string cmd = "thrusters simulate " + quoted("examples/thrusters/reference-6.yaml") + " " +
                          quoted("examples/maneuvers/slew-5deg.yaml") + " --quiet --monte-carlo 6 --seed 3 --out '";
  const auto r = run_satlayout(cmd + (dir / "one").string() + "' --threads 1 --compare " +
                               quoted("examples/thrusters/geo-12.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"compare.txt", "compare.json", "compare_error.svg", "compare/summary.json",
                        "monte_carlo.json", "monte_carlo.csv", "monte_carlo_fuel.svg", "monte_carlo_pointing.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir / "one" / f)) << f;
  EXPECT_NE(slurp(dir / "one" / "compare.txt").find("geo-12"), std::string::npos);
  ASSERT_EQ(run_satlayout(cmd + (dir / "two").string() + "' --threads 2").exit_code, 0);
  EXPECT_EQ(slurp(dir / "one" / "monte_carlo.json"), slurp(dir / "two" / "monte_carlo.json"));
  EXPECT_EQ(slurp(dir / "one" / "monte_carlo.csv"), slurp(dir / "two" / "monte_carlo.csv"));
  const auto mc = nlohmann::json::parse(slurp(dir / "one" / "monte_carlo.json"));
  EXPECT_EQ(mc["cases_run"].get<int>(), 6);
  EXPECT_TRUE(mc["p99"].contains("fuel"));
}

TEST(ThrustersSimulateCli, BadInputExitsTwoNamingTheProblemAndWritesNothing) {
  const auto dir = temp_dir("simulate-cli-bad");
  std::filesystem::remove_all(dir / "x");
  const auto bad = dir / "bad.yaml";
  std::ofstream(bad) << "controller: {preset: study_t}\nsequence: [{type: slew, duration: 10 s}]\n";
  const auto r = run_satlayout("thrusters simulate " + quoted("examples/thrusters/reference-6.yaml") + " '" +
                               bad.string() + "' --quiet --out '" + (dir / "x").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("target"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
  // A configuration without mass_properties cannot be simulated.
  const auto r2 = run_satlayout("thrusters simulate " + quoted("examples/thrusters/tetra-4.yaml") + " " +
                                quoted("examples/maneuvers/slew-5deg.yaml") + " --quiet --out '" +
                                (dir / "x").string() + "'");
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_NE(r2.err.find("mass_properties"), std::string::npos) << r2.err;
}
