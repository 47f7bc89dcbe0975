// The stages of a layout run (optimize/internal/layout_run_stages), each on
// a small problem from a state set up by hand; and the run as their
// sequence.
#include <gtest/gtest.h>

#include "../support/layout_test_problems.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/optimize/internal/layout_run_stages.hpp"

#include <cmath>
#include <numbers>

using namespace satlayout;
using namespace satlayout::layout;

namespace {

// A problem and its settings resolved, kept alive for a RunState.
struct ProblemAndSettings {
  explicit ProblemAndSettings(const LayoutFile& file) : problem(file.spec), settings(resolve(file.settings, problem)) {}
  LayoutProblem problem;
  LayoutAlgorithmSettings settings;
};

LayoutFile file_of(const std::string& yaml) { return read_layout_file(load_spec_text(yaml, "stage.yaml")); }

// Eight cylinders of rising mass on a disc, the four light ones inside and
// the four heavy ones outside: a feasible layout whose moments the
// exchanges lower (the heavy ones want the middle).
Pose heavy_outside() {
  Pose q(3 * 8, 0.0);
  for (int k = 0; k < 4; ++k) {
    const double inner = 0.5 * std::numbers::pi * k, outer = inner + 0.25 * std::numbers::pi;
    q[3 * k] = 0.13 * std::cos(inner);
    q[3 * k + 1] = 0.13 * std::sin(inner);
    q[3 * (k + 4)] = 0.34 * std::cos(outer);
    q[3 * (k + 4) + 1] = 0.34 * std::sin(outer);
  }
  return q;
}

// The annealing stages, up to the chain the run goes on from.
void anneal_to_the_best_chain(RunState& s) {
  start_chains(s);
  anneal_chains(s);
  pick_best_chain(s);
}

}  // namespace

TEST(LayoutRunStages, ChainsAnnealFromTheirOwnStartsAndTheBestGoesOn) {
  auto file = satlayout::testing::three_mixed_parts();
  file.settings.chains = 3;
  file.settings.candidates = 2;
  const ProblemAndSettings setup(file);
  RunState s(setup.problem, setup.settings, 5);
  start_chains(s);
  ASSERT_EQ(s.chains.size(), 3u);
  EXPECT_EQ(s.annealing.candidates, 1) << "three chains share two candidates: one each";
  EXPECT_FALSE(s.joined) << "side by side, each has its share of the evaluation limit";
  anneal_chains(s);
  EXPECT_TRUE(s.joined);
  int steps = 0;
  for (const auto& c : s.chains) {
    EXPECT_GT(c->result.steps, 0);
    steps += c->result.steps;
  }
  pick_best_chain(s);
  EXPECT_EQ(s.run.annealing_steps, steps);
  ASSERT_EQ(s.run.chains.size(), 3u);
  for (const auto& c : s.run.chains) EXPECT_LE(s.run.chains[s.winner].merit, c.merit);
  EXPECT_EQ(s.pose, s.chain().result.best);
  EXPECT_EQ(s.r, s.chain().r);
  EXPECT_EQ(s.run.best_chain, static_cast<int>(s.winner));
  end_annealing(s);
  EXPECT_EQ(s.run.stop_reason, s.chain().stop.value_or(s.chain().result.steps >= s.annealing.iterations
                                                            ? StopReason::iterations
                                                            : StopReason::patience));
}

// The refine stage goes on from a stall, from the annealing's best layout,
// within the iterations left; after the iterations ran out it does nothing.
TEST(LayoutRunStages, RefineGoesOnFromAStallOnly) {
  auto file = satlayout::testing::three_mixed_parts();
  file.settings.iterations = 1000;
  file.settings.patience = 1000;
  file.settings.stall_window = 60;
  file.settings.chains = 1;
  file.settings.refine_evaluations = 400;
  file.settings.refine_work = 1e9;
  const ProblemAndSettings setup(file);
  RunState s(setup.problem, setup.settings, 1);
  anneal_to_the_best_chain(s);
  ASSERT_EQ(s.chain().stop, StopReason::stall);
  const int first = s.run.annealing_steps;
  const double before = setup.problem.evaluate(s.pose, s.chain().r, nullptr);
  refine(s);
  EXPECT_GE(s.run.refine_steps, 60);
  EXPECT_EQ(s.run.annealing_steps, first + s.run.refine_steps);
  EXPECT_EQ(s.chain().settle_evaluations, 400) << "long solves";
  EXPECT_EQ(s.chain().screen_moves, 1) << "unscreened";
  EXPECT_LE(setup.problem.evaluate(s.pose, s.chain().r, nullptr), before) << "the better of start and end";
  end_annealing(s);
  EXPECT_EQ(s.run.stop_reason, StopReason::stall);

  file.settings.stall_window = 0;
  file.settings.iterations = 200;
  const ProblemAndSettings budget(file);
  RunState b(budget.problem, budget.settings, 1);
  anneal_to_the_best_chain(b);
  refine(b);
  EXPECT_EQ(b.run.refine_steps, 0);
  end_annealing(b);
  EXPECT_EQ(b.run.stop_reason, StopReason::iterations);
}

