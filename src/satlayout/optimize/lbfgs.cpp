#include "satlayout/optimize/lbfgs.hpp"

#include "satlayout/core/validation.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace satlayout::optimize {
namespace {

struct Context {
  const GradientFunction* f;
  std::vector<double> grad;
  std::vector<double> best_x;
  double best = std::numeric_limits<double>::infinity();
  int evaluations = 0;
};

double trampoline(unsigned n, const double* x, double* grad, void* data) {
  auto* ctx = static_cast<Context*>(data);
  std::vector<double> xv(x, x + n);
  ctx->grad.assign(n, 0.0);
  const double v = (*ctx->f)(xv, ctx->grad);
  ++ctx->evaluations;
  if (grad) std::copy(ctx->grad.begin(), ctx->grad.end(), grad);
  if (v < ctx->best) {
    ctx->best = v;
    ctx->best_x = std::move(xv);
  }
  return v;
}

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval reached";
    case nlopt::FTOL_REACHED: return "ftol reached";
    case nlopt::XTOL_REACHED: return "xtol reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval reached";
    case nlopt::MAXTIME_REACHED: return "maxtime reached";
    default: return "failure";
  }
}

}  // namespace

void validate(const LbfgsOptions& o) {
  require_at_least("lbfgs.max_evaluations", o.max_evaluations, 1);
  require_at_least("lbfgs.memory", o.memory, 1);
  require_non_negative("lbfgs.ftol_rel", o.ftol_rel);
  require_non_negative("lbfgs.xtol_rel", o.xtol_rel);
}

LbfgsResult lbfgs_minimize(const GradientFunction& f, std::vector<double>& x, const std::vector<double>& lower,
                           const std::vector<double>& upper, const LbfgsOptions& options) {
  if (lower.size() != x.size() || upper.size() != x.size())
    throw std::invalid_argument("lbfgs_minimize: bounds and x must have the same size");
  validate(options);
  LbfgsResult result;
  Context ctx{&f, {}, x, std::numeric_limits<double>::infinity(), 0};
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::clamp(x[k], lower[k], upper[k]);
  if (x.empty()) {
    std::vector<double> g;
    result.value = f(x, g);
    result.evaluations = 1;
    result.status = "no variables";
    return result;
  }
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
    result.status = result_name(opt.optimize(xw, value));
  } catch (const nlopt::roundoff_limited&) {
    result.status = "roundoff limited";
  } catch (const nlopt::forced_stop&) {
    result.status = "forced stop";
  } catch (const std::runtime_error&) {
    result.status = "failure";  // NLopt reports line-search failures this way
  }
  if (ctx.evaluations > 0) {
    x = ctx.best_x;
    result.value = ctx.best;
  } else {
    std::vector<double> g;
    result.value = f(x, g);
  }
  result.evaluations = ctx.evaluations;
  return result;
}

}  // namespace satlayout::optimize
