#pragma once
// The bus design run (issue 10): configuration design -> primary layout
// (MILP or PSO) -> detail layout of all floors together (K independent runs
// of optimize/layout_optimizer, run k with seed + k) -> if no run is exactly
// feasible, tighten γ of the floors whose parts broke a constraint by
// gamma_step (not below γ0) and repeat, at most `retries` times -> the two
// conditions, stability table and modal estimate of the best run.

#include "satlayout/bus/bus_conditions.hpp"
#include "satlayout/bus/bus_layout.hpp"
#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/bus/configuration_design.hpp"
#include "satlayout/bus/floor_assignment.hpp"
#include "satlayout/optimize/layout_optimizer.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace satlayout::bus {

struct DesignAttempt {
  std::vector<double> gamma;        // per floor
  Assignment assignment;
  int feasible_runs = 0;
  std::vector<int> tightened;       // 1-based floors whose γ dropped after this attempt
};

struct BusDesign {
  BusConfiguration config;
  std::vector<DesignAttempt> attempts;
  AssignmentProblem problem;  // of the last attempt (its γ)
  Assignment assignment;   // of the last attempt
  Assignment alternative;  // the other method on the same γ (MILP vs PSO comparison)
  layout::LayoutSpec layout;
  layout::LayoutAlgorithmSettings layout_settings;  // what its runs used (the "auto" ones resolved)
  std::vector<layout::LayoutRun> runs;  // of the last attempt
  layout::RunStatistics statistics;
  Conditions conditions;                // of the best run
  bool feasible = false;
  std::string stop_reason;  // why the loop ended
  double primary_seconds = 0;      //!< [s] wall time of the assignment solves of every attempt (timing.json only)
  double alternative_seconds = 0;  //!< [s] wall time of the other method's solve
  double detail_seconds = 0;   //!< [s] wall time of all detail-layout runs
  const layout::LayoutRun& best() const { return runs[statistics.best_run]; }
};

struct BusDesignOptions {
  std::uint64_t seed = 1;
  int runs = 1;
  // attempt (0-based), run (0-based), annealing step, best merit -> false stops the run early.
  std::function<bool(int, int, int, double)> progress;
};

BusDesign design_bus(const BusSpec& spec, const BusDesignOptions& options);

// The primary layout with the spec's method.
Assignment solve_assignment(const BusSpec& spec, const AssignmentProblem& problem, std::uint64_t seed,
                            bool other_method = false);

}  // namespace satlayout::bus
