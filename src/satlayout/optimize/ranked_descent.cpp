#include "satlayout/optimize/ranked_descent.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/optimize/parallel_settle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace satlayout::optimize {

void validate(const RankedDescentOptions& o) {
  if (o.max_tries < 0) invalid_field("descent.max_tries", value_text(o.max_tries), "must be >= 0");
  if (o.candidates < 1 || o.candidates > 64)
    invalid_field("descent.candidates", value_text(o.candidates), "must lie in [1, 64]");
  if (!std::isfinite(o.improvement) || o.improvement < 0)
    invalid_field("descent.improvement", value_text(o.improvement), "must be finite and >= 0");
}

RankedDescentResult ranked_descent(std::vector<double> start, double merit, const RankedDescentHooks& hooks,
                                   const RankedDescentOptions& options) {
  validate(options);
  RankedDescentResult res;
  res.best = std::move(start);
  res.merit = merit;
  std::set<std::size_t> failed;
  const auto batch_max = static_cast<std::size_t>(options.candidates);
  std::vector<std::vector<double>> trial(batch_max);
  std::vector<double> trial_merit(batch_max);
  bool go = true;
  while (go && res.tries < options.max_tries) {
    std::vector<std::size_t> moves;
    for (std::size_t id : hooks.rank(res.best))
      if (!failed.count(id)) moves.push_back(id);
    bool taken = false;
    for (std::size_t next = 0; next < moves.size() && !taken && go && res.tries < options.max_tries;) {
      // Never settle beyond the tries left: the work stays that of the examined moves.
      const std::size_t n = std::min({batch_max, moves.size() - next,
                                      static_cast<std::size_t>(options.max_tries - res.tries)});
      for (std::size_t k = 0; k < n; ++k) {
        trial[k] = res.best;
        hooks.apply(trial[k], moves[next + k]);
      }
      const double bound = res.merit - options.improvement * std::abs(res.merit);
      if (hooks.settle_below)
        settle_in_parallel(trial, n, trial_merit, [&](std::vector<double>& x) { return hooks.settle_below(x, bound); });
      else
        settle_in_parallel(trial, n, trial_merit, hooks.settle);
      for (std::size_t k = 0; k < n; ++k) {
        ++res.tries;
        if (trial_merit[k] == std::numeric_limits<double>::infinity()) ++res.given_up;
        if (trial_merit[k] < bound) {
          res.best = std::move(trial[k]);
          res.merit = trial_merit[k];
          res.taken.push_back(moves[next + k]);
          res.dropped += static_cast<int>(n - k - 1);
          taken = true;
        } else {
          failed.insert(moves[next + k]);
        }
        if (hooks.progress && !hooks.progress(res.tries, res.merit)) go = false;
        if (taken || !go) break;
      }
      next += n;
    }
    if (!taken) break;  // every ranked move failed (or a stop)
  }
  return res;
}

}  // namespace satlayout::optimize
