#include "satlayout/bus/bus_layout.hpp"

#include <fmt/format.h>

namespace satlayout::bus {
namespace {

void append(std::vector<Part>& to, const std::vector<Part>& from) { to.insert(to.end(), from.begin(), from.end()); }

std::vector<Part> common_fixed_parts(const BusSpec& spec, const BusConfiguration& config) {
  std::vector<Part> parts = config.structure_parts;
  append(parts, wall_unit_parts(spec));
  append(parts, spec.other_masses);
  return parts;
}

}  // namespace

std::vector<std::size_t> floor_unit_indices(const BusSpec& spec) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < spec.equipment.size(); ++i)
    if (spec.equipment[i].mount == Mount::floor) idx.push_back(i);
  return idx;
}

std::vector<Part> launch_fixed_parts(const BusSpec& spec, const BusConfiguration& config) {
  auto parts = common_fixed_parts(spec, config);
  append(parts, tank_parts(config, true));
  append(parts, array_parts(spec, config, false));
  return parts;
}

std::vector<Part> nominal_fixed_parts(const BusSpec& spec, const BusConfiguration& config) {
  auto parts = common_fixed_parts(spec, config);
  append(parts, tank_parts(config, false));
  append(parts, array_parts(spec, config, true));
  return parts;
}

std::vector<Part> fixed_parts_at_fill(const BusSpec& spec, const BusConfiguration& config, double fill, bool deployed) {
  auto parts = common_fixed_parts(spec, config);
  append(parts, tank_parts(config, fill));
  append(parts, array_parts(spec, config, deployed));
  return parts;
}

AssignmentProblem assignment_problem(const BusSpec& spec, const BusConfiguration& config,
                                     const std::vector<double>& gamma) {
  if (gamma.size() != config.floors.size()) throw std::invalid_argument("one gamma per floor");
  AssignmentProblem p;
  p.expected_com_z = spec.primary.expected_com_z;
  for (std::size_t j = 0; j < config.floors.size(); ++j) {
    const auto& f = config.floors[j];
    p.floors.push_back({f.face_z, f.clear_height, f.area, gamma[j]});
  }
  for (const std::size_t i : floor_unit_indices(spec)) {
    const auto& e = spec.equipment[i];
    p.units.push_back({e.name, e.mass, e.footprint_area(), e.part_height(), pinned_floor(spec, e) - 1});
  }
  for (const auto& part : launch_fixed_parts(spec, config)) {
    p.other_mass += part.mass;
    p.other_moment_z += part.mass * part.position_B.z();
  }
  validate(p);
  return p;
}

layout::LayoutSpec detail_layout_spec(const BusSpec& spec, const BusConfiguration& config,
                                      const Assignment& assignment) {
  using namespace layout;
  LayoutSpec ls;
  ls.source = spec.source;
  ls.description = spec.description.empty() ? "bus detail layout, nominal condition" : spec.description;
  for (const auto& f : config.floors) {
    Domain d;
    d.face = fmt::format("floor{}", f.number);
    d.z_B = f.face_z;
    d.normal_sign = +1;
    d.outline = Rect{Eigen::Vector2d::Zero(), 0.5 * config.floor_outline, 0};
    d.keep_outs.push_back(Circle{Eigen::Vector2d::Zero(), config.cylinder_radius});
    ls.domains.push_back(d);
  }
  const auto units = floor_unit_indices(spec);
  if (assignment.floor_of.size() != units.size()) throw std::invalid_argument("assignment does not match the units");
  std::vector<std::size_t> component_of(spec.equipment.size(), 0);
  for (std::size_t k = 0; k < units.size(); ++k) {
    const auto& e = spec.equipment[units[k]];
    Component c;
    c.name = e.name;
    c.shape = e.shape;
    c.size = e.size;
    c.radius = e.radius;
    c.height = e.height;
    c.mass = e.mass;
    c.domain = static_cast<std::size_t>(assignment.floor_of[k]);
    // Boxes turn by quarter turns (their sides stay parallel to the walls);
    // a cylinder's rotation changes nothing.
    c.rotation = e.shape == ComponentShape::box ? RotationMode::steps90 : RotationMode::fixed;
    component_of[units[k]] = k;
    ls.components.push_back(c);
  }
  ls.fixed_parts = nominal_fixed_parts(spec, config);
  for (auto r : spec.near) {
    r.a = component_of[r.a];
    r.b = component_of[r.b];
    ls.near.push_back(r);
  }
  for (auto r : spec.far) {
    r.a = component_of[r.a];
    r.b = component_of[r.b];
    ls.far.push_back(r);
  }
  for (auto r : spec.near_wall) {
    r.component = component_of[r.component];
    ls.near_wall.push_back(r);
  }
  ls.com.enabled = true;
  ls.com.expected = Eigen::Vector2d::Zero();
  ls.com.tolerance = spec.com_tolerance;
  ls.stability = spec.stability;
  ls.objective = Objective{1, 0};
  ls.circle_accuracy = spec.circle_accuracy;
  return ls;
}

}  // namespace satlayout::bus
