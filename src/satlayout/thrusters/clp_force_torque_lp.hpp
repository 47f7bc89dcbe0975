#pragma once
// The force-and-torque allocation LPs solved by COIN-OR Clp: the reference
// the fast path (LexicographicSimplex<6>) is held to, its fallback, and the
// solver of the best-effort mode. Each solve builds its model afresh and
// solves it in stages. The fuel LP keeps its first stage's optimum as a row
// (relative slack 1e-12 plus 1e-13 of the problem's scale), as
// ClpAllocationLp does; the best effort fixes each stage's columns at their
// optimum (the torque errors, then the force along u), which is exact and
// keeps Clp's restart feasible; with an unattainable torque that keeps the
// first stage's error per axis, not only its sum. Allocates on the heap (Clp
// does); not for hot loops.

#include "satlayout/thrusters/allocation_simplex.hpp"

namespace satlayout::thrusters {

class ClpForceTorqueLp {
 public:
  using Simplex = LexicographicSimplex<6>;

  // The fuel LP in the fast path's form: C x + p - q = rhs, 0 <= x <= upper
  // (+inf allowed), p, q >= 0; min sum w_k (p_k + q_k), then min cost . x.
  // Throws std::runtime_error if Clp does not prove optimality.
  void solve(const Simplex::Columns& C, const Simplex::Values& upper, const Simplex::Values& cost,
             const Simplex::Column& weight, const Simplex::Column& rhs, double scale, Simplex::Values& x);
  double last_l1_error() const { return l1_error_; }  //!< the first stage's optimum

  // Best effort: over 0 <= F <= upper, with the rows `inequalities` . F <= 0
  // held: min |A F - tau|_1, then max along . F, then min cost . F.
  void maximize(const Eigen::Matrix<double, 1, Eigen::Dynamic>& along, const Eigen::MatrixXd& inequalities,
                const TorqueMatrix& A, const Eigen::Vector3d& tau, const ThrustVector& upper, const ThrustVector& cost,
                double scale, ThrustVector& F);

 private:
  double l1_error_ = 0;
};

}  // namespace satlayout::thrusters
