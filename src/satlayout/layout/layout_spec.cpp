#include "satlayout/layout/layout_spec.hpp"

#include "satlayout/core/name_rule.hpp"

#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace satlayout::layout {
namespace {

void validate_footprint(const std::string& at, const Footprint& f, Violations& v) {
  if (const auto* c = std::get_if<Circle>(&f)) {
    v.require_positive(at + ".radius", c->radius, "m");
    if (!c->center.allFinite()) v.add(at + ".center", value_text(c->center), "must be finite");
    return;
  }
  const auto& r = std::get<Rect>(f);
  if (!(r.half_size.minCoeff() > 0) || !r.half_size.allFinite())
    v.add(at + ".size", value_text(Eigen::Vector2d(2 * r.half_size)), "both sides must be positive (m)");
  if (!r.center.allFinite()) v.add(at + ".center", value_text(r.center), "must be finite");
  v.require_finite(at + ".rotation_deg", r.angle);
}

void validate_domains(const LayoutSpec& spec, Violations& v) {
  if (spec.domains.empty()) v.add("domains", "[]", "must list at least one domain");
  std::set<std::string> faces;
  for (std::size_t d = 0; d < spec.domains.size(); ++d) {
    const Domain& dom = spec.domains[d];
    const std::string at = fmt::format("domains[{}]", d);
    if (const auto rule = broken_name_rule(dom.face)) v.add(at + ".face", "'" + dom.face + "'", *rule + " (it names the SVG file)");
    if (!faces.insert(dom.face).second) v.add(at + ".face", dom.face, "duplicate face name");
    v.require_finite(at + ".z", dom.z_B);
    validate_footprint(at + ".outline", dom.outline, v);
    for (std::size_t k = 0; k < dom.keep_outs.size(); ++k)
      validate_footprint(fmt::format("{}.keep_outs[{}]", at, k), dom.keep_outs[k], v);
  }
}

void validate_components(const LayoutSpec& spec, Violations& v) {
  if (spec.components.empty()) v.add("components", "[]", "must list at least one component");
  std::set<std::string> names;
  for (std::size_t i = 0; i < spec.components.size(); ++i) {
    const Component& c = spec.components[i];
    const std::string at = fmt::format("components[{}]", i);
    if (c.name.empty()) v.add(at + ".name", "''", "must not be empty");
    if (!names.insert(c.name).second) v.add(at + ".name", c.name, "duplicate component name");
    if (c.shape == ComponentShape::box) {
      if (!(c.size.minCoeff() > 0) || !c.size.allFinite())
        v.add(at + ".size", value_text(c.size), "every side must be positive (m)");
    } else {
      v.require_positive(at + ".radius", c.radius, "m");
      v.require_positive(at + ".height", c.height, "m");
    }
    v.require_positive(at + ".mass", c.mass, "kg");
    if (c.domain >= spec.domains.size()) v.add(at + ".face", std::to_string(c.domain), "no domain has this face name");
    if (c.position_fixed && !c.has_position) v.add(at, c.name, "a fixed component needs a position");
    if (!c.xy.allFinite()) v.add(at + ".position", value_text(c.xy), "must be finite");
    v.require_finite(at + ".rotation_deg", c.angle_rad);
  }
  for (std::size_t k = 0; k < spec.fixed_parts.size(); ++k)
    if (names.count(spec.fixed_parts[k].name))
      v.add(fmt::format("fixed_parts[{}].name", k), spec.fixed_parts[k].name,
            fmt::format("fixed part '{}' has the name of a component", spec.fixed_parts[k].name));
}

void validate_rules(const LayoutSpec& spec, Violations& v) {
  const std::size_t n = spec.components.size();
  auto pairs = [&](const char* kind, const std::vector<PairRule>& rules) {
    for (std::size_t k = 0; k < rules.size(); ++k) {
      const std::string at = fmt::format("constraints.{}[{}]", kind, k);
      const PairRule& r = rules[k];
      if (r.a >= n) v.add(at + ".a", std::to_string(r.a), "no component has this index");
      if (r.b >= n) v.add(at + ".b", std::to_string(r.b), "no component has this index");
      if (r.a == r.b && r.b < n) v.add(at + ".b", spec.components[r.b].name, "a pair needs two different components");
      v.require_positive(at + ".distance", r.distance, "m");
    }
  };
  pairs("near", spec.near);
  pairs("far", spec.far);
  for (std::size_t k = 0; k < spec.near_wall.size(); ++k) {
    const std::string at = fmt::format("constraints.near_wall[{}]", k);
    const WallRule& r = spec.near_wall[k];
    v.require_non_negative(at + ".distance", r.distance, "m");
    if (r.component >= n) {
      v.add(at + ".part", std::to_string(r.component), "no component has this index");
      continue;
    }
    const std::size_t d = spec.components[r.component].domain;
    if (d >= spec.domains.size()) continue;  // reported with the component
    const bool circle = std::holds_alternative<Circle>(spec.domains[d].outline);
    if (circle != (r.wall == Wall::outline))
      v.add(at + ".wall", std::string(enum_name(r.wall)),
            circle ? "the part's face is a circle: its only wall is 'outline'"
                   : "the part's face is a rectangle: its walls are +x, -x, +y, -y (its own axes)");
  }
}

void validate_other_rules(const LayoutSpec& spec, Violations& v) {
  if (spec.com.enabled) {
    if (!(spec.com.tolerance.minCoeff() >= 0) || !spec.com.tolerance.allFinite())
      v.add("constraints.com.tolerance", value_text(spec.com.tolerance), "tolerances must not be negative (m)");
    if (!spec.com.expected.allFinite())
      v.add("constraints.com.expected", value_text(spec.com.expected), "must be finite");
  }
  if (spec.inertia_angle.enabled &&
      !(spec.inertia_angle.max_rad > 0 && spec.inertia_angle.max_rad < std::numbers::pi / 4))
    v.add("constraints.inertia_angle.max", value_text(spec.inertia_angle.max_rad) + " rad",
          "must lie between 0 and 45 deg (exclusive)");
  if (spec.stability.include[4] && spec.stability.region == StabilityRegion::a)
    v.add("constraints.stability.include", "g11", "g11 belongs to region B (eq. 17)");
  const Objective& o = spec.objective;
  if (!(o.w_products >= 0 && o.w_moments >= 0) || !std::isfinite(o.w_products) || !std::isfinite(o.w_moments))
    v.add("objective", fmt::format("products {}, moments {}", o.w_products, o.w_moments), "weights must not be negative");
  else if (!(o.w_products + o.w_moments > 0))
    v.add("objective", fmt::format("products {}, moments {}", o.w_products, o.w_moments),
          "at least one weight must be positive");
}

}  // namespace

void validate(const LayoutSpec& spec) {
  Violations v;
  validate_domains(spec, v);
  validate_components(spec, v);
  validate_rules(spec, v);
  validate_other_rules(spec, v);
  // The two entries of the optimizer block that are the problem's.
  v.require_positive("optimizer.circle_accuracy", spec.circle_accuracy, "m");
  v.require_non_negative("optimizer.tolerance", spec.tolerance, "m");
  v.throw_if_any();
}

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

}  // namespace satlayout::layout
