#pragma once
// A manoeuvre for the closed-loop check: initial state, controller,
// disturbances and a sequence of segments (slew, hold, damp, coast), plus the
// Monte Carlo 1σ dispersions. Read from YAML by maneuver_reader; format in
// docs/attitude-simulation.md. validate() throws InputError naming the field,
// value and rule, whoever built the model.

#include "satlayout/attitude/environment.hpp"
#include "satlayout/core/quaternion.hpp"
#include "satlayout/core/enum_names.hpp"
#include "satlayout/io/spec_node.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/firing.hpp"

#include <Eigen/Dense>

#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace satlayout {
class Violations;
}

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

// Bounds of an accepted manoeuvre (docs/hardening.md, "Bounded work"): each
// a physical range, so that no accepted input drives the simulation's
// numbers non-finite, and the work of a run is bounded before it starts.
inline constexpr double kMaxInitialRate = 1;            //!< [rad/s] |ω(0)|
using thrusters::kMinControlPeriod;                     // [s] t_s, as for a configuration
inline constexpr double kMinIntegrationStep = 1e-5;     //!< [s] RK4
inline constexpr double kMinNaturalFrequency = 1e-6;    //!< [rad/s]
inline constexpr double kMaxNaturalFrequency = 1e3;     //!< [rad/s]
using thrusters::kMinGain;                              // [N*m/rad] K
using thrusters::kMaxGain;                              // [N*m/rad] K, [N*m*s/rad] K_d
inline constexpr double kMaxDampingRatio = 100;
inline constexpr double kMaxThrustError = 1;            // relative
inline constexpr double kMaxComSigma = 1;               //!< [m] Monte Carlo 1σ
inline constexpr double kMaxTiltSigma = 10 * std::numbers::pi / 180; //!< [rad] Monte Carlo 1σ
inline constexpr long kMaxControlPeriods = 100'000'000;       // one run
inline constexpr long kMaxIntegrationSteps = 1'000'000'000;   // one run
inline constexpr long kMaxTimeseriesRows = 1'000'000;         // with sample_interval

// Whole control periods in `duration` (within 1e-9 of a whole number: that number).
long periods_in(double duration, double period);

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
  // The file's tree when read from one: validate() reports a broken rule at
  // its line (io/spec_locate), even one found against the configuration.
  std::optional<SpecNode> source;

  double duration() const;  //!< [s] of all segments
  double control_period(const thrusters::ThrusterConfig& config) const;  //!< [s] t_s: the controller's, else the configuration's
  long control_periods(double period) const;  //!< whole control periods of all segments
  // Throws one InputError naming every broken rule (field, value, rule of
  // each): an inconsistency, also against the configuration (thruster names
  // of thruster_errors, its control period), a value outside its physical
  // range, a run beyond the work bounds.
  void validate(const thrusters::ThrusterConfig& config) const;

  // Throws InputError for the rule broken by the field `key` (value as text):
  // at the file's line when read from one, else naming the field.
  [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& rule) const;

 private:
  void validate_controller(Violations& v) const;
  void validate_disturbances(const thrusters::ThrusterConfig& config, Violations& v) const;
  void validate_work(double period, const std::string& period_from, Violations& v) const;
  // Throws v's issues (if any) at the file's lines when read from one.
  void throw_located(const Violations& v) const;
};

}  // namespace satlayout::attitude
