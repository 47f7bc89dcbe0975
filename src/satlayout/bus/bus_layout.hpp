#pragma once
// From the configuration to the two layout problems: the primary-layout
// assignment problem (floor_assignment.hpp) and the detail layout of all
// floors together as one LayoutSpec (SPEC §3.3, §3.5), so the whole
// satellite is balanced, not floor by floor. The detail layout is posed in
// the nominal condition (tanks empty, arrays deployed): its products of
// inertia are the objective; the tanks sit on the axis, so the CoM box of the
// nominal condition also bounds the launch condition's (docs/bus-design.md).

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/bus/configuration_design.hpp"
#include "satlayout/bus/floor_assignment.hpp"
#include "satlayout/layout/layout_spec.hpp"

#include <vector>

namespace satlayout::bus {

// Indices into spec.equipment of the floor units, in the order of the
// assignment problem's units and of the layout's components.
std::vector<std::size_t> floor_unit_indices(const BusSpec& spec);

// Masses that stay where they are in the launch condition (everything but
// the floor units): structure, tanks full, wall units, other masses, arrays stowed.
std::vector<Part> launch_fixed_parts(const BusSpec& spec, const BusConfiguration& config);
// The nominal condition's: tanks empty, arrays deployed.
std::vector<Part> nominal_fixed_parts(const BusSpec& spec, const BusConfiguration& config);
// The same at a propellant fill fraction in [0, 1], arrays stowed or deployed
// (the CoM path of the design pipeline; fill 1 stowed = launch, 0 deployed = nominal).
std::vector<Part> fixed_parts_at_fill(const BusSpec& spec, const BusConfiguration& config, double fill, bool deployed);

// gamma[j] per floor. Objective in the launch condition (what the launcher sees).
AssignmentProblem assignment_problem(const BusSpec& spec, const BusConfiguration& config,
                                     const std::vector<double>& gamma);

// Floors as faces "floor1".."floorN" (parts stand on the plate's top face),
// the central cylinder as a keep-out, Table 7's rules, the CoM box about the
// axis, the products objective, the nominal condition's fixed parts.
layout::LayoutSpec detail_layout_spec(const BusSpec& spec, const BusConfiguration& config,
                                      const Assignment& assignment);

}  // namespace satlayout::bus
