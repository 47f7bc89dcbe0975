// Layout runs through the API on a small problem: the best run's report is
// the exact verification of its pose; a stop keeps the finished runs;
// overrides are validated naming the setting; the files are the command's.
#include <gtest/gtest.h>

#include "../support/layout_test_problems.hpp"
#include "../support/run_command.hpp"
#include "api_test_support.hpp"
#include "satlayout/api/layout_optimize.hpp"
#include "satlayout/layout/layout_verifier.hpp"

#include <filesystem>

using namespace satlayout;
using satlayout::testing::rejected_field;

namespace {
api::LayoutOptimizeRequest small() {
  api::LayoutOptimizeRequest req;
  auto [spec, settings] = satlayout::testing::three_mixed_parts();
  req.spec = std::move(spec);
  req.settings = std::move(settings);
  req.spec_file = "three.yaml";
  req.runs = 3;
  req.seed = 4;
  req.threads = 1;
  return req;
}
}  // namespace

TEST(LayoutOptimizeApi, TheBestRunIsTheExactVerificationOfItsPose) {
  const auto r = api::run_layout_optimize(small());
  ASSERT_FALSE(r.empty());
  EXPECT_FALSE(r.interrupted());
  ASSERT_EQ(r.set.runs.size(), 3u);
  EXPECT_EQ(r.set.runs[2].seed, 6u);
  const auto& best = r.set.best();
  const auto again = layout::verify_layout(r.set.spec(), best.pose);
  EXPECT_EQ(again.feasible, best.report.feasible);
  EXPECT_DOUBLE_EQ(again.objective, best.report.objective);
  EXPECT_EQ(r.feasible(), best.report.feasible);

  const auto dir = satlayout::testing::temp_dir("api-layout") / "out";
  std::filesystem::remove_all(dir);
  OutputSet out(dir, "result.json");
  api::write_layout_optimize_files(r, out);
  out.commit();
  for (const char* f : {"result.json", "timing.json", "f.svg"}) EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
}

TEST(LayoutOptimizeApi, AStopKeepsTheFinishedRuns) {
  auto req = small();
  req.runs = 6;
  const api::RunHooks hooks = satlayout::testing::stop_at_message("run 3/6");  // during the third run
  const auto r = api::run_layout_optimize(req, hooks);
  EXPECT_TRUE(r.interrupted());
  EXPECT_EQ(r.set.runs.size(), 2u);
  EXPECT_EQ(r.set.requested_runs, 6);
}

TEST(LayoutOptimizeApi, OverridesAreValidatedNamingTheSetting) {
  auto req = small();
  req.runs = 0;
  EXPECT_EQ(rejected_field([&] { req.validate(); }), "optimizer.runs");
  req = small();
  req.threads = -1;
  EXPECT_EQ(rejected_field([&] { api::run_layout_optimize(req); }), "threads");
  req = small();
  req.stall_tolerance = -3;
  EXPECT_EQ(rejected_field([&] { req.validate(); }).rfind("optimizer.", 0), 0u);
}
