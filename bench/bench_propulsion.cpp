// Lifetime propellant budget and force-and-torque allocation, one core.
//  - LifetimeBudget: one evaluate() of a 12-thruster configuration for the
//    15-year mission of examples/propulsion/geo-comsat-15y.yaml (burn table
//    at 5 fill samples, the sizing's flights, the tanks), record off: what the
//    thruster optimiser's `lifetime` objective will call per candidate.
//    Target: <= 1 ms. geo-12-sk keeps station; geo-12 cannot burn north or
//    south, so its evaluation stops at the first north-south burn.
//  - BudgetFlight: one flight of the mission with a fixed load.
//  - BurnTable: the allocation and firing of 4 directions x 5 fill samples.
//  - ForceTorque*: one 6-row allocation (random demand) on the fast simplex / Clp.
// `bench_propulsion --table` prints the budget of both example missions
// flown by geo-12-sk instead (the numbers of docs/propulsion.md).
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "satlayout/core/rng.hpp"
#include "satlayout/propulsion/mission_profile_reader.hpp"
#include "satlayout/propulsion/propellant_budget.hpp"
#include "satlayout/thrusters/force_torque_allocation.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace satlayout;
using namespace satlayout::propulsion;

std::string source(const std::string& rel) { return std::string(SATLAYOUT_SOURCE_DIR) + "/examples/" + rel; }

const PropellantBudget& mission() {
  static const PropellantBudget budget(read_mission_profile_file(source("propulsion/geo-comsat-15y.yaml")));
  return budget;
}

void BM_LifetimeBudget(benchmark::State& state, const char* config_file) {
  const auto config = thrusters::read_thruster_config_file(source(config_file));
  const PropellantBudget& budget = mission();
  const ComAtFill com = budget.com_path(config);
  LifetimeBudget out;
  for (auto _ : state) {
    budget.evaluate(config, com, out, {false});
    // Not DoNotOptimize(out.loaded_propellant): Debian's libbenchmark 1.7
    // "+m,r" constraint corrupts a double lvalue with GCC 12.
    benchmark::ClobberMemory();
  }
  state.counters["loaded_kg"] = out.loaded_propellant;
  state.counters["flights"] = out.iterations;
  state.counters["ok"] = out.status == BudgetStatus::ok;
}
BENCHMARK_CAPTURE(BM_LifetimeBudget, geo_12_sk, "thrusters/geo-12-sk.yaml")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LifetimeBudget, geo_12, "thrusters/geo-12.yaml")->Unit(benchmark::kMicrosecond);

void BM_BudgetFlight(benchmark::State& state) {
  const auto config = thrusters::read_thruster_config_file(source("thrusters/geo-12-sk.yaml"));
  const PropellantBudget& budget = mission();
  LifetimeBudget out;
  budget.evaluate(config, out, {false});
  const double P = out.loaded_propellant;
  for (auto _ : state) benchmark::DoNotOptimize(budget.fly(P, out, false));
  state.counters["burns"] = static_cast<double>(budget.plan().events.size());
}
BENCHMARK(BM_BudgetFlight)->Unit(benchmark::kMicrosecond);

void BM_BurnTable(benchmark::State& state) {
  const auto config = thrusters::read_thruster_config_file(source("thrusters/geo-12-sk.yaml"));
  const ComAtFill com = mission().com_path(config);
  BurnTableOptions opt;
  opt.max_parasitic_ratio = 0.1;
  LifetimeBudget out;  // the table lives in the budget in the real use
  for (auto _ : state) {
    out.burns.build(config, com, opt, {true, true, true, true});
    benchmark::DoNotOptimize(out.burns.pattern(BurnDirection::north, 0).along);
  }
}
BENCHMARK(BM_BurnTable)->Unit(benchmark::kMicrosecond);

