// The annealing on known problems, and the layout
// driver on small layouts with known optima and on one Teng run.
#include <gtest/gtest.h>

#include <set>

#include "satlayout/core/error.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/optimize/layout_optimizer.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/optimize/annealing.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include <tbb/task_arena.h>

#include "../support/layout_test_problems.hpp"

using namespace satlayout;
using namespace satlayout::layout;

namespace {

// A 1-D function with many local minima, near the integers; the global one at x = 0.
double many_minima(double x) { return x * x + 10 * (1 - std::cos(2 * M_PI * x)); }

// Annealing over its minima: moves of up to ±3, settled by a crude local
// search (to the nearest integer).
optimize::AnnealingHooks many_minima_hooks() {
  optimize::AnnealingHooks hooks;
  hooks.move = [](std::vector<double>& x, Rng& rng) { x[0] += uniform(rng, -3, 3); };
  hooks.settle = [](std::vector<double>& x) {
    x[0] = std::round(x[0]);
    return many_minima(x[0]);
  };
  hooks.score = [](const std::vector<double>& x) { return many_minima(x[0]); };
  return hooks;
}

// One run of a layout file's problem, its settings resolved for it.
LayoutRun run_of(const LayoutFile& file, std::uint64_t seed) {
  const LayoutProblem problem(file.spec);
  return optimize_layout_run(problem, resolve(file.settings, problem), seed);
}

}  // namespace

TEST(Annealing, EscapesLocalMinimaAndIsReproducible) {
  // Annealing over the minima must find the global one.
  const optimize::AnnealingHooks hooks = many_minima_hooks();
  optimize::AnnealingOptions opt;
  opt.iterations = 400;
  opt.patience = 400;
  Rng a(5), b(5);
  const auto ra = optimize::anneal({17.0}, hooks, opt, a);
  const auto rb = optimize::anneal({17.0}, hooks, opt, b);
  EXPECT_EQ(ra.best[0], 0.0);
  EXPECT_EQ(ra.best, rb.best);
  EXPECT_EQ(ra.accepted, rb.accepted);
  opt.patience = 0;
  EXPECT_THROW(optimize::anneal({0.0}, hooks, opt, a), InputError);
}

// The screened move is the lowest-scoring of its draws, drawn in order from
// the caller's generator; one draw, unscored, when screening is off.
TEST(Annealing, ScreenedMoveIsTheBestOfItsDrawsInOrder) {
  const auto move = [](std::vector<double>& x, Rng& g) { x[0] += uniform(g, -1, 1); };
  std::atomic<int> scored{0};  // scored in parallel
  const auto score = [&](const std::vector<double>& x) {
    ++scored;
    return std::abs(x[0] - 0.3);
  };
  for (const int count : {1, 2, 8, 50}) {
    Rng rng(11), replay(11);
    std::vector<double> x{0.0};
    scored = 0;
    optimize::screened_move(x, rng, count, move, score);
    EXPECT_EQ(scored.load(), count > 1 ? count : 0) << count;
    double best = 0, best_score = 0;
    for (int k = 0; k < count; ++k) {
      const double d = uniform(replay, -1, 1);
      if (k == 0 || std::abs(d - 0.3) < best_score) {
        best = d;
        best_score = std::abs(d - 0.3);
      }
    }
    EXPECT_EQ(x[0], best) << count;
    EXPECT_EQ(uniform01(rng), uniform01(replay)) << "the same draws were used, count " << count;
    if (count == 50) {
      EXPECT_LT(best_score, 0.1);
    }
  }
}

