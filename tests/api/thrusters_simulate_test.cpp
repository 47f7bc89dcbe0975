// Closed-loop simulation through the API: the fuel of a slew is the fired
// on-time times the common mass flow; a second configuration and a Monte
// Carlo add their files; a stop keeps the simulated time reached and marks
// the main summary; bad counts are rejected naming the field.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api_test_support.hpp"
#include "satlayout/api/thrusters_simulate.hpp"
#include "satlayout/attitude/maneuver_reader.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <map>

using namespace satlayout;
using satlayout::testing::example;
using satlayout::testing::rejected_field;

namespace {
api::SimulateRequest slew() {
  api::SimulateRequest req;
  req.config = thrusters::read_thruster_config_file(example("thrusters/reference-6.yaml"));
  req.config_file = "reference-6.yaml";
  req.maneuver = attitude::read_maneuver_file(example("maneuvers/slew-5deg.yaml"));
  req.maneuver_file = "slew-5deg.yaml";
  return req;
}
std::map<std::string, std::string> files_of(const api::SimulateResult& r) {
  std::map<std::string, std::string> f;
  for (const auto& [name, text] : api::simulation_files(r, "run/")) f[name] = text;
  return f;
}
}  // namespace

TEST(SimulateApi, FuelIsTheFiredOnTimeTimesTheMassFlow) {
  const auto req = slew();
  const auto r = api::run_simulation(req);
  EXPECT_FALSE(r.interrupted);
  const auto& m = r.main.result;
  EXPECT_GT(m.pulses, 0);
  const double mass_flow = req.config.thrusters.front().mass_flow();
  for (const auto& t : req.config.thrusters) ASSERT_DOUBLE_EQ(t.mass_flow(), mass_flow);
  EXPECT_NEAR(m.fuel, m.total_on_time * mass_flow, 1e-12);
  const auto f = files_of(r);
  for (const char* n : {"run/summary.json", "run/timeseries.csv", "run/error.svg", "run/rates.svg", "run/firing.svg",
                        "run/timing.json"})
    EXPECT_TRUE(f.count(n)) << n;
  EXPECT_FALSE(nlohmann::json::parse(f.at("run/summary.json"))["interrupted"].get<bool>());
}

TEST(SimulateApi, ACompareRunAndAMonteCarloAddTheirFiles) {
  auto req = slew();
  req.compare = req.config;  // the same configuration: the comparison must show no difference
  req.compare->name = "copy";
  req.compare_file = "copy.yaml";
  req.monte_carlo = 3;
  req.threads = 1;
  const auto r = api::run_simulation(req);
  ASSERT_TRUE(r.compare && r.monte_carlo);
  EXPECT_EQ(r.compare->result.fuel, r.main.result.fuel);
  EXPECT_EQ(r.monte_carlo->result.cases.size(), 3u);
  const auto f = files_of(r);
  for (const char* n : {"run/compare/summary.json", "run/compare.txt", "run/compare.json", "run/compare_error.svg",
                        "run/monte_carlo.json", "run/monte_carlo.csv", "run/monte_carlo_fuel.svg",
                        "run/monte_carlo_pointing.svg"})
    EXPECT_TRUE(f.count(n)) << n;
  EXPECT_EQ(f.at("run/compare.txt"), api::simulation_comparison_table(r));
}

TEST(SimulateApi, AStopKeepsTheSimulatedTimeReached) {
  auto req = slew();
  req.monte_carlo = 10;
  // The stop is polled every control period: true from the 100th poll on (20 s of a 0.2 s period).
  int polls = 0;
  api::RunHooks hooks;
  hooks.stop = [&] { return ++polls >= 100; };
  const auto r = api::run_simulation(req, hooks);
  EXPECT_TRUE(r.interrupted);
  EXPECT_TRUE(r.main.result.stopped);
  EXPECT_NEAR(r.main.result.simulated_time, 99 * req.config.control_period, 1.5 * req.config.control_period);
  EXPECT_LT(r.main.result.simulated_time, req.maneuver.duration());
  EXPECT_FALSE(r.monte_carlo);  // later runs are skipped
  EXPECT_TRUE(nlohmann::json::parse(files_of(r).at("run/summary.json"))["interrupted"].get<bool>());
}

TEST(SimulateApi, BadCountsAreRejectedNamingTheField) {
  auto req = slew();
  req.monte_carlo = -1;
  EXPECT_EQ(rejected_field([&] { api::run_simulation(req); }), "monte_carlo");
  req = slew();
  req.threads = -2;
  EXPECT_EQ(rejected_field([&] { req.validate(); }), "threads");
}
