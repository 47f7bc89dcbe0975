#pragma once
// Pulse-width firing of allocated thrusts (SPEC §2.3): on-time
// t_p = F t_s / F_max (capped at t_s), a minimum-on-time policy, fuel
// m_f = mdot sum t_p, and the torque actually delivered by the fired
// on-times (period average: sum a_i F_max_i t_p,i / t_s).
// Stateful for the `carry` policy: create one Firing per thruster set and
// feed it every control period. allocate_and_fire() is one control period
// from the demand on: allocation, the policy (with `reallocate`, the
// allocation again without the thrusters it drops), the fired pulses.

#include "satlayout/thrusters/allocation.hpp"

#include "satlayout/core/enum_names.hpp"

#include <cstdint>
#include <string_view>

namespace satlayout::thrusters {

enum class MinOnTimePolicy {
  drop,        //!< a command below t_min is not fired
  round_up,    //!< a command in (0, t_min) is fired for t_min
  carry,       //!< commands below t_min accumulate until they reach t_min, then fire (sigma-delta)
  reallocate,  //!< as drop, and the demand is allocated again without the dropped thrusters (allocate_and_fire)
};

inline constexpr EnumNames<MinOnTimePolicy, 4> kMinOnTimePolicyNames{
    "minimum-on-time policy",
    {{{MinOnTimePolicy::drop, "drop"},
      {MinOnTimePolicy::round_up, "round_up"},
      {MinOnTimePolicy::carry, "carry"},
      {MinOnTimePolicy::reallocate, "reallocate"}}}};
constexpr const auto& enum_names(MinOnTimePolicy) { return kMinOnTimePolicyNames; }

struct FiringResult {
  ThrustVector commanded_on_time;                      //!< [s] F t_s / F_max, capped at t_s
  ThrustVector on_time;                                //!< [s] fired, after the policy
  Eigen::Vector3d achieved = Eigen::Vector3d::Zero();  //!< [N*m] period-average torque of the fired pulses
  double fuel = 0;                                     //!< [kg] sum mdot_i t_p,i
  double total_on_time = 0;                            //!< [s] sum t_p,i
  int pulses = 0;                                      //!< thrusters fired this period
};

// |M - achieved| of the fired pulses: the torque error the satellite sees [N*m].
double fired_error(const FiringResult& fired, const Eigen::Vector3d& demand);

class Firing {
 public:
  // A: torque matrix [N*m/N]; f_max [N]; mass_flow [kg/s] at full thrust;
  // min_on_time [s]; period t_s [s]. Throws std::invalid_argument on bad sizes/values.
  Firing(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max, const Eigen::VectorXd& mass_flow,
         const Eigen::VectorXd& min_on_time, double period, MinOnTimePolicy policy);
  Firing(const ThrusterConfig& config, const Eigen::Vector3d& com_B, MinOnTimePolicy policy);

  // One control period with thrusts F [N].
  void fire(const ThrustVector& thrust, FiringResult& out);
  FiringResult fire(const ThrustVector& thrust) {
    FiringResult r;
    fire(thrust, r);
    return r;
  }
  // Forgets carried remainders.
  void reset() { carried_.setZero(); }
  const ThrustVector& carried() const { return carried_; }  //!< [s] on-time owed per thruster
  MinOnTimePolicy policy() const { return policy_; }
  // True when thruster i was commanded a pulse (beyond round-off) that `out` does not fire.
  bool dropped(const FiringResult& out, Eigen::Index i) const;

 private:
  double negligible_command() const { return 1e-12 * period_; }  //!< [s] commands below are round-off, not pulses

  TorqueMatrix A_;
  ThrustVector f_max_, mdot_, t_min_;
  double period_;
  MinOnTimePolicy policy_;
  ThrustVector carried_;
};

// One control period from the demand on: what was commanded and what was
// fired, side by side; every figure of merit is taken from `fired`.
struct FiredDemand {
  AllocationResult commanded;  //!< the allocation whose pulses were fired: thrusts, A F and |A F - M|
  FiringResult fired;          //!< the pulses after the minimum-on-time policy
  double fired_error = 0;      //!< [N*m] |M - achieved of the fired pulses|
  int reallocations = 0;       //!< `reallocate`: allocations run after the first
  std::uint32_t switched_off = 0;  //!< `reallocate`: bit i set = thruster i left out of `commanded`
};
static_assert(kMaxThrusters <= 32, "FiredDemand::switched_off holds one bit per thruster");

// Allocates `demand` and fires the thrusts with `firing` (its state, for
// `carry`, is kept: reset() it first for a separate manoeuvre). Under
// `reallocate`, each round switches off the thruster of the shortest
// dropped command (below t_min; ties: the lowest index) and allocates the
// demand again on the others, until no command is dropped or no thruster is
// left (at most n rounds); the round whose fired pulses come closest to the
// demand is fired (within the allocator's tolerance: the least on-time, then
// the earliest round; so never worse than `drop`). The re-allocations build
// allocators of the same method, cold, on the heap.
void allocate_and_fire(Allocator& allocator, Firing& firing, const Eigen::Vector3d& demand, FiredDemand& out);

}  // namespace satlayout::thrusters
