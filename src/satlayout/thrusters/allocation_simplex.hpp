#pragma once
// The fuel-optimal allocation LP, solved by a dense bounded primal simplex
// written for its shape: 3 equality rows, n thrust columns with bounds
// [0, F_max] and 6 error columns (p_k, q_k >= 0, A F + p - q = M):
//   lexicographically  min sum(p + q)  (the L1 error), then  min sum F.
// Lexicographic pricing (a column enters if it lowers the error, or keeps it
// and lowers the fuel) solves both stages in one run. The 3 x 3 basis is
// refactored at every pivot. Dantzig pricing, Bland's rule after 50 pivots
// (no cycling), a hard cap after which solve() reports failure so the caller
// can fall back to Clp. Warm start: the previous optimal basis is reused when
// it is primal feasible for the new demand. Fixed-size storage, no heap.

#include "satlayout/thrusters/allocation.hpp"

#include <array>

namespace satlayout::thrusters {

class AllocationSimplex {
 public:
  AllocationSimplex(const TorqueMatrix& A, const ThrustVector& f_max);

  // F receives the optimum. Returns false if the pivot cap was hit (F is then
  // the last feasible point, within bounds but maybe not optimal).
  bool solve(const Eigen::Vector3d& demand, ThrustVector& F, bool warm_start);
  int last_pivots() const { return pivots_; }
  bool last_was_warm() const { return warm_; }  //!< the last solve started from the previous basis
  double last_l1_error() const { return l1_error_; }  //!< [N*m]

 private:
  enum class At : unsigned char { lower, upper, basic };
  Eigen::Vector3d column(int j) const;
  double upper(int j) const;
  void cold_basis(const Eigen::Vector3d& demand);
  // Basis inverse and basic values for the current basis; false if singular.
  bool factor(const Eigen::Vector3d& demand);

  int n_;
  TorqueMatrix A_;
  ThrustVector u_;
  std::array<int, 3> basis_{};
  std::array<At, kMaxThrusters + 6> at_{};
  Eigen::Matrix3d binv_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d xb_ = Eigen::Vector3d::Zero();
  bool have_basis_ = false;
  bool warm_ = false;
  int pivots_ = 0;
  double l1_error_ = 0;
  double feas_tol_ = 0;
};

}  // namespace satlayout::thrusters
