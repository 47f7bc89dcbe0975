#include "satlayout/optimize/lbfgs.hpp"

#include "satlayout/core/validation.hpp"

#include <LBFGS.h>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace satlayout::optimize {
namespace {

// The give-up rule of LbfgsOptions, fed the best value after every evaluation.
class GiveUpRule {
 public:
  explicit GiveUpRule(const LbfgsOptions& o)
      : bound_(o.give_up_above), factor_(o.give_up_factor), every_(std::max(1, o.max_evaluations / kCheckpoints)) {}
  // True once the solve should stop.
  bool after(int evaluations, double best) {
    if (factor_ <= 0 || !(best > bound_) || evaluations % every_ != 0) return false;
    const int checkpoint = evaluations / every_;
    const double descent = last_ - best;
    last_ = best;
    if (checkpoint < kFirstCheck || checkpoint >= kCheckpoints) return false;  // the last: the solve ends anyway
    return best - bound_ > factor_ * descent * (kCheckpoints - checkpoint);
  }

 private:
  static constexpr int kCheckpoints = 10, kFirstCheck = 4;
  double bound_, factor_;
  int every_;
  double last_ = std::numeric_limits<double>::infinity();
};

struct Context {
  const GradientFunction* f;
  std::vector<double> grad;
  std::vector<double> best_x;
  double best = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  GiveUpRule give_up;
  bool gave_up = false;
};

double trampoline(unsigned n, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  if (ctx->gave_up) throw nlopt::forced_stop();  // NLopt may call once more before it stops
  std::vector<double> xv(x, x + n);
  ctx->grad.assign(n, 0.0);
  const double v = (*ctx->f)(xv, ctx->grad);
  ++ctx->evaluations;
  if (grad) std::copy(ctx->grad.begin(), ctx->grad.end(), grad);
  if (v < ctx->best) {
    ctx->best = v;
    ctx->best_x = std::move(xv);
  }
  if (ctx->give_up.after(ctx->evaluations, ctx->best)) {
    ctx->gave_up = true;
    throw nlopt::forced_stop();
  }
  return v;
}

LbfgsStatus nlopt_status(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return LbfgsStatus::success;
    case nlopt::STOPVAL_REACHED: return LbfgsStatus::stopval_reached;
    case nlopt::MAXTIME_REACHED: return LbfgsStatus::maxtime_reached;
    case nlopt::FTOL_REACHED: return LbfgsStatus::ftol_reached;
    case nlopt::XTOL_REACHED: return LbfgsStatus::xtol_reached;
    case nlopt::MAXEVAL_REACHED: return LbfgsStatus::maxeval_reached;
    default: return LbfgsStatus::failure;
  }
}

// Nothing to minimise: f at x, once.
LbfgsResult without_variables(const GradientFunction& f, std::vector<double>& x) {
  LbfgsResult result;
  std::vector<double> g;
  result.value = f(x, g);
  result.evaluations = 1;
  result.status = LbfgsStatus::no_variables;
  return result;
}

// Thrown by the unbounded solver's function at the evaluation cap (LBFGSpp
// counts iterations, not evaluations) and by the give-up rule.
struct EvaluationCapReached {};
struct GaveUp {};

}  // namespace

void validate(const LbfgsOptions& o) {
  require_at_least("lbfgs.max_evaluations", o.max_evaluations, 1);
  require_at_least("lbfgs.memory", o.memory, 1);
  require_non_negative("lbfgs.ftol_rel", o.ftol_rel);
  require_non_negative("lbfgs.xtol_rel", o.xtol_rel);
  require_non_negative("lbfgs.give_up_factor", o.give_up_factor);
  if (std::isnan(o.give_up_above)) invalid_field("lbfgs.give_up_above", "nan", "must be a number (inf: never)");
}