TEST(Annealing, ParallelCandidatesDependOnTheirNumberNotOnTheThreads) {
  std::atomic<int> settles{0};
  std::mutex seen_mutex;
  std::set<std::thread::id> threads_seen;
  optimize::AnnealingHooks hooks = many_minima_hooks();
  const auto settle = hooks.settle;
  hooks.settle = [&](std::vector<double>& x) {
    ++settles;
    {
      const std::lock_guard lock(seen_mutex);
      threads_seen.insert(std::this_thread::get_id());
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));  // long enough for both threads to take one
    return settle(x);
  };
  optimize::AnnealingOptions opt;
  opt.iterations = 300;
  opt.patience = 300;
  opt.candidates = 3;
  auto run_on = [&](int threads) {
    tbb::task_arena arena(threads);
    optimize::AnnealingResult r;
    Rng rng(11);
    settles = 0;
    arena.execute([&] { r = optimize::anneal({17.0}, hooks, opt, rng); });
    return std::pair{r, settles.load()};
  };
  const auto [one, settles_one] = run_on(1);
  threads_seen.clear();
  const auto [two, settles_two] = run_on(2);
  EXPECT_EQ(one.best, two.best);
  EXPECT_EQ(one.accepted, two.accepted);
  EXPECT_EQ(one.steps, two.steps);
  EXPECT_EQ(one.dropped, two.dropped);
  EXPECT_EQ(settles_one, settles_two);
  // An arena of two has a second thread only where the machine has two.
  if (std::thread::hardware_concurrency() >= 2) {
    EXPECT_GE(threads_seen.size(), 2u) << "the candidates of a round were not settled in parallel";
  }
  EXPECT_EQ(one.best[0], 0.0);
  // Every settle is either an examined step, a dropped candidate or the start.
  EXPECT_EQ(settles_one, 1 + one.steps + one.dropped);
  EXPECT_EQ(one.steps, opt.iterations);
  EXPECT_GT(one.dropped, 0);  // some rounds were won by an earlier candidate
  // One candidate a round is the plain annealing: nothing is dropped.
  opt.candidates = 1;
  const auto [plain, settles_plain] = run_on(2);
  EXPECT_EQ(plain.dropped, 0);
  EXPECT_EQ(settles_plain, 1 + plain.steps);
  opt.candidates = 0;
  EXPECT_THROW(run_on(1), InputError);
  opt.candidates = 65;
  EXPECT_THROW(run_on(1), InputError);
}

// Early rejection: a settle that gives up only on candidates the Metropolis
// test would reject (here an oracle: it settles, then gives up whenever the
// result is not below its bound) leaves the chain exactly as a settle that
// never gives up, draw for draw; the draws are made before the settles.
TEST(Annealing, EarlyRejectionDropsOnlyCandidatesTheMetropolisTestRejects) {
  const optimize::AnnealingHooks hooks = many_minima_hooks();
  optimize::AnnealingOptions opt;
  opt.iterations = 400;
  opt.patience = 400;
  opt.candidates = 2;
  std::atomic<int> bounded{0};
  auto run_with = [&](bool give_up) {
    optimize::AnnealingHooks h = hooks;
    h.settle_below = [&, give_up](std::vector<double>& x, double bound) {
      ++bounded;
      const double m = hooks.settle(x);
      return give_up && !(m < bound) ? HUGE_VAL : m;
    };
    Rng rng(3);
    return optimize::anneal({17.0}, h, opt, rng);
  };
  const auto keep = run_with(false);
  EXPECT_GT(bounded.load(), 100) << "the bounded settle serves once the temperature is known";
  const auto cut = run_with(true);
  EXPECT_EQ(keep.given_up, 0);
  EXPECT_GT(cut.given_up, 50);
  EXPECT_EQ(cut.best, keep.best);
  EXPECT_EQ(cut.steps, keep.steps);
  EXPECT_EQ(cut.accepted, keep.accepted);
  EXPECT_EQ(cut.dropped, keep.dropped);
  EXPECT_EQ(cut.improvements, keep.improvements);
  EXPECT_EQ(cut.best[0], 0.0);
  Rng rng(3);
  EXPECT_EQ(optimize::anneal({17.0}, hooks, opt, rng).given_up, 0);
}

TEST(LayoutOptimizer, TwoEqualMassesWithProductsObjectiveSitSymmetrically) {
  // Two equal boxes on a face above a heavy mass below the face: the
  // products vanish only when their CoM is on the axis (Ixz = Iyz = 0) and
  // they lie on a line through it along X or Y (Ixy = 0); the far rule keeps
  // them apart.
  const LayoutRun run = run_of(satlayout::testing::two_symmetric_boxes(), 11);
  ASSERT_TRUE(run.report.feasible);
  const Pose& q = run.pose;
  EXPECT_NEAR(q[0] + q[3], 0, 1e-4);  // mirror images through the axis
  EXPECT_NEAR(q[1] + q[4], 0, 1e-4);
  EXPECT_NEAR(q[0] * q[1], 0, 1e-4);  // on the X or the Y axis
  EXPECT_GE(std::hypot(q[0] - q[3], q[1] - q[4]), 0.5);
  EXPECT_LT(run.report.objective, 1e-4);
}

