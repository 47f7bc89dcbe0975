// Closed-loop attitude simulation speed (issue 9): the 24 h GEO hold at
// t_s = 0.2 s with gravity gradient and SRP on (target >= 50,000x real time on
// one core), and Monte Carlo of 1 h holds on N threads.
#include "satlayout/attitude/maneuver_reader.hpp"
#include "satlayout/attitude/monte_carlo.hpp"
#include "satlayout/attitude/simulation.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <benchmark/benchmark.h>

#include <string>

using namespace satlayout;
using namespace satlayout::attitude;

namespace {
std::string source(const std::string& rel) { return std::string(SATLAYOUT_SOURCE_DIR) + "/" + rel; }

void BM_Hold24h(benchmark::State& state, const char* config_file) {
  const auto config = thrusters::read_thruster_config_file(source(config_file));
  const auto maneuver = read_maneuver_file(source("examples/maneuvers/hold-24h.yaml"));
  const Plant plant = nominal_plant(config, maneuver);
  SimulationOptions o;
  o.record_timeseries = true;  // as the CLI does
  double simulated = 0;
  for (auto _ : state) {
    const auto r = simulate(config, maneuver, plant, o);
    simulated += r.simulated_time;
    benchmark::DoNotOptimize(r.fuel);
  }
  state.counters["sim_s_per_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Hold24h, reference6, "examples/thrusters/reference-6.yaml")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_Hold24h, geo12, "examples/thrusters/geo-12.yaml")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_MonteCarlo1h(benchmark::State& state) {
  const auto config = thrusters::read_thruster_config_file(source("examples/thrusters/reference-6.yaml"));
  const auto maneuver = read_maneuver_file(source("examples/maneuvers/hold-1h.yaml"));
  MonteCarloOptions o;
  o.cases = static_cast<int>(state.range(0));
  o.threads = static_cast<int>(state.range(1));
  o.seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(run_monte_carlo(config, maneuver, o).fuel.p99);
  state.counters["cases_per_s"] = benchmark::Counter(static_cast<double>(o.cases), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MonteCarlo1h)->Args({1000, 2})->Args({1000, 1})->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
}  // namespace

BENCHMARK_MAIN();
