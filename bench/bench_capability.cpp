// Thruster capability (SPEC §2.4) at n = 6, 12, 16: these run inside the
// configuration optimiser's objective, once per candidate and CoM (and once
// more per failed thruster for single-failure tolerance).
#include <benchmark/benchmark.h>

#include "satlayout/core/rng.hpp"
#include "satlayout/thrusters/capability.hpp"

namespace {

using namespace satlayout;

// A random positively spanning torque matrix (arms up to ~1.7 m, 10 N).
struct Config {
  Eigen::Matrix3Xd A;
  Eigen::VectorXd f_max;
};

Config random_config(int n) {
  Rng rng(2026);
  Config c;
  c.f_max = Eigen::VectorXd::Constant(n, 10.0);
  do {
    c.A.resize(3, n);
    for (int j = 0; j < n; ++j)
      for (int r = 0; r < 3; ++r) c.A(r, j) = uniform(rng, -1.5, 1.5);
  } while (!thrusters::positively_spans(c.A, c.f_max));
  return c;
}

void BM_PositivelySpans(benchmark::State& state) {
  const Config c = random_config(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(thrusters::positively_spans(c.A, c.f_max));
}
void BM_CapabilityRadius(benchmark::State& state) {
  const Config c = random_config(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(thrusters::capability_radius(c.A, c.f_max));
}
void BM_AmsVolume(benchmark::State& state) {
  const Config c = random_config(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(thrusters::ams_volume(c.A, c.f_max));
}
void BM_MaxTorqueAlong(benchmark::State& state) {
  const Config c = random_config(static_cast<int>(state.range(0)));
  const Eigen::Vector3d u(0.3, -0.5, 0.8);
  for (auto _ : state) benchmark::DoNotOptimize(thrusters::max_torque_along(c.A, c.f_max, u));
}
BENCHMARK(BM_PositivelySpans)->Arg(6)->Arg(12)->Arg(16);
BENCHMARK(BM_CapabilityRadius)->Arg(6)->Arg(12)->Arg(16);
BENCHMARK(BM_AmsVolume)->Arg(6)->Arg(12)->Arg(16);
BENCHMARK(BM_MaxTorqueAlong)->Arg(6)->Arg(12)->Arg(16);

}  // namespace

BENCHMARK_MAIN();
