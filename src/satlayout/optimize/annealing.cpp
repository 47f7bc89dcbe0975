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

namespace {

// An annealing between its rounds.
struct Walk {
  std::vector<double> current;
  double current_merit = 0;
  double temperature = 0;      // from the options, or calibrated from the first uphill moves
  std::vector<double> uphill;  // merit rises of the first moves, to set the temperature
  int since_best = 0;
  int step = 0;
  bool stop = false;
  AnnealingResult out;
  // Of the round: its candidates, their merits and pre-drawn Metropolis numbers.
  std::vector<std::vector<double>> candidates;
  std::vector<double> merits, draws, bounds;
};

constexpr int kCalibration = 10;  // uphill moves that set the start temperature

double temperature_at(const Walk& w, const AnnealingOptions& o, int step) {
  const double progress = static_cast<double>(step) / std::max(1, o.iterations);
  return w.temperature * std::pow(o.final_temperature_ratio, progress);
}

// One round: k moves from the current point (drawn in order from rng),
// settled at once. True when their Metropolis numbers were drawn first.
bool settle_round(Walk& w, std::size_t k_round, const AnnealingHooks& hooks, const AnnealingOptions& o, Rng& rng) {
  for (std::size_t k = 0; k < k_round; ++k) {
    w.candidates[k] = w.current;
    hooks.move(w.candidates[k], rng);
  }
  // Early rejection: the round's Metropolis numbers first, in order, so
  // each settle knows the merit it must end below.
  const bool predrawn = hooks.settle_below && w.temperature > 0;
  if (predrawn) {
    for (std::size_t k = 0; k < k_round; ++k) {
      w.draws[k] = uniform01(rng);
      w.bounds[k] = w.current_merit - temperature_at(w, o, w.step + static_cast<int>(k)) * std::log(w.draws[k]);
    }
    settle_in_parallel(w.candidates, k_round, w.merits,
                       [&](std::size_t k, std::vector<double>& x) { return hooks.settle_below(x, w.bounds[k]); });
  } else {
    settle_in_parallel(w.candidates, k_round, w.merits, hooks.settle);
  }
  return predrawn;
}

// The Metropolis test of candidate k at the current step; before the
// temperature is known, an uphill move only calibrates it (rejected).
bool metropolis(Walk& w, std::size_t k, bool predrawn, const AnnealingOptions& o, Rng& rng) {
  const double merit = w.merits[k];
  if (merit == std::numeric_limits<double>::infinity()) ++w.out.given_up;
  const double delta = merit - w.current_merit;
  if (delta <= 0) return true;
  if (w.temperature <= 0) {
    w.uphill.push_back(delta);
    if (static_cast<int>(w.uphill.size()) >= kCalibration) {
      // Accept a median uphill step with probability ½ at the start.
      std::nth_element(w.uphill.begin(), w.uphill.begin() + w.uphill.size() / 2, w.uphill.end());
      w.temperature = w.uphill[w.uphill.size() / 2] / std::log(2.0);
    }
    return false;
  }
  const double u = predrawn ? w.draws[k] : uniform01(rng);
  return u < std::exp(-delta / temperature_at(w, o, w.step));
}

// The round's candidates examined in order as consecutive steps, until one
// is accepted, the merit is rescaled or a stop: the later ones came from the
// old point (accepted) or were scored with the old merit (rescaled).
void examine_round(Walk& w, std::size_t k_round, bool predrawn, const AnnealingHooks& hooks,
                   const AnnealingOptions& o, Rng& rng) {
  AnnealingResult& out = w.out;
  for (std::size_t k = 0; k < k_round; ++k, ++w.step) {
    const bool accept = metropolis(w, k, predrawn, o, rng);
    if (accept) {
      w.current = std::move(w.candidates[k]);
      w.current_merit = w.merits[k];
      ++out.accepted;
    }
    if (w.current_merit < out.best_merit - o.improvement * std::abs(out.best_merit)) {
      out.best = w.current;
      out.best_merit = w.current_merit;
      ++out.improvements;
      w.since_best = 0;
    } else {
      ++w.since_best;
    }
    out.steps = w.step + 1;
    bool rescaled = false;
    if ((w.step + 1) % o.epoch == 0 && hooks.rescale && hooks.rescale(out.best)) {
      out.best_merit = hooks.score(out.best);
      w.current_merit = hooks.score(w.current);
      if (w.current_merit < out.best_merit) {
        out.best = w.current;
        out.best_merit = w.current_merit;
      }
      w.since_best = 0;
      rescaled = true;
    }
    if (hooks.progress && !hooks.progress(out.steps, out.best_merit)) w.stop = true;
    if (w.since_best >= o.patience) w.stop = true;
    if (w.stop || accept || rescaled) {
      out.dropped += static_cast<int>(k_round - k - 1);
      ++w.step;
      break;
    }
  }
}

}  // namespace

AnnealingResult anneal(std::vector<double> start, const AnnealingHooks& hooks, const AnnealingOptions& options,
                       Rng& rng) {
  if (!hooks.move || !hooks.settle || !hooks.score) throw std::invalid_argument("anneal: move, settle and score are required");
  validate(options);
  Walk w;
  w.current = std::move(start);
  w.current_merit = hooks.settle(w.current);
  w.out.best = w.current;
  w.out.best_merit = w.current_merit;
  w.temperature = options.initial_temperature;
  const auto k_max = static_cast<std::size_t>(options.candidates);
  w.candidates.resize(k_max);
  w.merits.resize(k_max);
  w.draws.resize(k_max);
  w.bounds.resize(k_max);
  while (w.step < options.iterations && !w.stop) {
    // No more candidates than the steps left.
    const std::size_t k_round = std::min<std::size_t>(k_max, static_cast<std::size_t>(options.iterations - w.step));
    const bool predrawn = settle_round(w, k_round, hooks, options, rng);
    examine_round(w, k_round, predrawn, hooks, options, rng);
  }
  w.out.temperature = w.temperature > 0 ? temperature_at(w, options, w.out.steps) : 0;
  return std::move(w.out);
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
