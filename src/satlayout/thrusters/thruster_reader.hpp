#pragma once
// Reads a thruster-configuration file (YAML, format in docs/thrusters.md)
// into a ThrusterConfig. Errors of form (unknown key, wrong type, zero-length
// direction) are found here; the model's rules by validate(ThrusterConfig),
// which the reader calls and whose errors it reports at the file's line.

#include "satlayout/io/spec_node.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <string>
#include <vector>

namespace satlayout::thrusters {

// The field definitions (io/spec_fields.hpp) of a thruster file; the blocks
// it shares with a thruster design file; its thruster_defaults field.
const MapDef& thruster_file_fields();
std::vector<Field> shared_block_fields();
Field thruster_defaults_field(bool required);

ThrusterConfig read_thruster_config(const SpecNode& root);
ThrusterConfig read_thruster_config_file(const std::string& path);

// The blocks other inputs (thruster design files) share with a thruster file:
// name, source, body, com, control, plume_half_angle, appendages; same rules.
// The root's own keys are not checked here (the caller's allow_keys does it)
// and `thrusters` is left empty.
ThrusterConfig read_shared_blocks(const SpecNode& root);
// The root's `thruster_defaults` (required) read as one thruster (name empty,
// position 0): max_thrust, isp or mass_flow, min_on_time, all required.
Thruster read_default_thruster(const SpecNode& root);

// Study T's angles: d = (cos a cos b, sin a, cos a sin b); b in the XZ plane
// from +X, a out of it toward +Y. [rad]
Eigen::Vector3d direction_from_angles(double alpha, double beta);

}  // namespace satlayout::thrusters
