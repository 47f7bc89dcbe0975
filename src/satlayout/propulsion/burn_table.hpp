#pragma once
// The ΔV burns a thruster configuration can make along the CoM path as the
// tanks empty (SPEC §5.2, docs/propulsion.md "Burns"). For each burn
// direction and each fill sample (CoM from the caller's function of the
// fill), the force-and-torque allocation gives the least-propellant pattern
// with the torque held at zero about that CoM, the busiest thruster on for
// the whole control period and the others off-pulsed
// (ForceTorqueAllocator::allocate_burn). The pattern is then fired through
// thrusters/firing with the minimum-on-time policy: the fired on-times give
// the force, the torque left (attitude not held by what was commanded), the
// mass flow and the effective exhaust velocity c_eff = (u . force) / mass
// flow that the rocket equation uses. Between fill samples the burn is
// interpolated linearly. Built once per geometry; at() does not allocate.

#include "satlayout/propulsion/station_keeping.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/firing.hpp"
#include "satlayout/thrusters/force_torque_allocation.hpp"

#include <array>
#include <functional>

namespace satlayout::propulsion {

// CoM of the satellite [m, body frame] at a propellant fill in [0, 1]
// (remaining / loaded propellant mass).
using ComAtFill = std::function<Eigen::Vector3d(double fill)>;

struct BurnPattern {
  thrusters::AllocationStatus status = thrusters::AllocationStatus::unattainable;
  double fill = 0;
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();  //!< [m] the CoM the torque is taken about
  thrusters::ThrustVector commanded_thrust;        //!< [N] the allocation
  thrusters::ThrustVector commanded_on_time;       //!< [s] per control period
  thrusters::ThrustVector fired_on_time;           //!< [s] per period after the policy (carry: the window's mean)
  double commanded_efficiency = 0;                 //!< u . D F / sum F of the allocation
  double fired_efficiency = 0;                     //!< the same for the fired pulses
  Eigen::Vector3d fired_force_B = Eigen::Vector3d::Zero();      //!< [N] period mean
  Eigen::Vector3d fired_torque_B = Eigen::Vector3d::Zero();     //!< [N*m] period mean about com_B
  Eigen::Vector3d parasitic_force_B = Eigen::Vector3d::Zero();  //!< [N] fired force across the burn direction
  double along = 0;             //!< [N] fired force along the burn direction
  double mass_flow = 0;         //!< [kg/s] period mean of the fired pulses
  double exhaust_velocity = 0;  //!< [m/s] along / mass_flow (0 when nothing fires)
  int thrusters_fired = 0;      //!< thrusters with a fired on-time
};

// A burn between two fill samples (linear in the fill).
struct BurnPoint {
  bool attainable = false;      //!< both samples allocated exactly and something fires along u
  double along = 0;             //!< [N]
  double mass_flow = 0;         //!< [kg/s]
  double exhaust_velocity = 0;  //!< [m/s] along / mass_flow
  double efficiency = 0;        //!< fired
  double torque = 0;            //!< [N*m] |fired torque|, stored by the wheels during the burn
  double parasitic_force = 0;   //!< [N] |fired force across u|
};

struct BurnTableOptions {
  thrusters::MinOnTimePolicy min_on_time = thrusters::MinOnTimePolicy::drop;
  double max_parasitic_ratio = 0.05;  //!< each lateral force component within this fraction of the force along u
  int samples = 5;                    //!< fill samples 0, 1/(k-1), ..., 1 (2 .. kMaxSamples)
  int carry_periods = 50;             //!< control periods fired to average the `carry` policy
  thrusters::LpSolver lp_solver = thrusters::LpSolver::fast;
};

class BurnTable {
 public:
  static constexpr int kMaxSamples = 33;

  // Allocates and fires every direction in `directions` at every fill sample.
  // Throws std::invalid_argument on bad options (samples out of range).
  void build(const thrusters::ThrusterConfig& config, const ComAtFill& com_at_fill, const BurnTableOptions& options,
             const std::array<bool, kBurnDirections>& directions);

  int samples() const { return samples_; }
  double fill(int sample) const { return static_cast<double>(sample) / (samples_ - 1); }
  bool has(BurnDirection d) const { return built_[static_cast<int>(d)]; }
  const BurnPattern& pattern(BurnDirection d, int sample) const { return patterns_[static_cast<int>(d)][sample]; }
  BurnPoint at(BurnDirection d, double fill) const;
  const Eigen::Vector3d& com(int sample) const { return com_B_[sample]; }  //!< [m] the CoM at a fill sample
  Eigen::Vector3d com_at(double fill) const;  //!< [m] linear between the samples
  //! A quantity given at the fill samples, linear between them.
  double at_fill(const std::array<double, kMaxSamples>& values, double fill) const;
  const BurnTableOptions& options() const { return options_; }

 private:
  void fire(thrusters::Firing& firing, BurnPattern& p, const Eigen::Vector3d& u) const;

  BurnTableOptions options_;
  int samples_ = 0;
  std::array<bool, kBurnDirections> built_{};
  std::array<std::array<BurnPattern, kMaxSamples>, kBurnDirections> patterns_{};
  std::array<Eigen::Vector3d, kMaxSamples> com_B_{};
  // What at() interpolates, per direction and sample, contiguous.
  struct Scalars {
    std::array<double, kMaxSamples> along{}, mass_flow{}, efficiency{}, torque{}, parasitic{};
    std::array<bool, kMaxSamples> usable{};
  };
  std::array<Scalars, kBurnDirections> scalars_{};
  // The geometry the patterns were fired with (for the fired force and torque).
  thrusters::ForceMatrix directions_B_;  //!< unit thrust directions
  thrusters::ForceMatrix positions_B_;   //!< [m]
  thrusters::ThrustVector f_max_, mass_flow_;
  double period_ = 0;
};

}  // namespace satlayout::propulsion
