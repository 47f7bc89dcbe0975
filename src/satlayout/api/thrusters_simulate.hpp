#pragma once
// Closed-loop attitude simulation of a manoeuvre (docs/attitude-simulation.md),
// optionally a second configuration on the same manoeuvre and a Monte Carlo
// of dispersed plants: what `satlayout thrusters simulate` computes and writes.
//
//   api::SimulateRequest req;
//   req.config = thrusters::read_thruster_config_file("examples/thrusters/reference-6.yaml");
//   req.maneuver = attitude::read_maneuver_file("examples/maneuvers/slew-5deg.yaml");
//   req.monte_carlo = 100;                      // cases; 0: none
//   const auto r = api::run_simulation(req, hooks);
//   r.main.result.fuel;                         // [kg] of the fired pulses
//   OutputSet out("out/slew", "summary.json");
//   api::write_simulation_files(r, out);
//   out.commit();

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/attitude/maneuver.hpp"
#include "satlayout/attitude/monte_carlo.hpp"
#include "satlayout/attitude/simulation.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace satlayout::api {

struct SimulateRequest {
  thrusters::ThrusterConfig config;  //!< with mass_properties (the plant)
  std::string config_file;           //!< label in the outputs; may be empty
  attitude::Maneuver maneuver;
  std::string maneuver_file;         //!< label in the outputs; may be empty
  std::optional<thrusters::ThrusterConfig> compare;  //!< a second configuration on the same manoeuvre
  std::string compare_file;
  int monte_carlo = 0;     //!< cases of the first configuration; 0: none
  std::uint64_t seed = 1;  //!< Monte Carlo seed
  int threads = 0;         //!< Monte Carlo threads; 0: all cores (results do not depend on it)
  // The manoeuvre against each configuration, their plants, monte_carlo and threads >= 0.
  void validate() const;
};

struct SimulatedRun {
  thrusters::ThrusterConfig config;
  std::string config_file;
  attitude::SimulationResult result;  //!< result.stopped: cut short by the stop hook
  double wall_seconds = 0, cpu_seconds = 0;  //!< [s] timing.json only
};

struct MonteCarloRun {
  attitude::MonteCarloResult result;  //!< result.stopped: cut short; `cases` holds the finished ones
  int threads = 0;
  double wall_seconds = 0;  //!< [s] timing.json only
};

struct SimulateResult {
  attitude::Maneuver maneuver;
  std::string maneuver_file;
  SimulatedRun main;
  std::optional<SimulatedRun> compare;       //!< when asked for and the main run finished
  std::optional<MonteCarloRun> monte_carlo;  //!< when asked for and the runs before finished
  int monte_carlo_requested = 0;
  bool interrupted = false;  //!< the stop hook cut a run: what finished is kept
};

SimulateResult run_simulation(const SimulateRequest& request, const RunHooks& hooks = {});

// summary.json (marked "interrupted"), timeseries.csv, error/rates/firing.svg;
// compare/..., compare.txt, compare.json, compare_error.svg with a second
// configuration; monte_carlo.{json,csv}, monte_carlo_{fuel,pointing}.svg;
// timing.json: (name, contents), names under `prefix` ("" or "dir/").
std::vector<std::pair<std::string, std::string>> simulation_files(const SimulateResult& result,
                                                                  const std::string& prefix = {});
void write_simulation_files(const SimulateResult& result, OutputSet& out, const std::string& prefix = {});

// The side-by-side table of the two configurations (compare.txt), empty without one.
std::string simulation_comparison_table(const SimulateResult& result);

}  // namespace satlayout::api
