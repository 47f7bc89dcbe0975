#pragma once
// Control allocation (SPEC §2.2): given a torque demand M, thrusts F with
// 0 <= F_i <= F_max_i and A F ~ M. One interface for every method; the
// methods live in their own units (pinv_allocator, redistributed_allocator,
// lp_allocator). Storage is fixed-size (kMaxThrusters) so allocate() never
// touches the heap.

#include "satlayout/thrusters/thruster_config.hpp"

#include "satlayout/core/enum_names.hpp"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <string_view>

namespace satlayout::thrusters {

using ThrustVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxThrusters, 1>;               //!< [N]
using TorqueMatrix = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxThrusters>;  //!< [N*m/N]

enum class AllocationMethod { pinv, redistributed, lp };

enum class AllocationStatus {
  exact,         //!< |A F - M| within the allocator's tolerance
  approximate,   //!< error left; the method does not decide whether M is attainable (pinv)
  unattainable,  //!< M lies outside the attainable moment set; F is the method's least-error answer
};

struct AllocationResult {
  ThrustVector thrust;                                  //!< [N] F, 0 <= F_i <= F_max_i
  Eigen::Vector3d achieved = Eigen::Vector3d::Zero();  //!< [N*m] A F, body axes about the CoM
  double error = 0;                                     //!< [N*m] |A F - M|_2
  AllocationStatus status = AllocationStatus::exact;
};

inline constexpr EnumNames<AllocationMethod, 3> kAllocationMethodNames{
    "allocation method",
    {{{AllocationMethod::pinv, "pinv"}, {AllocationMethod::redistributed, "redistributed"}, {AllocationMethod::lp, "lp"}}}};
constexpr const auto& enum_names(AllocationMethod) { return kAllocationMethodNames; }
inline constexpr EnumNames<AllocationStatus, 3> kAllocationStatusNames{
    "allocation status",
    {{{AllocationStatus::exact, "exact"},
      {AllocationStatus::approximate, "approximate"},
      {AllocationStatus::unattainable, "unattainable"}}}};
constexpr const auto& enum_names(AllocationStatus) { return kAllocationStatusNames; }

// Which solver the lp method uses: the dense bounded simplex written for
// three rows (fast path, default) or COIN-OR Clp (reference).
enum class LpSolver { fast, clp };

struct AllocatorOptions {
  LpSolver lp_solver = LpSolver::fast;
  bool warm_start = true;  //!< lp fast path: start from the previous optimal basis when it is still feasible
};

class Allocator {
 public:
  virtual ~Allocator() = default;
  Allocator(const Allocator&) = delete;
  Allocator& operator=(const Allocator&) = delete;

  // Allocates `demand` [N*m]; fills thrust, achieved, error, status.
  void allocate(const Eigen::Vector3d& demand, AllocationResult& out);
  AllocationResult allocate(const Eigen::Vector3d& demand) {
    AllocationResult r;
    allocate(demand, r);
    return r;
  }

  AllocationMethod method() const { return method_; }
  const TorqueMatrix& torque_matrix() const { return A_; }
  const ThrustVector& max_thrust() const { return f_max_; }
  int size() const { return static_cast<int>(f_max_.size()); }
  // Error below which a result counts as exact: 1e-10 of the largest
  // single-thruster torque. [N*m]
  double tolerance() const { return tol_; }

 protected:
  // A: 3 x n torque matrix [N*m/N], f_max: n bounds [N] (0 = failed thruster).
  // Throws std::invalid_argument on sizes, negative or non-finite values.
  Allocator(AllocationMethod method, const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max);
  // Sets out.thrust; out.status may be set to unattainable (others are decided from the error).
  virtual void do_allocate(const Eigen::Vector3d& demand, AllocationResult& out) = 0;

  // A demand whose largest component exceeds kFarDemand times reach_ is
  // handed to the methods scaled down to that size (see allocate()).
  static constexpr double kFarDemand = 1e3;

  AllocationMethod method_;
  TorqueMatrix A_;
  ThrustVector f_max_;
  double tol_ = 0;
  double reach_ = 0;       //!< [N*m] sum of f_max_i |A_i|, a bound on |A F|
  double far_demand_ = 0;  //!< [N*m] kFarDemand * reach_
};

std::unique_ptr<Allocator> make_allocator(AllocationMethod method, const Eigen::Matrix3Xd& A,
                                          const Eigen::VectorXd& f_max, const AllocatorOptions& options = {});

}  // namespace satlayout::thrusters
