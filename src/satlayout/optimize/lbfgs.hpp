#pragma once
// Bound-constrained quasi-Newton minimisation (L-BFGS, NLopt's LD_LBFGS).
// The function supplies its own analytic gradient. NLopt can stop with a
// line-search or round-off failure when the penalised function is stiff; the
// best point seen is returned in every case, so a failure only means "no
// further progress".

#include <functional>
#include <string>
#include <vector>

namespace satlayout::optimize {

// f(x, grad): value at x; writes ∂f/∂x into grad (same size as x).
using GradientFunction = std::function<double(const std::vector<double>& x, std::vector<double>& grad)>;

struct LbfgsOptions {
  int max_evaluations = 1000;
  double ftol_rel = 1e-14;
  double xtol_rel = 1e-12;
  int memory = 10;  // stored correction pairs
};

// max_evaluations >= 1, memory >= 1, tolerances finite and >= 0
// (InputError naming "lbfgs.<field>"). lbfgs_minimize() calls it.
void validate(const LbfgsOptions& options);

struct LbfgsResult {
  double value = 0;     // f at the returned x
  int evaluations = 0;
  std::string status;   // NLopt's result or the failure it reported
};

// Minimises f from x (moved into the bounds first) and leaves the best point in x.
LbfgsResult lbfgs_minimize(const GradientFunction& f, std::vector<double>& x, const std::vector<double>& lower,
                           const std::vector<double>& upper, const LbfgsOptions& options = {});

}  // namespace satlayout::optimize
