#include "satlayout/optimize/annealing.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/optimize/parallel_settle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <tbb/parallel_for.h>

namespace satlayout::optimize {

void validate(const AnnealingOptions& o) {
  require_at_least("annealing.iterations", o.iterations, 0);
  require_at_least("annealing.patience", o.patience, 1);
  require_at_least("annealing.epoch", o.epoch, 1);
  if (!(o.final_temperature_ratio > 0 && o.final_temperature_ratio <= 1))
    invalid_field("annealing.final_temperature_ratio", value_text(o.final_temperature_ratio), "must lie in (0, 1]");
  if (!std::isfinite(o.initial_temperature))
    invalid_field("annealing.initial_temperature", value_text(o.initial_temperature),
                  "must be finite (<= 0: set from the first moves)");
  require_non_negative("annealing.improvement", o.improvement);
  if (o.candidates < 1 || o.candidates > 64)
    invalid_field("annealing.candidates", value_text(o.candidates), "must lie in [1, 64]");
}

AnnealingResult anneal(std::vector<double> start, const AnnealingHooks& hooks, const AnnealingOptions& options,
                       Rng& rng) {
  if (!hooks.move || !hooks.settle || !hooks.score) throw std::invalid_argument("anneal: move, settle and score are required");
  validate(options);

  AnnealingResult out;
  std::vector<double> current = std::move(start);
  double current_merit = hooks.settle(current);
  out.best = current;
  out.best_merit = current_merit;

  double temperature = options.initial_temperature;
  std::vector<double> uphill;  // merit rises of the first moves, to set the temperature
  const int calibration = 10;
  int since_best = 0;
  const auto k_max = static_cast<std::size_t>(options.candidates);
  std::vector<std::vector<double>> candidates(k_max);
  std::vector<double> merits(k_max), draws(k_max), bounds(k_max);
  int step = 0;
  bool stop = false;
  auto temperature_at = [&](int s) {
    const double progress = static_cast<double>(s) / std::max(1, options.iterations);
    return temperature * std::pow(options.final_temperature_ratio, progress);
  };
  while (step < options.iterations && !stop) {
    // One round: k moves from the current point (drawn in order from rng),
    // settled at once; no more than the steps left.
    const std::size_t k_round = std::min<std::size_t>(k_max, static_cast<std::size_t>(options.iterations - step));
    for (std::size_t k = 0; k < k_round; ++k) {
      candidates[k] = current;
      hooks.move(candidates[k], rng);
    }
    // Early rejection: the round's Metropolis numbers first, in order, so
    // each settle knows the merit it must end below.
    const bool predrawn = hooks.settle_below && temperature > 0;
    if (predrawn) {
      for (std::size_t k = 0; k < k_round; ++k) {
        draws[k] = uniform01(rng);
        bounds[k] = current_merit - temperature_at(step + static_cast<int>(k)) * std::log(draws[k]);
      }
      settle_in_parallel(candidates, k_round, merits,
                         [&](std::size_t k, std::vector<double>& x) { return hooks.settle_below(x, bounds[k]); });
    } else {
      settle_in_parallel(candidates, k_round, merits, hooks.settle);
    }
    for (std::size_t k = 0; k < k_round; ++k, ++step) {
      const double merit = merits[k];
      if (merit == std::numeric_limits<double>::infinity()) ++out.given_up;
      const double delta = merit - current_merit;
      bool accept = delta <= 0;
      if (!accept) {
        if (temperature <= 0) {
          uphill.push_back(delta);
          if (static_cast<int>(uphill.size()) >= calibration) {
            // Accept a median uphill step with probability ½ at the start.
            std::nth_element(uphill.begin(), uphill.begin() + uphill.size() / 2, uphill.end());
            temperature = uphill[uphill.size() / 2] / std::log(2.0);
          }
        } else {
          const double u = predrawn ? draws[k] : uniform01(rng);
          accept = u < std::exp(-delta / temperature_at(step));
        }
      }
      if (accept) {
        current = std::move(candidates[k]);
        current_merit = merit;
        ++out.accepted;
      }
      if (current_merit < out.best_merit - options.improvement * std::abs(out.best_merit)) {
        out.best = current;
        out.best_merit = current_merit;
        ++out.improvements;
        since_best = 0;
      } else {
        ++since_best;
      }
      out.steps = step + 1;
      bool rescaled = false;
      if ((step + 1) % options.epoch == 0 && hooks.rescale && hooks.rescale(out.best)) {
        out.best_merit = hooks.score(out.best);
        current_merit = hooks.score(current);
        if (current_merit < out.best_merit) {
          out.best = current;
          out.best_merit = current_merit;
        }
        since_best = 0;
        rescaled = true;
      }
      if (hooks.progress && !hooks.progress(out.steps, out.best_merit)) stop = true;
      if (since_best >= options.patience) stop = true;
      // The round's later candidates came from the old point (accepted) or
      // were scored with the old merit (rescaled).
      if (stop || accept || rescaled) {
        out.dropped += static_cast<int>(k_round - k - 1);
        ++step;
        break;
      }
    }
  }
  out.temperature = temperature > 0 ? temperature_at(out.steps) : 0;
  return out;
}

void screened_move(std::vector<double>& x, Rng& rng, int count,
                   const std::function<void(std::vector<double>&, Rng&)>& move,
                   const std::function<double(const std::vector<double>&)>& score) {
  if (count <= 1) {
    move(x, rng);
    return;
  }
  const auto n = static_cast<std::size_t>(count);
  std::vector<std::vector<double>> trials(n, x);
  for (auto& t : trials) move(t, rng);
  std::vector<double> scores(n);
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t k) { scores[k] = score(trials[k]); });
  const auto best = std::min_element(scores.begin(), scores.end()) - scores.begin();
  x = std::move(trials[static_cast<std::size_t>(best)]);
}

}  // namespace satlayout::optimize
