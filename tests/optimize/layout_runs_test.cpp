// Multi-start layout runs through the library API (optimize/layout_runs).
#include <gtest/gtest.h>

#include "../support/layout_test_problems.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/optimize/layout_runs.hpp"

#include <algorithm>
#include <initializer_list>
#include <cmath>
#include <optional>

using namespace satlayout;
using namespace satlayout::layout;

TEST(LayoutRuns, RunsSeedsInOrderAndPicksTheBest) {
  auto spec = satlayout::testing::three_mixed_parts();
  spec.settings.runs = 3;
  spec.settings.seed = 7;
  const LayoutRunSet set = run_layouts(spec.spec, spec.settings);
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
  const LayoutRun single = optimize_layout_run(*set.problem, set.settings, 8);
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
  const LayoutRunSet set = run_layouts(spec.spec, spec.settings, options);
  EXPECT_TRUE(set.interrupted);
  ASSERT_EQ(set.runs.size(), 1u);
  EXPECT_EQ(set.runs[0].seed, spec.settings.seed);
  EXPECT_EQ(set.statistics.runs, 1);
  EXPECT_EQ(finished, 1);
}

namespace {

LayoutRunOptions on_threads(int threads) {
  LayoutRunOptions o;
  o.threads = threads;
  return o;
}

// The first run of `spec` with `change` made to its settings.
LayoutRun first_run_with(LayoutFile spec, void (*change)(OptimizerSettings&)) {
  change(spec.settings);
  return run_layouts(spec.spec, spec.settings).runs.at(0);
}

// validate() rejects the settings of `spec` with each change made (one at a time).
void expect_each_rejected(const LayoutFile& spec, std::initializer_list<void (*)(OptimizerSettings&)> changes) {
  for (auto change : changes) {
    OptimizerSettings s = spec.settings;
    change(s);
    EXPECT_THROW(validate(s), InputError);
  }
}

// The set of `spec` on one thread, expected equal run by run to the set on two.
LayoutRunSet same_on_one_and_two_threads(const LayoutFile& spec) {
  LayoutRunSet a = run_layouts(spec.spec, spec.settings, on_threads(1));
  const LayoutRunSet b = run_layouts(spec.spec, spec.settings, on_threads(2));
  EXPECT_EQ(a.runs.size(), static_cast<std::size_t>(resolve(spec.settings, LayoutProblem(spec.spec)).runs));
  EXPECT_EQ(b.runs.size(), a.runs.size());
  for (std::size_t k = 0; k < std::min(a.runs.size(), b.runs.size()); ++k) {
    EXPECT_EQ(a.runs[k].seed, b.runs[k].seed);
    EXPECT_EQ(a.runs[k].pose, b.runs[k].pose);
    EXPECT_EQ(a.runs[k].local_evaluations, b.runs[k].local_evaluations);
    EXPECT_EQ(a.runs[k].stop_reason, b.runs[k].stop_reason);
    EXPECT_EQ(a.runs[k].dropped_candidates, b.runs[k].dropped_candidates);
  }
  EXPECT_EQ(a.statistics.best_run, b.statistics.best_run);
  return a;
}

}  // namespace

// Screened moves are drawn on the run's own thread (their scores on any):
// still thread-blind.
TEST(LayoutRuns, ScreenedMovesDoNotDependOnTheThreadCount) {
  auto spec = satlayout::testing::three_mixed_parts();
  spec.settings.runs = 4;
  spec.settings.screen_moves = 4;
  const LayoutRunSet a = same_on_one_and_two_threads(spec);
  spec.settings.screen_moves = 1;
  const LayoutRunSet unscreened = run_layouts(spec.spec, spec.settings, on_threads(1));
  ASSERT_EQ(a.runs.size(), unscreened.runs.size());
  int differ = 0;
  for (std::size_t k = 0; k < a.runs.size(); ++k) {
    EXPECT_TRUE(a.runs[k].report.feasible);
    differ += a.runs[k].local_evaluations != unscreened.runs[k].local_evaluations;
  }
  // The same optimum here, reached along other moves.
  EXPECT_GT(differ, 0) << "screening changes the moves";
}

