#pragma once
// A manoeuvre for the closed-loop check: initial state, controller,
// disturbances and a sequence of segments (slew, hold, damp, coast), plus the
// Monte Carlo 1σ dispersions. Read from YAML by maneuver_reader; format in
// docs/attitude-simulation.md. validate() throws InputError naming the field,
// value and rule, whoever built the model.

#include "satlayout/attitude/environment.hpp"
#include "satlayout/core/quaternion.hpp"
#include "satlayout/core/enum_names.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/firing.hpp"

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace satlayout::attitude {

enum class SegmentType {
  slew,   //!< PD to a new target attitude
  hold,   //!< PD on the current target
  damp,   //!< rate damping only (no attitude term); the target becomes the attitude reached
  coast,  //!< no commands: free motion
};
inline constexpr EnumNames<SegmentType, 4> kSegmentTypeNames{
    "segment type",
    {{{SegmentType::slew, "slew"}, {SegmentType::hold, "hold"}, {SegmentType::damp, "damp"}, {SegmentType::coast, "coast"}}}};
constexpr const auto& enum_names(SegmentType) { return kSegmentTypeNames; }

struct Segment {
  SegmentType type = SegmentType::hold;
  double duration = 0;                  //!< [s]
  std::optional<Quaternion> target;     //!< slew only
  std::string label;                    //!< for reports ("slew 5 deg about X")
};

// How the PD gains are set; K_d = 2 ζ ω_n J in every case (ω_n = sqrt(K/J) when K is given).
enum class GainMode { natural_frequency, proportional_gain, direct };

struct ControllerSpec {
  bool enabled = true;                              //!< false: `controller: none`
  GainMode gain_mode = GainMode::natural_frequency;
  double natural_frequency = 0.1;                   //!< [rad/s] ω_n (natural_frequency mode)
  Eigen::Vector3d proportional_gain = Eigen::Vector3d::Constant(600);  //!< [N*m/rad] K per axis (proportional_gain, direct)
  Eigen::Vector3d derivative_gain = Eigen::Vector3d::Zero();           //!< [N*m*s/rad] K_d per axis (direct)
  double damping_ratio = 0.7;                       //!< ζ
  double dead_band = 0;                             //!< [rad] per-axis dead zone on s = θ + (K_d/K) ω: demand −K (s ∓ band) outside; 0 = none
  thrusters::AllocationMethod allocation = thrusters::AllocationMethod::redistributed;
  thrusters::MinOnTimePolicy min_on_time_policy = thrusters::MinOnTimePolicy::drop;
  std::optional<double> period;                     //!< [s] t_s; default: the configuration's control.period
};

// Study T's preset: K = 600 N*m/rad on every axis (Table 6).
inline constexpr double kStudyTGain = 600;

struct ThrusterError {
  std::string name;                                     //!< thruster in the configuration
  Eigen::Vector3d tilt = Eigen::Vector3d::Zero();       //!< [rad] rotation vector applied to its direction
  double thrust_error = 0;                              //!< relative: F_true = (1 + e) F_max
};

struct DisturbanceSpec {
  bool gravity_gradient = false;
  bool solar_pressure = false;
  double reflectivity = 0;            //!< specular, of every appendage
  SunGeometry sun;
  Eigen::Vector3d constant_torque_B = Eigen::Vector3d::Zero();  //!< [N*m]
  std::vector<ThrusterError> thruster_errors;                   //!< the plant's, unknown to the controller
};

struct MonteCarloSigmas {
  double inertia = 0.05;         //!< relative 1σ on each diagonal moment
  double com = 0.01;             //!< [m] 1σ per axis
  double misalignment = 0.5 * 3.141592653589793 / 180;  //!< [rad] 1σ per tilt axis (two, normal to d)
  double thrust = 0.02;          //!< relative 1σ
};

struct Maneuver {
  std::string name;
  std::string file;                                              //!< where it was read from ("" = built in code)
  Quaternion initial_attitude = identity_quaternion();
  Eigen::Vector3d initial_rates_B = Eigen::Vector3d::Zero();     //!< [rad/s]
  ControllerSpec controller;
  DisturbanceSpec disturbances;
  std::vector<Segment> segments;
  double settling_band = 0.1 * 3.141592653589793 / 180;       //!< [rad] pointing error that counts as settled
  double rate_band = 0.01 * 3.141592653589793 / 180;          //!< [rad/s] |ω| that counts as damped
  std::optional<double> integration_step;                      //!< [s] longest RK4 step; default: the period
  std::optional<double> sample_interval;                       //!< [s] timeseries row spacing; default: see docs
  MonteCarloSigmas monte_carlo;

  double duration() const;  //!< [s] of all segments
  // Throws one InputError (field, value, rule of each) naming every
  // inconsistency, also against the configuration (thruster names of
  // thruster_errors).
  void validate(const thrusters::ThrusterConfig& config) const;
};

}  // namespace satlayout::attitude
