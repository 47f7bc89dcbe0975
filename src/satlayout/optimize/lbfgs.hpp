#pragma once
// Quasi-Newton minimisation (L-BFGS) with the function's own analytic
// gradient: bound-constrained (NLopt's LD_LBFGS) or unbounded (LBFGSpp's
// LBFGSSolver, for smooth functions whose constraints are penalty terms of
// the function itself). Either can stop with a line-search or round-off
// failure when a penalised function is stiff; the best point seen is
// returned in every case, so a failure only means "no further progress".

#include "satlayout/core/enum_names.hpp"

#include <functional>
#include <limits>
#include <vector>

namespace satlayout::optimize {

// f(x, grad): value at x; writes ∂f/∂x into grad (same size as x).
using GradientFunction = std::function<double(const std::vector<double>& x, std::vector<double>& grad)>;

struct LbfgsOptions {
  int max_evaluations = 1000;
  double ftol_rel = 1e-14;
  double xtol_rel = 1e-12;
  int memory = 10;  // stored correction pairs
  // Giving up: a caller that only wants to know whether f ends below
  // `give_up_above` (an annealing step judged by a pre-drawn Metropolis
  // bound) lets the solve stop once it plainly will not. The evaluations
  // are counted in ten checkpoints of max_evaluations / 10; from the
  // fourth on, the solve gives up when its best value is still above the
  // bound by more than give_up_factor times its descent over the last
  // checkpoint, carried over every checkpoint left (a solve slows down, so
  // that is more than it will still descend). 0 never gives up.
  double give_up_above = std::numeric_limits<double>::infinity();
  double give_up_factor = 0;
};

// max_evaluations >= 1, memory >= 1, tolerances and give_up_factor finite and >= 0
// (InputError naming "lbfgs.<field>"). lbfgs_minimize() calls it.
void validate(const LbfgsOptions& options);

// Why a solve ended: the solver's result or the failure it reported.
enum class LbfgsStatus {
  success,           // the solver's own convergence test
  stopval_reached,   // NLopt (no stopval is set)
  maxtime_reached,   // NLopt (no time limit is set)
  ftol_reached,      // NLopt: ftol_rel
  xtol_reached,      // NLopt: xtol_rel
  maxeval_reached,   // max_evaluations
  roundoff_limited,  // NLopt: no further progress in floating point
  forced_stop,       // NLopt: stopped from the function
  failure,           // a line search or direction failure (a stiff penalty, round-off)
  gave_up,           // the give-up rule (value still above give_up_above)
  no_variables,      // nothing to minimise: f evaluated once
};
// Their names (core/enum_names).
inline constexpr EnumNames<LbfgsStatus, 11> kLbfgsStatusNames{"L-BFGS status",
                                                              {{{LbfgsStatus::success, "success"},
                                                                {LbfgsStatus::stopval_reached, "stopval reached"},
                                                                {LbfgsStatus::maxtime_reached, "maxtime reached"},
                                                                {LbfgsStatus::ftol_reached, "ftol reached"},
                                                                {LbfgsStatus::xtol_reached, "xtol reached"},
                                                                {LbfgsStatus::maxeval_reached, "maxeval reached"},
                                                                {LbfgsStatus::roundoff_limited, "roundoff limited"},
                                                                {LbfgsStatus::forced_stop, "forced stop"},
                                                                {LbfgsStatus::failure, "failure"},
                                                                {LbfgsStatus::gave_up, "gave up"},
                                                                {LbfgsStatus::no_variables, "no variables"}}}};
constexpr const auto& enum_names(LbfgsStatus) { return kLbfgsStatusNames; }

struct LbfgsResult {
  double value = 0;     // f at the returned x
  int evaluations = 0;
  LbfgsStatus status = LbfgsStatus::success;
  bool gave_up = false;  // stopped by the give-up rule: value is still above give_up_above
};

// Minimises f from x (moved into the bounds first) and leaves the best point in x.
LbfgsResult lbfgs_minimize(const GradientFunction& f, std::vector<double>& x, const std::vector<double>& lower,
                           const std::vector<double>& upper, const LbfgsOptions& options = {});

// The same without bounds (LBFGSpp: Eigen vectors, backtracking line search
// to the Wolfe condition). No bound bookkeeping: at the layout's 480
// variables an evaluation costs about a quarter less than through NLopt
// (docs/benchmarks.md). Runs passes from the best point so far: a pass ends
// when f changes by at most ftol_rel of its value at the pass's start over
// one iteration (the solve ends), or when its line search fails (the next
// pass starts, unless this one improved nothing); the solve also ends after
// max_evaluations evaluations. xtol_rel is not used.
LbfgsResult lbfgs_minimize_unbounded(const GradientFunction& f, std::vector<double>& x,
                                     const LbfgsOptions& options = {});

}  // namespace satlayout::optimize