// Early rejection on a small layout (the NLopt solver) and with two
// candidates a round: steps given up, runs still feasible and thread-blind;
// off (0, and auto below kRejectEarlyParts) it gives nothing up.
TEST(LayoutRuns, EarlyRejectionGivesStepsUpAndStaysThreadBlind) {
  auto spec = satlayout::testing::three_mixed_parts();
  spec.settings.runs = 3;
  spec.settings.reject_early = 3;
  spec.settings.local_evaluations = 10;  // solves long enough to reach the checkpoints (three parts settle fast)
  const LayoutRunSet a = same_on_one_and_two_threads(spec);
  int given_up = 0;
  for (const auto& run : a.runs) {
    EXPECT_TRUE(run.report.feasible);
    EXPECT_LE(run.given_up_steps, run.annealing_steps);
    given_up += run.given_up_steps;
  }
  EXPECT_GT(given_up, 0);
  for (const std::optional<double> off : {std::optional<double>(0.0), std::optional<double>()}) {  // 0, auto
    spec.settings.reject_early = off;
    for (const auto& run : run_layouts(spec.spec, spec.settings).runs) EXPECT_EQ(run.given_up_steps, 0) << off.has_value();
  }
  expect_each_rejected(spec, {[](OptimizerSettings& s) { s.reject_early = -2; },
                              [](OptimizerSettings& s) { s.reject_early = HUGE_VAL; }});
}

// From kManyParts parts on, a moments objective anneals at the loose
// violation target: the chain's weight lets parts overlap by up to a
// centimetre, and the polish still ends every run exactly feasible.
TEST(LayoutRuns, ALooseAnnealingTargetOnTheMomentsStillEndsExactlyFeasible) {
  auto spec = satlayout::testing::twenty_cylinders_of_two_sizes();
  ASSERT_EQ(LayoutProblem(spec.spec).movable_parts(), kManyParts);
  EXPECT_EQ(resolve(spec.settings, LayoutProblem(spec.spec)).anneal_violation_target, kLooseViolationTarget);
  spec.settings.runs = 2;
  const LayoutRunSet loose = same_on_one_and_two_threads(spec);
  for (const auto& run : loose.runs) EXPECT_TRUE(run.report.feasible) << run.seed;
  const LayoutRun tight = first_run_with(spec, [](OptimizerSettings& o) { o.anneal_violation_target = kViolationTarget; });
  EXPECT_TRUE(tight.report.feasible);
  EXPECT_NE(tight.pose, loose.runs.at(0).pose) << "the target changes the chain";
  expect_each_rejected(spec, {[](OptimizerSettings& s) { s.anneal_violation_target = 0; },
                              [](OptimizerSettings& s) { s.anneal_violation_target = -2; },
                              [](OptimizerSettings& s) { s.anneal_violation_target = HUGE_VAL; }});
}

// Double exchanges (swap_doubles; auto only for a products objective): two
// exchanges at once whose CoM shifts cancel, tried once no single one is
// left. With a short annealing the descent has the assignment to do; in a
// 3 mm CoM box it takes some doubles after the singles, and the layout ends
// exactly feasible.
TEST(LayoutRuns, DoubleExchangesAreTakenWhereSingleOnesWouldLeaveTheCoMBox) {
  auto spec = satlayout::testing::twenty_cylinders_of_two_sizes();
  spec.settings.runs = 1;
  spec.settings.iterations = 100;
  spec.settings.stall_window = 0;
  spec.settings.swap_tries = 400;
  spec.settings.swap_doubles = layout::kSwapDoubles;
  const LayoutRun with = run_layouts(spec.spec, spec.settings).runs.at(0);
  EXPECT_GT(with.double_swaps, 0);
  EXPECT_LE(with.double_swaps, with.swaps);
  EXPECT_TRUE(with.report.feasible);
  spec.settings.swap_doubles = 0;
  const LayoutRun without = run_layouts(spec.spec, spec.settings).runs.at(0);
  EXPECT_EQ(without.double_swaps, 0);
  EXPECT_GT(without.swaps, 0);
  EXPECT_TRUE(without.report.feasible);
  EXPECT_EQ(without.annealing_steps, with.annealing_steps);  // the same annealing before the descent
  EXPECT_GT(with.swaps, without.swaps);                       // the singles' descent, then doubles
}

