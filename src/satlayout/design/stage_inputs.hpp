#pragma once
// The input files the design pipeline writes for each stage
// (docs/design-pipeline.md, "Stages"), and the command that re-runs the
// stage alone from the out folder on exactly those files: it writes the
// same files as the stage (a test holds it to that, byte for byte).

#include "satlayout/design/mission.hpp"
#include "satlayout/design/stage_data.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace satlayout::design {

struct StageInputFile {
  std::string name;  //!< relative to the stage folder
  std::string text;
};

// One closed-loop run of the simulate stage.
struct SimulationCase {
  std::string name, end, maneuver;         //!< "launch-slew-5deg", "launch", "slew-5deg"
  std::string config_file, maneuver_file;  //!< in the stage folder
};

struct StageInput {
  std::vector<StageInputFile> files;  //!< input.yaml, and the simulate stage's run files
  std::string command;                //!< re-runs the stage alone, from the out folder
  std::vector<SimulationCase> cases;  //!< the simulate stage's runs
  const std::string& text_of(const std::string& name) const;  //!< the text of files[name]
};

// `dir`: the stage folder relative to the out folder ("stages/bus").
// The bus design file with detail_layout.optimizer.{seed, runs, iterations} from the mission.
StageInput bus_stage_input(const Mission& mission, std::uint64_t seed, const std::string& dir);
// The mission's thruster block with the bus box as body, every CoM of the path and the seed.
StageInput thruster_stage_input(const Mission& mission, const BusStageData& bus, std::uint64_t seed,
                                const std::string& dir);
// The designed thrusters about both ends of the CoM path (launch, end of life).
StageInput analyze_stage_input(thrusters::ThrusterConfig best, const BusStageData& bus, const std::string& dir);
// One thruster file per end with that end's mass properties, one file per
// manoeuvre, and input.yaml listing the runs (every manoeuvre at both ends).
StageInput simulate_stage_input(const Mission& mission, const thrusters::ThrusterConfig& best, const BusStageData& bus,
                                const std::string& dir);

}  // namespace satlayout::design
