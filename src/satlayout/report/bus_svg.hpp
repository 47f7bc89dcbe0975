#pragma once
// Three-view of the bus in the launch condition (docs/bus-design.md): front
// (X-Z, seen from -Y), side (Y-Z, seen from +X) and top (X-Y, seen from +Z),
// each with the fairing's static envelope (cylinder + cone) around the bus
// box, the central cylinder, the tanks, the floors, every floor unit of the
// detail layout, wall units and the stowed arrays. Metres drawn to one scale,
// with a scale bar; each element is a <g id=...> group with a <title>.

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/optimize/bus_design.hpp"

#include <string>

namespace satlayout::bus {

std::string bus_three_view_svg(const BusSpec& spec, const BusDesign& design);

}  // namespace satlayout::bus