void BM_ForceTorque(benchmark::State& state, thrusters::LpSolver solver) {
  const auto config = thrusters::read_thruster_config_file(source("thrusters/geo-12-sk.yaml"));
  thrusters::AllocatorOptions opt;
  opt.lp_solver = solver;
  thrusters::ForceTorqueAllocator alloc(config, config.com_B.back(), opt);
  Rng rng(7);
  std::vector<thrusters::ForceTorqueDemand> demands(1024);
  for (auto& d : demands) {
    d.force = Eigen::Vector3d(uniform(rng, -15, 15), uniform(rng, -15, 15), uniform(rng, 0, 30));
    d.torque = Eigen::Vector3d(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
    d.max_parasitic_ratio = 0.1;
  }
  thrusters::ForceTorqueResult r;
  std::size_t k = 0;
  int exact = 0;
  for (auto _ : state) {
    alloc.allocate(demands[k], r);
    exact += r.status == thrusters::AllocationStatus::exact;
    k = (k + 1) % demands.size();
  }
  state.counters["exact_fraction"] = static_cast<double>(exact) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(BM_ForceTorque, fast, thrusters::LpSolver::fast)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ForceTorque, clp, thrusters::LpSolver::clp)->Unit(benchmark::kMicrosecond);

void print_budget(const std::string& mission_file, const std::string& config_file) {
  const PropellantBudget budget(read_mission_profile_file(source(mission_file)));
  const auto config = thrusters::read_thruster_config_file(source(config_file));
  LifetimeBudget out;
  budget.evaluate(config, out);
  fmt::print("{} flown by {}: {}\n", mission_file, config_file, enum_name(out.status));
  fmt::print("  NS cycle {:.2f} d, EW cycle {:.2f} d, lambda'' {:.3e} deg/day^2, e_max {:.3e}, NS rate max {:.4f} deg/yr\n",
             budget.plan().north_south_cycle / 86400, budget.plan().east_west_cycle / 86400,
             budget.plan().longitude_acceleration * 86400 * 86400 * 180 / 3.141592653589793, budget.plan().eccentricity_max,
             budget.plan().max_inclination_rate * 365.25 * 86400 * 180 / 3.141592653589793);
  fmt::print("  {:<13} {:>10} {:>7} {:>10} {:>7} {:>11} {:>10} {:>6}\n", "line", "dV [m/s]", "margin", "flown", "burns",
             "burn [h]", "prop [kg]", "eta");
  for (int c = 0; c < kBudgetCategories; ++c) {
    const auto& l = out.lines[c];
    fmt::print("  {:<13} {:>10.3f} {:>7.3f} {:>10.3f} {:>7d} {:>11.3f} {:>10.3f} {:>6.3f}\n",
               enum_name(static_cast<BudgetCategory>(c)), l.delta_v, l.margin, l.delta_v_flown, l.burns,
               l.burn_time / 3600, l.propellant, l.efficiency());
  }
  fmt::print("  unloading momentum {:.1f} N*m*s; usable {:.2f} kg, loaded {:.2f} kg, launch {:.2f} kg, EOL {:.2f} kg, "
             "{} flights\n",
             out.lines[static_cast<int>(BudgetCategory::unloading)].momentum, out.usable_propellant, out.loaded_propellant,
             out.launch_mass, out.end_of_life_mass, out.iterations);
  fmt::print("  tanks: oxidiser {:.2f} kg, {:.1f} L; fuel {:.2f} kg, {:.1f} L (each tank {:.1f} L, {:.1f} L)\n",
             out.tanks.oxidiser_mass, out.tanks.oxidiser_volume * 1e3, out.tanks.fuel_mass, out.tanks.fuel_volume * 1e3,
             out.tanks.oxidiser_tank_volume * 1e3, out.tanks.fuel_tank_volume * 1e3);
  for (const auto d : kAllBurnDirections) {
    if (!out.burns.has(d)) continue;
    for (const int s : {out.burns.samples() - 1, 0}) {
      const auto& p = out.burns.pattern(d, s);
      fmt::print("  burn {:<5} fill {:.2f}: {} along {:.3f} N, eta commanded {:.4f} fired {:.4f}, c_eff {:.1f} m/s, "
                 "{} fired, torque left {:.2e} N*m, parasitic {:.3f} N\n",
                 enum_name(d), p.fill, enum_name(p.status), p.along, p.commanded_efficiency,
                 p.fired_efficiency, p.exhaust_velocity, p.thrusters_fired, p.fired_torque_B.norm(),
                 p.parasitic_force_B.norm());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--table") == 0) {
    print_budget("propulsion/geo-comsat-15y.yaml", "thrusters/geo-12-sk.yaml");
    print_budget("propulsion/geo-60w-12y.yaml", "thrusters/geo-12-sk.yaml");
    print_budget("propulsion/geo-comsat-15y.yaml", "thrusters/geo-12.yaml");
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
