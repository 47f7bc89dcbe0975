// Requirements and verdicts: the margin's sign convention per relation,
// strict and non-strict limits, a run that never settles fails with an
// infinite value written as "never settled", and every stage's rows.
#include <gtest/gtest.h>

#include "satlayout/design/requirements.hpp"

#include <limits>

using namespace satlayout::design;

TEST(Requirements, MarginAndVerdictPerRelation) {
  EXPECT_DOUBLE_EQ(requirement("s", "n", 3, ">=", 1, "u").margin, 2);
  EXPECT_DOUBLE_EQ(requirement("s", "n", 3, "<=", 1, "u").margin, -2);
  EXPECT_TRUE(requirement("s", "n", 1, ">=", 1, "u").satisfied);   // on the limit holds for >=
  EXPECT_FALSE(requirement("s", "n", 1, ">", 1, "u").satisfied);   // not for >
  EXPECT_TRUE(requirement("s", "n", 1, "<=", 1, "u").satisfied);
  EXPECT_FALSE(requirement("s", "n", 1, "<", 1, "u").satisfied);
}

TEST(Requirements, EveryStageGivesItsRowsAndANeverSettledRunFails) {
  BusStageData b;
  b.margin = 0.1;
  b.required_margin = 0.05;
  b.lateral_hz = 20;
  b.lateral_min_hz = 10;
  b.axial_hz = 50;
  b.axial_min_hz = 30;
  b.feasible_runs = 0;  // no feasible detail-layout run: a failed row
  b.stability = {{"g7", -1, 0}, {"g8", 0.5, 0}};
  b.path = {{"launch", 1, "stowed", 10, {}, {}}, {"orbit, fill 1", 1, "deployed", 10, {}, {}},
            {"end of life", 0, "deployed", 5, {}, {}}};
  ThrusterStageData t;
  t.max_demand = 5;
  t.constraints = {{"e_min", 2, "<=", 1e-4, 2e-4, "rad", true}, {"T1 on a face", -1, "<=", 0, 1e-9, "m", true}};
  AnalyzeStageData a;
  a.ends = {{"launch", {}, true, 6, {}, 0, "T1"}, {"end of life", {}, false, 4, {}, 0, "T1"}};
  SimulateStageData s;
  s.runs = {{"launch-slew", "launch", "slew", 0, 0, 0, 0, 1e-3, 5, 0}, {"eol-slew", "end-of-life", "slew", 0, 0, 0, 0, std::nullopt, std::nullopt, 0}};
  const auto q = collect_requirements(b, t, a, s, 2e-3);
  ASSERT_EQ(q.size(), 4u + 2u + 2u + 4u + 2u);
  int failed = 0;
  for (const auto& r : q) failed += r.satisfied ? 0 : 1;
  // feasible runs, g8, positive spanning and capability at end of life, the run that never settled.
  EXPECT_EQ(failed, 5);
  EXPECT_EQ(q[6].name, "e_min (CoM 2: end of life)");
  EXPECT_EQ(q[7].name, "T1 on a face");
  const auto& never = q.back();
  EXPECT_FALSE(never.satisfied);
  EXPECT_EQ(never.value, std::numeric_limits<double>::infinity());
  const auto j = requirements_json(q);
  EXPECT_EQ(j.back()["value"], "never settled");
  EXPECT_TRUE(j.back()["margin"].is_null());
  EXPECT_EQ(j.back()["verdict"], "fail");
}
