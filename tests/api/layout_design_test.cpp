// Bus design through the API on study L's bus with a short annealing: the
// files are the command's, result.json keeps its uninterrupted form; a stop
// keeps the finished detail-layout runs and marks result.json and
// summary.md; runs are validated naming the setting.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/run_command.hpp"
#include "api_test_support.hpp"
#include "satlayout/api/layout_design.hpp"
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/io/spec_node.hpp"

#include <map>

using namespace satlayout;
using satlayout::testing::rejected_field;

namespace {
api::BusDesignRequest short_annealing(int runs) {
  std::string text = satlayout::testing::read_text(satlayout::testing::example("layout/geo-comsat.yaml"));
  const std::string from = "iterations: 1000";
  text.replace(text.find(from), from.size(), "iterations: 30");
  api::BusDesignRequest req;
  req.spec = bus::read_bus_spec(load_spec_text(text, "geo-comsat.yaml"));
  req.spec_file = "geo-comsat.yaml";
  req.runs = runs;
  return req;
}
std::map<std::string, std::string> files_of(const api::BusDesignResult& r) {
  std::map<std::string, std::string> f;
  for (const auto& [name, text] : api::bus_design_files(r)) f[name] = text;
  return f;
}
}  // namespace

TEST(BusDesignApi, WritesTheCommandsFiles) {
  const auto r = api::run_bus_design(short_annealing(1));
  ASSERT_TRUE(r.configured()) << r.infeasible;
  EXPECT_FALSE(r.interrupted());
  ASSERT_EQ(r.design.runs.size(), 1u);
  const auto f = files_of(r);
  for (const char* n : {"result.json", "timing.json", "bus.svg", "summary.md", "floor1.svg", "floor2.svg", "floor3.svg"})
    EXPECT_TRUE(f.count(n)) << n;
  const auto j = nlohmann::json::parse(f.at("result.json"));
  EXPECT_FALSE(j.contains("interrupted"));  // the uninterrupted form, as before the interrupt contract
  EXPECT_EQ(j["feasible"].get<bool>(), r.design.best().report.feasible);
}

TEST(BusDesignApi, AStopKeepsTheFinishedDetailRuns) {
  const auto req = short_annealing(3);
  const api::RunHooks hooks = satlayout::testing::stop_at_message("run 2/3");  // during the second run
  const auto r = api::run_bus_design(req, hooks);
  ASSERT_TRUE(r.configured());
  EXPECT_TRUE(r.interrupted());
  ASSERT_EQ(r.design.runs.size(), 1u);
  EXPECT_EQ(r.design.runs_requested, 3);
  EXPECT_EQ(r.design.stop_reason, "interrupted");
  const auto f = files_of(r);
  const auto j = nlohmann::json::parse(f.at("result.json"));
  EXPECT_TRUE(j["interrupted"].get<bool>());
  EXPECT_EQ(j["runs_requested"].get<int>(), 3);
  EXPECT_NE(f.at("summary.md").find("Interrupted"), std::string::npos);
}

TEST(BusDesignApi, AStopBeforeTheFirstRunLeavesNothingToWrite) {
  api::RunHooks hooks;
  hooks.stop = [] { return true; };
  const auto r = api::run_bus_design(short_annealing(2), hooks);
  ASSERT_TRUE(r.configured());
  EXPECT_TRUE(r.interrupted());
  EXPECT_TRUE(r.design.empty());
}

TEST(BusDesignApi, RunsAreValidatedNamingTheSetting) {
  auto req = short_annealing(0);
  EXPECT_EQ(rejected_field([&] { req.validate(); }), "detail_layout.optimizer.runs");
  req.runs = 10001;
  EXPECT_EQ(rejected_field([&] { api::run_bus_design(req); }), "detail_layout.optimizer.runs");
}
