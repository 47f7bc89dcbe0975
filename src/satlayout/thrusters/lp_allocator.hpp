#pragma once
// Fuel-optimal allocation (SPEC §2.2): min sum F s.t. A F = M,
// 0 <= F <= F_max; for an unattainable M, least L1 error |A F - M|_1 first,
// then least fuel. Solver: the 3-row bounded simplex (AllocationSimplex,
// default) or COIN-OR Clp (LpSolver::clp, the reference). The fast path falls
// back to Clp if it ever hits its pivot cap.

#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/allocation_simplex.hpp"
#include "satlayout/thrusters/clp_allocation_lp.hpp"

#include <memory>

namespace satlayout::thrusters {

class LpAllocator final : public Allocator {
 public:
  LpAllocator(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max, const AllocatorOptions& options = {});
  ~LpAllocator() override;

  double last_l1_error() const { return l1_error_; }  //!< [N*m] optimal |A F - M|_1
  int fallbacks() const { return fallbacks_; }        //!< fast-path solves handed to Clp

 private:
  void do_allocate(const Eigen::Vector3d& demand, AllocationResult& out) override;
  ClpAllocationLp& clp();

  AllocatorOptions options_;
  AllocationSimplex simplex_;
  std::unique_ptr<ClpAllocationLp> clp_;
  double l1_error_ = 0;
  int fallbacks_ = 0;
};

}  // namespace satlayout::thrusters
