// Multi-start layout runs through the library API (optimize/layout_runs).
#include <gtest/gtest.h>

#include "../support/layout_test_problems.hpp"
#include "satlayout/optimize/layout_runs.hpp"

using namespace satlayout;
using namespace satlayout::layout;

TEST(LayoutRuns, RunsSeedsInOrderAndPicksTheBest) {
  auto spec = satlayout::testing::three_mixed_parts();
  spec.settings.runs = 3;
  spec.settings.seed = 7;
  const LayoutRunSet set = run_layouts(spec);
  ASSERT_EQ(set.runs.size(), 3u);
  EXPECT_FALSE(set.interrupted);
  EXPECT_EQ(set.requested_runs, 3);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(set.runs[k].seed, 7 + k);
  EXPECT_EQ(set.statistics.runs, 3);
  ASSERT_TRUE(set.best().report.feasible);
  for (const auto& r : set.runs) {
    if (r.report.feasible) {
      EXPECT_LE(set.best().report.objective, r.report.objective);
    }
  }
  // Run k of a set is the single run with seed + k.
  const LayoutRun single = optimize_layout_run(*set.problem, 8);
  EXPECT_EQ(single.pose, set.runs[1].pose);
}

TEST(LayoutRuns, StopKeepsTheFinishedRunsAndDropsTheCutOne) {
  auto spec = satlayout::testing::three_mixed_parts();
  spec.settings.runs = 5;
  int finished = 0, last_run = -1;
  LayoutRunOptions options;
  // Stop during the second run's annealing.
  options.progress = [&](int run, int, double) {
    if (run != last_run && last_run >= 0) ++finished;
    last_run = run;
  };
  options.stop = [&] { return last_run == 1; };
  const LayoutRunSet set = run_layouts(spec, options);
  EXPECT_TRUE(set.interrupted);
  ASSERT_EQ(set.runs.size(), 1u);
  EXPECT_EQ(set.runs[0].seed, spec.settings.seed);
  EXPECT_EQ(set.statistics.runs, 1);
  EXPECT_EQ(finished, 1);
}
