#include "satlayout/layout/layout_spec.hpp"

namespace satlayout::layout {

Pose spec_pose(const LayoutSpec& spec) {
  Pose q(3 * spec.components.size(), 0.0);
  for (std::size_t i = 0; i < spec.components.size(); ++i) {
    const auto& c = spec.components[i];
    q[3 * i] = c.xy.x();
    q[3 * i + 1] = c.xy.y();
    q[3 * i + 2] = c.angle_rad;
  }
  return q;
}

double component_z(const LayoutSpec& spec, std::size_t i) {
  const auto& c = spec.components[i];
  const auto& d = spec.domains[c.domain];
  return d.z_B + d.normal_sign * 0.5 * c.part_height();
}

Part component_part(const LayoutSpec& spec, std::size_t i, double x, double y, double angle) {
  const auto& c = spec.components[i];
  Part p;
  p.name = c.name;
  p.mass = c.mass;
  if (c.shape == ComponentShape::box)
    p.shape = SolidBox{c.size};
  else
    p.shape = SolidCylinder{c.radius, c.height};
  p.position_B = Eigen::Vector3d(x, y, component_z(spec, i));
  p.dcm_BP = rotation_about_z(angle);
  return p;
}

Footprint component_footprint(const Component& c, double x, double y, double angle) {
  if (c.shape == ComponentShape::cylinder) return Circle{Eigen::Vector2d(x, y), c.radius};
  return Rect{Eigen::Vector2d(x, y), 0.5 * c.size.head<2>(), angle};
}

std::vector<Part> all_parts(const LayoutSpec& spec, const Pose& pose) {
  std::vector<Part> parts;
  parts.reserve(spec.components.size() + spec.fixed_parts.size());
  for (std::size_t i = 0; i < spec.components.size(); ++i)
    parts.push_back(component_part(spec, i, pose[3 * i], pose[3 * i + 1], pose[3 * i + 2]));
  parts.insert(parts.end(), spec.fixed_parts.begin(), spec.fixed_parts.end());
  return parts;
}

const char* wall_name(Wall wall) {
  switch (wall) {
    case Wall::plus_x: return "+x";
    case Wall::minus_x: return "-x";
    case Wall::plus_y: return "+y";
    case Wall::minus_y: return "-y";
    case Wall::outline: return "outline";
  }
  return "?";
}

const char* rotation_name(RotationMode mode) {
  switch (mode) {
    case RotationMode::fixed: return "fixed";
    case RotationMode::free: return "free";
    case RotationMode::steps90: return "steps90";
  }
  return "?";
}

}  // namespace satlayout::layout
