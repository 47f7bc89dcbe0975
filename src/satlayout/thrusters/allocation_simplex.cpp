#include "satlayout/thrusters/allocation_simplex.hpp"

#include <Eigen/LU>

#include <cmath>
#include <limits>

namespace satlayout::thrusters {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCostTol = 1e-11;  // reduced costs are O(1): costs and weights are O(1)
constexpr int kDantzigPivots = 50;
constexpr int kMaxPivots = 500;

}  // namespace

template <int Rows>
LexicographicSimplex<Rows>::LexicographicSimplex(const Columns& columns, const Values& upper, const Values& cost,
                                                 const Column& error_weight, double scale)
    : n_(static_cast<int>(columns.cols())), C_(columns), u_(upper), c_(cost), w_(error_weight) {
  feas_tol_ = 1e-12 * std::max(scale, 1e-300);
}

// Columns 0..n-1: structural; n..n+R-1: p_k = +e_k; n+R..n+2R-1: q_k = -e_k.
template <int Rows>
typename LexicographicSimplex<Rows>::Column LexicographicSimplex<Rows>::column(int j) const {
  if (j < n_) return C_.col(j);
  Column e = Column::Zero();
  e[(j - n_) % Rows] = j < n_ + Rows ? 1.0 : -1.0;
  return e;
}

template <int Rows>
double LexicographicSimplex<Rows>::upper(int j) const {
  return j < n_ ? u_[j] : kInf;
}

template <int Rows>
double LexicographicSimplex<Rows>::primary_cost(int j) const {
  return j >= n_ ? w_[(j - n_) % Rows] : 0.0;
}

template <int Rows>
double LexicographicSimplex<Rows>::secondary_cost(int j) const {
  return j < n_ ? c_[j] : 0.0;
}

template <int Rows>
void LexicographicSimplex<Rows>::cold_basis(const Column& rhs) {
  for (int j = 0; j < n_ + 2 * Rows; ++j) at_[j] = At::lower;
  for (int k = 0; k < Rows; ++k) {
    basis_[k] = rhs[k] >= 0 ? n_ + k : n_ + Rows + k;
    at_[basis_[k]] = At::basic;
  }
}

template <int Rows>
bool LexicographicSimplex<Rows>::factor(const Column& rhs) {
  Eigen::Matrix<double, Rows, Rows> B;
  double size = 1;
  for (int k = 0; k < Rows; ++k) B.col(k) = column(basis_[k]);
  if constexpr (Rows == 3) {
    const double det = B.determinant();
    size = B.col(0).norm() * B.col(1).norm() * B.col(2).norm();
    if (!(std::abs(det) > 1e-13 * size)) return false;
    binv_ = B.inverse();
  } else {
    for (int k = 0; k < Rows; ++k) size *= B.col(k).norm();
    const Eigen::PartialPivLU<Eigen::Matrix<double, Rows, Rows>> lu(B);
    if (!(std::abs(lu.determinant()) > 1e-13 * size)) return false;
    binv_ = lu.inverse();
  }
  Column b = rhs;
  for (int j = 0; j < n_; ++j)
    if (at_[j] == At::upper) b -= u_[j] * C_.col(j);
  xb_ = binv_ * b;
  return true;
}

