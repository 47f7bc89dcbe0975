#pragma once
// Descent over a ranked neighbourhood: from the current point the caller
// ranks the moves it expects most of (best first, e.g. by the objective
// change of the move alone); they are applied and settled (a local search)
// in rank order, and the first whose settled merit is lower by more than
// `improvement` (relative) becomes the current point, from which the moves
// are ranked again. A move that has failed is not tried again: one accepted
// move rarely changes another's neighbourhood enough to make it succeed, and
// retrying them from the top of every new ranking costs most of the work.
// The descent ends when every ranked move has failed or after `max_tries`
// examined moves.
//
// Moves are settled `candidates` at a time in parallel (TBB, on the caller's
// arena) and examined in rank order; those after an accepted one are dropped
// unexamined and stay untried, so the result (and the count of examined
// moves) depends on nothing but the ranking: not on `candidates`, not on
// the thread count. With candidates > 1, `settle` must be safe to call
// concurrently.

#include <cstddef>
#include <functional>
#include <vector>

namespace satlayout::optimize {

struct RankedDescentOptions {
  int max_tries = 0;          // examined moves at most (0: none)
  int candidates = 1;         // moves settled at once
  double improvement = 1e-9;  // relative fall of the merit that accepts a move
};

// max_tries >= 0, 1 <= candidates <= 64, improvement finite and >= 0
// (InputError naming "descent.<field>"). ranked_descent() calls it.
void validate(const RankedDescentOptions& options);

struct RankedDescentHooks {
  // The moves worth trying from x, best first (ids the caller knows).
  std::function<std::vector<std::size_t>(const std::vector<double>& x)> rank;
  // Applies move `id` to x.
  std::function<void(std::vector<double>& x, std::size_t id)> apply;
  // Local search from x (may change x); returns the merit at the result.
  std::function<double(std::vector<double>& x)> settle;
  // Optional, used in place of `settle` when set: a settle told `bound`, the
  // merit the move must end below to be taken, that may give up (return
  // +inf) once it plainly will not reach it; a given-up move counts as failed.
  std::function<double(std::vector<double>& x, double bound)> settle_below;
  // Called after every examined move with the count so far and the current
  // merit; returns false to stop. May be empty.
  std::function<bool(int tries, double merit)> progress;
};

struct RankedDescentResult {
  std::vector<double> best;
  double merit = 0;
  int tries = 0;     // moves examined
  std::vector<std::size_t> taken;  // of them, the ids of those taken, in order
  int dropped = 0;   // settled but not examined (an earlier one of their batch was taken)
  int given_up = 0;  // examined moves whose settle gave up (settle_below)
};

// `merit`: the merit of `start` (as settle would score it).
RankedDescentResult ranked_descent(std::vector<double> start, double merit, const RankedDescentHooks& hooks,
                                   const RankedDescentOptions& options);

}  // namespace satlayout::optimize
