#pragma once
// The fuel-optimal allocation LP solved by COIN-OR Clp: the reference the
// fast path (AllocationSimplex) is held to, and its fallback. Two solves:
//   1. min sum(p + q)  s.t. A F + p - q = M, 0 <= F <= F_max, p, q >= 0
//   2. min sum F       with, in addition, sum(p + q) <= e1 (1 + 1e-12) + tiny
// One Clp model per object, warm-started from the previous solve. Allocates
// on the heap (Clp does); not for hot loops.

#include "satlayout/thrusters/allocation.hpp"

#include <memory>

namespace satlayout::thrusters {

class ClpAllocationLp {
 public:
  ClpAllocationLp(const TorqueMatrix& A, const ThrustVector& f_max);
  ~ClpAllocationLp();
  ClpAllocationLp(const ClpAllocationLp&) = delete;
  ClpAllocationLp& operator=(const ClpAllocationLp&) = delete;

  // F receives the lexicographic optimum; throws std::runtime_error if Clp
  // does not prove optimality.
  void solve(const Eigen::Vector3d& demand, ThrustVector& F);
  double last_l1_error() const { return l1_error_; }  //!< [N*m] stage-1 optimum
  // [N/(N*m)] fuel saved per unit of extra L1 error at the stage-2 optimum
  // (|dual| of the error budget row). Stage 2 may use the budget's slack and
  // Clp's primal tolerance, so its fuel is below the exact lexicographic
  // optimum by up to this rate times the extra error it used.
  double last_fuel_per_error() const { return fuel_per_error_; }

 private:
  struct Model;
  std::unique_ptr<Model> model_;
  int n_;
  double scale_;
  double l1_error_ = 0;
  double fuel_per_error_ = 0;
};

}  // namespace satlayout::thrusters
