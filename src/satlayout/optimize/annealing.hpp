#pragma once
// Simulated annealing over local minima (a basin-hopping form of SA): each
// step perturbs the current point with a problem-supplied move, settles it
// with a problem-supplied local search, and accepts it by the Metropolis rule
// at a temperature that falls geometrically. The merit may change during the
// run (a penalty weight growing, eq. 21): every `epoch` steps the caller may
// rescale it and the current and best points are scored again.
//
// Plain SA over the raw coordinates (pagmo's Corana-style
// simulated_annealing, scipy's dual_annealing) moves every coordinate by
// small random steps and has no local solve; on layouts whose feasible set is
// thin (Teng's benchmark has a single packing) it stops centimetres short of
// feasibility, which is why this form is used. See docs/layout.md.

#include "satlayout/core/rng.hpp"

#include <functional>
#include <vector>

namespace satlayout::optimize {

struct AnnealingOptions {
  int iterations = 1000;          // steps (move + settle)
  int patience = 200;             // stop after this many steps without a new best
  double initial_temperature = 0; // <= 0: from the spread of the first moves
  double final_temperature_ratio = 1e-3;
  int epoch = 50;                 // steps between calls of `rescale`
  double improvement = 1e-9;      // relative decrease that counts as a new best
  // Speculative parallel annealing: each round draws this many moves from
  // the current point and settles them at once (TBB, on the threads the
  // caller's arena has), then examines them in order as consecutive steps;
  // the first accepted one wins and the rest, drawn from a point that is no
  // longer current, are dropped. Late in a run, when most moves are
  // rejected, little is dropped, so on two cores a round of two costs about
  // the wall time of one step. The result depends on `candidates`, never on the thread
  // count; with candidates > 1 `settle` must be safe to call concurrently.
  int candidates = 1;
};

// iterations >= 0, patience >= 1, epoch >= 1, 1 <= candidates <= 64, 0 < final_temperature_ratio
// <= 1, initial_temperature and improvement finite and >= 0 (InputError
// naming "annealing.<field>"). anneal() calls it.
void validate(const AnnealingOptions& options);

struct AnnealingHooks {
  // Replaces x by a neighbour.
  std::function<void(std::vector<double>& x, Rng& rng)> move;
  // Local search from x (may change x); returns the merit at the result.
  std::function<double(std::vector<double>& x)> settle;
  // Optional, for early rejection: a local search from x that may give up
  // once its merit will plainly not end below `bound`, returning +infinity
  // then (the candidate is rejected). When it is set, each candidate's
  // Metropolis number is drawn before its settle (once the temperature is
  // known), so that its bound, the merit below which it is accepted, is
  // known: current − T ln u. A different draw order than without it, so a
  // different (equally valid) chain; `settle` still settles the start.
  std::function<double(std::vector<double>& x, double bound)> settle_below;
  // Merit of x without changing it.
  std::function<double(const std::vector<double>& x)> score;
  // Called every epoch with the best point; returns true if the merit
  // changed (e.g. a grown penalty weight) so that points must be rescored.
  std::function<bool(const std::vector<double>& best)> rescale;
  // Called after every step; returns false to stop.
  std::function<bool(int step, double best_merit)> progress;
};

struct AnnealingResult {
  std::vector<double> best;
  double best_merit = 0;
  int steps = 0;                 // candidates examined
  int dropped = 0;               // candidates settled but not examined (an earlier one of their round won)
  int given_up = 0;              // candidates examined whose settle gave up (settle_below): all rejected
  int accepted = 0;
  int improvements = 0;
  double temperature = 0;        // at the last step (0: never calibrated)
};

AnnealingResult anneal(std::vector<double> start, const AnnealingHooks& hooks, const AnnealingOptions& options,
                       Rng& rng);

// Screened move: replaces x by the best (lowest `score`, the first of equals)
// of `count` neighbours drawn from x by `move`, in order from rng, so it is as
// reproducible as one move; they are scored in parallel (TBB, on the
// caller's arena), so `score` must be safe to call concurrently. count <= 1:
// one move, unscored. A move judged before its local search: in a dense
// layout most relocations land on a neighbour, and the best of a few finds a
// hole (docs/layout.md).
void screened_move(std::vector<double>& x, Rng& rng, int count,
                   const std::function<void(std::vector<double>&, Rng&)>& move,
                   const std::function<double(const std::vector<double>&)>& score);

}  // namespace satlayout::optimize
