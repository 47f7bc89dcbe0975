#include "satlayout/thrusters/force_torque_allocation.hpp"

#include "satlayout/core/vector_math.hpp"
#include "satlayout/thrusters/allocation_simplex.hpp"
#include "satlayout/thrusters/clp_force_torque_lp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace satlayout::thrusters {
namespace {

using Simplex = LexicographicSimplex<6>;
constexpr double kInf = std::numeric_limits<double>::infinity();
// A demand beyond this many times the set's reach is handed to the solvers
// scaled down (as Allocator::allocate does): it is unattainable whatever its size.
constexpr double kFarDemand = 1e3;

Eigen::Vector3d unit_direction(const Eigen::Vector3d& direction) {
  const auto u = safe_normalized(direction, 1e-300);
  if (!u) throw std::invalid_argument("force-torque allocation: the direction must be finite and non-zero");
  return *u;
}

}  // namespace

std::pair<Eigen::Vector3d, Eigen::Vector3d> lateral_axes(const Eigen::Vector3d& u) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(u[i]) < std::abs(u[k])) k = i;
  const Eigen::Vector3d v1 = u.cross(Eigen::Vector3d::Unit(k)).normalized();
  return {v1, u.cross(v1)};
}

ForceTorqueAllocator::ForceTorqueAllocator(const Eigen::Matrix3Xd& D, const Eigen::Matrix3Xd& A,
                                           const Eigen::VectorXd& f_max, const Eigen::VectorXd& isp,
                                           const AllocatorOptions& options)
    : options_(options) {
  const auto n = A.cols();
  if (D.cols() != n || f_max.size() != n || (isp.size() != 0 && isp.size() != n))
    throw std::invalid_argument("force-torque allocator: D, A, f_max and isp sizes differ");
  if (n < 1 || n > kMaxThrusters)
    throw std::invalid_argument(fmt::format("force-torque allocator: 1 to {} thrusters supported, got {}", kMaxThrusters, n));
  if (!D.allFinite() || !A.allFinite() || !f_max.allFinite() || (f_max.array() < 0).any())
    throw std::invalid_argument("force-torque allocator: D and A must be finite and 0 <= f_max < inf");
  if (isp.size() != 0 && !(isp.allFinite() && (isp.array() > 0).all()))
    throw std::invalid_argument("force-torque allocator: every Isp must be positive and finite");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(std::abs(D.col(i).norm() - 1) <= 1e-9))
      throw std::invalid_argument("force-torque allocator: every thrust direction must be a unit vector");
  D_ = D;
  f_max_ = f_max;
  cost_ = ThrustVector::Ones(n);
  if (isp.size() != 0)
    for (Eigen::Index i = 0; i < n; ++i) cost_[i] = isp.maxCoeff() / isp[i];
  set_torque_matrix(A);
}

namespace {
Eigen::VectorXd isps(const ThrusterConfig& c) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(c.thrusters.size()));
  for (std::size_t i = 0; i < c.thrusters.size(); ++i) v[static_cast<Eigen::Index>(i)] = c.thrusters[i].isp;
  return v;
}
}  // namespace

ForceTorqueAllocator::ForceTorqueAllocator(const ThrusterConfig& config, const Eigen::Vector3d& com_B,
                                           const AllocatorOptions& options)
    : ForceTorqueAllocator(thrusters::force_matrix(config), thrusters::torque_matrix(config, com_B),
                           max_thrusts(config), isps(config), options) {}

ForceTorqueAllocator::~ForceTorqueAllocator() = default;