// From kManyParts to below kRefineFullParts movable parts a default run set
// is two independent chains of one candidate each (the best is kept):
// thread-blind, nothing dropped, and the chains those settings give when set.
TEST(LayoutRuns, TwentyPartsRunTwoChainsOfOneCandidateByDefault) {
  auto spec = satlayout::testing::twenty_cylinders_of_two_sizes();
  ASSERT_FALSE(spec.settings.runs);  // auto
  ASSERT_FALSE(spec.settings.candidates);
  const LayoutRunSet set = same_on_one_and_two_threads(spec);
  ASSERT_EQ(set.runs.size(), static_cast<std::size_t>(kSmallProblemRuns));
  EXPECT_EQ(set.requested_runs, kSmallProblemRuns);
  double best = HUGE_VAL;
  for (const auto& run : set.runs) {
    EXPECT_TRUE(run.report.feasible) << run.seed;
    EXPECT_EQ(run.dropped_candidates, 0) << "one candidate a round drops nothing";
    best = std::min(best, run.report.objective);
  }
  EXPECT_EQ(set.runs[1].seed, set.runs[0].seed + 1);
  EXPECT_EQ(set.best().report.objective, best);
  spec.settings.runs = kSmallProblemRuns;
  spec.settings.candidates = 1;
  const LayoutRunSet set_by_hand = run_layouts(spec.spec, spec.settings, on_threads(2));
  ASSERT_EQ(set_by_hand.runs.size(), set.runs.size());
  for (std::size_t k = 0; k < set.runs.size(); ++k) EXPECT_EQ(set_by_hand.runs[k].pose, set.runs[k].pose);
  // One run set by hand: one chain of two candidates, which drops some.
  const LayoutRun single = first_run_with(spec, [](OptimizerSettings& o) {
    o.runs = 1;
    o.candidates.reset();  // auto
  });
  EXPECT_TRUE(single.report.feasible);
  EXPECT_GT(single.dropped_candidates, 0);
  EXPECT_NE(single.pose, set.runs[0].pose) << "two candidates a round make another chain";
  expect_each_rejected(spec, {[](OptimizerSettings& s) { s.runs = -1; }, [](OptimizerSettings& s) { s.runs = 10001; },
                              [](OptimizerSettings& s) { s.candidates = -1; },
                              [](OptimizerSettings& s) { s.candidates = 65; }});
}

// Chains (settings.chains): each anneals from a start of its own, side by
// side; the stages after go on from the one of lowest merit. Thread-blind,
// and chain 0 is the run's one chain of old (the run's stream, its share
// of the candidates).
TEST(LayoutRuns, ChainsAnnealFromTheirOwnStartsAndTheBestGoesOn) {
  auto spec = satlayout::testing::three_mixed_parts();
  spec.settings.runs = 2;
  spec.settings.chains = 3;
  spec.settings.candidates = 2;
  const LayoutRunSet set = same_on_one_and_two_threads(spec);
  int differ = 0;
  for (const auto& run : set.runs) {
    EXPECT_TRUE(run.report.feasible) << run.seed;
    ASSERT_EQ(run.chains.size(), 3u);
    ASSERT_GE(run.best_chain, 0);
    ASSERT_LT(run.best_chain, 3);
    int steps = 0;
    for (std::size_t k = 0; k < run.chains.size(); ++k) {
      const auto& c = run.chains[k];
      steps += c.steps;
      EXPECT_GT(c.steps, 0);
      EXPECT_GE(c.penalty, spec.settings.penalty_start);
      EXPECT_LE(run.chains[static_cast<std::size_t>(run.best_chain)].merit, c.merit) << "the best chain goes on";
      if (static_cast<int>(k) < run.best_chain) {
        EXPECT_LT(run.chains[static_cast<std::size_t>(run.best_chain)].merit, c.merit) << "the first of equals";
      }
      differ += c.steps != run.chains[0].steps || c.merit != run.chains[0].merit;
    }
    EXPECT_EQ(run.annealing_steps, steps + run.refine_steps);
  }
  EXPECT_GT(differ, 0) << "chains start apart";
  // Three chains share two candidates: one each, so chain 0 is the chain of
  // a one-chain run of one candidate.
  const LayoutRun one = first_run_with(spec, [](OptimizerSettings& o) {
    o.chains = 1;
    o.candidates = 1;
  });
  ASSERT_EQ(one.chains.size(), 1u);
  EXPECT_EQ(one.best_chain, 0);
  EXPECT_EQ(one.chains[0].steps, set.runs[0].chains[0].steps);
  EXPECT_EQ(one.chains[0].penalty, set.runs[0].chains[0].penalty);
  // An evaluation limit is shared by the chains: each stops at its share.
  const LayoutRun limited = first_run_with(spec, [](OptimizerSettings& o) { o.max_evaluations = 300; });
  EXPECT_EQ(limited.stop_reason, StopReason::evaluation_limit);
  for (const auto& c : limited.chains) EXPECT_LT(c.steps, set.runs[0].annealing_steps);
  expect_each_rejected(spec, {[](OptimizerSettings& s) { s.chains = -1; }, [](OptimizerSettings& s) { s.chains = 65; }});
}