TEST(LayoutOptimizer, TheUnboundedLocalSolverFindsTheSameOptima) {
  // local_solver: lbfgspp (LBFGSpp, unbounded) on the two cases with known
  // optima: the symmetric pair, and Teng's packing at f = 111.70; the same
  // seed gives the same layout.
  auto spec = satlayout::testing::two_symmetric_boxes();
  spec.settings.local_solver = LocalSolver::lbfgspp;
  const LayoutRun run = run_of(spec, 11);
  ASSERT_TRUE(run.report.feasible);
  EXPECT_NEAR(run.pose[0] + run.pose[3], 0, 1e-4);
  EXPECT_NEAR(run.pose[1] + run.pose[4], 0, 1e-4);
  EXPECT_NEAR(run.pose[0] * run.pose[1], 0, 1e-4);
  EXPECT_LT(run.report.objective, 1e-4);
  auto teng = read_layout_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/layout/teng-2010.yaml");
  teng.settings.patience = 150;
  teng.settings.local_solver = LocalSolver::lbfgspp;
  const LayoutRun t = run_of(teng, 1);
  EXPECT_TRUE(t.report.feasible);
  EXPECT_NEAR(t.report.objective, 111.70, 0.01);
  EXPECT_EQ(run_of(teng, 1).pose, t.pose);
}

TEST(LayoutOptimizer, TengBenchmarkOneRunIsExactlyFeasible) {
  auto spec = read_layout_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/layout/teng-2010.yaml");
  spec.settings.patience = 150;  // shorter than the default; bench/layout_teng.sh runs the full benchmark
  const LayoutRun run = run_of(spec, 1);
  EXPECT_TRUE(run.report.feasible);
  EXPECT_NEAR(run.report.objective, 111.70, 0.01);
  EXPECT_LE(run.report.deepest_overlap, 1e-6);
}

// The smooth model's inertia angles are planar: on Teng's R = 600 mm
// variant, arrangement f = 112.674 has its x and y angles at the 0.03 rad
// limit, and the polish (margin 0.1 tolerance) can end a little past it by
// the exact eigenvectors (0.030127 rad, seeds 4 and 10 of the benchmark).
// The run then polishes again with a ten times wider margin until the exact
// check passes. Every seed of bench/layout_teng.sh ends exactly feasible;
// at least one needed the wider margin (if none does any more, this test
// no longer covers the widening and wants a new case).
TEST(LayoutOptimizer, AnExactCheckFailureOnTheInertiaAnglesIsPolishedAgain) {
  const auto file = read_layout_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/layout/teng-2010-r600.yaml");
  const LayoutProblem problem(file.spec);
  const LayoutAlgorithmSettings settings = resolve(file.settings, problem);
  int widened = 0;
  for (std::uint64_t seed : {4u, 10u}) {
    const LayoutRun run = optimize_layout_run(problem, settings, seed);
    EXPECT_TRUE(run.report.feasible) << seed;
    EXPECT_LE(run.widened_polishes, 5) << seed;
    if (run.widened_polishes > 0) {
      ++widened;
      EXPECT_EQ(run.pose, optimize_layout_run(problem, settings, seed).pose) << "reproducible";
      for (const auto& c : run.report.constraints) {
        if (c.name.rfind("inertia angle", 0) == 0) {
          EXPECT_LE(c.value, c.limit) << c.name;
        }
      }
    }
  }
  EXPECT_GT(widened, 0) << "the premise: one of these seeds needs the wider margin";
}

TEST(LayoutOptimizer, SameSeedSameLayoutAndStatistics) {
  const auto spec = satlayout::testing::three_mixed_parts();
  const LayoutRun a = run_of(spec, 3);
  const LayoutRun b = run_of(spec, 3);
  EXPECT_EQ(a.pose, b.pose);
  EXPECT_EQ(a.report.objective, b.report.objective);
  EXPECT_TRUE(a.report.feasible);
  const auto stats = run_statistics({a, b});
  EXPECT_EQ(stats.feasible, 2);
  EXPECT_EQ(stats.success_rate, 1.0);
  EXPECT_EQ(stats.best_objective, a.report.objective);
}

