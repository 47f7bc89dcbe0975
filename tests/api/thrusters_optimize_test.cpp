// Thruster design through the API, small budgets: the result is judged on
// best.yaml as written (re-read, the same configuration); a stop hook ends
// the run between generations and keeps the best so far; overrides are
// validated naming the field; the files are the command's.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api_test_support.hpp"
#include "satlayout/api/thrusters_optimize.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/thruster_design/design_reader.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <map>

using namespace satlayout;
using satlayout::testing::example;
using satlayout::testing::rejected_field;

namespace {
api::ThrusterOptimizeRequest small() {
  api::ThrusterOptimizeRequest req;
  req.spec = thruster_design::read_design_spec_file(example("thrusters/study-t.yaml"));
  req.population = 12;
  req.generations = 6;
  req.seed = 3;
  return req;
}
}  // namespace

TEST(ThrusterOptimizeApi, JudgesTheWrittenBestFile) {
  const auto r = api::run_thruster_optimize(small());
  EXPECT_FALSE(r.interrupted());
  EXPECT_EQ(r.run.generations_completed, 6);
  EXPECT_EQ(r.spec.optimizer.population, 12);
  const auto reread = thrusters::read_thruster_config(load_spec_text(api::best_config_yaml(r), "best.yaml"));
  ASSERT_EQ(reread.thrusters.size(), r.best.thrusters.size());
  for (std::size_t i = 0; i < reread.thrusters.size(); ++i) {
    EXPECT_EQ(reread.thrusters[i].position_B, r.best.thrusters[i].position_B);  // shortest round-trip numbers
    EXPECT_NEAR((reread.thrusters[i].direction_B - r.best.thrusters[i].direction_B).norm(), 0, 1e-15);
  }
  EXPECT_NEAR(r.recheck.total_on_time, r.run.best.total_on_time, 1e-9 * r.run.best.total_on_time);
  std::map<std::string, std::string> files;
  for (const auto& [name, text] : api::thruster_optimize_files(r)) files[name] = text;
  for (const char* f : {"best.yaml", "convergence.svg", "config.svg", "timing.json", "result.json", "compare.json",
                        "fig5-on-time.svg"})
    EXPECT_TRUE(files.count(f)) << f;  // study-t has a reference: the Fig. 5 comparison
  const auto j = nlohmann::json::parse(files["result.json"]);
  EXPECT_EQ(j["recheck_from_file"]["feasible"].get<bool>(), r.recheck.feasible);
}

TEST(ThrusterOptimizeApi, AStopKeepsTheBestOfTheFinishedGenerations) {
  auto req = small();
  req.generations = 1000;
  const satlayout::testing::StopAfter stop(3);
  const auto r = api::run_thruster_optimize(req, stop.hooks());
  EXPECT_TRUE(r.interrupted());
  EXPECT_GE(r.run.generations_completed, 2);
  EXPECT_LT(r.run.generations_completed, 1000);
  EXPECT_EQ(r.run.history.size(), static_cast<std::size_t>(r.run.generations_completed) + 1);
  EXPECT_FALSE(r.best.thrusters.empty());
}

TEST(ThrusterOptimizeApi, OverridesAreValidatedNamingTheField) {
  auto req = small();
  req.algorithm = "magic";
  EXPECT_EQ(rejected_field([&] { req.validate(); }), "design.optimizer.algorithm");
  req.algorithm = "nsga2";  // study-t's objective is a single one
  EXPECT_EQ(rejected_field([&] { api::run_thruster_optimize(req); }), "design.optimizer.algorithm");
  req = small();
  req.generations = 0;
  EXPECT_NE(rejected_field([&] { req.validate(); }).find("generations"), std::string::npos);
}