void ForceTorqueAllocator::set_torque_matrix(const TorqueMatrix& A) {
  if (A.cols() != D_.cols() || !A.allFinite())
    throw std::invalid_argument("force-torque allocator: the torque matrix must be finite, one column per thruster");
  A_ = A;
  double f_big = 0, t_big = 0, arm = 0, scale = 0;
  for (Eigen::Index i = 0; i < A_.cols(); ++i) {
    f_big = std::max(f_big, f_max_[i]);
    t_big = std::max(t_big, f_max_[i] * A_.col(i).norm());
    arm = std::max(arm, A_.col(i).norm());
    scale = std::max(scale, f_max_[i] * std::max(D_.col(i).cwiseAbs().maxCoeff(), A_.col(i).cwiseAbs().maxCoeff()));
  }
  force_tol_ = 1e-10 * std::max(f_big, 1e-300);
  torque_tol_ = 1e-10 * std::max(t_big, 1e-300);
  arm_ = arm > 0 ? arm : 1.0;
  scale_ = scale;
}

ClpForceTorqueLp& ForceTorqueAllocator::clp() {
  if (!clp_) clp_ = std::make_unique<ClpForceTorqueLp>();
  return *clp_;
}

void ForceTorqueAllocator::solve(const Eigen::Vector3d& u, double f_u, double b, const Eigen::Vector3d& tau,
                                 bool bounded, ThrustVector& F) {
  const auto [v1, v2] = lateral_axes(u);
  const int n = size();
  // Rows: along u, the two lateral axes (each with a slack column in [-b, b],
  // shifted to [0, 2b]), the torque.
  Simplex::Columns C(6, n + 2);
  Simplex::Values upper(n + 2), cost(n + 2);
  for (int j = 0; j < n; ++j) {
    C.col(j) << u.dot(D_.col(j)), v1.dot(D_.col(j)), v2.dot(D_.col(j)), A_.col(j);
    upper[j] = bounded || !(f_max_[j] > 0) ? f_max_[j] : kInf;
    cost[j] = cost_[j];
  }
  for (int k = 0; k < 2; ++k) {
    C.col(n + k).setZero();
    C(1 + k, n + k) = -1;
    upper[n + k] = 2 * b;
    cost[n + k] = 0;
  }
  Simplex::Column weight, rhs;
  weight << 1, 1, 1, 1 / arm_, 1 / arm_, 1 / arm_;
  rhs << f_u, -b, -b, tau;
  Simplex::Values x;
  bool done = false;
  if (options_.lp_solver == LpSolver::fast) {
    Simplex lp(C, upper, cost, weight, scale_);
    done = lp.solve(rhs, x, false);
    if (!done) ++fallbacks_;
  }
  if (!done) clp().solve(C, upper, cost, weight, rhs, scale_, x);
  F = x.head(n);
}

void ForceTorqueAllocator::finish(const Eigen::Vector3d& u, double f_u, double b, const Eigen::Vector3d& tau,
                                  ForceTorqueResult& out) const {
  out.thrust = out.thrust.cwiseMax(0.0).cwiseMin(f_max_);  // removes round-off only
  out.force = D_ * out.thrust;
  out.torque = A_ * out.thrust;
  out.along = u.dot(out.force);
  out.parasitic_force = out.force - out.along * u;
  const auto [v1, v2] = lateral_axes(u);
  const double e1 = std::max(std::abs(v1.dot(out.force)) - b, 0.0);
  const double e2 = std::max(std::abs(v2.dot(out.force)) - b, 0.0);
  out.force_error = std::min(safe_norm(Eigen::Vector3d(out.along - f_u, e1, e2)), std::numeric_limits<double>::max());
  out.torque_error = std::min(safe_norm(out.torque - tau), std::numeric_limits<double>::max());
  const double total = out.thrust.sum();
  out.efficiency = total > 0 ? out.along / total : 0.0;
  out.status = out.force_error <= force_tol_ && out.torque_error <= torque_tol_ ? AllocationStatus::exact
                                                                                 : AllocationStatus::unattainable;
}

