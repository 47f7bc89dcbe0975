// Study T's comparison through the API: counts x algorithms x runs cells
// with seeds seed + k; a stop keeps the finished runs; counts and
// algorithms are validated naming the entry.
#include <gtest/gtest.h>

#include "api_test_support.hpp"
#include "satlayout/api/thrusters_study.hpp"
#include "satlayout/thruster_design/design_reader.hpp"

#include <algorithm>
#include <map>

using namespace satlayout;
using satlayout::testing::example;
using satlayout::testing::rejected_field;

namespace {
api::ThrusterStudyRequest small() {
  api::ThrusterStudyRequest req;
  req.spec = thruster_design::read_design_spec_file(example("thrusters/study-t.yaml"));
  req.counts = {4, 6};
  req.algorithms = {"de", "ga"};
  req.runs = 2;
  req.population = 10;
  req.generations = 3;
  req.seed = 5;
  return req;
}
}  // namespace

TEST(ThrusterStudyApi, EveryCellHoldsItsRunsInSeedOrder) {
  const auto r = api::run_thruster_study(small());
  ASSERT_EQ(r.cells.size(), 4u);
  EXPECT_EQ(r.runs_requested, 8u);
  EXPECT_EQ(r.runs_completed, 8u);
  EXPECT_FALSE(r.interrupted());
  for (const auto& c : r.cells) {
    ASSERT_EQ(c.runs.size(), 2u);
    EXPECT_EQ(c.runs[0].seed, 5u);
    EXPECT_EQ(c.runs[1].seed, 6u);
    EXPECT_LE(c.best, c.worst);
  }
  std::map<std::string, std::string> files;
  for (const auto& [name, text] : api::thruster_study_files(r)) files[name] = text;
  for (const char* f : {"study.json", "study.md", "fig3-time.svg", "fig4-fitness.svg", "timing.json"})
    EXPECT_TRUE(files.count(f)) << f;
  EXPECT_EQ(files["study.md"], api::thruster_study_markdown(r));
}

TEST(ThrusterStudyApi, AStopKeepsTheFinishedRuns) {
  auto req = small();
  req.runs = 30;
  req.threads = 1;
  // Progress counts the finished runs: stop once two have finished.
  std::size_t done = 0;
  api::RunHooks hooks;
  hooks.progress = [&](const api::ProgressEvent& e) { done = std::max(done, e.done); };
  hooks.stop = [&] { return done >= 2; };
  const auto r = api::run_thruster_study(req, hooks);
  EXPECT_TRUE(r.interrupted());
  EXPECT_GE(r.runs_completed, 2u);
  EXPECT_LT(r.runs_completed, r.runs_requested);
  EXPECT_NE(api::thruster_study_markdown(r).find("Interrupted"), std::string::npos);
}

TEST(ThrusterStudyApi, CountsAndAlgorithmsAreValidatedNamingTheEntry) {
  auto req = small();
  req.counts = {4, 0};
  EXPECT_EQ(rejected_field([&] { req.validate(); }), "counts[1]");
  req = small();
  req.algorithms = {"de", "nsga2"};
  EXPECT_EQ(rejected_field([&] { api::run_thruster_study(req); }), "algorithms[1]");
  req = small();
  req.runs = 0;
  EXPECT_EQ(rejected_field([&] { req.validate(); }), "runs");
  req.counts = {0, 4, 99};
  req.algorithms = {"magic"};
  EXPECT_EQ(satlayout::testing::rejected_fields([&] { req.validate(); }),
            (std::vector<std::string>{"counts[0]", "counts[2]", "algorithms[0]", "runs"}));
}
