#include "satlayout/layout/optimizer_settings.hpp"

#include "satlayout/core/validation.hpp"

#include <cmath>
#include <string>

namespace satlayout::layout {
namespace {

// The value of a field, or nullptr when it is auto (the given form only).
template <class T>
const T* given(const std::optional<T>& v) {
  return v ? &*v : nullptr;
}
template <class T>
const T* given(const T& v) {
  return &v;
}

bool finite_at_least(double x, double lo) { return x >= lo && std::isfinite(x); }

// The rules of the fields that may be auto: each is checked when given.
template <template <class> class Auto>
void validate_auto_fields(const OptimizerSettingsOf<Auto>& s, const std::string& at, Violations& v) {
  if (const int* x = given(s.runs); x && (*x < 1 || *x > 10000))
    v.add(at + "runs", std::to_string(*x), "must lie in [1, 10000] or be auto");
  if (const int* x = given(s.patience); x && *x < 1)
    v.add(at + "patience", std::to_string(*x), "must be at least 1 or auto");
  if (const int* x = given(s.local_evaluations); x && *x < 10)
    v.add(at + "local_evaluations", std::to_string(*x), "must be at least 10 or auto");
  if (const double* x = given(s.anneal_violation_target); x && !(*x > 0 && std::isfinite(*x)))
    v.add(at + "anneal_violation_target", value_text(*x), "must be positive and finite (normalised) or auto");
  if (const int* x = given(s.screen_moves); x && (*x < 1 || *x > 1000))
    v.add(at + "screen_moves", std::to_string(*x), "must lie in [1, 1000] (1: off) or be auto");
  if (const int* x = given(s.chains); x && (*x < 1 || *x > 64))
    v.add(at + "chains", std::to_string(*x), "must lie in [1, 64] or be auto");
  if (const int* x = given(s.candidates); x && (*x < 1 || *x > 64))
    v.add(at + "candidates", std::to_string(*x), "must lie in [1, 64] or be auto");
  if (const int* x = given(s.stall_window); x && *x < 0)
    v.add(at + "stall_window", std::to_string(*x), "must be at least 0 (0: off) or auto");
  if (const double* x = given(s.stall_tolerance); x && !(*x >= 0 && *x < 1))
    v.add(at + "stall_tolerance", value_text(*x), "must lie in [0, 1) or be auto");
  if (const int* x = given(s.refine_evaluations); x && *x < 0)
    v.add(at + "refine_evaluations", std::to_string(*x), "must be at least 0 (0: no refine stage) or auto");
  if (const double* x = given(s.refine_work); x && !(*x > 0 && std::isfinite(*x)))
    v.add(at + "refine_work", value_text(*x), "must be positive and finite (evaluations x parts) or auto");
  if (const int* x = given(s.swap_tries); x && *x < 0)
    v.add(at + "swap_tries", std::to_string(*x), "must be at least 0 (0: no swap descent) or auto");
  if (const double* x = given(s.reject_early); x && !finite_at_least(*x, 0))
    v.add(at + "reject_early", value_text(*x), "must be finite and at least 0 (0: off) or auto");
  if (const double* x = given(s.swap_doubles); x && !finite_at_least(*x, 0))
    v.add(at + "swap_doubles", value_text(*x),
          "must be finite and at least 0 (CoM-box tolerances; 0: off) or auto");
}

template <template <class> class Auto>
void validate_settings(const OptimizerSettingsOf<Auto>& s) {
  const std::string at = "optimizer.";
  Violations v;
  validate_auto_fields(s, at, v);
  v.require_positive(at + "penalty_start", s.penalty_start);
  if (!(s.penalty_growth > 1) || !std::isfinite(s.penalty_growth))
    v.add(at + "penalty_growth", value_text(s.penalty_growth), "must be greater than 1");
  v.require_positive(at + "penalty_max", s.penalty_max);
  if (s.penalty_max < s.penalty_start)
    v.add(at + "penalty_max", value_text(s.penalty_max), "must not be below penalty_start");
  v.require_at_least(at + "iterations", s.iterations, 0);
  if (!(s.anneal_penalty_span >= 1) || !std::isfinite(s.anneal_penalty_span))
    v.add(at + "anneal_penalty_span", value_text(s.anneal_penalty_span), "must be at least 1");
  v.require_at_least(at + "polish_rounds", s.polish_rounds, 1);
  v.require_at_least(at + "polish_evaluation_factor", s.polish_evaluation_factor, 1);
  v.require_non_negative(at + "polish_margin", s.polish_margin);
  if (!(s.polish_overlap > 0 && s.polish_overlap <= 1))
    v.add(at + "polish_overlap", value_text(s.polish_overlap), "must lie in (0, 1] (a share of tolerance)");
  if (!(s.dense_move_share >= 0 && s.dense_move_share <= 1))
    v.add(at + "dense_move_share", value_text(s.dense_move_share), "must lie in [0, 1] (a share of the moves)");
  if (!(s.similar_area >= 0 && s.similar_area < 1))
    v.add(at + "similar_area", value_text(s.similar_area), "must lie in [0, 1) (a share of the larger area)");
  v.require_at_least(at + "repair_iterations", s.repair_iterations, 0);
  v.require_at_least(at + "repair_patience", s.repair_patience, 1);
  v.require_at_least(at + "repair_relocations", s.repair_relocations, 0);
  if (s.refine_circles < 1 || s.refine_circles > 16)
    v.add(at + "refine_circles", std::to_string(s.refine_circles), "must lie in [1, 16] (1: off)");
  v.require_non_negative(at + "time_limit", s.time_limit, "s");
  if (s.max_evaluations < 0)
    v.add(at + "max_evaluations", std::to_string(s.max_evaluations), "must not be negative (0: no limit)");
  if (!(s.refine_cooling > 0 && s.refine_cooling <= 1))
    v.add(at + "refine_cooling", value_text(s.refine_cooling), "must lie in (0, 1]");
  if (!(s.swap_similar_area >= 0 && s.swap_similar_area < 1))
    v.add(at + "swap_similar_area", value_text(s.swap_similar_area),
          "must lie in [0, 1) (a share of the larger area)");
  v.throw_if_any();
}

}  // namespace

void validate(const OptimizerSettingsOf<MaybeAuto>& settings) { validate_settings(settings); }
void validate(const OptimizerSettingsOf<Resolved>& settings) { validate_settings(settings); }

}  // namespace satlayout::layout
