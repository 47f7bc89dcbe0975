// Mass properties of N random boxes: the inner loop of every layout objective.
#include <benchmark/benchmark.h>

#include "satlayout/core/rng.hpp"
#include "satlayout/mass/mass_properties.hpp"

namespace {

std::vector<satlayout::Part> random_parts(int n) {
  satlayout::Rng rng(7);
  std::vector<satlayout::Part> parts(n);
  for (auto& p : parts) {
    p.mass = satlayout::uniform(rng, 1, 30);
    p.shape = satlayout::SolidBox{{satlayout::uniform(rng, 0.1, 0.5), satlayout::uniform(rng, 0.1, 0.5), 0.2}};
    p.position_B = {satlayout::uniform(rng, -1, 1), satlayout::uniform(rng, -1, 1), satlayout::uniform(rng, 0, 2)};
    p.dcm_BP = satlayout::rotation_about_z(satlayout::uniform(rng, 0, 3));
  }
  return parts;
}

void BM_MassProperties(benchmark::State& state) {
  const auto parts = random_parts(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(satlayout::compute_mass_properties(parts));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_MassProperties)->Arg(20)->Arg(200);

}  // namespace

BENCHMARK_MAIN();