// Four cylinders of radius 0.124 m in a 0.5 m square: only the 2 x 2 grid
// fits (1 mm of slack), and the moments objective pulls them together. With
// the weight held at r = 10 (no growth, one annealing step) the polish ends with
// centimetres of overlap; the repair (objective off) must then find the grid.
TEST(LayoutOptimizer, RepairMakesATightPackingFeasibleThatThePolishLeftViolated) {
  auto spec = layout::read_layout_file(load_spec_text(R"(
domains: [{face: f, z: 0, side: above, outline: {shape: rectangle, size: [0.5, 0.5]}}]
components:
  - {name: A, shape: cylinder, radius: 0.124, height: 0.1, mass: 1, face: f}
  - {name: B, shape: cylinder, radius: 0.124, height: 0.1, mass: 1, face: f}
  - {name: C, shape: cylinder, radius: 0.124, height: 0.1, mass: 1, face: f}
  - {name: D, shape: cylinder, radius: 0.124, height: 0.1, mass: 1, face: f}
objective: moments
optimizer: {iterations: 1, patience: 1, penalty_start: 10, penalty_max: 10, polish_rounds: 1, repair_iterations: 0}
)", "four.yaml"));
  const LayoutRun without = run_of(spec, 2);
  EXPECT_FALSE(without.report.feasible);
  EXPECT_EQ(without.repair_steps, 0);
  EXPECT_GT(without.report.deepest_overlap, 1e-3);  // the objective's pull at a small weight

  spec.settings.repair_iterations = 300;
  const LayoutRun with = run_of(spec, 2);
  EXPECT_TRUE(with.report.feasible);
  EXPECT_LE(with.report.deepest_overlap, spec.spec.tolerance);
  // Every centre in its own quadrant: the grid, the only packing that fits.
  std::set<int> quadrants;
  for (int i = 0; i < 4; ++i) quadrants.insert((with.pose[3 * i] > 0 ? 1 : 0) + (with.pose[3 * i + 1] > 0 ? 2 : 0));
  EXPECT_EQ(quadrants.size(), 4u);
  // Same seed, same repaired layout.
  EXPECT_EQ(run_of(spec, 2).pose, with.pose);
}

TEST(LayoutOptimizer, FinerCirclesFitBoxesTheCoarseCoverCannot) {
  // Two 0.40 x 0.20 m boxes end to end in a 0.805 x 0.205 m deck: 5 mm of
  // room in all. Circles that bulge up to 20 mm beyond each box overlap
  // wherever the boxes go; circles 4x finer fit, and the exact check agrees.
  auto spec = layout::read_layout_file(load_spec_text(R"(
domains: [{face: f, z: 0, side: above, outline: {shape: rectangle, size: [0.805, 0.205]}}]
components:
  - {name: A, shape: box, size: [0.4, 0.2, 0.1], mass: 1, face: f, rotation: fixed}
  - {name: B, shape: box, size: [0.4, 0.2, 0.1], mass: 1, face: f, rotation: fixed}
objective: moments
optimizer: {iterations: 5, patience: 5, circle_accuracy: 0.02, repair_iterations: 0, refine_circles: 1}
)", "snug.yaml"));
  const LayoutRun coarse = run_of(spec, 3);
  EXPECT_FALSE(coarse.report.feasible);
  EXPECT_GT(coarse.report.deepest_overlap, 1e-3);

  spec.settings.refine_circles = 4;
  const LayoutRun fine = run_of(spec, 3);
  EXPECT_TRUE(fine.report.feasible);
  EXPECT_LE(fine.report.deepest_overlap, spec.spec.tolerance);
  // End to end: centres 0.2 m either side of the middle, within the room.
  EXPECT_NEAR(std::abs(fine.pose[0] - fine.pose[3]), 0.4, 5e-3 + 1e-9);
  EXPECT_NEAR(fine.pose[1], fine.pose[4], 5e-3 + 1e-9);
  EXPECT_EQ(run_of(spec, 3).pose, fine.pose);

  spec.settings.refine_circles = 17;
  EXPECT_THROW(validate(spec.settings), InputError);
}