template <int Rows>
int LexicographicSimplex<Rows>::price(bool bland) const {
  // Duals of both objectives: y = B^-T c_B.
  Column c1, c2;
  for (int k = 0; k < Rows; ++k) {
    c1[k] = primary_cost(basis_[k]);
    c2[k] = secondary_cost(basis_[k]);
  }
  const Column y1 = binv_.transpose() * c1;
  const Column y2 = binv_.transpose() * c2;
  int enter = -1;
  bool enter_primary = false;
  double best = 0;
  for (int j = 0; j < n_ + 2 * Rows; ++j) {
    if (at_[j] == At::basic) continue;
    if (j < n_ && !(u_[j] > 0)) continue;  // fixed at 0 (a failed thruster, a zero slack range)
    double d1, d2;
    if (j < n_) {
      d1 = -y1.dot(C_.col(j));
      d2 = c_[j] - y2.dot(C_.col(j));
    } else {
      const int k = (j - n_) % Rows;
      const double s = j < n_ + Rows ? 1.0 : -1.0;
      d1 = w_[k] - s * y1[k];
      d2 = -s * y2[k];
    }
    // Moving up from the lower bound wants negative reduced costs, down from the upper positive.
    const double sign = at_[j] == At::lower ? 1.0 : -1.0;
    d1 *= sign;
    d2 *= sign;
    const bool primary = d1 < -kCostTol;
    const bool secondary = !primary && d1 <= kCostTol && d2 < -kCostTol;
    if (!primary && !secondary) continue;
    if (bland) return j;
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
  return enter;
}

template <int Rows>
bool LexicographicSimplex<Rows>::pivot(int enter, bool bland) {
  const double dir = at_[enter] == At::lower ? 1.0 : -1.0;
  const Column w = binv_ * column(enter);
  // x_B(theta) = x_B - dir * theta * w: the first basic variable to hit a bound leaves.
  int leave = -1;
  bool leave_to_upper = false;
  double t_min = kInf, leave_piv = 0;
  for (int k = 0; k < Rows; ++k) {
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
  if (flip <= t_min) leave = -1;  // the entering column reaches its other bound first
  const double theta = std::min(flip, t_min);
  if (!(theta < kInf)) return false;  // unbounded: impossible for these LPs, so a numerical failure
  if (leave < 0) {
    at_[enter] = at_[enter] == At::lower ? At::upper : At::lower;
  } else {
    at_[basis_[leave]] = leave_to_upper ? At::upper : At::lower;
    basis_[leave] = enter;
    at_[enter] = At::basic;
  }
  return true;
}

template <int Rows>
void LexicographicSimplex<Rows>::read_point(Values& x) {
  x.resize(n_);
  for (int j = 0; j < n_; ++j) x[j] = at_[j] == At::upper ? u_[j] : 0.0;
  l1_error_ = 0;
  for (int k = 0; k < Rows; ++k) {
    const int j = basis_[k];
    if (j < n_)
      x[j] = std::clamp(xb_[k], 0.0, u_[j]);
    else
      l1_error_ += w_[(j - n_) % Rows] * std::max(xb_[k], 0.0);
  }
}

template <int Rows>
bool LexicographicSimplex<Rows>::solve(const Column& rhs, Values& x, bool warm_start) {
  bool warm = false;
  if (warm_start && have_basis_ && factor(rhs)) {
    warm = true;
    for (int k = 0; k < Rows; ++k)
      if (xb_[k] < -feas_tol_ || xb_[k] > upper(basis_[k]) + feas_tol_) warm = false;
  }
  if (!warm) {
    cold_basis(rhs);
    factor(rhs);  // +-identity: never singular
  }
  have_basis_ = true;
  warm_ = warm;
  bool optimal = false;
  for (pivots_ = 0; pivots_ < kMaxPivots; ++pivots_) {
    const bool bland = pivots_ >= kDantzigPivots;
    const int enter = price(bland);
    if (enter < 0) {
      optimal = true;
      break;
    }
    if (!pivot(enter, bland)) return false;
    if (!factor(rhs)) {
      have_basis_ = false;
      return false;
    }
  }
  read_point(x);
  if (!optimal) have_basis_ = false;
  return optimal;
}

template class LexicographicSimplex<3>;
template class LexicographicSimplex<6>;

namespace {

double torque_scale(const TorqueMatrix& A, const ThrustVector& f_max) {
  double scale = 0;
  for (Eigen::Index j = 0; j < A.cols(); ++j) scale = std::max(scale, f_max[j] * A.col(j).cwiseAbs().maxCoeff());
  return scale;
}

}  // namespace

AllocationSimplex::AllocationSimplex(const TorqueMatrix& A, const ThrustVector& f_max)
    : lp_(A, f_max, LexicographicSimplex<3>::Values::Ones(A.cols()), Eigen::Vector3d::Ones(), torque_scale(A, f_max)) {}

bool AllocationSimplex::solve(const Eigen::Vector3d& demand, ThrustVector& F, bool warm_start) {
  const bool optimal = lp_.solve(demand, x_, warm_start);
  F = x_;
  return optimal;
}

}  // namespace satlayout::thrusters
