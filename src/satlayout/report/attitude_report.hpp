#pragma once
// Files of `satlayout thrusters simulate` (contract in
// docs/attitude-simulation.md): summary.json, timeseries.csv, the comparison
// table of two configurations and the Monte Carlo JSON/CSV. SI units, angles
// in rad; same input, same bytes (timings go to timing.json, written by the CLI).

#include "satlayout/attitude/monte_carlo.hpp"
#include "satlayout/attitude/simulation.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace satlayout::attitude {

struct RunLabel {
  std::string config_file, maneuver_file;
};

nlohmann::json summary_to_json(const thrusters::ThrusterConfig& config, const Maneuver& maneuver,
                               const SimulationResult& result, const RunLabel& label);
// t, qw, qx, qy, qz, wx, wy, wz, error, then on_<thruster> per thruster: on-time [s] since the previous row.
std::string timeseries_csv(const thrusters::ThrusterConfig& config, const SimulationResult& result);

// Side by side: fuel, on-time, pulses, settling, pointing, per segment.
std::string comparison_table(const thrusters::ThrusterConfig& a, const SimulationResult& ra,
                             const thrusters::ThrusterConfig& b, const SimulationResult& rb);
nlohmann::json comparison_to_json(const thrusters::ThrusterConfig& a, const SimulationResult& ra,
                                  const thrusters::ThrusterConfig& b, const SimulationResult& rb);

nlohmann::json monte_carlo_to_json(const thrusters::ThrusterConfig& config, const Maneuver& maneuver,
                                   const MonteCarloResult& mc, const RunLabel& label);
std::string monte_carlo_csv(const MonteCarloResult& mc);

}  // namespace satlayout::attitude
