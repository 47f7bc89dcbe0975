#include "satlayout/thrusters/clp_allocation_lp.hpp"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace satlayout::thrusters {
namespace {
constexpr double kMaxDemandScale = 1e6 * kMaxThrusters;
}  // namespace

struct ClpAllocationLp::Model {
  ClpSimplex simplex;
};

ClpAllocationLp::ClpAllocationLp(const TorqueMatrix& A, const ThrustVector& f_max)
    : model_(std::make_unique<Model>()), n_(static_cast<int>(A.cols())), scale_(0) {
  const int cols = n_ + 6;
  // Rows 0-2: torque equalities; row 3: the error budget of stage 2.
  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> value;
  std::vector<double> col_lb(cols, 0.0), col_ub(cols, COIN_DBL_MAX), obj(cols, 0.0);
  for (int j = 0; j < n_; ++j) {
    for (int k = 0; k < 3; ++k)
      if (A(k, j) != 0) {
        index.push_back(k);
        value.push_back(A(k, j));
      }
    start.push_back(static_cast<CoinBigIndex>(index.size()));
    col_ub[j] = f_max[j];
    scale_ = std::max(scale_, f_max[j] * A.col(j).cwiseAbs().maxCoeff());
  }
  for (int s = 0; s < 6; ++s) {
    index.push_back(s % 3);
    value.push_back(s < 3 ? 1.0 : -1.0);
    index.push_back(3);
    value.push_back(1.0);
    start.push_back(static_cast<CoinBigIndex>(index.size()));
  }
  std::vector<double> row_lb{0, 0, 0, -COIN_DBL_MAX}, row_ub{0, 0, 0, COIN_DBL_MAX};
  auto& m = model_->simplex;
  m.setLogLevel(0);
  m.loadProblem(cols, 4, start.data(), index.data(), value.data(), col_lb.data(), col_ub.data(), obj.data(),
                row_lb.data(), row_ub.data());
  m.setPrimalTolerance(1e-10);
  m.setDualTolerance(1e-10);
}

ClpAllocationLp::~ClpAllocationLp() = default;

void ClpAllocationLp::solve(const Eigen::Vector3d& demand, ThrustVector& F) {
  // Clp asserts on huge bounds (from ~1e100); Allocator::allocate hands it
  // demands scaled to at most a few thousand times the set's reach.
  if (!demand.allFinite() || !(demand.cwiseAbs().maxCoeff() <= kMaxDemandScale * std::max(scale_, 1e-300)))
    throw std::invalid_argument("Clp allocation LP: the demand must be finite and within 1e6 of the set's reach");
  auto& m = model_->simplex;
  for (int k = 0; k < 3; ++k) {
    m.setRowLower(k, demand[k]);
    m.setRowUpper(k, demand[k]);
  }
  // Stage 1: least L1 error.
  m.setRowUpper(3, COIN_DBL_MAX);
  for (int j = 0; j < n_ + 6; ++j) m.setObjectiveCoefficient(j, j < n_ ? 0.0 : 1.0);
  m.primal();
  if (!m.isProvenOptimal()) throw std::runtime_error("Clp: allocation LP stage 1 not solved to optimality");
  l1_error_ = std::max(m.objectiveValue(), 0.0);
  // Stage 2: least fuel at that error.
  m.setRowUpper(3, l1_error_ * (1 + 1e-12) + 1e-13 * std::max(scale_, 1e-300));
  for (int j = 0; j < n_ + 6; ++j) m.setObjectiveCoefficient(j, j < n_ ? 1.0 : 0.0);
  m.primal();
  if (!m.isProvenOptimal()) throw std::runtime_error("Clp: allocation LP stage 2 not solved to optimality");
  fuel_per_error_ = std::abs(m.dualRowSolution()[3]);
  const double* x = m.primalColumnSolution();
  F.resize(n_);
  for (int j = 0; j < n_; ++j) F[j] = x[j];
}

}  // namespace satlayout::thrusters
