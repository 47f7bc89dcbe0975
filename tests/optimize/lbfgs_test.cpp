// The two L-BFGS solvers on problems with known minima, and the unbounded
// one (LBFGSpp) against the bounded one (NLopt) where no bound is active.
#include <gtest/gtest.h>

#include "satlayout/core/error.hpp"
#include "satlayout/optimize/lbfgs.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

using namespace satlayout;

namespace {

// Σ 100 (x_{k+1} − x_k²)² + (1 − x_k)²: minimum 0 at x = 1.
const optimize::GradientFunction rosenbrock = [](const std::vector<double>& x, std::vector<double>& g) {
  double f = 0;
  g.assign(x.size(), 0.0);
  for (std::size_t k = 0; k + 1 < x.size(); ++k) {
    const double a = 1 - x[k], b = x[k + 1] - x[k] * x[k];
    f += a * a + 100 * b * b;
    g[k] += -2 * a - 400 * x[k] * b;
    g[k + 1] += 200 * b;
  }
  return f;
};

}  // namespace

TEST(Lbfgs, FindsTheMinimumOfABoundedRosenbrock) {
  const auto& f = rosenbrock;
  std::vector<double> x = {-1.2, 1.0};
  auto r = optimize::lbfgs_minimize(f, x, {-2, -2}, {2, 2});
  EXPECT_NEAR(x[0], 1, 1e-6);
  EXPECT_NEAR(x[1], 1, 1e-6);
  EXPECT_LT(r.value, 1e-12);
  // An active bound: x0 <= 0.5 gives x = (0.5, 0.25).
  x = {-1.2, 1.0};
  optimize::lbfgs_minimize(f, x, {-2, -2}, {0.5, 2});
  EXPECT_NEAR(x[0], 0.5, 1e-7);
  EXPECT_NEAR(x[1], 0.25, 1e-6);
  EXPECT_THROW(optimize::lbfgs_minimize(f, x, {0}, {1}), std::invalid_argument);
  optimize::LbfgsOptions bad;
  bad.max_evaluations = 0;
  try {
    optimize::lbfgs_minimize(f, x, {-2, -2}, {2, 2}, bad);
    ADD_FAILURE() << "max_evaluations 0 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "lbfgs.max_evaluations");
    EXPECT_EQ(e.value(), "0");
  }
}

TEST(LbfgsUnbounded, FindsTheMinimumOfRosenbrock) {
  std::vector<double> x = {-1.2, 1.0};
  const auto r = optimize::lbfgs_minimize_unbounded(rosenbrock, x);
  EXPECT_NEAR(x[0], 1, 1e-6);
  EXPECT_NEAR(x[1], 1, 1e-6);
  EXPECT_LT(r.value, 1e-12);
  std::vector<double> g;
  EXPECT_EQ(r.value, rosenbrock(x, g));  // the returned point is the one valued
  // 20 variables from a start away from the minimum.
  std::vector<double> y(20, -0.5);
  optimize::LbfgsOptions o;
  o.max_evaluations = 5000;
  optimize::lbfgs_minimize_unbounded(rosenbrock, y, o);
  for (double v : y) EXPECT_NEAR(v, 1, 1e-5);
}

TEST(LbfgsUnbounded, ConvergesOnFunctionsOfAnyScale) {
  // A repair minimises Σ max(0, g)² of order 1e-13: the stop on a change of
  // f must be relative, not absolute. Rosenbrock scaled by 1e-13 and 1e6
  // reaches the same minimum as the unscaled one.
  for (double s : {1e-13, 1.0, 1e6}) {
    const optimize::GradientFunction f = [&](const std::vector<double>& x, std::vector<double>& g) {
      const double v = rosenbrock(x, g);
      for (double& gk : g) gk *= s;
      return s * v;
    };
    std::vector<double> x = {-1.2, 1.0};
    const auto r = optimize::lbfgs_minimize_unbounded(f, x);
    EXPECT_NEAR(x[0], 1, 1e-6) << s;
    EXPECT_NEAR(x[1], 1, 1e-6) << s;
    EXPECT_LT(r.value, 1e-12 * s) << s;
  }
}

