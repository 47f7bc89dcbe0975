#pragma once
// Monte Carlo dispersions of the closed-loop simulation: each case draws the
// plant's inertia (relative, each diagonal moment), CoM (per axis),
// thruster misalignment (two tilt axes normal to each direction) and thrust
// error from normal laws with the manoeuvre's 1σ values, and runs the
// manoeuvre. Case k's numbers come from its own engine seeded from (seed, k),
// and results are stored by k, so a seed gives the same results whatever the
// thread count.

#include "satlayout/attitude/simulation.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace satlayout::attitude {

struct MonteCarloCase {
  int index = 0;
  std::uint64_t seed = 0;                           //!< of this case's engine
  Eigen::Vector3d inertia_scale = Eigen::Vector3d::Ones();  //!< applied to each diagonal moment
  Eigen::Vector3d com_offset_B = Eigen::Vector3d::Zero();   //!< [m]
  double max_misalignment = 0;                      //!< [rad] largest thruster tilt drawn
  double fuel = 0, total_on_time = 0;               //!< [kg], [s]
  long pulses = 0;
  bool settled = false;
  bool diverged = false;                            //!< the loop ran away (SimulationResult::diverged)
  std::optional<double> settling_time, max_error, rms_error;  //!< [s], [rad], [rad]
  double max_error_run = 0;                         //!< [rad] over the whole of every slew and hold
  double final_error = 0;                           //!< [rad]
};

struct Distribution {
  int count = 0;  //!< cases with a value
  double mean = 0, std_dev = 0, min = 0, p50 = 0, p99 = 0, max = 0;
};
// Nearest-rank percentiles of the values (empty: count 0).
Distribution distribution_of(std::vector<double> values);

struct MonteCarloResult {
  std::uint64_t seed = 0;
  int requested = 0;
  bool stopped = false;  //!< should_stop ended the run; `cases` holds the finished ones
  MonteCarloSigmas sigmas;
  std::vector<MonteCarloCase> cases;  //!< in index order
  Distribution fuel, total_on_time, pulses, max_error, rms_error, settling_time, final_error;
  Distribution max_error_run;  //!< every case: the pointing figure of a hold, settled or not
  int unsettled = 0;
  int diverged = 0;  //!< cases whose loop ran away (also counted unsettled)
};

// The nominal plant with case k's dispersions (engine seeded from seed and k).
Plant dispersed_plant(const thrusters::ThrusterConfig& config, const Plant& nominal, const MonteCarloSigmas& sigmas,
                      std::uint64_t case_seed, MonteCarloCase& drawn);
std::uint64_t case_seed(std::uint64_t seed, int index);

struct MonteCarloOptions {
  int cases = 100;
  std::uint64_t seed = 1;
  int threads = 0;  //!< 0: all cores
  std::function<bool()> should_stop;           //!< checked before each case
  std::function<void(int)> on_progress;        //!< cases finished (called under a lock)
};

// Control periods a Monte Carlo run may take over all its cases
// (docs/hardening.md, "Bounded work").
inline constexpr double kMaxMonteCarloPeriods = 1e9;

// Throws InputError (at the manoeuvre's sequence) when `cases` runs of the
// manoeuvre take more than kMaxMonteCarloPeriods control periods; called
// by run_monte_carlo, and by a command before its first run.
void check_monte_carlo_work(const thrusters::ThrusterConfig& config, const Maneuver& maneuver, int cases);

MonteCarloResult run_monte_carlo(const thrusters::ThrusterConfig& config, const Maneuver& maneuver,
                                 const MonteCarloOptions& options);

}  // namespace satlayout::attitude
