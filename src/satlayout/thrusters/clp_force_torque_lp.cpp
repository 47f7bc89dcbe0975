#include "satlayout/thrusters/clp_force_torque_lp.hpp"

#include <ClpSimplex.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace satlayout::thrusters {
namespace {

double bound(double v) { return std::isfinite(v) ? v : COIN_DBL_MAX; }

// A dense LP solved in lexicographic stages: each stage minimises its
// objective, then keeps it at its optimum (with a tiny slack) as a row.
class StagedLp {
 public:
  StagedLp(const Eigen::MatrixXd& M, const std::vector<double>& row_lb, const std::vector<double>& row_ub,
           const std::vector<double>& col_ub, double scale)
      : cols_(static_cast<int>(M.cols())), slack_(1e-13 * std::max(scale, 1e-300)) {
    std::vector<CoinBigIndex> start{0};
    std::vector<int> index;
    std::vector<double> value;
    for (int j = 0; j < cols_; ++j) {
      for (int r = 0; r < M.rows(); ++r)
        if (M(r, j) != 0) {
          index.push_back(r);
          value.push_back(M(r, j));
        }
      start.push_back(static_cast<CoinBigIndex>(index.size()));
    }
    std::vector<double> lb(cols_, 0.0), ub(cols_), obj(cols_, 0.0);
    for (int j = 0; j < cols_; ++j) ub[j] = bound(col_ub[j]);
    std::vector<double> rl(row_lb.size()), ru(row_ub.size());
    for (std::size_t r = 0; r < rl.size(); ++r) {
      rl[r] = std::isfinite(row_lb[r]) ? row_lb[r] : -COIN_DBL_MAX;
      ru[r] = bound(row_ub[r]);
    }
    m_.setLogLevel(0);
    m_.loadProblem(cols_, static_cast<int>(M.rows()), start.data(), index.data(), value.data(), lb.data(), ub.data(),
                   obj.data(), rl.data(), ru.data());
    m_.setPrimalTolerance(1e-10);
    m_.setDualTolerance(1e-10);
  }

  // Minimises c . x; returns the optimum.
  double minimize(const std::vector<double>& c, const char* stage) {
    for (int j = 0; j < cols_; ++j) m_.setObjectiveCoefficient(j, c[j]);
    m_.primal();
    if (!m_.isProvenOptimal())
      throw std::runtime_error(std::string("Clp: force-torque LP, ") + stage + " not optimal (status " +
                               std::to_string(m_.status()) + ")");
    return m_.objectiveValue();
  }

  // Minimises c . x and keeps c . x at most its optimum for the next stages.
  double minimize_and_keep(const std::vector<double>& c, const char* stage) {
    const double best = minimize(c, stage);
    std::vector<int> index;
    std::vector<double> value;
    for (int j = 0; j < cols_; ++j)
      if (c[j] != 0) {
        index.push_back(j);
        value.push_back(c[j]);
      }
    m_.addRow(static_cast<int>(index.size()), index.data(), value.data(), -COIN_DBL_MAX,
              best + 1e-12 * std::abs(best) + slack_);
    return best;
  }

  // Fixes columns [first, last) at their values in the last solution: the
  // current point stays feasible, so the next stage starts from it.
  void fix(int first, int last) {
    const double* v = m_.primalColumnSolution();
    std::vector<double> keep(v + first, v + last);
    for (int j = first; j < last; ++j) m_.setColumnBounds(j, keep[j - first], keep[j - first]);
  }

  const double* x() const { return m_.primalColumnSolution(); }

 private:
  ClpSimplex m_;
  int cols_;
  double slack_;
};

}  // namespace

void ClpForceTorqueLp::solve(const Simplex::Columns& C, const Simplex::Values& upper, const Simplex::Values& cost,
                             const Simplex::Column& weight, const Simplex::Column& rhs, double scale,
                             Simplex::Values& x) {
  const int m = static_cast<int>(C.cols());
  Eigen::MatrixXd M(6, m + 12);
  M.leftCols(m) = C;
  M.block(0, m, 6, 6) = Eigen::Matrix<double, 6, 6>::Identity();
  M.block(0, m + 6, 6, 6) = -Eigen::Matrix<double, 6, 6>::Identity();
  std::vector<double> rows(rhs.data(), rhs.data() + 6), col_ub(m + 12, COIN_DBL_MAX);
  for (int j = 0; j < m; ++j) col_ub[j] = upper[j];
  StagedLp lp(M, rows, rows, col_ub, scale);
  std::vector<double> error(m + 12, 0.0), fuel(m + 12, 0.0);
  for (int k = 0; k < 12; ++k) error[m + k] = weight[k % 6];
  for (int j = 0; j < m; ++j) fuel[j] = cost[j];
  l1_error_ = std::max(lp.minimize_and_keep(error, "least error"), 0.0);
  lp.minimize_and_keep(fuel, "least fuel");
  x.resize(m);
  for (int j = 0; j < m; ++j) x[j] = std::clamp(lp.x()[j], 0.0, upper[j]);
}

void ClpForceTorqueLp::maximize(const Eigen::Matrix<double, 1, Eigen::Dynamic>& along,
                                const Eigen::MatrixXd& inequalities, const TorqueMatrix& A, const Eigen::Vector3d& tau,
                                const ThrustVector& upper, const ThrustVector& cost, double scale, ThrustVector& F) {
  const int n = static_cast<int>(A.cols());
  const int q = static_cast<int>(inequalities.rows());
  // Columns: F (n), the force along g, the torque errors p, q (6). Rows: 3
  // torque equalities, along . F - g = 0, q inequalities <= 0. Each stage's
  // optimum is kept by fixing its columns (exact, and Clp restarts feasible).
  const int g = n, err = n + 1, cols = n + 7;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(4 + q, cols);
  M.topLeftCorner(3, n) = A;
  M.block(0, err, 3, 3) = Eigen::Matrix3d::Identity();
  M.block(0, err + 3, 3, 3) = -Eigen::Matrix3d::Identity();
  M.block(3, 0, 1, n) = along;
  M(3, g) = -1;
  M.bottomLeftCorner(q, n) = inequalities;
  std::vector<double> row_lb(4 + q, -COIN_DBL_MAX), row_ub(4 + q, 0.0), col_ub(cols, COIN_DBL_MAX);
  for (int k = 0; k < 3; ++k) row_lb[k] = row_ub[k] = tau[k];
  row_lb[3] = 0;
  for (int j = 0; j < n; ++j) col_ub[j] = upper[j];
  StagedLp lp(M, row_lb, row_ub, col_ub, scale);
  std::vector<double> error(cols, 0.0), force(cols, 0.0), fuel(cols, 0.0);
  for (int k = 0; k < 6; ++k) error[err + k] = 1.0;
  force[g] = -1.0;
  for (int j = 0; j < n; ++j) fuel[j] = cost[j];
  l1_error_ = std::max(lp.minimize(error, "least torque error"), 0.0);
  lp.fix(err, err + 6);
  lp.minimize(force, "largest force");
  lp.fix(g, g + 1);
  lp.minimize(fuel, "least fuel");
  F.resize(n);
  for (int j = 0; j < n; ++j) F[j] = std::clamp(lp.x()[j], 0.0, upper[j]);
}

}  // namespace satlayout::thrusters
