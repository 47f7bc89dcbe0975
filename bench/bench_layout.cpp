// Component layout: cost of one penalised evaluation (value + gradient) and
// time to an exactly feasible layout, for n random parts on one face
// (boxes and cylinders, 35 % of the face covered, CoM box 5 mm, products
// objective). Counters: feasible (1/0), deepest overlap [m], f [kg m^2].
// Also one evaluation on instances of the layout benchmark family
// (tools/layout_family, issue 13), N = 10-320, round plates and rectangular decks.
#include <benchmark/benchmark.h>

#include "family/layout_family.hpp"
#include "satlayout/core/rng.hpp"
#include "satlayout/layout/internal/layout_problem_probe.hpp"
#include "satlayout/optimize/layout_optimizer.hpp"

#include <cmath>
#include <string>

namespace {

using namespace satlayout;
using namespace satlayout::layout;

LayoutSpec random_layout(int n, std::uint64_t seed) {
  Rng rng(seed);
  LayoutSpec s;
  double area = 0;
  for (int i = 0; i < n; ++i) {
    Component c;
    c.name = "P" + std::to_string(i);
    if (i % 2 == 0) {
      c.shape = ComponentShape::box;
      c.size = {uniform(rng, 0.08, 0.3), uniform(rng, 0.08, 0.3), uniform(rng, 0.05, 0.3)};
      c.rotation = RotationMode::free;
      area += c.size.x() * c.size.y();
    } else {
      c.shape = ComponentShape::cylinder;
      c.radius = uniform(rng, 0.04, 0.12);
      c.height = uniform(rng, 0.05, 0.3);
      area += M_PI * c.radius * c.radius;
    }
    c.mass = uniform(rng, 0.5, 20);
    s.components.push_back(c);
  }
  const double side = std::sqrt(area / 0.35);
  Domain d;
  d.face = "deck";
  d.outline = Rect{Eigen::Vector2d::Zero(), Eigen::Vector2d(0.6 * side, 0.5 * side / 1.2), 0};  // 1.2 : 1
  d.z_B = 0.5;
  s.domains.push_back(d);
  Part tank;
  tank.name = "tank";
  tank.mass = 200;
  tank.position_B = {0, 0, -0.5};
  s.fixed_parts.push_back(tank);
  s.com.enabled = true;
  s.com.tolerance = {0.005, 0.005};
  s.objective = {1, 0};
  s.circle_accuracy = 0.01;
  return s;
}

void BM_LayoutEvaluation(benchmark::State& state) {
  const LayoutProblem p(random_layout(static_cast<int>(state.range(0)), 1));
  Rng rng(2);
  const Pose q = p.random_pose(rng);
  Pose g;
  for (auto _ : state) benchmark::DoNotOptimize(p.evaluate(q, 100.0, &g));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["candidate_pairs"] = static_cast<double>(LayoutProblemProbe::candidate_pairs(p, q));
}
BENCHMARK(BM_LayoutEvaluation)->Arg(20)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

// One evaluation with gradient on a family instance (tools/layout_family): range(0)
// = 0 circ / 1 rect, range(1) = N, fill 0.65, seed 1. Two poses: the known
// packing jittered by 2 mm and 0.02 rad (dense, near contact: what a local
// solve sees late) and a random start (parts piled up: what it sees first).
void family_evaluation(benchmark::State& state, bool dense) {
  const auto shape = state.range(0) == 0 ? layout_family::FamilyShape::circ : layout_family::FamilyShape::rect;
  const auto inst = layout_family::make_family_instance(shape, static_cast<int>(state.range(1)), 0.65, 1);
  const LayoutProblem p(inst.spec);
  Rng rng(2);
  Pose q = p.random_pose(rng);
  if (dense) {
    q = inst.known;
    for (std::size_t i = 0; i < q.size(); ++i) q[i] += uniform(rng, -1, 1) * (i % 3 == 2 ? 0.02 : 0.002);
  }
  // Two poses in turn, the free angles 1e-6 rad apart, as in a local solve
  // (the evaluation keeps the cosine and sine of an unchanged angle).
  Pose q2 = q;
  for (std::size_t i = 0; i < inst.spec.components.size(); ++i)
    if (inst.spec.components[i].rotation == RotationMode::free) q2[3 * i + 2] += 1e-6;
  Pose g;
  bool second = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.evaluate(second ? q2 : q, 100.0, &g));
    second = !second;
  }
  state.SetItemsProcessed(state.iterations() * state.range(1));
  state.counters["candidate_pairs"] = static_cast<double>(LayoutProblemProbe::candidate_pairs(p, q));
  std::size_t circles = 0;
  for (std::size_t i = 0; i < inst.spec.components.size(); ++i) circles += p.world_circles(i, q).size();
  state.counters["circles"] = static_cast<double>(circles);
}
void BM_FamilyEvaluationDense(benchmark::State& state) { family_evaluation(state, true); }
void BM_FamilyEvaluationRandom(benchmark::State& state) { family_evaluation(state, false); }
BENCHMARK(BM_FamilyEvaluationDense)->ArgsProduct({{0, 1}, {10, 40, 160, 320}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FamilyEvaluationRandom)->ArgsProduct({{0, 1}, {10, 40, 160, 320}})->Unit(benchmark::kMicrosecond);

// range(1) = annealing steps: 0 = one local solve + the penalty polish.
void BM_LayoutTimeToFeasible(benchmark::State& state) {
  LayoutSpec spec = random_layout(static_cast<int>(state.range(0)), 1);
  OptimizerSettings given;
  given.iterations = static_cast<int>(state.range(1));
  given.patience = 50;
  const LayoutProblem p(spec);
  const LayoutAlgorithmSettings settings = resolve(given, p);
  LayoutRun run;
  for (auto _ : state) run = optimize_layout_run(p, settings, 1);
  state.counters["feasible"] = run.report.feasible;
  state.counters["deepest_overlap_m"] = run.report.deepest_overlap;
  state.counters["f"] = run.report.objective;
  state.counters["steps"] = run.annealing_steps;
}
BENCHMARK(BM_LayoutTimeToFeasible)
    ->ArgsProduct({{20, 50, 100, 200}, {0, 100}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
