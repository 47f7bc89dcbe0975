// Control allocation rate, one core: allocations per second for each method
// at n = 6 (study T's reference set), 12 (examples/thrusters/geo-12.yaml)
// and 16 (a random layout on the 2 m cube, seed 16).
// Demand sets, 4096 demands each, cycled:
//   mixed:  random direction, magnitude uniform up to sum_i F_max |a_i| / 3
//           (about half of them outside the attainable set)
//   inside: the same with a third of that reach (nearly all attainable)
#include <benchmark/benchmark.h>

#include "../tests/thrusters/allocation_test_support.hpp"
#include "satlayout/core/rng.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <string>
#include <vector>

namespace {

using namespace satlayout;
using namespace satlayout::thrusters;

// The examples at n = 6 and 12, a random cube layout otherwise: the same
// generators the allocation tests use.
testing::AllocationCase make_case(int n) {
  if (n == 6) return testing::example_case("reference-6.yaml");
  if (n == 12) return testing::example_case("geo-12.yaml");
  Rng rng(static_cast<std::uint64_t>(n));
  return testing::random_case(rng, n);
}

std::vector<Eigen::Vector3d> demands(const testing::AllocationCase& c, double reach) {
  Rng rng(99);
  std::vector<Eigen::Vector3d> out(4096);
  for (auto& m : out) m = testing::random_demand(rng, c, reach);
  return out;
}

void run(benchmark::State& state, AllocationMethod method, LpSolver solver, double reach) {
  const testing::AllocationCase c = make_case(static_cast<int>(state.range(0)));
  AllocatorOptions opt;
  opt.lp_solver = solver;
  const auto alloc = make_allocator(method, c.A, c.f_max, opt);
  const auto m = demands(c, reach);
  AllocationResult r;
  std::size_t k = 0;
  int exact = 0;
  for (auto _ : state) {
    alloc->allocate(m[k], r);
    exact += r.status == AllocationStatus::exact;
    benchmark::DoNotOptimize(r);
    k = (k + 1) % m.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["exact_fraction"] = static_cast<double>(exact) / static_cast<double>(state.iterations());
}

void BM_Pinv_Mixed(benchmark::State& s) { run(s, AllocationMethod::pinv, LpSolver::fast, 1.0); }
void BM_Redistributed_Mixed(benchmark::State& s) { run(s, AllocationMethod::redistributed, LpSolver::fast, 1.0); }
void BM_Redistributed_Inside(benchmark::State& s) { run(s, AllocationMethod::redistributed, LpSolver::fast, 1.0 / 3); }
void BM_LpFast_Mixed(benchmark::State& s) { run(s, AllocationMethod::lp, LpSolver::fast, 1.0); }
void BM_LpFast_Inside(benchmark::State& s) { run(s, AllocationMethod::lp, LpSolver::fast, 1.0 / 3); }
void BM_LpClp_Mixed(benchmark::State& s) { run(s, AllocationMethod::lp, LpSolver::clp, 1.0); }

BENCHMARK(BM_Pinv_Mixed)->Arg(6)->Arg(12)->Arg(16);
BENCHMARK(BM_Redistributed_Mixed)->Arg(6)->Arg(12)->Arg(16);
BENCHMARK(BM_Redistributed_Inside)->Arg(6)->Arg(12)->Arg(16);
BENCHMARK(BM_LpFast_Mixed)->Arg(6)->Arg(12)->Arg(16);
BENCHMARK(BM_LpFast_Inside)->Arg(6)->Arg(12)->Arg(16);
BENCHMARK(BM_LpClp_Mixed)->Arg(6)->Arg(12)->Arg(16);

}  // namespace

BENCHMARK_MAIN();
