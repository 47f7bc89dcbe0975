#pragma once
// The settings the layout driver (optimize/layout_optimizer) runs with: the
// fields of the `optimizer:` block (layout/optimizer_settings.hpp) with every
// `auto` one chosen for the problem at hand, the rules of that choice
// (resolve) and their description (describe_default, which the CLI help and
// docs/layout.md quote). The problem does not know these settings: the
// driver is handed them beside it, as an algorithm is handed its problem.

#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/layout/optimizer_settings.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace satlayout::layout {

// Resolved: every field a value (validate() of layout/optimizer_settings.hpp).
using LayoutAlgorithmSettings = OptimizerSettingsOf<Resolved>;

// What the auto choices depend on.
struct ProblemFacts {
  std::size_t movable_parts = 0;  // parts whose position or angle is free
  bool weighs_products = true;    // the objective has a weight on the products
};
ProblemFacts problem_facts(const LayoutProblem& problem);

// The given settings with each auto field chosen by the facts (docs/layout.md,
// "Defaults by size"; measurements in docs/benchmarks.md); given fields are
// kept. "Many parts" is kManyParts movable parts or more, or a products
// objective at any size (the small sizes' choices were made on the round
// plate, a moments objective; on the decks below 20 parts they left a gap of
// 19-37 % to the 10x budget).
//  - local_evaluations 100, screen_moves 8 and local_solver lbfgspp for many
//    parts; 400, 1 (unscreened) and nlopt below.
//  - stall_window max(100, movable parts): every part gets about one move in
//    a window. A products objective below kManyParts: at least
//    kSmallProductsStallWork / movable parts (its steps are cheap and its
//    chains stall in a draw; decks N = 10 over five seeds and N = 15 over
//    two: gap to the best 10x budget 4.6 -> 2.9 % and 4.8 -> 3.8 %); from
//    kRefineFullParts to below kLongDescentParts: at least
//    kMidProductsStallWindow.
//  - patience kPatience; a products objective below kManyParts: the stall
//    window + kSmallProductsPatienceMargin, at least kPatience, so that the
//    chain is not out of patience before its window ends.
//  - refine_evaluations 400 (the long solves the screened moves left out)
//    for many parts, else 0 (no stage). refine_work kRefineWork / movable
//    parts from kRefineFullParts on (7.5e5 at 40 parts: a smaller share of a
//    larger problem's time, where the swap descent gains more for the same
//    work), kRefineWork x kRefineFullParts / movable parts² below (3e6 at 20
//    parts, where the stage comes nearest the 10x budget and a run has time
//    to spare), kMidProductsRefineFactor times kRefineWork / parts from
//    kRefineFullParts to below kLongDescentParts on a products objective.
//  - anneal_violation_target kLooseViolationTarget for the moments alone
//    with many parts (a compact packing is found better by a chain whose
//    weight lets parts pass each other by a centimetre; the polish takes the
//    overlaps out), else kViolationTarget (a products objective decided on
//    the CoM box's edge or at its zero optimum is not).
//  - stall_tolerance kStallTolerance; from kLongDescentParts on, movable
//    parts x kStallTolerancePerPart (0.01 at 80 parts), x
//    kLooseStallTolerancePerPart at the loose violation target (set or auto):
//    there the run hands over sooner to a longer swap descent, which gains
//    more for the work.
//  - swap_tries kSwapWork / movable parts for many parts (an exchange's
//    long solve costs about in proportion to the parts: 240 at 20 parts, 60
//    at 79), else 0; from kLongDescentParts on kLongDescentTries x movable
//    parts, kLooseDescentWork / movable parts at the loose target (960 at 80
//    parts, 480 at 160).
//  - reject_early kRejectEarly from kRejectEarlyParts on, else 0 (at 20 and
//    40 parts it cost objective; at 160 it takes a round plate run within
//    its 10 s).
//  - swap_doubles kSwapDoubles for many parts below kRefineFullParts on a
//    products objective (single exchanges move the CoM out of its box,
//    where a products objective is decided), else 0 (on the round plate they
//    cost up to 1.3 s a run at 30 parts; from 40 parts a first measurement
//    found little for about 0.5 s more a run: docs/layout.md, "Double
//    exchanges").
//  - runs kSmallProblemRuns for the moments alone from kManyParts to below
//    kRefineFullParts (one chain's outcome is a draw from a wide spread and a
//    run is short: the best of two chains, one a core, is worth more than
//    one chain's speculative candidates), else 1.
//  - candidates 1 for several runs in that range (the runs fill the cores),
//    else 2.
//  - chains with one run: kProductsChains on a products objective below
//    kRefineFullParts with many parts and from kRefineFullParts to below
//    kLongDescentParts (the annealing is the short part of such a run, the
//    arrangement is the best of two draws), kSmallMomentsChains for the
//    moments alone below kManyParts (round plate N = 10-19: gap to the best
//    10x budget 1.6-5.2 % with one chain, 0.6-0.9 % with three), else 1.
LayoutAlgorithmSettings resolve(const OptimizerSettings& settings, const ProblemFacts& facts);
// For `problem`: resolve(settings, problem_facts(problem)).
LayoutAlgorithmSettings resolve(const OptimizerSettings& settings, const LayoutProblem& problem);

inline constexpr std::size_t kManyParts = 20;
inline constexpr std::size_t kRefineFullParts = 40;
inline constexpr std::size_t kLongDescentParts = 80;
inline constexpr std::size_t kRejectEarlyParts = 80;
inline constexpr int kShortSolve = 100;  // L-BFGS evaluations of a screened step
inline constexpr int kLongSolve = 400;   // of an unscreened step and of the refine stage
inline constexpr int kScreenMoves = 8;
inline constexpr std::size_t kStallWindow = 100;  // at least; and at least the movable parts
inline constexpr double kViolationTarget = 1e-3;
inline constexpr double kLooseViolationTarget = 1e-2;
inline constexpr double kStallTolerance = 1e-3;
inline constexpr double kStallTolerancePerPart = 1.25e-4;
inline constexpr double kLooseStallTolerancePerPart = 2.5e-4;
inline constexpr int kSmallProblemRuns = 2;
inline constexpr int kProductsChains = 2;
inline constexpr int kSmallMomentsChains = 3;
inline constexpr std::size_t kSmallProductsStallWork = 3500;
inline constexpr int kPatience = 300;
inline constexpr int kSmallProductsPatienceMargin = 100;
inline constexpr std::size_t kMidProductsStallWindow = 150;
inline constexpr double kMidProductsRefineFactor = 2;
inline constexpr double kSwapDoubles = 1;
inline constexpr std::size_t kSwapWork = 4800;
inline constexpr std::size_t kLongDescentTries = 6;
inline constexpr std::size_t kLooseDescentWork = 76800;
inline constexpr double kRefineWork = 3e7;
inline constexpr double kRejectEarly = 3;

// The default of an optimizer field in words, from the constants above: the
// auto rule of a field that may be auto ("max(100, movable parts); ..."),
// the value of one that may not ("0"). The CLI help and docs/layout.md say
// the same (tests). std::invalid_argument for a name that is no field.
std::string describe_default(std::string_view field);

}  // namespace satlayout::layout
