#include "satlayout/thrusters/allocation.hpp"

#include "satlayout/thrusters/lp_allocator.hpp"
#include "satlayout/thrusters/pinv_allocator.hpp"
#include "satlayout/thrusters/redistributed_allocator.hpp"

#include <fmt/format.h>

#include "satlayout/core/vector_math.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace satlayout::thrusters {

Allocator::Allocator(AllocationMethod method, const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max)
    : method_(method) {
  if (A.cols() != f_max.size()) throw std::invalid_argument("allocator: A and f_max sizes differ");
  if (A.cols() < 1 || A.cols() > kMaxThrusters)
    throw std::invalid_argument(fmt::format("allocator: 1 to {} thrusters supported, got {}", kMaxThrusters, A.cols()));
  if (!A.allFinite() || !f_max.allFinite() || (f_max.array() < 0).any())
    throw std::invalid_argument("allocator: A must be finite and 0 <= f_max < inf");
  A_ = A;
  f_max_ = f_max;
  double scale = 0;
  for (Eigen::Index i = 0; i < A.cols(); ++i) scale = std::max(scale, f_max[i] * A.col(i).norm());
  tol_ = 1e-10 * std::max(scale, 1e-300);
  reach_ = 0;
  for (Eigen::Index i = 0; i < A.cols(); ++i) reach_ += f_max[i] * A.col(i).norm();
  far_demand_ = kFarDemand * reach_;
}

void Allocator::allocate(const Eigen::Vector3d& demand, AllocationResult& out) {
  out.status = AllocationStatus::exact;
  out.thrust.resize(f_max_.size());
  if (!demand.allFinite()) throw std::invalid_argument("allocator: the torque demand must be finite");
  // A demand far beyond the largest torque the set can give (|A F| <= reach_)
  // is unattainable whatever its size; the methods see it scaled down to
  // kFarDemand * reach_ along the same direction, where their numbers stay
  // well conditioned (Clp asserts from 1e100), and give the least-error
  // answer for that direction. Only the error is taken against the true demand.
  const double largest = demand.cwiseAbs().maxCoeff();
  const bool far = largest > far_demand_;
  if (reach_ == 0 && largest > 0) {
    out.thrust.setZero();  // no thruster can act: zero thrust is the least-error answer
    out.status = AllocationStatus::unattainable;
  } else {
    do_allocate(far ? Eigen::Vector3d(demand / largest * far_demand_) : demand, out);
  }
  // Every method promises 0 <= F <= F_max; clamping here only removes round-off.
  out.thrust = out.thrust.cwiseMax(0.0).cwiseMin(f_max_);
  out.achieved = A_ * out.thrust;
  // Scaled before squaring, so a finite demand up to ~1e308 N*m gives a finite error.
  out.error = std::min(safe_norm(out.achieved - demand), std::numeric_limits<double>::max());
  if (far) out.status = AllocationStatus::unattainable;
  if (out.error <= tol_)
    out.status = AllocationStatus::exact;
  else if (out.status == AllocationStatus::exact)
    out.status = AllocationStatus::approximate;
}

std::unique_ptr<Allocator> make_allocator(AllocationMethod method, const Eigen::Matrix3Xd& A,
                                          const Eigen::VectorXd& f_max, const AllocatorOptions& options) {
  switch (method) {
    case AllocationMethod::pinv: return std::make_unique<PinvAllocator>(A, f_max);
    case AllocationMethod::redistributed: return std::make_unique<RedistributedAllocator>(A, f_max);
    case AllocationMethod::lp: return std::make_unique<LpAllocator>(A, f_max, options);
  }
  throw std::invalid_argument("unknown allocation method");
}

}  // namespace satlayout::thrusters
