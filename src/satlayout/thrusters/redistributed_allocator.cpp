#include "satlayout/thrusters/redistributed_allocator.hpp"

#include "satlayout/thrusters/bounded_least_squares.hpp"
#include "satlayout/thrusters/small_linear_algebra.hpp"

#include <array>
#include <cmath>

namespace satlayout::thrusters {
namespace {

enum class Role : unsigned char { active, dropped, pinned };

// h(s) = min over 0 <= F <= u of (F^2 / 2 - F s): the dual's per-thruster term.
double dual_term(double s, double u) {
  if (s <= 0) return 0;
  if (s >= u) return 0.5 * u * u - u * s;
  return -0.5 * s * s;
}

}  // namespace

RedistributedAllocator::RedistributedAllocator(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max)
    : Allocator(AllocationMethod::redistributed, A, f_max) {}

Eigen::Vector3d RedistributedAllocator::greedy(const Eigen::Vector3d& demand, ThrustVector& F) const {
  const int n = size();
  std::array<Role, kMaxThrusters> role;
  for (int i = 0; i < n; ++i) role[i] = f_max_[i] > 0 ? Role::active : Role::dropped;
  F.setZero(n);
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  for (int iter = 0; iter <= n; ++iter) {
    Eigen::Vector3d rest = demand;
    Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
    int active = 0;
    for (int i = 0; i < n; ++i) {
      if (role[i] == Role::pinned) rest -= f_max_[i] * A_.col(i);
      if (role[i] == Role::active) {
        G.noalias() += A_.col(i) * A_.col(i).transpose();
        ++active;
      }
    }
    if (active == 0) break;
    psd_pseudo_solve(G, rest, y);
    bool violated = false;
    for (int i = 0; i < n; ++i) {
      if (role[i] != Role::active) continue;
      const double f = A_.col(i).dot(y);
      F[i] = f;
      if (f < 0) {
        role[i] = Role::dropped;
        violated = true;
      } else if (f > f_max_[i]) {
        role[i] = Role::pinned;
        violated = true;
      }
    }
    if (!violated) break;
  }
  for (int i = 0; i < n; ++i) {
    if (role[i] == Role::dropped) F[i] = 0;
    if (role[i] == Role::pinned) F[i] = f_max_[i];
  }
  return y;
}

bool RedistributedAllocator::min_norm_exact(const Eigen::Vector3d& demand, Eigen::Vector3d y, ThrustVector& F) const {
  const int n = size();
  // Dual: maximise g(y) = y.M + sum h(a_i.y); gradient M - A F(y), F = clamp(A^T y).
  const auto evaluate = [&](const Eigen::Vector3d& yy, ThrustVector& FF, Eigen::Vector3d& grad) {
    double g = yy.dot(demand);
    grad = demand;
    for (int i = 0; i < n; ++i) {
      const double s = A_.col(i).dot(yy);
      g += dual_term(s, f_max_[i]);
      FF[i] = std::clamp(s, 0.0, f_max_[i]);
      grad -= FF[i] * A_.col(i);
    }
    return g;
  };
  double trace_all = 0;
  for (int i = 0; i < n; ++i) trace_all += A_.col(i).squaredNorm();
  ThrustVector trial(n);
  F.resize(n);
  Eigen::Vector3d grad, trial_grad;
  double g = evaluate(y, F, grad);
  for (int it = 0; it < 40; ++it) {
    if (grad.norm() <= 0.1 * tol_) return true;
    Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
    for (int i = 0; i < n; ++i) {
      const double s = A_.col(i).dot(y);
      if (s > 0 && s < f_max_[i]) G.noalias() += A_.col(i) * A_.col(i).transpose();
    }
    // A little regularisation keeps the step defined when few thrusters are free.
    G.diagonal().array() += 1e-10 * trace_all;
    Eigen::Vector3d step;
    psd_pseudo_solve(G, grad, step);
    double t = 1;
    double g_trial = 0;
    int backtracks = 0;
    for (; backtracks < 40; ++backtracks) {
      g_trial = evaluate(y + t * step, trial, trial_grad);
      if (g_trial >= g + 1e-4 * t * step.dot(grad)) break;
      t *= 0.5;
    }
    if (backtracks == 40) return false;
    y += t * step;
    g = g_trial;
    F = trial;
    grad = trial_grad;
  }
  return grad.norm() <= 0.1 * tol_;
}

void RedistributedAllocator::do_allocate(const Eigen::Vector3d& demand, AllocationResult& out) {
  const Eigen::Vector3d y = greedy(demand, out.thrust);
  if ((A_ * out.thrust - demand).norm() <= 0.1 * tol_) {
    last_stage_ = Stage::greedy;
    return;
  }
  bounded_least_squares(A_, f_max_, demand, out.thrust);
  if ((A_ * out.thrust - demand).norm() > tol_) {
    last_stage_ = Stage::least_squares;
    out.status = AllocationStatus::unattainable;
    return;
  }
  ThrustVector F(size());
  if (min_norm_exact(demand, y, F)) {
    out.thrust = F;
    last_stage_ = Stage::min_norm;
  } else {
    last_stage_ = Stage::least_squares;
  }
}

}  // namespace satlayout::thrusters
