#pragma once
// The laid-out satellite in its two conditions (SPEC §3.5): launch (tanks
// full, arrays stowed) and nominal (tanks empty, arrays deployed); the CoM
// migration between them; the stability inequalities g7-g11 of the nominal
// condition (study L's Table 15, region B); the first lateral and axial
// frequencies of the launch condition (modal_estimate.hpp).

#include "satlayout/bus/bus_spec.hpp"
#include "satlayout/bus/configuration_design.hpp"
#include "satlayout/layout/layout_spec.hpp"
#include "satlayout/mass/mass_properties.hpp"

#include <string>
#include <vector>

namespace satlayout::bus {

struct StabilityRow {
  std::string name;  // g7 .. g11
  double value = 0;
  double limit = 0;  // value <= limit holds
  bool satisfied = false;
};

struct Conditions {
  MassProperties launch, nominal;
  Eigen::Vector3d com_migration_B = Eigen::Vector3d::Zero();  //!< [m] nominal CoM - launch CoM
  std::vector<StabilityRow> stability;                        // nominal condition, region B
  ModalResult lateral, axial;                                 // launch condition
};

// The satellite's parts in the launch condition: the floor units at `pose`
// (from the layout spec) and the launch condition's fixed parts.
std::vector<Part> launch_parts(const BusSpec& spec, const BusConfiguration& config, const layout::LayoutSpec& layout,
                               const layout::Pose& pose);

// The satellite's parts at a propellant fill fraction in [0, 1], arrays
// stowed or deployed: launch_parts at (1, stowed), the nominal condition's at (0, deployed).
std::vector<Part> parts_at_fill(const BusSpec& spec, const BusConfiguration& config, const layout::LayoutSpec& layout,
                                const layout::Pose& pose, double fill, bool deployed);

// Beam model of the launch condition: every part lumped at its CoM height
// (clamped to the bus), the central cylinder as the beam.
BeamModel launch_beam(const BusSpec& spec, const BusConfiguration& config, const std::vector<Part>& launch);

Conditions evaluate_conditions(const BusSpec& spec, const BusConfiguration& config, const layout::LayoutSpec& layout,
                               const layout::Pose& pose);

}  // namespace satlayout::bus
