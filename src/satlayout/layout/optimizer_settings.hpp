#pragma once
// The settings of the algorithm that solves a layout problem: the
// `optimizer:` block of a layout file without its two entries that belong to
// the problem (circle_accuracy and tolerance are LayoutSpec's: docs/layout.md,
// "Problem and algorithm"). Plain data, in two forms that share one field
// list:
//
//   OptimizerSettings        as written in a file or set in code: a field
//                            that may be `auto` is a std::optional, empty
//                            for auto;
//   LayoutAlgorithmSettings  resolved for one problem, every field a value
//                            (optimize/layout_algorithm_settings.hpp, where
//                            resolve() makes the auto choices).
//
// The readers (layout and bus) fill the first and check it with validate();
// the layout problem sees neither form; the driver (optimize/layout_optimizer)
// runs on the second.

#include "satlayout/core/enum_names.hpp"

#include <cstdint>
#include <optional>

namespace satlayout::layout {

// The L-BFGS of the local solves (docs/layout.md, "The local solver"):
// NLopt's bounded LD_LBFGS, or LBFGSpp's unbounded one (cheaper an
// evaluation, the outlines held by the domain term only).
enum class LocalSolver { nlopt, lbfgspp };
// Its names in files and results (core/enum_names); a file may also say `auto`.
inline constexpr EnumNames<LocalSolver, 2> kLocalSolverNames{
    "local solver", {{{LocalSolver::nlopt, "nlopt"}, {LocalSolver::lbfgspp, "lbfgspp"}}}};
constexpr const auto& enum_names(LocalSolver) { return kLocalSolverNames; }

// A field's type in the given form (empty: auto) and in the resolved form.
template <class T>
using MaybeAuto = std::optional<T>;
template <class T>
using Resolved = T;

// The fields that are never auto: the same in both forms.
struct OptimizerFixedSettings {
  std::uint64_t seed = 1;       // run k of a set uses seed + k
  double penalty_start = 10;    // r_0 of eq. 21 (constraints normalised, see docs/layout.md)
  double penalty_growth = 10;   // c of eq. 21
  double penalty_max = 1e12;
  int iterations = 3000;        // annealing steps (each a move + a local solve)
  // Tuning of the driver (optimize/layout_optimizer.cpp, docs/layout.md):
  double anneal_penalty_span = 1e4;   // r during annealing stays <= penalty_start * this
  int polish_rounds = 60;             // most r-growth rounds of the polish
  int polish_evaluation_factor = 20;  // L-BFGS evaluations per polish round = this * local_evaluations
  double polish_margin = 0.1;         // non-geometric margin in the polish = this * tolerance / L_ref
  double polish_overlap = 0.5;        // polish ends when circle overlap <= this * tolerance
  // Annealing moves: this share of them swaps two parts of similar
  // footprint (areas within similar_area of the larger) or turns a box by
  // 90 deg; the rest relocate, swap or jitter (LayoutProblem::random_move).
  double dense_move_share = 0.25;
  double similar_area = 0.2;
  // Feasibility repair after a polish that ended violated: annealing on the
  // constraints alone (objective off), at most repair_iterations steps;
  // a chain that found nothing better in repair_patience steps restarts from
  // the best layout with repair_relocations random moves. 0 turns it off.
  int repair_iterations = 2000;
  int repair_patience = 100;
  int repair_relocations = 3;
  // A polish that ends violated is repeated on a circle cover this many
  // times finer (circle_accuracy / refine_circles) before any repair: the
  // coarse cover's bulge is room a dense layout may need. 1 turns it off.
  int refine_circles = 4;
  // Budgets of a run's annealing (docs/layout.md); 0 turns one off. The
  // polish after it always runs. A time limit makes a run depend on the
  // machine's speed: only the other budgets keep runs reproducible.
  double time_limit = 0;          //!< [s] wall time since the run started
  long long max_evaluations = 0;  // L-BFGS evaluations of the run
  double refine_cooling = 0.3;    // the refine stage's start temperature, a share of the stalled one
  double swap_similar_area = 0.5; // the swap descent's "similar footprint" (a share of the larger area)
};

// All fields: the fixed ones and those that may be auto (Auto<T>).
template <template <class> class Auto>
struct OptimizerSettingsOf : OptimizerFixedSettings {
  Auto<int> runs{};               // independent runs, seeds seed .. seed + runs - 1
  Auto<int> patience{};           // stop after this many steps without a better layout
  Auto<int> local_evaluations{};  // L-BFGS evaluations per annealing step
  // The annealing stops growing r once the best violates by <= this (normalised).
  Auto<double> anneal_violation_target{};
  // Each annealing move is the best of this many drawn moves by the merit
  // before any local solve (one evaluation each, no gradient): a relocation
  // lands in a hole rather than on a neighbour. 1 turns it off.
  Auto<int> screen_moves{};
  // Moves settled at once per annealing round (speculative parallel
  // annealing, optimize/annealing.hpp): on two cores two candidates cost
  // about the wall time of one. Results depend on it, never on the threads.
  Auto<int> candidates{};
  // Annealing chains of a run, from starts of their own, side by side on
  // the run's candidates; the refine stage, the swap descent and the polish
  // go on from the best one.
  Auto<int> chains{};
  Auto<LocalSolver> local_solver{};
  // A budget too: stop when the best merit, at a feasible-looking layout,
  // has not fallen by stall_tolerance (a share) over stall_window steps
  // (window 0: off; the choice in docs/layout.md, the measurements in
  // docs/benchmarks.md).
  Auto<int> stall_window{};
  Auto<double> stall_tolerance{};
  // Refine stage: when the annealing stalls (or runs out of patience) it
  // goes on from the best layout, refine_cooling times colder, with
  // unscreened moves and refine_evaluations L-BFGS evaluations a step, until
  // it stalls again or has spent refine_work / (movable parts) L-BFGS
  // evaluations (an evaluation costs about in proportion to the parts, so
  // refine_work bounds the stage's time). Short screened solves find the
  // region fast; the long ones rank its layouts truly (docs/layout.md).
  // refine_evaluations 0 turns it off.
  Auto<int> refine_evaluations{};
  Auto<double> refine_work{};  // L-BFGS evaluations x movable parts
  // Swap descent after the annealing (not after a stop the caller or a
  // budget asked for): exchanges of two parts of similar footprint (areas
  // within swap_similar_area of the larger) that lower the objective, tried
  // in the order of that gain and settled with refine_evaluations L-BFGS
  // evaluations (local_evaluations when the refine stage is off); the first
  // that lowers the merit is taken, a failed one is not tried again; at
  // most swap_tries exchanges examined. 0 turns it off.
  Auto<int> swap_tries{};
  // Double exchanges in the swap descent: two exchanges at once whose CoM
  // ends at most swap_doubles CoM-box tolerances (the smaller of x, y)
  // outside the box, tried once no single one is left. 0 turns them off
  // (docs/layout.md, "Double exchanges").
  Auto<double> swap_doubles{};
  // Early rejection in the annealing and its refine stage: each step's
  // Metropolis number is drawn before its local solve, and the solve gives
  // up (the step is rejected) once its merit is still above the bound
  // that number sets by more than reject_early times its descent over the
  // last tenth of its evaluations, carried over the tenths left (from the
  // fourth tenth on; optimize/lbfgs.hpp). 0 turns it off.
  Auto<double> reject_early{};
};

// As written: empty optionals are `auto`.
using OptimizerSettings = OptimizerSettingsOf<MaybeAuto>;

// Every field in range, an auto one (empty) passing: one InputError with
// an issue for each broken rule ("optimizer.<field>", the value, the rule).
// The readers call it at the source; the driver calls the resolved form's.
void validate(const OptimizerSettingsOf<MaybeAuto>& settings);
void validate(const OptimizerSettingsOf<Resolved>& settings);

}  // namespace satlayout::layout
