#pragma once
// Picture of a thruster configuration: three orthographic views (looking
// along -X, -Y, -Z, or a documented choice) of the body box, thruster
// positions, thrust arrows, exhaust plume cones (half-angle psi) and the
// appendages (solar arrays), with the CoM marked and a legend.

#include "satlayout/thrusters/thruster_config.hpp"

#include <string>

namespace satlayout {

std::string thruster_config_svg(const thrusters::ThrusterConfig& config, const Eigen::Vector3d& com_B);

}  // namespace satlayout
