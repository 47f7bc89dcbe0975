#pragma once
// Force and torque allocation (SPEC §5.2): thrusts F, 0 <= F_i <= F_max_i,
// with [D; A] F = [f; tau] about a given CoM. The force demand f names a
// direction u = f / |f| and a size |f|; across u the force may carry a
// bounded parasitic part: each of its two components (along the lateral axes
// of lateral_axes(u)) within max_parasitic_ratio * |f| (0: D F = f exactly).
//
// Three questions, one allocator (docs/propulsion.md):
//  - allocate(): least propellant for the demand; an unattainable demand gets
//    the least weighted L1 error first (force rows per N, torque rows per N*m
//    over the largest arm), then least propellant. Fast path: the 6-row
//    bounded simplex (LexicographicSimplex<6>); COIN-OR Clp as the reference
//    (LpSolver::clp) and the fallback.
//  - allocate_burn(): a pure ΔV burn along u with the torque held at zero:
//    the least-propellant thrust pattern per newton along u (the LP without
//    upper bounds, which is homogeneous), scaled so that the busiest thruster
//    is on for the whole control period. The others are off-pulsed to hold
//    the attitude.
//  - maximize_force() ("best effort"): the largest force along u with the
//    torque held (least torque error first), the parasitic force bounded as
//    above, then least propellant at that force. Clp.
// The LP's propellant is sum F_i / c_i, written as sum (c_max / c_i) F_i so
// that it is sum F for thrusters of one Isp (the torque LP's objective).
// Statuses are the torque allocators' (allocation.hpp). Storage is
// fixed-size: allocate() and allocate_burn() on the fast path do not touch
// the heap.

#include "satlayout/thrusters/allocation.hpp"

#include <memory>

namespace satlayout::thrusters {

using ForceMatrix = TorqueMatrix;  //!< 3 x n, D = [d_1 ... d_n] (unit directions)

struct ForceTorqueDemand {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   //!< [N] f, body axes
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  //!< [N*m] tau about the CoM
  double max_parasitic_ratio = 0;  //!< each lateral force component within this fraction of |f|
};

struct ForceTorqueResult {
  ThrustVector thrust;                                        //!< [N] F, 0 <= F_i <= F_max_i
  Eigen::Vector3d force = Eigen::Vector3d::Zero();            //!< [N] D F
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();           //!< [N*m] A F about the CoM
  double along = 0;                                           //!< [N] u . D F
  Eigen::Vector3d parasitic_force = Eigen::Vector3d::Zero();  //!< [N] D F - (u . D F) u
  double force_error = 0;   //!< [N] distance of D F from the demanded force set
  double torque_error = 0;  //!< [N*m] |A F - tau|
  double efficiency = 0;    //!< u . D F / sum F (cosine and off-pulsing losses); 0 when sum F = 0
  AllocationStatus status = AllocationStatus::exact;
};

// Two unit vectors completing u to a right-handed orthonormal frame
// (u, v1, v2): v1 = u x e / |u x e| with e the body axis least aligned with
// u, v2 = u x v1. The lateral components of a force are its parts along them.
std::pair<Eigen::Vector3d, Eigen::Vector3d> lateral_axes(const Eigen::Vector3d& u);

class ClpForceTorqueLp;

class ForceTorqueAllocator {
 public:
  // D: 3 x n unit directions, A: 3 x n torque matrix about the CoM [N*m/N],
  // f_max: n bounds [N] (0 = failed thruster), isp: n exhaust velocities
  // [N*s/kg] (empty: all equal). Throws std::invalid_argument on sizes,
  // negative or non-finite values.
  ForceTorqueAllocator(const Eigen::Matrix3Xd& D, const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max,
                       const Eigen::VectorXd& isp = {}, const AllocatorOptions& options = {});
  // The configuration about com_B (its thrusters' F_max and Isp).
  ForceTorqueAllocator(const ThrusterConfig& config, const Eigen::Vector3d& com_B, const AllocatorOptions& options = {});
  ~ForceTorqueAllocator();
  ForceTorqueAllocator(const ForceTorqueAllocator&) = delete;
  ForceTorqueAllocator& operator=(const ForceTorqueAllocator&) = delete;

  // A new CoM: the torque matrix about it (same thrusters). No heap.
  void set_torque_matrix(const TorqueMatrix& A);

  void allocate(const ForceTorqueDemand& demand, ForceTorqueResult& out);
  ForceTorqueResult allocate(const ForceTorqueDemand& demand) {
    ForceTorqueResult r;
    allocate(demand, r);
    return r;
  }
  // direction: non-zero (normalised here). Status unattainable when no
  // thrust pattern gives force along u with zero torque (thrust then 0).
  void allocate_burn(const Eigen::Vector3d& direction, double max_parasitic_ratio, ForceTorqueResult& out);
  void maximize_force(const Eigen::Vector3d& direction, const Eigen::Vector3d& torque, double max_parasitic_ratio,
                      ForceTorqueResult& out);

  const ForceMatrix& force_matrix() const { return D_; }
  const TorqueMatrix& torque_matrix() const { return A_; }
  const ThrustVector& max_thrust() const { return f_max_; }
  int size() const { return static_cast<int>(f_max_.size()); }
  double force_tolerance() const { return force_tol_; }    //!< [N] 1e-10 of the largest F_max
  double torque_tolerance() const { return torque_tol_; }  //!< [N*m] 1e-10 of the largest F_max |a_i|
  double arm() const { return arm_; }  //!< [m] largest |a_i|, the torque rows' weight is 1 / arm (1 m if all are 0)
  const ThrustVector& propellant_cost() const { return cost_; }  //!< c_max / c_i
  int fallbacks() const { return fallbacks_; }  //!< fast-path solves handed to Clp

 private:
  // Solves the fuel LP for the force frame (u, v1, v2), along-force f_u,
  // lateral bound b, torque tau; bounded = false drops the upper bounds.
  void solve(const Eigen::Vector3d& u, double f_u, double b, const Eigen::Vector3d& tau, bool bounded, ThrustVector& F);
  // Fills achieved quantities, errors, efficiency and status from out.thrust.
  void finish(const Eigen::Vector3d& u, double f_u, double b, const Eigen::Vector3d& tau, ForceTorqueResult& out) const;
  ClpForceTorqueLp& clp();

  AllocatorOptions options_;
  ForceMatrix D_;
  TorqueMatrix A_;
  ThrustVector f_max_, cost_;
  double force_tol_ = 0, torque_tol_ = 0, arm_ = 1, scale_ = 0;
  std::unique_ptr<ClpForceTorqueLp> clp_;
  int fallbacks_ = 0;
};

}  // namespace satlayout::thrusters
