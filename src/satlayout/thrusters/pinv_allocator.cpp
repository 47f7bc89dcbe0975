#include "satlayout/thrusters/pinv_allocator.hpp"

namespace satlayout::thrusters {

PinvAllocator::PinvAllocator(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max)
    : Allocator(AllocationMethod::pinv, A, f_max) {
  Eigen::Matrix3Xd usable = A;
  for (Eigen::Index i = 0; i < A.cols(); ++i)
    if (f_max[i] <= 0) usable.col(i).setZero();
  Eigen::CompleteOrthogonalDecomposition<Eigen::Matrix3Xd> cod(usable);
  // Singular values below 1e-12 of the largest count as zero.
  cod.setThreshold(1e-12);
  pinv_ = cod.pseudoInverse();
}

void PinvAllocator::do_allocate(const Eigen::Vector3d& demand, AllocationResult& out) {
  out.thrust.noalias() = pinv_ * demand;
  out.thrust = out.thrust.cwiseMax(0.0).cwiseMin(f_max_);
}

}  // namespace satlayout::thrusters