TEST(LayoutRuns, ThreadCountDoesNotChangeTheRuns) {
  auto spec = satlayout::testing::three_mixed_parts();
  spec.settings.runs = 6;
  const LayoutRunSet a = same_on_one_and_two_threads(spec);
  // Two candidates a round (the default) drop some; one drops none.
  int dropped = 0;
  for (const auto& run : a.runs) dropped += run.dropped_candidates;
  EXPECT_GT(dropped, 0);
  spec.settings.candidates = 1;
  for (const auto& run : run_layouts(spec.spec, spec.settings, on_threads(2)).runs) EXPECT_EQ(run.dropped_candidates, 0);
  EXPECT_THROW(run_layouts(spec.spec, spec.settings, on_threads(-1)), InputError);
}

TEST(LayoutRuns, BudgetsStopTheAnnealingAndSayWhy) {
  auto spec = satlayout::testing::three_mixed_parts();
  spec.settings.iterations = 400;
  spec.settings.patience = 400;
  spec.settings.stall_window = 0;
  spec.settings.chains = 1;  // a run's steps are its chains' sum: one chain counts as the budget
  const LayoutRun plain = run_layouts(spec.spec, spec.settings).runs.at(0);
  EXPECT_EQ(plain.stop_reason, StopReason::iterations);
  EXPECT_EQ(plain.annealing_steps, 400);

  const LayoutRun e = first_run_with(spec, [](OptimizerSettings& o) { o.max_evaluations = 200; });
  EXPECT_EQ(e.stop_reason, StopReason::evaluation_limit);
  EXPECT_LT(e.annealing_steps, 400);

  // Three parts with room to spare: the best merit settles long before 400 steps.
  const LayoutRun s = first_run_with(spec, [](OptimizerSettings& o) {
    o.stall_window = 60;
    o.stall_tolerance = 1e-3;
  });
  EXPECT_EQ(s.stop_reason, StopReason::stall);
  EXPECT_LT(s.annealing_steps, 400);
  EXPECT_GE(s.annealing_steps, 60);
  EXPECT_TRUE(s.report.feasible);

  const LayoutRun t = first_run_with(spec, [](OptimizerSettings& o) { o.time_limit = 1e-9; });
  EXPECT_EQ(t.stop_reason, StopReason::time_limit);
  EXPECT_EQ(t.annealing_steps, 1);

  expect_each_rejected(spec, {[](OptimizerSettings& s) { s.max_evaluations = -1; },
                              [](OptimizerSettings& s) { s.stall_window = -3; }});
}

// The refine stage goes on from the first stage's stall: draw for draw the
// same first stage, then colder, unscreened, long solves until it stalls
// or spends its work budget.
TEST(LayoutRuns, RefineStageGoesOnFromAStallWithinItsWork) {
  auto spec = satlayout::testing::three_mixed_parts();
  spec.settings.iterations = 1000;
  spec.settings.patience = 1000;
  spec.settings.stall_window = 60;
  spec.settings.refine_evaluations = 0;
  const LayoutRun plain = run_layouts(spec.spec, spec.settings).runs.at(0);
  ASSERT_EQ(plain.stop_reason, StopReason::stall);
  EXPECT_EQ(plain.refine_steps, 0);

  auto refined = spec;
  refined.settings.refine_evaluations = 400;
  refined.settings.refine_work = 1e9;
  const LayoutRun r = run_layouts(refined.spec, refined.settings).runs.at(0);
  EXPECT_GE(r.refine_steps, 60);
  EXPECT_EQ(r.annealing_steps - r.refine_steps, plain.annealing_steps);
  EXPECT_EQ(r.stop_reason, StopReason::stall);
  EXPECT_GT(r.local_evaluations, plain.local_evaluations);
  EXPECT_TRUE(r.report.feasible);

  // 2000 evaluations of three parts
  const LayoutRun c = first_run_with(refined, [](OptimizerSettings& o) { o.refine_work = 3 * 2000; });
  EXPECT_EQ(c.stop_reason, StopReason::refine_work);
  EXPECT_GT(c.refine_steps, 0);
  EXPECT_LT(c.refine_steps, r.refine_steps);

  // A budget stop (here the iterations) ends the run: nothing to refine.
  const LayoutRun f = first_run_with(refined, [](OptimizerSettings& o) {
    o.stall_window = 0;
    o.iterations = 300;
  });
  EXPECT_EQ(f.stop_reason, StopReason::iterations);
  EXPECT_EQ(f.refine_steps, 0);

  refined.settings.runs = 3;
  same_on_one_and_two_threads(refined);

  expect_each_rejected(spec, {[](OptimizerSettings& s) { s.refine_evaluations = -2; },
                              [](OptimizerSettings& s) { s.refine_cooling = 0; },
                              [](OptimizerSettings& s) { s.refine_work = 0; },
                              [](OptimizerSettings& s) { s.refine_work = -2; }});
}