TEST(LbfgsUnbounded, TakesTheTinyStepsOfAStiffPolish) {
  // A stiff penalty 3 nm from its minimum: the first step (length 1 along
  // −g) must be halved ~28 times before it decreases f.
  const double target = 0.3 + 3e-9;
  const optimize::GradientFunction f = [&](const std::vector<double>& x, std::vector<double>& g) {
    const double d = x[0] - target;
    g = {2e12 * d, 0.0};
    return 1e12 * d * d + 0 * x[1];
  };
  std::vector<double> x = {0.3, 0.0};
  optimize::lbfgs_minimize_unbounded(f, x);
  EXPECT_NEAR(x[0], target, 1e-12);
}

TEST(LbfgsUnbounded, AgreesWithTheBoundedSolverWhereNoBoundIsActive) {
  // ½ xᵀAx − bᵀx with A symmetric positive definite (condition ~1e3): the
  // minimum A⁻¹b, far inside the bounds given to NLopt; both stop on a
  // relative change of f, so x is as close as the conditioning allows.
  std::mt19937_64 gen(7);
  std::normal_distribution<double> normal;
  for (int n : {5, 60, 480}) {
    Eigen::MatrixXd Q(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) Q(i, j) = normal(gen);
    Eigen::VectorXd d = (Eigen::VectorXd::LinSpaced(n, 0, 3) * std::log(10.0)).array().exp();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(Q);
    const Eigen::MatrixXd U = qr.householderQ();
    const Eigen::MatrixXd A = U * d.asDiagonal() * U.transpose();
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b(i) = normal(gen);
    const Eigen::VectorXd xstar = A.ldlt().solve(b);
    const double fstar = -0.5 * b.dot(xstar);
    const optimize::GradientFunction f = [&](const std::vector<double>& x, std::vector<double>& g) {
      const Eigen::Map<const Eigen::VectorXd> xv(x.data(), n);
      const Eigen::VectorXd Ax = A * xv;
      g.assign(Ax.data(), Ax.data() + n);
      for (int i = 0; i < n; ++i) g[i] -= b(i);
      return 0.5 * xv.dot(Ax) - b.dot(xv);
    };
    optimize::LbfgsOptions o;
    o.max_evaluations = 20000;
    std::vector<double> xu(n, 0.0), xb(n, 0.0);
    const auto ru = optimize::lbfgs_minimize_unbounded(f, xu, o);
    const auto rb = optimize::lbfgs_minimize(f, xb, std::vector<double>(n, -1e3), std::vector<double>(n, 1e3), o);
    const Eigen::Map<const Eigen::VectorXd> u(xu.data(), n), v(xb.data(), n);
    EXPECT_LT((u - xstar).norm(), 1e-5 * xstar.norm()) << "n = " << n;
    EXPECT_LT((v - xstar).norm(), 1e-5 * xstar.norm()) << "n = " << n;
    EXPECT_NEAR(ru.value, fstar, 1e-10 * std::abs(fstar)) << "n = " << n;
    EXPECT_NEAR(rb.value, fstar, 1e-10 * std::abs(fstar)) << "n = " << n;
  }
}

TEST(LbfgsUnbounded, StopsAtTheEvaluationCapWithTheBestPointSeen) {
  for (int cap : {1, 2, 7, 30}) {
    int calls = 0;
    double lowest = HUGE_VAL;
    const optimize::GradientFunction f = [&](const std::vector<double>& x, std::vector<double>& g) {
      ++calls;
      const double v = rosenbrock(x, g);
      lowest = std::min(lowest, v);
      return v;
    };
    std::vector<double> x = {-1.2, 1.0, 0.3};
    optimize::LbfgsOptions o;
    o.max_evaluations = cap;
    const auto r = optimize::lbfgs_minimize_unbounded(f, x, o);
    EXPECT_EQ(calls, cap);
    EXPECT_EQ(r.evaluations, cap);
    EXPECT_EQ(r.status, optimize::LbfgsStatus::maxeval_reached);
    EXPECT_EQ(r.value, lowest);
    std::vector<double> g;
    EXPECT_EQ(rosenbrock(x, g), lowest);
  }
}

TEST(LbfgsUnbounded, KeepsTheBestPointWhenTheLineSearchFails) {
  // |x| + |y|: no descent direction at the kink the iterates reach, so the
  // line search fails; the best point is still returned, at the kink.
  const optimize::GradientFunction f = [](const std::vector<double>& x, std::vector<double>& g) {
    g = {x[0] > 0 ? 1.0 : -1.0, x[1] > 0 ? 1.0 : -1.0};
    return std::abs(x[0]) + std::abs(x[1]);
  };
  std::vector<double> x = {0.7, -0.3};
  const auto r = optimize::lbfgs_minimize_unbounded(f, x);
  std::vector<double> g;
  EXPECT_TRUE(std::isfinite(r.value));
  EXPECT_EQ(r.value, f(x, g));
  EXPECT_LT(r.value, 1.0);
  EXPECT_LE(r.evaluations, optimize::LbfgsOptions{}.max_evaluations);
}

