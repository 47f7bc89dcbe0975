#include "satlayout/thrusters/allocation_simplex.hpp"

#include <cmath>
#include <limits>

namespace satlayout::thrusters {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCostTol = 1e-11;  // reduced costs are O(1): costs are 0 or 1
constexpr int kDantzigPivots = 50;
constexpr int kMaxPivots = 500;

}  // namespace

AllocationSimplex::AllocationSimplex(const TorqueMatrix& A, const ThrustVector& f_max)
    : n_(static_cast<int>(A.cols())), A_(A), u_(f_max) {
  double scale = 0;
  for (int j = 0; j < n_; ++j) scale = std::max(scale, u_[j] * A_.col(j).cwiseAbs().maxCoeff());
  feas_tol_ = 1e-12 * std::max(scale, 1e-300);
}

// Columns 0..n-1: thrusters a_j; n..n+2: p_k = +e_k; n+3..n+5: q_k = -e_k.
Eigen::Vector3d AllocationSimplex::column(int j) const {
  if (j < n_) return A_.col(j);
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[(j - n_) % 3] = j < n_ + 3 ? 1.0 : -1.0;
  return e;
}

double AllocationSimplex::upper(int j) const { return j < n_ ? u_[j] : kInf; }

void AllocationSimplex::cold_basis(const Eigen::Vector3d& demand) {
  for (int j = 0; j < n_ + 6; ++j) at_[j] = At::lower;
  for (int k = 0; k < 3; ++k) {
    basis_[k] = demand[k] >= 0 ? n_ + k : n_ + 3 + k;
    at_[basis_[k]] = At::basic;
  }
}

bool AllocationSimplex::factor(const Eigen::Vector3d& demand) {
  Eigen::Matrix3d B;
  for (int k = 0; k < 3; ++k) B.col(k) = column(basis_[k]);
  const double det = B.determinant();
  const double size = B.col(0).norm() * B.col(1).norm() * B.col(2).norm();
  if (!(std::abs(det) > 1e-13 * size)) return false;
  binv_ = B.inverse();
  Eigen::Vector3d rhs = demand;
  for (int j = 0; j < n_; ++j)
    if (at_[j] == At::upper) rhs -= u_[j] * A_.col(j);
  xb_ = binv_ * rhs;
  return true;
}

bool AllocationSimplex::solve(const Eigen::Vector3d& demand, ThrustVector& F, bool warm_start) {
  bool warm = false;
  if (warm_start && have_basis_ && factor(demand)) {
    warm = true;
    for (int k = 0; k < 3; ++k)
      if (xb_[k] < -feas_tol_ || xb_[k] > upper(basis_[k]) + feas_tol_) warm = false;
  }
  if (!warm) {
    cold_basis(demand);
    factor(demand);  // +-identity: never singular
  }
  have_basis_ = true;
  warm_ = warm;
  bool optimal = false;
  for (pivots_ = 0; pivots_ < kMaxPivots; ++pivots_) {
    // Duals of both objectives: y = B^-T c_B.
    Eigen::Vector3d c1, c2;
    for (int k = 0; k < 3; ++k) {
      c1[k] = basis_[k] >= n_ ? 1.0 : 0.0;
      c2[k] = basis_[k] < n_ ? 1.0 : 0.0;
    }
    const Eigen::Vector3d y1 = binv_.transpose() * c1;
    const Eigen::Vector3d y2 = binv_.transpose() * c2;
    const bool bland = pivots_ >= kDantzigPivots;
    int enter = -1;
    bool enter_primary = false;
    double best = 0;
    for (int j = 0; j < n_ + 6 && !(bland && enter >= 0); ++j) {
      if (at_[j] == At::basic) continue;
      if (j < n_ && !(u_[j] > 0)) continue;  // failed thruster: fixed at 0
      double d1, d2;
      if (j < n_) {
        d1 = -y1.dot(A_.col(j));
        d2 = 1.0 - y2.dot(A_.col(j));
      } else {
        const int k = (j - n_) % 3;
        const double s = j < n_ + 3 ? 1.0 : -1.0;
        d1 = 1.0 - s * y1[k];
        d2 = -s * y2[k];
      }
      // Moving up from the lower bound wants negative reduced costs, down from the upper positive.
      const double sign = at_[j] == At::lower ? 1.0 : -1.0;
      d1 *= sign;
      d2 *= sign;
      const bool primary = d1 < -kCostTol;
      const bool secondary = !primary && d1 <= kCostTol && d2 < -kCostTol;
      if (!primary && !secondary) continue;
      if (bland) {
        enter = j;
        break;
      }
      // Dantzig on the error first; fuel only when no column lowers the error.
      if (primary && (!enter_primary || -d1 > best)) {
        enter = j;
        enter_primary = true;
        best = -d1;
      } else if (secondary && !enter_primary && -d2 > best) {
        enter = j;
        best = -d2;
      }
    }
    if (enter < 0) {
      optimal = true;
      break;
    }
    const double dir = at_[enter] == At::lower ? 1.0 : -1.0;
    const Eigen::Vector3d w = binv_ * column(enter);
    // x_B(theta) = x_B - dir * theta * w: the first basic variable to hit a bound leaves.
    int leave = -1;
    bool leave_to_upper = false;
    double t_min = kInf, leave_piv = 0;
    for (int k = 0; k < 3; ++k) {
      const double rate = -dir * w[k];
      constexpr double kPivotTol = 1e-11;
      double t = kInf;
      bool to_upper = false;
      if (rate < -kPivotTol) {
        t = std::max(xb_[k], 0.0) / -rate;
      } else if (rate > kPivotTol && upper(basis_[k]) < kInf) {
        t = std::max(upper(basis_[k]) - xb_[k], 0.0) / rate;
        to_upper = true;
      } else {
        continue;
      }
      // Ties: the larger pivot is the stabler one; in Bland mode the smaller index.
      const double tie = 1e-13 * std::max(1.0, t);
      const bool wins = leave < 0 || t < t_min - tie ||
                        (t <= t_min + tie && (bland ? basis_[k] < basis_[leave] : std::abs(rate) > leave_piv));
      if (wins) {
        leave = k;
        t_min = t;
        leave_to_upper = to_upper;
        leave_piv = std::abs(rate);
      }
    }
    const double flip = upper(enter);
    if (flip <= t_min) leave = -1;  // the entering thruster reaches its other bound first
    const double theta = std::min(flip, t_min);
    if (!(theta < kInf)) return false;  // unbounded: impossible for this LP, so a numerical failure
    if (leave < 0) {
      at_[enter] = at_[enter] == At::lower ? At::upper : At::lower;
    } else {
      at_[basis_[leave]] = leave_to_upper ? At::upper : At::lower;
      basis_[leave] = enter;
      at_[enter] = At::basic;
    }
    if (!factor(demand)) {
      have_basis_ = false;
      return false;
    }
  }
  // Read the point off the basis.
  F.resize(n_);
  for (int j = 0; j < n_; ++j) F[j] = at_[j] == At::upper ? u_[j] : 0.0;
  l1_error_ = 0;
  for (int k = 0; k < 3; ++k) {
    const int j = basis_[k];
    if (j < n_)
      F[j] = std::clamp(xb_[k], 0.0, u_[j]);
    else
      l1_error_ += std::max(xb_[k], 0.0);
  }
  if (!optimal) have_basis_ = false;
  return optimal;
}

}  // namespace satlayout::thrusters
