#pragma once
// Internal (not part of the library's interface, not installed): the stages
// of one layout run, each a function over the state the run passes on.
// optimize_layout_run (optimize/layout_optimizer.cpp) calls them in order:
//
//   start_chains     the annealing chains, from starts of their own
//   anneal_chains    their annealing, side by side on the run's candidates
//   pick_best_chain  the chain the run goes on from (its layout and weight)
//   refine           the refine stage, after a stall or patience stop
//   end_annealing    why the annealing ended (run.stop_reason)
//   swap_descent     exchanges of parts of similar footprint
//   polish           the penalty weight grown until the circles are feasible,
//                    again on finer circles when it ends violated
//   repair           annealing on the constraints alone, when still violated
//   verify           the exact check, and polishes with a wider margin
//   finish           the run's times; the result
//
// A test may start at any stage on a state it set up (pose, r, ...).

#include "satlayout/core/rng.hpp"
#include "satlayout/layout/layout_problem.hpp"
#include "satlayout/optimize/annealing.hpp"
#include "satlayout/optimize/layout_optimizer.hpp"
#include "satlayout/optimize/stall_window.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace satlayout::layout {

// Processor time of the calling thread [s].
double thread_cpu_seconds();

// Moves that keep a dense layout dense, added to the problem's own
// (relocate anywhere, swap any two, jitter): a swap of two parts of similar
// footprint (area within `similar_area`) and a quarter turn of a part that
// may rotate. A swap of a large and a small part, or a relocation, opens a
// hole and a conflict at once; these do neither.
class DenseMoves {
 public:
  DenseMoves(const LayoutProblem& problem, double similar_area, double share);
  void operator()(Pose& q, Rng& rng) const;
  // Every swappable pair once (i < j).
  std::vector<std::pair<std::size_t, std::size_t>> swap_pairs() const;

 private:
  const LayoutProblem& problem_;
  double share_;
  std::vector<std::vector<std::size_t>> partners_;
  std::vector<std::size_t> swappable_, turnable_;
};

// One annealing chain of a run.
struct Chain {
  Chain(std::size_t index, std::uint64_t seed, const LayoutAlgorithmSettings& s)
      : index(index), rng(seed), r(s.penalty_start), stall(s.stall_window, s.stall_tolerance),
        screen_moves(s.screen_moves), settle_evaluations(s.local_evaluations) {}
  std::size_t index;
  Rng rng;  // chain 0 draws from the run's stream instead (RunState::chain_rng)
  double r;
  bool settled = false;  // the best layout violates by <= anneal_violation_target
  optimize::StallWindow stall;
  std::optional<StopReason> stop;  // why its annealing ended, when not by its own end
  int step_offset = 0;             // steps of the stage before the refine stage
  long long refine_budget = -1;    // L-BFGS evaluations the refine stage may reach (-1: not refining)
  long long evaluations = 0;       // L-BFGS evaluations of its settles
  int screen_moves, settle_evaluations;  // the refine stage changes both (settings.refine_evaluations)
  std::function<double(const Pose&)> screen_score;
  optimize::AnnealingHooks hooks;
  optimize::AnnealingResult result;
};

struct RunState {
  RunState(const LayoutProblem& problem, const LayoutAlgorithmSettings& settings, std::uint64_t seed,
           RunProgress progress = {});
  RunState(const RunState&) = delete;
  RunState& operator=(const RunState&) = delete;

  const LayoutProblem& problem;
  const LayoutAlgorithmSettings& settings;
  const RunProgress progress;
  const std::chrono::steady_clock::time_point start;
  const double start_cpu;
  Rng rng;  // the run's stream: chain 0, the repair
  LayoutRun run;

  // Settles and screens may run on other threads: their evaluations and
  // processor time are summed here (under work_mutex).
  std::mutex work_mutex;
  const std::thread::id run_thread = std::this_thread::get_id();
  double helper_cpu = 0;

  const DenseMoves moves;
  const std::function<void(Pose&, Rng&)> draw;  // moves, as the annealing takes them
  optimize::AnnealingOptions annealing;         // of the chains (iterations 0: no moves or no steps)

  std::vector<std::unique_ptr<Chain>> chains;
  std::size_t winner = 0;  // the chain the stages after the annealing go on from
  // The caller's progress sees the steps of all chains and the lowest best
  // merit, one call at a time; while chains run side by side each has its
  // share of the evaluation limit (`joined` false).
  std::mutex progress_mutex;
  std::vector<int> chain_steps;
  std::vector<double> chain_best;
  bool joined = true;

  // What a stage passes on to the next.
  Pose pose;                   // the layout
  double r = 0;                // its penalty weight
  std::optional<StopReason> stop;  // why the annealing ended, when not by its own end (end_annealing)
  double margin = 0;           // the polish's on the non-geometric constraints (normalised)
  Evaluation circles;          // of `pose` on `*model` at weight r with `margin`
  std::optional<LayoutProblem> fine;  // the finer circle model, once a polish needed it
  const LayoutProblem* model;  // &problem or &*fine

  Chain& chain() { return *chains.at(winner); }
  Rng& chain_rng(Chain& c) { return c.index == 0 ? rng : c.rng; }
  double seconds() const;  // since the run started
  // `score`, its processor time counted when it runs on another thread.
  std::function<double(const Pose&)> counted(std::function<double(const Pose&)> score);
};

// Local search at weight r: L-BFGS over the continuous variables of `model`
// (the solver settings.local_solver). objective_weight 0: the constraints
// alone. bound < inf: the solve may give up once it will plainly not end
// below it (settings.reject_early); it then returns +inf and q is not used.
double local_solve(RunState& s, const LayoutProblem& model, Pose& q, double r, int evaluations, double margin,
                   double objective_weight, double bound = std::numeric_limits<double>::infinity(),
                   long long* chain_evaluations = nullptr);

// The stop the caller or a budget asks for after a step (none: nullopt). c:
// the chain that took it (nullptr: a stage after the annealing).
std::optional<StopReason> asked_stop(RunState& s, const Chain* c, int step, double best_merit);

void start_chains(RunState& s);
void anneal_chains(RunState& s);
void pick_best_chain(RunState& s);
void refine(RunState& s);
void end_annealing(RunState& s);
void swap_descent(RunState& s);
bool circle_feasible(const RunState& s, const Evaluation& e);
// The polish on `model` from `pose` at `weight` (both updated), `e` its end.
void polish_on(RunState& s, const LayoutProblem& model, Pose& pose, double& weight, Evaluation& e);
void polish(RunState& s);
void repair(RunState& s);
void verify(RunState& s);
LayoutRun finish(RunState& s);

}  // namespace satlayout::layout
