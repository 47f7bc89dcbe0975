#pragma once
// A mission file (docs/design-pipeline.md): the satellite's bus design input,
// the thruster design block, the manoeuvres to simulate and the pointing
// requirement, for the one-file design pipeline (issue 12). Each stage input
// is either a path (relative to the mission file) or held inline; the reader
// keeps it as YAML text so the pipeline can write it out as that stage's
// own input file.

#include <cstdint>
#include <string>
#include <vector>

namespace satlayout {
struct MapDef;
}

namespace satlayout::design {

struct StageSource {
  std::string yaml;         //!< the stage input as YAML text (a referenced file's content, or the inline block)
  std::string origin;       //!< the file it came from (the mission file for an inline block), for messages
};

struct ManeuverSource {
  std::string name;         //!< file stem or the inline block's `name`
  StageSource source;
};

struct Mission {
  std::string file;         //!< the mission file, for messages
  std::string name;
  std::uint64_t seed = 1;
  StageSource bus;          //!< a bus design file (docs/bus-design.md)
  int bus_runs = 1;         //!< detail-layout runs
  int bus_iterations = 0;   //!< 0 = the bus file's own annealing budget
  StageSource thrusters;    //!< a thruster design file without `body` and `com` (the pipeline sets them)
  int com_points = 4;       //!< deployed points on the CoM path (fill 1 .. 0), >= 2; the launch point comes on top
  std::vector<ManeuverSource> maneuvers;
  double pointing_requirement = 0;  //!< [rad] max pointing error after settling, every simulated run
};

// Throws InputError naming, for every broken rule, the field, its value and the rule.
void validate(const Mission& mission);

// The field definitions (io/spec_fields.hpp) of a mission file.
const MapDef& mission_file_fields();

Mission read_mission_file(const std::string& path);

}  // namespace satlayout::design