LbfgsResult lbfgs_minimize(const GradientFunction& f, std::vector<double>& x, const std::vector<double>& lower,
                           const std::vector<double>& upper, const LbfgsOptions& options) {
  if (lower.size() != x.size() || upper.size() != x.size())
    throw std::invalid_argument("lbfgs_minimize: bounds and x must have the same size");
  validate(options);
  LbfgsResult result;
  Context ctx{&f, {}, x, std::numeric_limits<double>::infinity(), 0, GiveUpRule(options), false};
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::clamp(x[k], lower[k], upper[k]);
  if (x.empty()) return without_variables(f, x);
  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(x.size()));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(trampoline, &ctx);
  opt.set_maxeval(options.max_evaluations);
  opt.set_ftol_rel(options.ftol_rel);
  opt.set_xtol_rel(options.xtol_rel);
  opt.set_vector_storage(static_cast<unsigned>(options.memory));
  std::vector<double> xw = x;
  double value = 0;
  try {
    result.status = nlopt_status(opt.optimize(xw, value));
  } catch (const nlopt::roundoff_limited&) {
    result.status = LbfgsStatus::roundoff_limited;
  } catch (const nlopt::forced_stop&) {
    result.status = LbfgsStatus::forced_stop;
  } catch (const std::runtime_error&) {
    result.status = LbfgsStatus::failure;  // NLopt reports line-search failures this way
  }
  if (ctx.gave_up) result.status = LbfgsStatus::gave_up;  // however NLopt passed the stop on
  if (ctx.evaluations > 0) {
    x = ctx.best_x;
    result.value = ctx.best;
  } else {
    std::vector<double> g;
    result.value = f(x, g);
  }
  result.evaluations = ctx.evaluations;
  result.gave_up = ctx.gave_up;
  return result;
}

LbfgsResult lbfgs_minimize_unbounded(const GradientFunction& f, std::vector<double>& x,
                                     const LbfgsOptions& options) {
  validate(options);
  const std::size_t n = x.size();
  if (n == 0) return without_variables(f, x);
  LbfgsResult result;
  // f sees std::vectors: the point and gradient are copied through these
  // buffers (a few hundred doubles, small against one evaluation).
  std::vector<double> xs(n), gs(n), best_x = x;
  double best = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  // LBFGSpp stops when f changes by delta * max(|f|, 1): absolute below 1,
  // where a repair's Σ g² (1e-13) would stop at once. Each pass therefore
  // sees f / |f(start)|, so the stop is relative to the pass's start value
  // (the iterates are those of f: L-BFGS and its line search are
  // invariant under scaling f).
  double scale = 0;  // 0: set by the pass's first evaluation
  GiveUpRule give_up(options);
  auto fun = [&](const Eigen::VectorXd& xv, Eigen::VectorXd& g) {
    if (evaluations >= options.max_evaluations) throw EvaluationCapReached{};
    std::copy(xv.data(), xv.data() + n, xs.begin());
    gs.assign(n, 0.0);
    const double v = f(xs, gs);
    ++evaluations;
    if (scale == 0) scale = std::isfinite(v) && v != 0 ? 1 / std::abs(v) : 1;
    g = scale * Eigen::Map<const Eigen::VectorXd>(gs.data(), static_cast<Eigen::Index>(n));
    if (v < best) {
      best = v;
      best_x = xs;
    }
    if (give_up.after(evaluations, best)) throw GaveUp{};
    return scale * v;
  };
  LBFGSpp::LBFGSParam<double> param;
  param.m = options.memory;
  param.epsilon = 0;  // no gradient-norm stop: the penalised functions have no natural scale for it
  param.epsilon_rel = 0;
  param.past = 1;
  param.delta = options.ftol_rel;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_WOLFE;
  // A pass starts with a step of length 1 along -g and halves it: 20
  // halvings (the default) stop at 1e-6 of a variable unit (a µm for the
  // layout), short of the sub-µm corrections a stiff polish needs.
  param.max_linesearch = 64;
  LBFGSpp::LBFGSSolver<double> solver(param);
  // A failed line search (a stiff penalty, a kink of a smoothed |x|) ends
  // one pass; the next starts afresh from the best point, without the
  // curvature pairs that misled it, while passes still improve.
  while (true) {
    Eigen::VectorXd xe = Eigen::Map<const Eigen::VectorXd>(best_x.data(), static_cast<Eigen::Index>(n));
    double value = 0;
    const double pass_start = best;
    scale = 0;
    try {
      solver.minimize(fun, xe, value);
      result.status = LbfgsStatus::success;
      break;
    } catch (const EvaluationCapReached&) {
      result.status = LbfgsStatus::maxeval_reached;
      break;
    } catch (const GaveUp&) {
      result.status = LbfgsStatus::gave_up;
      result.gave_up = true;
      break;
    } catch (const std::logic_error&) {
      result.status = LbfgsStatus::failure;  // LBFGSpp: the direction does not descend (round-off)
    } catch (const std::runtime_error&) {
      result.status = LbfgsStatus::failure;  // LBFGSpp: the line search failed
    }
    if (!(best < pass_start)) break;
  }
  x = best_x;
  result.value = best;
  result.evaluations = evaluations;
  return result;
}

}  // namespace satlayout::optimize
