#pragma once
// Closed-loop attitude simulation of a thruster configuration (SPEC §2.7):
// every control period t_s the PD law turns the attitude error into a torque
// demand, the allocator and firing policy of thrusters/ turn it into on-times
// (at the start of the period), and the rigid body is integrated with RK4,
// the step split wherever a thruster switches off so an impulse is never
// smeared over the period. The controller knows the nominal configuration;
// the plant may differ (thruster errors, Monte Carlo dispersions).

#include "satlayout/attitude/maneuver.hpp"
#include "satlayout/attitude/rigid_body.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace satlayout::attitude {

// The true spacecraft: what the dynamics integrate.
struct Plant {
  Eigen::Matrix3d inertia_C = Eigen::Matrix3d::Identity();  //!< [kg*m^2]
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();          //!< [m]
  std::vector<Eigen::Vector3d> thrust_dir_B;                //!< unit, per thruster
  std::vector<double> thrust;                               //!< [N] true thrust when on, per thruster
};

// The configuration's mass properties with the manoeuvre's thruster errors
// applied. Throws InputError when the configuration has no mass_properties.
Plant nominal_plant(const thrusters::ThrusterConfig& config, const Maneuver& maneuver);

// The PD gains per axis from the controller spec and the nominal inertia.
struct PdGains {
  Eigen::Vector3d kp = Eigen::Vector3d::Zero();  //!< [N*m/rad]
  Eigen::Vector3d kd = Eigen::Vector3d::Zero();  //!< [N*m*s/rad]
};
PdGains pd_gains(const ControllerSpec& spec, const Eigen::Matrix3d& inertia_C);

// A body rate beyond this is no spacecraft's ([rad/s], about 1.6 turns a
// second): a closed loop that drives the rates there has diverged, and the
// run ends there as a result (SimulationResult::diverged), not an error.
inline constexpr double kRunawayRate = 10;
// Timeseries rows when the manoeuvre gives no sample_interval: about this many.
inline constexpr long kDefaultTimeseriesRows = 20'000;

// Periods per timeseries row: sample_interval rounded to whole periods, else
// enough for about kDefaultTimeseriesRows rows over `total_periods`.
int timeseries_stride(const Maneuver& maneuver, double period, long total_periods);

struct SimulationOptions {
  bool record_timeseries = true;
  // Checked once per control period; true stops the run at that period's
  // start, keeping the results so far (result.stopped).
  std::function<bool()> should_stop;
  // Called every few thousand periods with the simulated time [s].
  std::function<void(double)> on_progress;
};

struct SegmentSummary {
  SegmentType type = SegmentType::hold;
  std::string label;
  double start = 0, duration = 0;          //!< [s]
  // Pointing segments (slew, hold, coast): pointing error [rad]; damp: |ω| [rad/s].
  bool settled = false;
  std::optional<double> settling_time;     //!< [s] from the segment start
  std::optional<double> max_after_settling, rms_after_settling;
  double max_value = 0, rms_value = 0;  //!< over the whole segment
  double final_value = 0;
  double fuel = 0, on_time = 0;            //!< [kg], [s]
  long pulses = 0;
};

struct ThrusterTotals {
  double on_time = 0;  //!< [s]
  long pulses = 0;
  double fuel = 0;     //!< [kg]
};

struct SimulationResult {
  double period = 0;            //!< [s] t_s
  double integration_step = 0;  //!< [s] longest RK4 step
  double simulated_time = 0;    //!< [s]
  bool stopped = false;         //!< should_stop ended the run early
  // The loop diverged: the period starting at `diverged_at` took the body
  // rate past kRunawayRate (or the state out of the finite numbers); the run
  // ended at its start (that period is not kept), the segment under way never
  // settled and later ones did not run.
  bool diverged = false;
  double diverged_at = 0;       //!< [s]
  double fuel = 0;              //!< [kg] ṁ × on-time, summed
  double total_on_time = 0;     //!< [s]
  long pulses = 0;
  long unattainable_periods = 0;  //!< periods whose demand lay outside the attainable set
  std::vector<ThrusterTotals> per_thruster;
  std::vector<SegmentSummary> segments;
  // Over the pointing segments (slew, hold) only:
  std::optional<double> settling_time;  //!< [s] the longest segment settling time; empty if one never settled
  std::optional<double> max_error_after_settling, rms_error_after_settling;  //!< [rad]
  double max_error = 0;                 //!< [rad] over the whole of every slew and hold, settled or not
  double final_error = 0;               //!< [rad] at the end
  State final_state{};

  // Timeseries, one row every `sample_stride` periods (and at t = 0): the
  // plots' samples, bounded (Maneuver::validate); the statistics above are
  // computed on every period, streamed, so memory does not grow with the duration.
  int sample_stride = 1;
  std::vector<double> time;                //!< [s]
  std::vector<State> state;
  std::vector<double> error;               //!< [rad] against the current target
  std::vector<double> on_time;             //!< [s] rows x n, row-major: on-time since the previous row
};

// Advances x over one control period [t, t + period): thruster i pushes with
// torque_B.col(i) [N*m] for on_time[i] from the period's start, and the step is
// split at every switch-off (never smeared), each piece in RK4 steps of at
// most h_max; disturbance(t, x) -> torque [N*m] is added at every stage.
template <class Disturbance>
void propagate_period(const RigidBody& body, State& x, double t, double period, double h_max,
                      const thrusters::ThrustVector& on_time, const thrusters::TorqueMatrix& torque_B,
                      Disturbance&& disturbance) {
  const auto n = on_time.size();
  std::array<double, thrusters::kMaxThrusters + 1> switches{};
  int ns = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (on_time[i] > 0 && on_time[i] < period) switches[static_cast<std::size_t>(ns++)] = on_time[i];
  std::sort(switches.begin(), switches.begin() + ns);
  switches[static_cast<std::size_t>(ns++)] = period;
  double local = 0;
  for (int s = 0; s < ns; ++s) {
    const double end = switches[static_cast<std::size_t>(s)];
    if (end <= local) continue;
    Eigen::Vector3d thrust_torque = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < n; ++i)
      if (on_time[i] > local) thrust_torque += torque_B.col(i);
    const int sub = static_cast<int>(std::ceil((end - local) / h_max - 1e-9));
    const double h = (end - local) / sub;
    for (int k = 0; k < sub; ++k)
      rk4_step(body, x, t + local + k * h, h,
               [&](double ts, const State& xs) -> Eigen::Vector3d { return thrust_torque + disturbance(ts, xs); });
    local = end;
  }
}

// Throws InputError on a manoeuvre or configuration the simulation cannot run.
SimulationResult simulate(const thrusters::ThrusterConfig& config, const Maneuver& maneuver, const Plant& plant,
                          const SimulationOptions& options = {});

}  // namespace satlayout::attitude