// The swap descent after the annealing: exchanges of equal parts that lower
// the objective, each settled; it ends when none is left or at swap_tries,
// and never after a stop the caller or a budget asked for.
TEST(LayoutRuns, SwapDescentExchangesPartsTheObjectiveWantsElsewhere) {
  auto spec = satlayout::testing::eight_equal_cylinders();
  spec.settings.iterations = 3;  // the annealing barely starts: the assignment is left to the descent
  spec.settings.stall_window = 0;
  spec.settings.refine_evaluations = 0;
  spec.settings.swap_tries = 0;
  const LayoutRun plain = run_layouts(spec.spec, spec.settings).runs.at(0);
  ASSERT_EQ(plain.stop_reason, StopReason::iterations);
  EXPECT_EQ(plain.swap_tries, 0);
  ASSERT_TRUE(plain.report.feasible);

  auto swapping = spec;
  swapping.settings.swap_tries = 200;
  const LayoutRun s = run_layouts(swapping.spec, swapping.settings).runs.at(0);
  EXPECT_GT(s.swaps, 0);
  EXPECT_LT(s.swap_tries, 200);  // it ended by itself: no ranked exchange left that settles lower
  EXPECT_EQ(s.annealing_steps, plain.annealing_steps);
  EXPECT_TRUE(s.report.feasible);
  EXPECT_LT(s.report.objective, 0.97 * plain.report.objective);
  // The heaviest part ends nearer the centre of mass than the lightest.
  const auto& com = s.report.mass_properties.com_B;
  auto dist = [&](std::size_t i) { return std::hypot(s.pose[3 * i] - com.x(), s.pose[3 * i + 1] - com.y()); };
  EXPECT_LT(dist(7), dist(0));

  // Masses a millionth apart: every exchange gains less than the inertia
  // resolution of the geometric tolerance, so none is worth a try.
  auto alike = satlayout::testing::eight_equal_cylinders(1e-6);
  alike.settings = swapping.settings;
  const LayoutRun a = run_layouts(alike.spec, alike.settings).runs.at(0);
  EXPECT_EQ(a.swap_tries, 0);

  const LayoutRun o = first_run_with(swapping, [](OptimizerSettings& x) { x.swap_tries = 1; });
  EXPECT_EQ(o.swap_tries, 1);

  const LayoutRun t = first_run_with(swapping, [](OptimizerSettings& x) { x.time_limit = 1e-9; });
  EXPECT_EQ(t.stop_reason, StopReason::time_limit);
  EXPECT_EQ(t.swap_tries, 0);

  // Early rejection: an exchange's solve may give up once it plainly will
  // not end below the current merit; the descent still gains, thread-blind.
  auto two_sizes = satlayout::testing::ten_cylinders_of_two_sizes();
  two_sizes.settings = swapping.settings;
  two_sizes.settings.local_evaluations = 20;  // solves long enough to reach the checkpoints (ten parts settle fast)
  two_sizes.settings.runs = 3;
  for (const double factor : {0.0, 3.0}) {
    two_sizes.settings.reject_early = factor;
    const LayoutRunSet e = same_on_one_and_two_threads(two_sizes);
    int given_up = 0, failed = 0;
    for (const auto& run : e.runs) {
      EXPECT_TRUE(run.report.feasible);
      EXPECT_GT(run.swaps, 0);
      EXPECT_LE(run.given_up_swaps, run.swap_tries - run.swaps);
      given_up += run.given_up_swaps;
      failed += run.swap_tries - run.swaps;
    }
    EXPECT_GT(failed, 0) << factor;  // exchanges that do not fit
    if (factor > 0)
      EXPECT_GT(given_up, 0);
    else
      EXPECT_EQ(given_up, 0);
  }

  swapping.settings.runs = 3;
  same_on_one_and_two_threads(swapping);

  expect_each_rejected(spec, {[](OptimizerSettings& s) { s.swap_tries = -2; },
                              [](OptimizerSettings& s) { s.swap_similar_area = 1; }});
}
