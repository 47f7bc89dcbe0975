#pragma once
// Minimum-norm allocation F = A^+ M (study T eq. 12), then clipped to
// [0, F_max]. A^+ comes from a complete orthogonal decomposition of A (rank
// revealing, no explicit inverse of A A^T) computed once; each allocation is
// one 12 x 3 product. Failed thrusters (F_max = 0) are left out of A^+.

#include "satlayout/thrusters/allocation.hpp"

namespace satlayout::thrusters {

class PinvAllocator final : public Allocator {
 public:
  PinvAllocator(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max);

 private:
  void do_allocate(const Eigen::Vector3d& demand, AllocationResult& out) override;
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxThrusters, 3> pinv_;  //!< A^+, n x 3 [N/(N*m)]
};

}  // namespace satlayout::thrusters
