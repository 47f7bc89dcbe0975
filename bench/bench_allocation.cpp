// Control allocation rate, one core: allocations per second for each method
// at n = 6 (study T's reference set), 12 (examples/thrusters/geo-12.yaml)
// and 16 (a random layout on the 2 m cube, seed 16).
// Demand sets, 4096 demands each, cycled:
//   mixed:  random direction, magnitude uniform up to sum_i F_max |a_i| / 3
//           (about half of them outside the attainable set)
//   inside: the same with a third of that reach (nearly all attainable)
#include <benchmark/benchmark.h>

#include "satlayout/core/rng.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <string>
#include <vector>

namespace {

using namespace satlayout;
using namespace satlayout::thrusters;

struct Case {
  Eigen::Matrix3Xd A;
  Eigen::VectorXd f_max;
};

Eigen::Vector3d random_unit(Rng& rng) {
  for (;;) {
    const Eigen::Vector3d v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    if (v.norm() > 0.1 && v.norm() <= 1) return v.normalized();
  }
}

Case make_case(int n) {
  if (n == 6 || n == 12) {
    const auto c = read_thruster_config_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/" +
                                             (n == 6 ? "reference-6.yaml" : "geo-12.yaml"));
    return {torque_matrix(c, c.com_B.front()), max_thrusts(c)};
  }
  Rng rng(static_cast<std::uint64_t>(n));
  Case c{Eigen::Matrix3Xd(3, n), Eigen::VectorXd::Constant(n, 10.0)};
  for (int i = 0; i < n; ++i) {
    const int axis = static_cast<int>(uniform_index(rng, 3));
    const double side = uniform01(rng) < 0.5 ? -1.0 : 1.0;
    Eigen::Vector3d r(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    r[axis] = side;
    Eigen::Vector3d d = random_unit(rng);
    if (d[axis] * side > 0) d[axis] = -d[axis];
    c.A.col(i) = r.cross(d);
  }
  return c;
}

std::vector<Eigen::Vector3d> demands(const Case& c, double reach) {
  Rng rng(99);
  double s = 0;
  for (Eigen::Index i = 0; i < c.A.cols(); ++i) s += c.f_max[i] * c.A.col(i).norm();
  std::vector<Eigen::Vector3d> out(4096);
  for (auto& m : out) m = random_unit(rng) * uniform(rng, 0, reach * s / 3);
  return out;
}

void run(benchmark::State& state, AllocationMethod method, LpSolver solver, double reach) {
  const Case c = make_case(static_cast<int>(state.range(0)));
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