TEST(LayoutRunStages, SwapDescentExchangesFromAGivenLayout) {
  auto file = satlayout::testing::eight_equal_cylinders();
  file.settings.swap_tries = 100;
  const ProblemAndSettings setup(file);
  RunState s(setup.problem, setup.settings, 1);
  s.pose = heavy_outside();
  s.r = setup.settings.penalty_start;
  Evaluation before;
  setup.problem.evaluate(s.pose, s.r, nullptr, &before);
  ASSERT_LT(before.max_overlap, 1e-9) << "the start is a packing";
  swap_descent(s);
  EXPECT_GT(s.run.swaps, 0);
  EXPECT_LE(s.run.swap_tries, 100);
  Evaluation after;
  setup.problem.evaluate(s.pose, s.r, nullptr, &after);
  EXPECT_LT(after.objective, before.objective);
  EXPECT_LT(after.merit, before.merit);
  // The heaviest part ends nearer the middle than the lightest.
  EXPECT_LT(std::hypot(s.pose[21], s.pose[22]), std::hypot(s.pose[0], s.pose[1]));

  // Not after a stop the caller or a budget asked for.
  RunState asked(setup.problem, setup.settings, 1);
  asked.pose = heavy_outside();
  asked.r = s.r;
  asked.stop = StopReason::time_limit;
  swap_descent(asked);
  EXPECT_EQ(asked.run.swap_tries, 0);
  EXPECT_EQ(asked.pose, heavy_outside());
  // A stop during the descent is the run's stop.
  RunState cut(setup.problem, setup.settings, 1, [](int, double) { return false; });
  cut.pose = heavy_outside();
  cut.r = s.r;
  swap_descent(cut);
  EXPECT_EQ(cut.run.swap_tries, 1);
  EXPECT_EQ(cut.run.stop_reason, StopReason::stopped);
}

// Two boxes closer than their far rule: the polish grows the weight until
// the rule holds with its margin, and the exact check passes.
TEST(LayoutRunStages, PolishAndVerifyMakeASlightViolationFeasible) {
  const auto file = satlayout::testing::two_symmetric_boxes();
  const ProblemAndSettings setup(file);
  RunState s(setup.problem, setup.settings, 1);
  s.pose = {-0.24, 0, 0, 0.24, 0, 0};  // 0.48 m apart, the rule wants 0.5
  s.r = setup.settings.penalty_start;
  Evaluation before;
  setup.problem.evaluate(s.pose, s.r, nullptr, &before);
  ASSERT_GT(before.max_other, 0) << "the start violates the far rule";
  polish(s);
  EXPECT_TRUE(circle_feasible(s, s.circles));
  EXPECT_EQ(s.model, &setup.problem) << "no finer circles needed";
  EXPECT_GT(s.margin, 0);
  EXPECT_GE(std::hypot(s.pose[0] - s.pose[3], s.pose[1] - s.pose[4]), 0.5);
  repair(s);
  EXPECT_EQ(s.run.repair_steps, 0) << "nothing to repair";
  verify(s);
  EXPECT_TRUE(s.run.report.feasible);
  EXPECT_EQ(s.run.widened_polishes, 0);
  const Pose pose = s.pose;
  const LayoutRun run = finish(s);
  EXPECT_EQ(run.pose, pose);
  EXPECT_EQ(run.final_penalty, s.r);
  EXPECT_GE(run.seconds, 0);
}

// Two 0.40 m boxes end to end in a 0.805 m deck: circles bulging 20 mm
// cannot fit, the polish goes on on circles four times finer, which model
// the boxes closer (their circles still reach beyond the deck's ends) and
// leave the boxes where the exact check passes.
TEST(LayoutRunStages, PolishGoesOnOnFinerCircles) {
  auto file = file_of(R"(
domains: [{face: f, z: 0, side: above, outline: {shape: rectangle, size: [0.805, 0.205]}}]
components:
  - {name: A, shape: box, size: [0.4, 0.2, 0.1], mass: 1, face: f, rotation: fixed}
  - {name: B, shape: box, size: [0.4, 0.2, 0.1], mass: 1, face: f, rotation: fixed}
objective: moments
optimizer: {circle_accuracy: 0.02, refine_circles: 4}
)");
  const Pose start = {-0.2, 0, 0, 0.2, 0, 0};
  const ProblemAndSettings setup(file);
  RunState s(setup.problem, setup.settings, 1);
  s.pose = start;
  s.r = setup.settings.penalty_start;
  polish(s);
  ASSERT_TRUE(s.fine) << "the coarse cover cannot fit";
  EXPECT_EQ(s.model, &*s.fine);
  EXPECT_DOUBLE_EQ(s.fine->spec().circle_accuracy, 0.005);
  verify(s);
  EXPECT_TRUE(s.run.report.feasible);

  file.settings.refine_circles = 1;  // the coarse cover alone
  const ProblemAndSettings coarse_setup(file);
  RunState coarse(coarse_setup.problem, coarse_setup.settings, 1);
  coarse.pose = start;
  coarse.r = coarse_setup.settings.penalty_start;
  polish(coarse);
  EXPECT_FALSE(coarse.fine);
  EXPECT_FALSE(circle_feasible(coarse, coarse.circles));
  EXPECT_LT(s.circles.max_overlap, coarse.circles.max_overlap);
  verify(coarse);
  EXPECT_FALSE(coarse.run.report.feasible);
}

