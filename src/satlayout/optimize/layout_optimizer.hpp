#pragma once
// The detail-layout driver: one run is simulated annealing over local minima
// (optimize/annealing) whose local search is L-BFGS (optimize/lbfgs) on the
// penalised function of LayoutProblem, then a polish that grows the penalty
// weight (eq. 21, r <- c r while violated) until the circles overlap by less
// than half the geometric tolerance, then the exact verification. Runs are
// independent and reproducible: run k uses seed + k. The stages of a run
// are functions of their own (optimize/internal/layout_run_stages.hpp).

#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/layout/layout_verifier.hpp"
#include "satlayout/optimize/layout_algorithm_settings.hpp"

#include "satlayout/core/enum_names.hpp"

#include <cstdint>
#include <functional>
#include <vector>

namespace satlayout::layout {

// Why the annealing (its last stage: the chains, or the refine stage after
// them) ended. The last three are stops the caller or a budget asked for;
// they also cut the swap descent short.
enum class StopReason {
  iterations,        // every step of settings.iterations taken
  patience,          // settings.patience steps without a better layout
  stall,             // the stall window (settings.stall_window, stall_tolerance)
  refine_work,       // the refine stage spent settings.refine_work
  evaluation_limit,  // settings.max_evaluations
  time_limit,        // settings.time_limit (the only machine-dependent one)
  stopped,           // the caller's progress returned false
};
// Their names in result.json ("stop"; core/enum_names).
inline constexpr EnumNames<StopReason, 7> kStopReasonNames{"stop reason",
                                                           {{{StopReason::iterations, "iterations"},
                                                             {StopReason::patience, "patience"},
                                                             {StopReason::stall, "stall"},
                                                             {StopReason::refine_work, "refine_work"},
                                                             {StopReason::evaluation_limit, "evaluation_limit"},
                                                             {StopReason::time_limit, "time_limit"},
                                                             {StopReason::stopped, "stopped"}}}};
constexpr const auto& enum_names(StopReason) { return kStopReasonNames; }
// A stop the caller or a budget asked for (not the annealing's own end).
bool asked_for(StopReason reason);

// One annealing chain of a run (settings.chains) at its end.
struct ChainSummary {
  int steps = 0;        // its annealing steps (before any refine stage)
  double penalty = 0;   // its weight r at the end
  double merit = 0;     // its best layout's merit at the highest weight of the run's chains
};

struct LayoutRun {
  std::uint64_t seed = 0;
  Pose pose;
  VerificationReport report;  // exact
  Evaluation circles;         // the penalised circle model at the end
  double seconds = 0;         //!< [s] wall time of the run
  double cpu_seconds = 0;     //!< [s] processor time of the run (its thread + its settles on other threads)
  int annealing_steps = 0;
  int dropped_candidates = 0;  // annealing candidates settled but dropped (an earlier one of their round won)
  int refine_steps = 0;       // of annealing_steps, those of the refine stage
  int given_up_steps = 0;     // of annealing_steps, those rejected early (their solve gave up)
  int swap_tries = 0;         // exchanges the swap descent examined
  int swaps = 0;              // of them, taken
  int double_swaps = 0;       // of those, two exchanges at once (settings.swap_doubles)
  int given_up_swaps = 0;     // of swap_tries, those rejected early (their solve gave up)
  int repair_steps = 0;       // steps of the feasibility repair (0: the polish was feasible)
  int widened_polishes = 0;   // polishes with a wider margin after the exact check failed (0: none needed or none passed)
  int local_evaluations = 0;  // function evaluations of all L-BFGS calls
  double final_penalty = 0;   // r at the end
  std::vector<ChainSummary> chains;  // settings.chains of them
  int best_chain = 0;                // the one (the lowest merit, the first of equals) the stages after go on from
  StopReason stop_reason = StopReason::iterations;
};

// step, best merit -> false to stop the annealing early.
using RunProgress = std::function<bool(int step, double best_merit)>;

// One run on `problem` with `settings` (resolved for it: resolve(given,
// problem_facts(problem)); validated here).
LayoutRun optimize_layout_run(const LayoutProblem& problem, const LayoutAlgorithmSettings& settings, std::uint64_t seed,
                              const RunProgress& progress = {});

struct RunStatistics {
  int runs = 0;
  int feasible = 0;
  double success_rate = 0;
  double best_objective = 0;     //!< [kg*m^2] over the feasible runs (NaN if none)
  double median_objective = 0;   //!< [kg*m^2] over the feasible runs (NaN if none)
  double median_seconds = 0;
  double median_cpu_seconds = 0;
  double mean_seconds = 0;
  double min_seconds = 0;
  double max_seconds = 0;
  std::size_t best_run = 0;      // feasible first, then the lowest objective
};

RunStatistics run_statistics(const std::vector<LayoutRun>& runs);

}  // namespace satlayout::layout