void ForceTorqueAllocator::allocate(const ForceTorqueDemand& demand, ForceTorqueResult& out) {
  if (!demand.force.allFinite() || !demand.torque.allFinite())
    throw std::invalid_argument("force-torque allocator: the demand must be finite");
  if (!(demand.max_parasitic_ratio >= 0 && std::isfinite(demand.max_parasitic_ratio)))
    throw std::invalid_argument("force-torque allocator: max_parasitic_ratio must be finite and >= 0");
  const double f_u = safe_norm(demand.force);
  const Eigen::Vector3d u = f_u > 0 ? Eigen::Vector3d(demand.force / f_u) : Eigen::Vector3d::UnitX();
  const double b = demand.max_parasitic_ratio * f_u;
  // Far beyond reach: the solvers see the demand scaled down (errors are taken against the true one).
  const double reach_f = f_max_.sum(), reach_t = (A_.colwise().norm().transpose().cwiseProduct(f_max_)).sum();
  double s = 1;
  if (f_u > kFarDemand * std::max(reach_f, 1e-300)) s = std::min(s, kFarDemand * reach_f / f_u);
  const double t = safe_norm(demand.torque);
  if (t > kFarDemand * std::max(reach_t, 1e-300)) s = std::min(s, kFarDemand * reach_t / t);
  solve(u, s * f_u, s * b, s * demand.torque, true, out.thrust);
  finish(u, f_u, b, demand.torque, out);
}

void ForceTorqueAllocator::allocate_burn(const Eigen::Vector3d& direction, double max_parasitic_ratio,
                                         ForceTorqueResult& out) {
  const Eigen::Vector3d u = unit_direction(direction);
  if (!(max_parasitic_ratio >= 0 && std::isfinite(max_parasitic_ratio)))
    throw std::invalid_argument("force-torque allocator: max_parasitic_ratio must be finite and >= 0");
  // The pattern per f_ref newton along u, without upper bounds: the LP is
  // homogeneous, so its optimum scaled by any k > 0 stays optimal.
  const double f_ref = std::max(f_max_.maxCoeff(), 1e-300);
  solve(u, f_ref, max_parasitic_ratio * f_ref, Eigen::Vector3d::Zero(), false, out.thrust);
  double k = kInf;
  for (int j = 0; j < size(); ++j)
    if (out.thrust[j] > 0) k = std::min(k, f_max_[j] / out.thrust[j]);
  if (!(k < kInf)) k = 0;  // no thruster fires: nothing along u is possible
  out.thrust *= k;
  // The ray's own errors, scaled the same way, decide the status.
  finish(u, k * f_ref, k * max_parasitic_ratio * f_ref, Eigen::Vector3d::Zero(), out);
  if (k == 0) out.status = AllocationStatus::unattainable;
}

void ForceTorqueAllocator::maximize_force(const Eigen::Vector3d& direction, const Eigen::Vector3d& torque,
                                          double max_parasitic_ratio, ForceTorqueResult& out) {
  const Eigen::Vector3d u = unit_direction(direction);
  if (!torque.allFinite()) throw std::invalid_argument("force-torque allocator: the torque must be finite");
  if (!(max_parasitic_ratio >= 0 && std::isfinite(max_parasitic_ratio)))
    throw std::invalid_argument("force-torque allocator: max_parasitic_ratio must be finite and >= 0");
  const auto [v1, v2] = lateral_axes(u);
  const int n = size();
  Eigen::Matrix<double, 1, Eigen::Dynamic> along(n);
  Eigen::MatrixXd lateral(4, n);
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d d = D_.col(j);
    along[j] = u.dot(d);
    const double slack = max_parasitic_ratio * along[j];
    lateral(0, j) = v1.dot(d) - slack;   //  v1 . D F <= ratio (u . D F)
    lateral(1, j) = -v1.dot(d) - slack;  // -v1 . D F <= ratio (u . D F)
    lateral(2, j) = v2.dot(d) - slack;
    lateral(3, j) = -v2.dot(d) - slack;
  }
  clp().maximize(along, lateral, A_, torque, f_max_, cost_, scale_, out.thrust);
  const double f_u = u.dot(D_ * out.thrust.cwiseMax(0.0).cwiseMin(f_max_));
  finish(u, f_u, max_parasitic_ratio * f_u, torque, out);
}

}  // namespace satlayout::thrusters
