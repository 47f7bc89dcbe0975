// The hooks of every long library call: events carry stage, done, total and
// message; a nested part reports under its outer stage, drops its own
// `finished` events and stops with the outer stop.
#include <gtest/gtest.h>

#include "satlayout/api/run_hooks.hpp"

#include <vector>

using namespace satlayout::api;

TEST(RunHooks, EmptyHooksNeitherReportNorStop) {
  const RunHooks h;
  EXPECT_FALSE(h.stop_requested());
  h.report("x", 1, 2, "m");  // no callback: nothing happens, nothing throws
  h.finish("x");
}

TEST(RunHooks, ReportAndFinishCarryTheirFields) {
  std::vector<ProgressEvent> seen;
  RunHooks h;
  h.progress = [&](const ProgressEvent& e) { seen.push_back(e); };
  h.report("layout a.yaml", 3, 10, "run 1/2");
  h.finish("layout a.yaml", "2/2 feasible");
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].stage, "layout a.yaml");
  EXPECT_EQ(seen[0].done, 3u);
  EXPECT_EQ(seen[0].total, 10u);
  EXPECT_EQ(seen[0].message, "run 1/2");
  EXPECT_FALSE(seen[0].finished);
  EXPECT_TRUE(seen[1].finished);
  EXPECT_EQ(seen[1].message, "2/2 feasible");
}

TEST(RunHooks, NestedHooksReportUnderTheOuterStageAndShareItsStop) {
  std::vector<ProgressEvent> seen;
  bool stop = false;
  RunHooks outer;
  outer.progress = [&](const ProgressEvent& e) { seen.push_back(e); };
  outer.stop = [&] { return stop; };
  const RunHooks inner = nested_hooks(outer, "stage 2/4 thrusters", "case 1: ");
  inner.report("thrusters optimize (de)", 5, 300, "best 1.5");
  inner.finish("thrusters optimize (de)", "best 1.4");  // the outer stage finishes itself
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].stage, "stage 2/4 thrusters");
  EXPECT_EQ(seen[0].done, 5u);
  EXPECT_EQ(seen[0].total, 300u);
  EXPECT_EQ(seen[0].message, "case 1: best 1.5");
  EXPECT_FALSE(inner.stop_requested());
  stop = true;
  EXPECT_TRUE(inner.stop_requested());
}

TEST(RunHooks, AFileStageNamesTheFileOrNothing) {
  EXPECT_EQ(file_stage("layout", "examples/layout/teng-2010.yaml"), "layout teng-2010.yaml");
  EXPECT_EQ(file_stage("design", ""), "design");  // built in code: no trailing blank
}
