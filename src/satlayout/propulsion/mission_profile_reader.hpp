#pragma once
// Reads a mission-profile block (YAML, format in docs/propulsion.md): a file
// of its own or a block of a larger file. Units: `m/s`, `deg/yr`, `N*m*s`,
// `years`, `kg/m^3` and every other unit of docs/input-files.md. Every rule
// broken is an InputError naming file, line, key, value and rule (exit 2).

#include "satlayout/io/spec_node.hpp"
#include "satlayout/propulsion/mission_profile.hpp"

#include <string>

namespace satlayout::propulsion {

// The field definitions of a mission-profile file (io/spec_fields.hpp): what
// the reader reads through and the JSON Schema is generated from.
const MapDef& mission_profile_fields();

MissionProfile read_mission_profile(const SpecNode& root);
MissionProfile read_mission_profile_file(const std::string& path);

}  // namespace satlayout::propulsion
