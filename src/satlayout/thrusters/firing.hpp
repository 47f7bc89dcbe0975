#pragma once
// Pulse-width firing of allocated thrusts (SPEC §2.3): on-time
// t_p = F t_s / F_max (capped at t_s), a minimum-on-time policy, fuel
// m_f = mdot sum t_p, and the torque actually delivered by the fired
// on-times (period average: sum a_i F_max_i t_p,i / t_s).
// Stateful for the `carry` policy: create one Firing per thruster set and
// feed it every control period.

#include "satlayout/thrusters/allocation.hpp"

#include "satlayout/core/enum_names.hpp"

#include <string_view>

namespace satlayout::thrusters {

enum class MinOnTimePolicy {
  drop,      //!< a command below t_min is not fired
  round_up,  //!< a command in (0, t_min) is fired for t_min
  carry,     //!< commands below t_min accumulate until they reach t_min, then fire (sigma-delta)
};

inline constexpr EnumNames<MinOnTimePolicy, 3> kMinOnTimePolicyNames{
    "minimum-on-time policy",
    {{{MinOnTimePolicy::drop, "drop"}, {MinOnTimePolicy::round_up, "round_up"}, {MinOnTimePolicy::carry, "carry"}}}};
constexpr const auto& enum_names(MinOnTimePolicy) { return kMinOnTimePolicyNames; }

struct FiringResult {
  ThrustVector commanded_on_time;                      //!< [s] F t_s / F_max, capped at t_s
  ThrustVector on_time;                                //!< [s] fired, after the policy
  Eigen::Vector3d achieved = Eigen::Vector3d::Zero();  //!< [N*m] period-average torque of the fired pulses
  double fuel = 0;                                     //!< [kg] sum mdot_i t_p,i
  double total_on_time = 0;                            //!< [s] sum t_p,i
  int pulses = 0;                                      //!< thrusters fired this period
};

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

 private:
  TorqueMatrix A_;
  ThrustVector f_max_, mdot_, t_min_;
  double period_;
  MinOnTimePolicy policy_;
  ThrustVector carried_;
};

}  // namespace satlayout::thrusters
