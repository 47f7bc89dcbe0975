#pragma once
// Picture of a thruster configuration: three orthographic views in
// third-angle arrangement — top (from +Z: X right, Y up), front (from -Y:
// X right, Z up) under it, side (from +X: Y right, Z up) to its right — of the
// body box, thruster positions (hollow when behind the body), thrust arrows
// d_i (a dot/cross symbol when d_i is along the line of sight), exhaust plume
// cones along -d_i (half-angle psi, drawn to 0.4 body edges), the appendages,
// the CoM com_B; a legend, a thruster table and the capability about com_B
// (SPEC §2.4). One scale for all views. SVG group ids "<view>-thruster-<i>",
// "<view>-arrow-<i>", "<view>-plume-<i>", "<view>-appendage-<i>" (view = top,
// front, side; i = index) make the parts findable. docs/thruster-capability.md.

#include "satlayout/thrusters/thruster_analysis.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <string>

namespace satlayout {

// `analysis` is analyze_about(config, com) (or an entry of analyze()): the
// picture draws its CoM and capability, it does not recompute them.
std::string thruster_config_svg(const thrusters::ThrusterConfig& config, const thrusters::ComAnalysis& analysis);

}  // namespace satlayout
