#include "satlayout/bus/bus_conditions.hpp"

#include "satlayout/bus/bus_layout.hpp"
#include "satlayout/layout/layout_verifier.hpp"

#include <algorithm>

namespace satlayout::bus {

std::vector<Part> launch_parts(const BusSpec& spec, const BusConfiguration& config, const layout::LayoutSpec& layout,
                               const layout::Pose& pose) {
  std::vector<Part> parts;
  for (std::size_t i = 0; i < layout.components.size(); ++i)
    parts.push_back(layout::component_part(layout, i, pose[3 * i], pose[3 * i + 1], pose[3 * i + 2]));
  const auto fixed = launch_fixed_parts(spec, config);
  parts.insert(parts.end(), fixed.begin(), fixed.end());
  return parts;
}

std::vector<Part> parts_at_fill(const BusSpec& spec, const BusConfiguration& config, const layout::LayoutSpec& layout,
                                const layout::Pose& pose, double fill, bool deployed) {
  std::vector<Part> parts;
  for (std::size_t i = 0; i < layout.components.size(); ++i)
    parts.push_back(layout::component_part(layout, i, pose[3 * i], pose[3 * i + 1], pose[3 * i + 2]));
  const auto fixed = fixed_parts_at_fill(spec, config, fill, deployed);
  parts.insert(parts.end(), fixed.begin(), fixed.end());
  return parts;
}

BeamModel launch_beam(const BusSpec& spec, const BusConfiguration& config, const std::vector<Part>& launch) {
  const double H = config.size.z();
  const auto& st = spec.structure;
  double cylinder_mass = 0;
  BeamModel beam;
  for (const auto& p : launch) {
    if (p.name == "central-cylinder") {
      cylinder_mass = p.mass;
      continue;
    }
    // Masses below the separation plane (engine in the adapter) sit on the
    // clamp and add nothing; above the bus they ride on its top.
    beam.masses.push_back({p.mass, std::clamp(p.position_B.z(), 0.0, H)});
  }
  const double mean_radius = config.cylinder_radius - 0.5 * st.cylinder_thickness;
  const BeamModel tube = thin_tube_beam(H, mean_radius, st.cylinder_thickness, st.young_modulus, cylinder_mass / H);
  beam.length = tube.length;
  beam.bending_stiffness = tube.bending_stiffness;
  beam.axial_stiffness = tube.axial_stiffness;
  beam.mass_per_length = tube.mass_per_length;
  return beam;
}

Conditions evaluate_conditions(const BusSpec& spec, const BusConfiguration& config, const layout::LayoutSpec& layout,
                               const layout::Pose& pose) {
  Conditions c;
  const auto launch = launch_parts(spec, config, layout, pose);
  c.launch = compute_mass_properties(launch);
  c.nominal = compute_mass_properties(layout::all_parts(layout, pose));
  c.com_migration_B = c.nominal.com_B - c.launch.com_B;
  const Eigen::Vector3d I = c.nominal.moments();
  const auto g = layout::stability_terms(layout::StabilityRegion::b, I.x(), I.y(), I.z());
  for (std::size_t k = 0; k < g.size(); ++k)
    c.stability.push_back({"g" + std::to_string(7 + k), g[k], 0.0, g[k] <= 0});
  const BeamModel beam = launch_beam(spec, config, launch);
  c.lateral.frequency_hz = lateral_frequency_hz(beam);
  c.lateral.required_hz = spec.launcher.min_lateral_hz;
  c.lateral.satisfied = c.lateral.frequency_hz > c.lateral.required_hz;
  c.axial.frequency_hz = axial_frequency_hz(beam);
  c.axial.required_hz = spec.launcher.min_axial_hz;
  c.axial.satisfied = c.axial.frequency_hz > c.axial.required_hz;
  return c;
}

}  // namespace satlayout::bus
