// End-to-end: `satlayout thrusters simulate` on the example configurations and manoeuvres.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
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

// The rows of a text table (io/text_table: cells two or more spaces apart,
// a rule of dashes under the header) by their first cell; the header's is "".
std::map<std::string, std::vector<std::string>> table_rows(const std::string& text) {
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream in(text);
  const std::regex gap(R"re(\s{2,})re");
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of('-') == std::string::npos) continue;  // the rule
    line.erase(line.find_last_not_of(' ') + 1);
    const auto first = line.find_first_not_of(' ');
    if (first == std::string::npos) continue;
    const std::string body = line.substr(first);
    std::vector<std::string> cells(std::sregex_token_iterator(body.begin(), body.end(), gap, -1), {});
    if (first > 0) cells.insert(cells.begin(), "");  // the header's empty corner
    const std::string label = cells.front();
    rows[label] = std::vector<std::string>(cells.begin() + 1, cells.end());
  }
  return rows;
}

// compare.txt's column `k` agrees with run k's own summary.json.
void expect_column_is_the_run(const std::map<std::string, std::vector<std::string>>& rows, std::size_t k,
                              const nlohmann::json& run) {
  const double deg = 180 / 3.14159265358979323846;
  auto cell = [&](const std::string& label) { return std::stod(rows.at(label).at(k)); };
  auto near = [](double table, double value) { return std::abs(table - value) <= 1e-5 * std::abs(value) + 1e-12; };
  EXPECT_EQ(rows.at("thrusters").at(k), std::to_string(run["thrusters"].size()));
  EXPECT_EQ(rows.at("pulses").at(k), std::to_string(run["pulses"].get<long>()));
  EXPECT_TRUE(near(cell("fuel [g]"), 1e3 * run["fuel"].get<double>())) << rows.at("fuel [g]").at(k);
  EXPECT_TRUE(near(cell("total on-time [s]"), run["total_on_time"].get<double>())) << rows.at("total on-time [s]").at(k);
  EXPECT_TRUE(near(cell("settling time [s]"), run["settling_time"].get<double>())) << rows.at("settling time [s]").at(k);
  EXPECT_TRUE(near(cell("final error [deg]"), deg * run["final_error"].get<double>())) << rows.at("final error [deg]").at(k);
  EXPECT_TRUE(near(cell("max error, whole run [deg]"), deg * run["max_error"].get<double>()));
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
  // compare.txt: one column per configuration, each the numbers of that run's own summary.
  const auto rows = table_rows(slurp(dir / "one" / "compare.txt"));
  ASSERT_TRUE(rows.count(""));
  EXPECT_EQ(rows.at(""), (std::vector<std::string>{"reference-6", "geo-12"}));
  const auto first = nlohmann::json::parse(slurp(dir / "one" / "summary.json"));
  const auto second = nlohmann::json::parse(slurp(dir / "one" / "compare" / "summary.json"));
  EXPECT_EQ(first["thrusters"].size(), 6u);
  EXPECT_EQ(second["thrusters"].size(), 12u);
  expect_column_is_the_run(rows, 0, first);
  expect_column_is_the_run(rows, 1, second);
  const auto cmp = nlohmann::json::parse(slurp(dir / "one" / "compare.json"));
  EXPECT_EQ(cmp["runs"][0]["fuel"], first["fuel"]);
  EXPECT_EQ(cmp["runs"][1]["fuel"], second["fuel"]);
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
