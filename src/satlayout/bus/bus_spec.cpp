#include "satlayout/bus/bus_spec.hpp"

#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

namespace satlayout::bus {
namespace {

SourceLocation field(const std::string& source, const std::string& key) {
  SourceLocation w;
  w.file = source;
  w.key = key;
  return w;
}

}  // namespace

double Equipment::footprint_area() const {
  if (shape == layout::ComponentShape::cylinder) return std::numbers::pi * radius * radius;
  return size.x() * size.y();
}

int pinned_floor(const BusSpec& spec, const Equipment& unit) {
  if (unit.floor > 0) return unit.floor;
  for (const auto& p : spec.primary.pins)
    if (p.subsystem == unit.subsystem) return p.floor;
  return 0;
}

void validate(const BusSpec& spec) {
  Violations v;
  const auto& s = spec.source;
  const auto& l = spec.launcher;
  if (!(l.capacity > 0)) v.add(l.where_capacity, fmt::format("{}", l.capacity), "the launcher capacity must be positive (kg)");
  if (!(l.mass_margin >= 0 && l.mass_margin < 1))
    v.add(field(s, "launcher.mass_margin"), fmt::format("{}", l.mass_margin), "must lie in [0, 1)");
  const auto& f = l.fairing;
  if (!(f.usable_diameter > 0 && f.cylinder_height > 0 && f.total_height >= f.cylinder_height))
    v.add(l.where_fairing, fmt::format("{} / {} / {}", f.usable_diameter, f.cylinder_height, f.total_height),
          "fairing: diameter and cylinder height positive, total height >= cylinder height");
  if (spec.sizing.floors < 1 || spec.sizing.floors > 8)
    v.add(field(s, "bus.floors"), std::to_string(spec.sizing.floors), "must lie in [1, 8]");
  if (spec.tanks.empty()) v.add(field(s, "tanks"), "[]", "at least one propellant tank");
  for (const auto& t : spec.tanks)
    if (!(t.volume > 0 && t.radius > 0 && t.propellant_mass >= 0 && t.shell_mass >= 0))
      v.add(t.where, t.name, "a tank needs positive volume and radius, non-negative masses");
  std::set<std::string> names;
  bool any_floor_unit = false;
  for (const auto& e : spec.equipment) {
    if (!names.insert(e.name).second) v.add(e.where, e.name, "duplicate unit name");
    if (!(e.mass >= 0)) v.add(e.where, e.name, "mass must not be negative");
    if (e.mount == Mount::wall) {
      // On the bus, so inside the fairing's static envelope (a unit 300 m
      // away made every layout run fail after all its work).
      const double radial = e.position_B.head<2>().norm();
      if (!(radial <= 0.5 * f.usable_diameter && e.position_B.z() >= -1.0 && e.position_B.z() <= f.total_height))
        v.add(e.where, e.name,
              fmt::format("a wall unit's CoM must lie inside the fairing's static envelope ({} m from the axis, {} m "
                          "up, 1 m below the separation plane at most): found {:.4g} m from the axis at {:.4g} m",
                          0.5 * f.usable_diameter, f.total_height, radial, e.position_B.z()));
    }
    if (e.mount == Mount::floor) {
      any_floor_unit = true;
      if (e.point) v.add(e.where, e.name, "a floor unit needs a shape (box or cylinder), not a point");
      const int pin = pinned_floor(spec, e);
      if (pin < 0 || pin > spec.sizing.floors)
        v.add(e.where, std::to_string(pin), fmt::format("pinned floor must lie in [1, {}]", spec.sizing.floors));
    }
  }
  if (!any_floor_unit) v.add(field(s, "equipment"), "", "at least one unit must be mounted on a floor");
  for (const auto& p : spec.primary.pins)
    if (p.floor < 1 || p.floor > spec.sizing.floors)
      v.add(field(s, "primary_layout.pins"), std::to_string(p.floor),
           fmt::format("pinned floor must lie in [1, {}]", spec.sizing.floors));
  const auto& pr = spec.primary;
  if (!(pr.gamma0 > 0 && pr.gamma0 + 0.2 <= 1))
    v.add(field(s, "primary_layout.gamma0"), fmt::format("{}", pr.gamma0), "γ0 must lie in (0, 0.8] so that γ0 + 0.2 <= 1");
  if (!(pr.gamma_step > 0 && pr.gamma_step <= 0.2))
    v.add(field(s, "primary_layout.gamma_step"), fmt::format("{}", pr.gamma_step), "must lie in (0, 0.2]");
  if (pr.retries < 0 || pr.retries > 20)
    v.add(field(s, "primary_layout.retries"), std::to_string(pr.retries), "must lie in [0, 20]");
  const auto& st = spec.structure;
  if (!(st.young_modulus > 0 && st.cylinder_thickness > 0))
    v.add(field(s, "structure.young_modulus"), fmt::format("{}", st.young_modulus),
          "the central cylinder needs a positive modulus and wall thickness");
  if (!(spec.com_tolerance.minCoeff() > 0))
    v.add(field(s, "detail_layout.com_tolerance"), "", "both tolerances must be positive");
  if (!(spec.arrays.mass >= 0)) v.add(field(s, "solar_arrays.mass"), "", "must not be negative");
  v.throw_if_any();
}

}  // namespace satlayout::bus