// Four cylinders that fit a 0.5 m square only as a 2 x 2 grid, all piled
// in the middle, at a weight that cannot grow: the polish ends violated and
// the repair (the constraints alone) finds the grid.
TEST(LayoutRunStages, RepairFindsThePackingThePolishMissed) {
  const auto file = file_of(R"(
domains: [{face: f, z: 0, side: above, outline: {shape: rectangle, size: [0.5, 0.5]}}]
components:
  - {name: A, shape: cylinder, radius: 0.124, height: 0.1, mass: 1, face: f}
  - {name: B, shape: cylinder, radius: 0.124, height: 0.1, mass: 1, face: f}
  - {name: C, shape: cylinder, radius: 0.124, height: 0.1, mass: 1, face: f}
  - {name: D, shape: cylinder, radius: 0.124, height: 0.1, mass: 1, face: f}
objective: moments
optimizer: {penalty_start: 10, penalty_max: 10, polish_rounds: 1, repair_iterations: 300}
)");
  const ProblemAndSettings setup(file);
  RunState s(setup.problem, setup.settings, 2);
  s.pose = {0.01, 0.0, 0, -0.01, 0.0, 0, 0.0, 0.01, 0, 0.0, -0.01, 0};
  s.r = 10;
  polish(s);
  ASSERT_FALSE(circle_feasible(s, s.circles));
  const double violated = s.circles.penalty_sum;
  repair(s);
  EXPECT_GT(s.run.repair_steps, 0);
  EXPECT_LT(s.circles.penalty_sum, violated);
  EXPECT_TRUE(circle_feasible(s, s.circles));
  verify(s);
  EXPECT_TRUE(s.run.report.feasible);
}

// The stops the caller and the budgets ask for, checked after each step.
TEST(LayoutRunStages, AskedStopsAreTheCallersAndTheBudgets) {
  const auto file = satlayout::testing::three_mixed_parts();
  const ProblemAndSettings setup(file);
  RunState quiet(setup.problem, setup.settings, 1);
  EXPECT_FALSE(asked_stop(quiet, nullptr, 1, 0.5));
  RunState stopped(setup.problem, setup.settings, 1, [](int step, double) { return step < 3; });
  EXPECT_FALSE(asked_stop(stopped, nullptr, 2, 0.5));
  EXPECT_EQ(asked_stop(stopped, nullptr, 3, 0.5), StopReason::stopped);
  auto limited = setup.settings;
  limited.max_evaluations = 10;
  RunState budget(setup.problem, limited, 1);
  budget.run.local_evaluations = 9;
  EXPECT_FALSE(asked_stop(budget, nullptr, 1, 0.5));
  budget.run.local_evaluations = 10;
  EXPECT_EQ(asked_stop(budget, nullptr, 1, 0.5), StopReason::evaluation_limit);
  for (StopReason r : {StopReason::stopped, StopReason::evaluation_limit, StopReason::time_limit})
    EXPECT_TRUE(asked_for(r)) << enum_name(r);
  for (StopReason r : {StopReason::iterations, StopReason::patience, StopReason::stall, StopReason::refine_work})
    EXPECT_FALSE(asked_for(r)) << enum_name(r);
}

// optimize_layout_run is the stages in order, nothing else.
TEST(LayoutRunStages, TheRunIsTheStagesInOrder) {
  auto file = satlayout::testing::eight_equal_cylinders();
  file.settings.iterations = 40;
  const ProblemAndSettings setup(file);
  RunState s(setup.problem, setup.settings, 4);
  anneal_to_the_best_chain(s);
  refine(s);
  end_annealing(s);
  swap_descent(s);
  polish(s);
  repair(s);
  verify(s);
  const LayoutRun staged = finish(s);
  const LayoutRun run = optimize_layout_run(setup.problem, setup.settings, 4);
  EXPECT_EQ(staged.pose, run.pose);
  EXPECT_EQ(staged.local_evaluations, run.local_evaluations);
  EXPECT_EQ(staged.stop_reason, run.stop_reason);
  EXPECT_EQ(staged.swaps, run.swaps);
  EXPECT_EQ(staged.report.objective, run.report.objective);
}

TEST(LayoutRunStages, StopReasonNamesAreOneTable) {
  for (const auto& [reason, name] : kStopReasonNames.names) EXPECT_EQ(enum_name(reason), name);
  EXPECT_EQ(enum_name(StopReason::evaluation_limit), "evaluation_limit");
}
