#include "satlayout/thrusters/lp_allocator.hpp"

namespace satlayout::thrusters {

LpAllocator::LpAllocator(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max, const AllocatorOptions& options)
    : Allocator(AllocationMethod::lp, A, f_max), options_(options), simplex_(A_, f_max_) {}

LpAllocator::~LpAllocator() = default;

ClpAllocationLp& LpAllocator::clp() {
  if (!clp_) clp_ = std::make_unique<ClpAllocationLp>(A_, f_max_);
  return *clp_;
}

void LpAllocator::do_allocate(const Eigen::Vector3d& demand, AllocationResult& out) {
  if (options_.lp_solver == LpSolver::fast && simplex_.solve(demand, out.thrust, options_.warm_start)) {
    l1_error_ = simplex_.last_l1_error();
  } else {
    if (options_.lp_solver == LpSolver::fast) ++fallbacks_;
    clp().solve(demand, out.thrust);
    l1_error_ = clp().last_l1_error();
  }
  if (l1_error_ > tol_) out.status = AllocationStatus::unattainable;
}

}  // namespace satlayout::thrusters
