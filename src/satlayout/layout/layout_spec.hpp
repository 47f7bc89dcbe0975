#pragma once
// The detail-layout problem as data (SPEC §3.3): design domains (faces of the
// floors), components to place, fixed masses, constraints, objective and
// optimiser settings. Plain structs, filled by layout_spec_reader and read by
// the problem (layout_problem), the optimiser and the verifier.

#include "satlayout/core/enum_names.hpp"
#include "satlayout/layout/shapes2d.hpp"
#include "satlayout/mass/part.hpp"

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace satlayout::layout {

enum class ComponentShape { box, cylinder };
inline constexpr EnumNames<ComponentShape, 2> kComponentShapeNames{
    "component shape", {{{ComponentShape::box, "box"}, {ComponentShape::cylinder, "cylinder"}}}};
constexpr const auto& enum_names(ComponentShape) { return kComponentShapeNames; }
enum class RotationMode {
  fixed,   // keeps angle_rad
  free,    // any angle about Z (a continuous variable)
  steps90  // multiples of 90 deg from angle_rad (a discrete variable)
};
inline constexpr EnumNames<RotationMode, 3> kRotationModeNames{
    "rotation mode",
    {{{RotationMode::fixed, "fixed"}, {RotationMode::free, "free"}, {RotationMode::steps90, "steps90"}}}};
constexpr const auto& enum_names(RotationMode) { return kRotationModeNames; }

struct Component {
  std::string name;
  ComponentShape shape = ComponentShape::box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  //!< [m] box a (x), b (y), h (z) in part axes
  double radius = 0;                               //!< [m] cylinder
  double height = 0;                               //!< [m] cylinder (a box's is size.z)
  double mass = 0;                                 //!< [kg]
  std::size_t domain = 0;                          // index into LayoutSpec::domains
  bool position_fixed = false;
  bool has_position = false;                       // xy given (start point, or the fixed pose)
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();    //!< [m] CoM in the face plane (body X, Y)
  RotationMode rotation = RotationMode::fixed;
  double angle_rad = 0;                            //!< [rad] about Z: fixed, start, or step origin

  double part_height() const { return shape == ComponentShape::box ? size.z() : height; }
};

// Centre distance rule between two components (SPEC eq. 13, 14, 18).
struct PairRule {
  std::size_t a = 0, b = 0;
  double distance = 0;  //!< [m] near: ΔL <= distance; far: ΔL >= distance
};

// Walls of a face's outline: the four sides of a rectangle (in the
// rectangle's own axes) or the circle itself.
enum class Wall { plus_x, minus_x, plus_y, minus_y, outline };
inline constexpr EnumNames<Wall, 5> kWallNames{
    "wall",
    {{{Wall::plus_x, "+x"}, {Wall::minus_x, "-x"}, {Wall::plus_y, "+y"}, {Wall::minus_y, "-y"}, {Wall::outline, "outline"}}}};
constexpr const auto& enum_names(Wall) { return kWallNames; }

// Distance from a component's centre to a wall <= distance.
struct WallRule {
  std::size_t component = 0;
  Wall wall = Wall::outline;
  double distance = 0;  //!< [m]
};

struct ComBox {
  bool enabled = false;
  Eigen::Vector2d expected = Eigen::Vector2d::Zero();   //!< [m] x_e, y_e
  Eigen::Vector2d tolerance = Eigen::Vector2d::Zero();  //!< [m] δx, δy
};

struct InertiaAngleRule {
  bool enabled = false;
  double max_rad = 0;  //!< [rad] for every body axis
};

// Passive-stability inequalities (SPEC §3.3, study L eq. 15-17). Region A
// uses g7 with eq. 16's g8-g10, region B g7 with eq. 17's g8-g11.
enum class StabilityRegion { none, a, b };
inline constexpr EnumNames<StabilityRegion, 3> kStabilityRegionNames{
    "stability region", {{{StabilityRegion::none, "none"}, {StabilityRegion::a, "A"}, {StabilityRegion::b, "B"}}}};
constexpr const auto& enum_names(StabilityRegion) { return kStabilityRegionNames; }
struct StabilityRule {
  StabilityRegion region = StabilityRegion::none;
  std::array<bool, 5> include{true, true, true, true, true};  // g7 .. g11
};

// f = w_products (|Ixy| + |Iyz| + |Izx|) + w_moments (Ix + Iy + Iz).
struct Objective {
  double w_products = 1;
  double w_moments = 0;
};

// The L-BFGS of the local solves (docs/layout.md, "The local solver"):
// NLopt's bounded LD_LBFGS, or LBFGSpp's unbounded one (cheaper an
// evaluation, the outlines held by the domain term only).
enum class LocalSolver { automatic, nlopt, lbfgspp };  // automatic: resolve_auto

struct OptimizerSettings {
  std::uint64_t seed = 1;
  int runs = 0;                    // independent runs, seeds seed .. seed + runs - 1 (0: auto, resolve_auto)
  double circle_accuracy = 0.005;  //!< [m] largest distance the circles bulge beyond a box
  double tolerance = 1e-6;         //!< [m] overlap depth / containment excess accepted by the exact check
  double penalty_start = 10;       // r_0 of eq. 21 (constraints normalised, see docs/layout.md)
  double penalty_growth = 10;      // c of eq. 21
  double penalty_max = 1e12;
  int iterations = 3000;           // annealing steps (each a move + a local solve)
  int patience = -1;               // stop after this many steps without a better layout (-1: auto, resolve_auto)
  int local_evaluations = 0;       // L-BFGS evaluations per annealing step (0: auto, below)
  // Tuning of the driver (optimize/layout_optimizer.cpp, docs/layout.md):
  double anneal_violation_target = -1;   // annealing stops growing r once the best violates by <= this
                                          // (normalised; -1: auto, resolve_auto)
  double anneal_penalty_span = 1e4;       // r during annealing stays <= penalty_start * this
  int polish_rounds = 60;                 // most r-growth rounds of the polish
  int polish_evaluation_factor = 20;      // L-BFGS evaluations per polish round = this * local_evaluations
  double polish_margin = 0.1;             // non-geometric margin in the polish = this * tolerance / L_ref
  double polish_overlap = 0.5;            // polish ends when circle overlap <= this * tolerance
  // Annealing moves: this share of them swaps two parts of similar
  // footprint (areas within similar_area of the larger) or turns a box by
  // 90 deg; the rest relocate, swap or jitter (LayoutProblem::random_move).
  double dense_move_share = 0.25;
  double similar_area = 0.2;
  // Each annealing move is the best of this many drawn moves by the merit
  // before any local solve (one evaluation each, no gradient): a relocation
  // lands in a hole rather than on a neighbour. 1 turns it off; 0: auto.
  int screen_moves = 0;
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
  // Moves settled at once per annealing round (speculative parallel
  // annealing, optimize/annealing.hpp): on two cores two candidates cost
  // about the wall time of one. Results depend on it, never on the threads.
  // 0: auto (resolve_auto).
  int candidates = 0;
  // Annealing chains of a run, from starts of their own, side by side on
  // the run's candidates; the refine stage, the swap descent and the polish
  // go on from the best one. 0: auto (resolve_auto).
  int chains = 0;
  LocalSolver local_solver = LocalSolver::automatic;
  // Budgets of a run's annealing (docs/layout.md); 0 turns one off. The
  // polish after it always runs. A time limit makes a run depend on the
  // machine's speed: only the other budgets keep runs reproducible.
  double time_limit = 0;           //!< [s] wall time since the run started
  long long max_evaluations = 0;   // L-BFGS evaluations of the run
  int stall_window = -1;           // steps: stop when the best merit, at a feasible-looking layout,
  double stall_tolerance = -1;     // has not fallen by this share over stall_window steps
                                   // (window 0: off; -1: auto for both, resolve_auto; the choice in
                                   // docs/layout.md, the table in docs/benchmarks.md)
  // Refine stage: when the annealing stalls (or runs out of patience) it
  // goes on from the best layout, refine_cooling times colder, with
  // unscreened moves and refine_evaluations L-BFGS evaluations a step, until
  // it stalls again or has spent refine_work / (movable parts) L-BFGS
  // evaluations (an evaluation costs about in proportion to the parts, so
  // refine_work bounds the stage's time). Short screened solves find the
  // region fast; the long ones rank its layouts truly (docs/layout.md).
  // refine_evaluations 0 turns it off; -1: auto (resolve_auto), and so is
  // refine_work -1.
  int refine_evaluations = -1;
  double refine_cooling = 0.3;
  double refine_work = -1;  // L-BFGS evaluations x movable parts
  // Swap descent after the annealing (not after a stop the caller or a
  // budget asked for): exchanges of two parts of similar footprint (areas
  // within swap_similar_area of the larger) that lower the objective, tried
  // in the order of that gain and settled with refine_evaluations L-BFGS
  // evaluations (local_evaluations when the refine stage is off); the first
  // that lowers the merit is taken, a failed one is not tried again; at
  // most swap_tries exchanges examined. 0 turns it off; -1: auto (resolve_auto).
  int swap_tries = -1;
  double swap_similar_area = 0.5;
  // Double exchanges in the swap descent: two exchanges at once whose CoM
  // ends at most swap_doubles CoM-box tolerances (the smaller of x, y)
  // outside the box, tried once no single one is left. 0 turns them off;
  // -1: auto (resolve_auto; docs/layout.md, "Double exchanges").
  double swap_doubles = -1;
  // Early rejection in the annealing and its refine stage: each step's
  // Metropolis number is drawn before its local solve, and the solve gives
  // up (the step is rejected) once its merit is still above the bound
  // that number sets by more than reject_early times its descent over the
  // last tenth of its evaluations, carried over the tenths left (from the
  // fourth tenth on; optimize/lbfgs.hpp). 0 turns it off; -1: auto (3 from
  // kRejectEarlyParts movable parts on, else off; docs/layout.md).
  double reject_early = -1;
};

// Every field in range (InputError naming "optimizer.<field>", value, rule).
void validate(const OptimizerSettings& settings);

// The "auto" search settings (0, LocalSolver::automatic) for a problem of
// `movable_parts` parts (docs/layout.md, "Defaults by size"): from
// kManyParts on, screened moves (screen_moves 8) and short local solves
// (local_evaluations 100) on LBFGSpp; below, unscreened moves and 400
// evaluations on NLopt. The stall window (-1) is max(100, movable parts):
// every part gets about one move in a window. The refine stage (-1) runs
// from kManyParts on, with 400 evaluations a step: it puts back the long
// solves that the screened moves left out; its work (-1) is kRefineWork /
// movable parts from kRefineFullParts on (7.5e5 at 40 parts, 1.9e5 at
// 160): a smaller share of a larger problem's time, where the swap descent
// gains more for the same work; from kManyParts to kRefineFullParts,
// kRefineWork x kRefineFullParts / movable parts² (3e6 at 20 parts), where
// the stage is what comes nearest the 10x budget and a run has time to spare
// (docs/benchmarks.md). The swap descent (-1) runs from
// kManyParts on, with at most kSwapWork / movable parts exchanges examined
// (an exchange's long solve costs about in proportion to the parts, so the
// descent's work is bounded whatever the size: 240 at 20 parts, 60 at 79).
// From kLongDescentParts on the run hands over sooner from the annealing to
// a longer swap descent, which there gains more for the work: the stall
// tolerance (-1) is movable parts x kStallTolerancePerPart (0.01 at 80
// parts, 0.02 at 160; 1e-3 below; twice that at the loose violation target
// below) and the descent examines up to
// kLongDescentTries x movable parts exchanges (it mostly ends by itself
// before, every ranked exchange failed).
// Early rejection (-1) is kRejectEarly from kRejectEarlyParts movable parts
// on, off below (at 20 and 40 parts it cost objective; at 160 it takes a
// round plate run within its 10 s: docs/benchmarks.md).
// The annealing's violation target (-1) is kLooseViolationTarget from
// kManyParts movable parts on when the objective is the moments alone, else
// kViolationTarget: a compact packing is found better by a chain whose
// weight lets parts pass each other by a centimetre (the polish takes the
// overlaps out), while a products objective decided on the CoM box's edge
// or at its zero optimum is not (docs/layout.md). A chain at the loose
// target (set or auto) keeps lowering its merit longer and its descent
// takes more exchanges, so from kLongDescentParts on its stall tolerance
// is movable parts x kLooseStallTolerancePerPart (0.02 at 80 parts, 0.04 at
// 160) and its descent examines up to kLooseDescentWork / movable parts
// exchanges (960 at 80 parts, 480 at 160: an exchange's solve costs about
// in proportion to the parts, so the descent's work stays bounded): about
// the earlier steps and time at 160 parts, for objectives within 0.2 % of
// an unbounded descent's at fill 0.65 (docs/benchmarks.md).
// Runs (0) are kSmallProblemRuns from kManyParts to below kRefineFullParts
// movable parts when the objective is the moments alone, else 1: there one
// chain's outcome is a draw from a wide spread and a run is short, so the
// best of two independent chains, one a core, is worth more than one
// chain's speculative candidates, for about 1.4-2 times the wall time
// (a products objective gains too but its chains run longer, up to 2-3
// times the wall time: docs/layout.md, "Two runs from 20 to 39 parts").
// Double exchanges (-1) are kSwapDoubles from kManyParts to below
// kRefineFullParts movable parts when the objective weighs the products,
// else off: a products objective is decided with the CoM on its box's
// edge, where single exchanges move the CoM out; on the family's decks
// there they lowered the products for up to 0.4 s more a run, while on the
// round plate (moments) they cost up to 1.3 s a run at 30 parts and raised
// some objectives (docs/benchmarks.md); from 40 parts on, where the
// decks already come within 1 % of their 10x budget, a first measurement
// found gains for about 0.5 s more a run, and they stay off.
// Candidates (0) are 1 for several runs in that range (the runs fill the
// cores; a run's candidates would only drop work), else 2 (runs set
// elsewhere keep their chains).
// Chains (0) are kProductsChains in that range when the objective weighs
// the products and one run is made, else 1: the two chains anneal side by
// side on the run's two candidates (one each) and the refine stage, the
// swap descent and the polish go on from the better. The annealing is the
// short part of such a run (0.15-0.4 s of 0.7-1.3 s), so its wall time
// hardly changes, while the draw of the arrangement is the best of two
// (decks N = 20: gap to the 10x budget 8.9 -> 3.9 %, docs/benchmarks.md).
// Below kManyParts, with one run, a moments objective gets
// kSmallMomentsChains: its one chain stalls early in a draw (round plate
// N = 10-19: gap to the best 10x budget 1.6-5.2 % with one chain, 0.8-2.1 %
// with two, 0.6-0.9 % with three over 20, 15 and 5 problems, median wall
// 1.2-1.4 s).
// A products objective takes the settings of kManyParts at every size
// (the small sizes' settings were chosen on the round plate; on the decks
// below 20 parts the gap to the 10x budget was 19-37 %), and below
// kManyParts a stall window of kSmallProductsStallWork / movable parts
// steps and a patience (-1) of that window plus
// kSmallProductsPatienceMargin, at least kPatience, so that the chain is
// not out of patience before its window ends (its chains settle fast and
// stall in a draw; decks N = 10 over five seeds a problem and N = 15 over
// two: gap to the best 10x budget 4.6 -> 2.9 % and 4.8 -> 3.8 %,
// docs/layout.md, "The decks below 20 parts, judged over seeds").
// Elsewhere patience is kPatience.
// From kRefineFullParts to below kLongDescentParts a products objective
// with one run gets kProductsChains, a stall window of
// kMidProductsStallWindow steps and kMidProductsRefineFactor times
// kRefineWork / parts of refine work: its runs were short (1.3 s of CPU)
// and their median gap to the old defaults' 10x budget 12.7 % (decks N =
// 40, ten problems, two seeds); two chains alone took it to 9.8 %, with
// the window 6.0 %, with the refine work as well 0.0 % (docs/layout.md,
// "The decks from 40 to 79 parts"; three seeds: 14.4 -> 0.0 %). Against
// the new defaults' own 10x they are +7.9 % (docs/benchmarks.md, "The
// decks against two 10x references").
// Set values are kept.
inline constexpr double kViolationTarget = 1e-3;
inline constexpr double kLooseViolationTarget = 1e-2;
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
inline constexpr std::size_t kLooseDescentWork = 76800;
inline constexpr std::size_t kManyParts = 20;
inline constexpr std::size_t kSwapWork = 4800;
inline constexpr double kRefineWork = 3e7;
inline constexpr std::size_t kRefineFullParts = 40;
inline constexpr double kRejectEarly = 3;
inline constexpr std::size_t kRejectEarlyParts = 80;
inline constexpr double kStallTolerance = 1e-3;
inline constexpr std::size_t kLongDescentParts = 80;
inline constexpr double kStallTolerancePerPart = 1.25e-4;
inline constexpr std::size_t kLongDescentTries = 6;
OptimizerSettings resolve_auto(OptimizerSettings settings, std::size_t movable_parts, const Objective& objective);

struct LayoutSpec {
  std::string source;  // file it was read from
  std::string description;
  std::vector<Domain> domains;
  std::vector<Component> components;
  std::vector<Part> fixed_parts;
  std::vector<PairRule> near;
  std::vector<PairRule> far;
  std::vector<WallRule> near_wall;
  ComBox com;
  InertiaAngleRule inertia_angle;
  StabilityRule stability;
  Objective objective;
  OptimizerSettings settings;
};

// The problem's rules, whoever built it (InputError naming the field as a key
// path of the input form, its value and the rule): at least one domain and
// one component; unique face and component names, faces usable as file
// names; positive sizes, masses and outline dimensions; component faces and
// rule indices in range; a fixed component has a position; pairs of two
// different components with positive distances; near-wall rules whose wall
// exists on the part's face; non-negative CoM tolerances; an inertia-angle
// limit in (0, 45) deg; g11 only in region B; non-negative objective weights
// with a positive sum; valid optimizer settings; no fixed part named like a
// component. The reader calls it.
void validate(const LayoutSpec& spec);

// A pose for every component: q[3i] = x, q[3i+1] = y [m], q[3i+2] = angle [rad].
using Pose = std::vector<double>;

// Exchanges the positions (x, y) of components i and j; each keeps its angle.
inline void swap_positions(Pose& q, std::size_t i, std::size_t j) {
  std::swap(q[3 * i], q[3 * j]);
  std::swap(q[3 * i + 1], q[3 * j + 1]);
}

// The poses written in the spec (components without a position at 0, 0).
Pose spec_pose(const LayoutSpec& spec);

// Height of a component's CoM: on its face, standing on or hanging below it.
double component_z(const LayoutSpec& spec, std::size_t i);

// The component as a rigid part at pose (x, y, angle).
Part component_part(const LayoutSpec& spec, std::size_t i, double x, double y, double angle);

// Its exact footprint on the face.
Footprint component_footprint(const Component& c, double x, double y, double angle);

// Every component (at `pose`) and every fixed part.
std::vector<Part> all_parts(const LayoutSpec& spec, const Pose& pose);


}  // namespace satlayout::layout
