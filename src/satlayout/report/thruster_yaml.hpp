#pragma once
// A thruster configuration as a thruster file (docs/thrusters.md) that
// `thrusters analyze` and `thrusters allocate` read unchanged. SI numbers in
// shortest round-trip form, so reading the file back gives the same doubles.

#include "satlayout/thrusters/thruster_config.hpp"

#include <string>
#include <vector>

namespace satlayout {

// header: comment lines written at the top (without "# ").
std::string thruster_config_yaml(const thrusters::ThrusterConfig& config, const std::vector<std::string>& header = {});

}  // namespace satlayout
