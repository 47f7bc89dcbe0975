#pragma once
// Reads a manoeuvre file (YAML, format in docs/attitude-simulation.md).
// Every rule broken is an InputError naming file, line, key, value and rule.

#include "satlayout/attitude/maneuver.hpp"
#include "satlayout/io/spec_node.hpp"

#include <string>

namespace satlayout::attitude {

// The field definitions (io/spec_fields.hpp) of a manoeuvre file.
const MapDef& maneuver_file_fields();

Maneuver read_maneuver(const SpecNode& root);
Maneuver read_maneuver_file(const std::string& path);

}  // namespace satlayout::attitude
