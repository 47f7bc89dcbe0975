#pragma once
// The allocation LPs, solved by a dense bounded primal simplex written for
// their shape: R equality rows (3 for torque allocation, 6 for force and
// torque), m structural columns x_j in [0, u_j] (thrusters, and bounded slack
// columns) and 2R error columns (p_k, q_k >= 0, C x + p - q = b):
//   lexicographically  min sum w_k (p_k + q_k)  (the weighted L1 error),
//   then               min sum c_j x_j           (the fuel).
// Lexicographic pricing (a column enters if it lowers the error, or keeps it
// and lowers the fuel) solves both stages in one run. The R x R basis is
// refactored at every pivot. Dantzig pricing, Bland's rule after 50 pivots
// (no cycling), a hard cap after which solve() reports failure so the caller
// can fall back to Clp. Warm start: the previous optimal basis is reused when
// it is primal feasible for the new right-hand side. An upper bound may be
// +inf. Fixed-size storage, no heap.
//
// AllocationSimplex is the torque LP (R = 3, thrusters only, unit weights and
// costs: min |A F - M|_1, then min sum F).

#include "satlayout/thrusters/allocation.hpp"

#include <array>

namespace satlayout::thrusters {

template <int Rows>
class LexicographicSimplex {
 public:
  static constexpr int kMaxColumns = kMaxThrusters + 2;  //!< thrusters plus two bounded slack columns
  using Column = Eigen::Matrix<double, Rows, 1>;
  using Columns = Eigen::Matrix<double, Rows, Eigen::Dynamic, 0, Rows, kMaxColumns>;
  using Values = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxColumns, 1>;

  // columns: Rows x m; upper: m bounds >= 0 (0 fixes a column at 0, +inf is
  // allowed); cost: m fuel costs; error_weight: Rows positive weights;
  // scale: the size of a typical column times its bound (the feasibility
  // tolerance is 1e-12 of it).
  LexicographicSimplex(const Columns& columns, const Values& upper, const Values& cost, const Column& error_weight,
                       double scale);

  // x receives the optimum. Returns false if the pivot cap was hit or the
  // basis went singular (x is then the last point, within bounds but maybe
  // not optimal).
  bool solve(const Column& rhs, Values& x, bool warm_start);
  int last_pivots() const { return pivots_; }
  bool last_was_warm() const { return warm_; }  //!< the last solve started from the previous basis
  double last_l1_error() const { return l1_error_; }  //!< optimal sum w_k (p_k + q_k)

 private:
  enum class At : unsigned char { lower, upper, basic };
  Column column(int j) const;
  double upper(int j) const;
  double primary_cost(int j) const;
  double secondary_cost(int j) const;
  void cold_basis(const Column& rhs);
  // Basis inverse and basic values for the current basis; false if singular.
  bool factor(const Column& rhs);
  // The entering column (or -1 when optimal) and whether it lowers the error.
  int price(bool bland) const;
  // Moves along the entering column; false if the step is unbounded.
  bool pivot(int enter, bool bland);
  void read_point(Values& x);

  int n_;
  Columns C_;
  Values u_, c_;
  Column w_;
  std::array<int, Rows> basis_{};
  std::array<At, kMaxColumns + 2 * Rows> at_{};
  Eigen::Matrix<double, Rows, Rows> binv_ = Eigen::Matrix<double, Rows, Rows>::Identity();
  Column xb_ = Column::Zero();
  bool have_basis_ = false;
  bool warm_ = false;
  int pivots_ = 0;
  double l1_error_ = 0;
  double feas_tol_ = 0;
};

extern template class LexicographicSimplex<3>;
extern template class LexicographicSimplex<6>;

class AllocationSimplex {
 public:
  AllocationSimplex(const TorqueMatrix& A, const ThrustVector& f_max);

  // F receives the optimum. Returns false if the pivot cap was hit (F is then
  // the last feasible point, within bounds but maybe not optimal).
  bool solve(const Eigen::Vector3d& demand, ThrustVector& F, bool warm_start);
  int last_pivots() const { return lp_.last_pivots(); }
  bool last_was_warm() const { return lp_.last_was_warm(); }  //!< the last solve started from the previous basis
  double last_l1_error() const { return lp_.last_l1_error(); }  //!< [N*m]

 private:
  LexicographicSimplex<3> lp_;
  LexicographicSimplex<3>::Values x_;
};

}  // namespace satlayout::thrusters
