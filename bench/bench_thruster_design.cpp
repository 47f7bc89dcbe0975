// Thruster design speed (issue 8): one fitness evaluation, and one whole
// `optimize` run of 12 thrusters, population 50 x 400 generations, 14
// demands, study objective, DE and GA, one thread; each under the shipped
// file's minimum-on-time policy (reallocate: a dropped pulse re-allocated,
// issue 35) and under drop. Results in docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <ctime>
#include <string>

#include "satlayout/optimize/thruster_optimizer.hpp"
#include "satlayout/optimize/thruster_study.hpp"
#include "satlayout/thruster_design/design_reader.hpp"

using namespace satlayout;

namespace {
// study-t.yaml with 12 thrusters; policy 0 = the file's (reallocate), 1 = drop.
thruster_design::DesignSpec spec_12(std::int64_t policy) {
  auto spec = thruster_design::read_design_spec_file(std::string(SATLAYOUT_SOURCE_DIR) +
                                                     "/examples/thrusters/study-t.yaml");
  if (policy == 1) spec.min_on_time = thrusters::MinOnTimePolicy::drop;
  return optimize::spec_for_count(spec, 12);
}

std::string policy_label(const thruster_design::DesignSpec& spec) {
  return std::string(enum_name(spec.min_on_time));
}

double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
}  // namespace

static void BM_StudyFitness12(benchmark::State& state) {
  const thruster_design::ThrusterDesignProblem problem(spec_12(state.range(0)));
  state.SetLabel(policy_label(problem.spec()));
  std::vector<double> x(static_cast<std::size_t>(problem.encoding().dimension()), 0.3);
  for (int g : problem.encoding().face_genes()) x[static_cast<std::size_t>(g)] = 0.5 + g % 6;
  for (auto _ : state) benchmark::DoNotOptimize(problem.fitness(x));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StudyFitness12)->Arg(0)->Arg(1);

static void BM_OptimizeStudy12Pop50Gen400(benchmark::State& state) {
  const thruster_design::ThrusterDesignProblem problem(spec_12(state.range(1)));
  optimize::ThrusterOptimizerOptions o = optimize::optimizer_options_from(problem.spec());
  o.algorithm = state.range(0) == 0 ? "de" : "ga";
  state.SetLabel(o.algorithm + ", " + policy_label(problem.spec()));
  o.threads = 1;
  o.population = 50;
  o.generations = 400;
  o.polish = false;  // the budget: 50 x 400 evaluations, no polish
  long long evaluations = 0;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = cpu_now();
    const auto run = optimize::optimize_thrusters(problem, o);
    cpu += cpu_now() - c0;
    evaluations += run.evaluations;
    benchmark::DoNotOptimize(run.best_x.data());
  }
  state.counters["evaluations"] = static_cast<double>(evaluations) / static_cast<double>(state.iterations());
  state.counters["evaluations_per_cpu_s"] = static_cast<double>(evaluations) / cpu;
  state.counters["cpu_s_per_run"] = cpu / static_cast<double>(state.iterations());
}
BENCHMARK(BM_OptimizeStudy12Pop50Gen400)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

BENCHMARK_MAIN();
