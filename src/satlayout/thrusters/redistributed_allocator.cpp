#include "satlayout/thrusters/redistributed_allocator.hpp"

#include "satlayout/thrusters/bounded_least_squares.hpp"
#include "satlayout/thrusters/small_linear_algebra.hpp"

#include <array>
#include <cmath>

namespace satlayout::thrusters {
namespace {

enum class Role : unsigned char { active, dropped, pinned };

}  // namespace

RedistributedAllocator::RedistributedAllocator(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max)
    : Allocator(AllocationMethod::redistributed, A, f_max) {
  gram_all_.setZero();
  for (int i = 0; i < size(); ++i)
    if (f_max_[i] > 0) gram_all_.noalias() += A_.col(i) * A_.col(i).transpose();
}

void RedistributedAllocator::greedy(const Eigen::Vector3d& demand, ThrustVector& F, bool* pinned) const {
  const int n = size();
  std::array<Role, kMaxThrusters> role;
  int active = 0;
  for (int i = 0; i < n; ++i) {
    role[i] = f_max_[i] > 0 ? Role::active : Role::dropped;
    active += role[i] == Role::active;
  }
  F.setZero(n);
  // G and the demand left for the active set are updated as thrusters leave it.
  Eigen::Matrix3d G = gram_all_;
  Eigen::Vector3d rest = demand;
  Eigen::Vector3d y;
  for (int iter = 0; iter <= n && active > 0; ++iter) {
    psd_pseudo_solve(G, rest, y);
    bool violated = false;
    for (int i = 0; i < n; ++i) {
      if (role[i] != Role::active) continue;
      const double f = A_.col(i).dot(y);
      F[i] = f;
      if (f < 0 || f > f_max_[i]) {
        violated = true;
        role[i] = f < 0 ? Role::dropped : Role::pinned;
        G.noalias() -= A_.col(i) * A_.col(i).transpose();
        if (f > 0) rest -= f_max_[i] * A_.col(i);
        --active;
      }
    }
    if (!violated) break;
  }
  for (int i = 0; i < n; ++i) {
    if (role[i] == Role::dropped) F[i] = 0;
    if (role[i] == Role::pinned) F[i] = f_max_[i];
    pinned[i] = role[i] == Role::pinned;
  }
}

bool RedistributedAllocator::min_norm_exact(const Eigen::Vector3d& demand, ThrustVector& F) const {
  const int n = size();
  enum class At : unsigned char { lower, upper, free };
  std::array<At, kMaxThrusters> at;
  for (int i = 0; i < n; ++i) {
    const double tiny = 1e-14 * f_max_[i];
    at[i] = F[i] <= tiny ? At::lower : (F[i] >= f_max_[i] - tiny ? At::upper : At::free);
    if (!(f_max_[i] > 0)) at[i] = At::lower;
    if (at[i] == At::lower) F[i] = 0;
    if (at[i] == At::upper) F[i] = f_max_[i];
  }
  const double mult_tol = 1e-12;  // on a_i . y, in N
  for (int it = 0; it < 4 * n + 8; ++it) {
    Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = demand;
    for (int i = 0; i < n; ++i) {
      if (at[i] == At::free)
        G.noalias() += A_.col(i) * A_.col(i).transpose();
      else if (at[i] == At::upper)
        rhs -= f_max_[i] * A_.col(i);
    }
    // Minimum-norm point on the working set: P_i = a_i . y for the free thrusters.
    Eigen::Vector3d y;
    psd_pseudo_solve(G, rhs, y);
    double alpha = 1;
    int block = -1;
    double step_norm = 0;
    for (int i = 0; i < n; ++i) {
      if (at[i] != At::free) continue;
      const double p = A_.col(i).dot(y) - F[i];
      step_norm = std::max(step_norm, std::abs(p));
      double a = 1;
      if (F[i] + p < 0)
        a = F[i] / -p;
      else if (F[i] + p > f_max_[i])
        a = (f_max_[i] - F[i]) / p;
      if (a < alpha) {
        alpha = a;
        block = i;
      }
    }
    if (step_norm > 1e-13 * f_max_.maxCoeff()) {
      for (int i = 0; i < n; ++i)
        if (at[i] == At::free) F[i] += alpha * (A_.col(i).dot(y) - F[i]);
      if (block >= 0) {
        at[block] = F[block] < 0.5 * f_max_[block] ? At::lower : At::upper;
        F[block] = at[block] == At::lower ? 0.0 : f_max_[block];
      }
      continue;
    }
    // Stationary on the working set: release the bound with the worst multiplier.
    int release = -1;
    double worst = mult_tol;
    for (int i = 0; i < n; ++i) {
      if (at[i] == At::free || !(f_max_[i] > 0)) continue;
      const double s = A_.col(i).dot(y);
      const double v = at[i] == At::lower ? s : f_max_[i] - s;
      if (v > worst) {
        worst = v;
        release = i;
      }
    }
    if (release < 0) break;
    at[release] = At::free;
  }
  return (A_ * F - demand).norm() <= tol_ && (F.array() >= 0).all() && (F.array() <= f_max_.array()).all();
}

void RedistributedAllocator::do_allocate(const Eigen::Vector3d& demand, AllocationResult& out) {
  std::array<bool, kMaxThrusters> pinned{};
  greedy(demand, out.thrust, pinned.data());
  if ((A_ * out.thrust - demand).norm() <= 0.1 * tol_) {
    last_stage_ = Stage::greedy;
    return;
  }
  // BVLS starts with the greedy's pinned thrusters at F_max: for a saturated
  // demand most of them stay there, which saves most of BVLS's iterations.
  bounded_least_squares(A_, f_max_, demand, out.thrust, pinned.data());
  if ((A_ * out.thrust - demand).norm() > tol_) {
    last_stage_ = Stage::least_squares;
    out.status = AllocationStatus::unattainable;
    return;
  }
  ThrustVector F = out.thrust;
  if (min_norm_exact(demand, F)) {
    out.thrust = F;
    last_stage_ = Stage::min_norm;
  } else {
    last_stage_ = Stage::least_squares;
  }
}

}  // namespace satlayout::thrusters