TEST(LbfgsUnbounded, RefusesBadOptions) {
  std::vector<double> x = {0.0, 0.0};
  optimize::LbfgsOptions bad;
  bad.memory = 0;
  try {
    optimize::lbfgs_minimize_unbounded(rosenbrock, x, bad);
    ADD_FAILURE() << "memory 0 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "lbfgs.memory");
  }
}

TEST(Lbfgs, WithoutVariablesBothSolversValueFOnce) {
  int calls = 0;
  const optimize::GradientFunction f = [&](const std::vector<double>&, std::vector<double>& g) {
    ++calls;
    g.clear();
    return 4.5;
  };
  std::vector<double> x;
  const auto b = optimize::lbfgs_minimize(f, x, {}, {});
  const auto u = optimize::lbfgs_minimize_unbounded(f, x);
  EXPECT_EQ(calls, 2);
  for (const auto& r : {b, u}) {
    EXPECT_EQ(r.value, 4.5);
    EXPECT_EQ(r.evaluations, 1);
    EXPECT_EQ(r.status, optimize::LbfgsStatus::no_variables);
  }
}

// The give-up rule: a solve told it must end below an unreachable bound
// stops at a checkpoint once its descent is too slow to get there; with a
// bound it reaches, or with the rule off, it is the plain solve bit for bit.
TEST(Lbfgs, GivesUpOnlyWhenItPlainlyWillNotEndBelowTheBound) {
  const std::vector<double> start = {-1.2, 1.0, 0.3, -0.5, 0.8, 1.1};
  const std::vector<double> lower(start.size(), -10.0), upper(start.size(), 10.0);
  for (const bool bounded : {false, true}) {
    auto solve = [&](double bound, double factor, std::vector<double>& x) {
      x = start;
      optimize::LbfgsOptions o;
      o.max_evaluations = 60;  // checkpoints every 6
      o.give_up_above = bound;
      o.give_up_factor = factor;
      return bounded ? optimize::lbfgs_minimize(rosenbrock, x, lower, upper, o)
                     : optimize::lbfgs_minimize_unbounded(rosenbrock, x, o);
    };
    std::vector<double> x_plain, x;
    const auto plain = solve(HUGE_VAL, 3, x_plain);
    EXPECT_FALSE(plain.gave_up);
    EXPECT_EQ(plain.evaluations, 60) << bounded;  // Rosenbrock in 6 dimensions takes longer
    // Rosenbrock is >= 0: a bound of -1 is out of reach.
    const auto r = solve(-1, 3, x);
    EXPECT_TRUE(r.gave_up) << bounded;
    EXPECT_EQ(r.status, optimize::LbfgsStatus::gave_up);
    EXPECT_GE(r.evaluations, 24) << "not before the fourth of ten checkpoints";
    EXPECT_LT(r.evaluations, plain.evaluations);
    EXPECT_EQ(r.evaluations % 6, 0) << "only at a checkpoint";
    std::vector<double> g;
    EXPECT_EQ(r.value, rosenbrock(x, g)) << "the best point seen is returned";
    // A reachable bound, or the rule off: the plain solve.
    for (const auto& [bound, factor] : {std::pair{plain.value + 1e-3, 3.0}, std::pair{-1.0, 0.0}}) {
      const auto same = solve(bound, factor, x);
      EXPECT_FALSE(same.gave_up);
      EXPECT_EQ(same.evaluations, plain.evaluations);
      EXPECT_EQ(x, x_plain);
    }
  }
  std::vector<double> x = start;
  optimize::LbfgsOptions bad;
  bad.give_up_factor = -1;
  try {
    optimize::lbfgs_minimize_unbounded(rosenbrock, x, bad);
    ADD_FAILURE() << "give_up_factor -1 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "lbfgs.give_up_factor");
  }
}

TEST(Lbfgs, StatusNamesAreOneTable) {
  for (const auto& [status, name] : satlayout::optimize::kLbfgsStatusNames.names) EXPECT_EQ(enum_name(status), name);
  EXPECT_EQ(enum_name(satlayout::optimize::LbfgsStatus::gave_up), "gave up");
}
