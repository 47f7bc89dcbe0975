#include "satlayout/bus/configuration_design.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace satlayout::bus {
namespace {

constexpr double kPi = std::numbers::pi;

double ceil_to(double v, double step) { return std::ceil(v / step - 1e-9) * step; }

std::string mm(double v) { return fmt::format("{:.1f} mm", 1e3 * v); }

// Thin plate a x b (in the part's xy plane) with a central circular hole of
// radius r: full plate less the disc, same areal mass.
Part plate_with_hole(const std::string& name, double a, double b, double r, double areal_mass, double z) {
  const double m_full = areal_mass * a * b, m_hole = areal_mass * kPi * r * r;
  Eigen::Matrix3d j = Eigen::Vector3d(m_full * b * b / 12, m_full * a * a / 12, m_full * (a * a + b * b) / 12).asDiagonal();
  j -= Eigen::Vector3d(m_hole * r * r / 4, m_hole * r * r / 4, m_hole * r * r / 2).asDiagonal();
  Part p;
  p.name = name;
  p.shape = GivenInertia{j};
  p.mass = m_full - m_hole;
  p.position_B = Eigen::Vector3d(0, 0, z);
  return p;
}

Part wall_panel(const std::string& name, double width, double height, double areal_mass, const Eigen::Vector3d& at,
                bool normal_x) {
  Part p;
  p.name = name;
  p.shape = ThinPanel{Eigen::Vector3d(width, height, 0)};
  p.mass = areal_mass * width * height;
  p.position_B = at;
  Eigen::Matrix3d r;
  if (normal_x)  // part x -> body y, part y -> body z
    r << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  else  // part x -> body x, part y -> body z
    r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  p.dcm_BP = r;
  return p;
}

double sum_mass(const std::vector<Part>& parts) {
  double m = 0;
  for (const auto& p : parts) m += p.mass;
  return m;
}

// Keeps a derived number with the rule that produced it.
void note(BusConfiguration& c, std::string name, double value, std::string unit, std::string rule) {
  c.numbers.push_back({std::move(name), value, std::move(unit), std::move(rule)});
}

// Bus box in the fairing's largest square section, less the stowed appendages.
void size_the_box(const BusSpec& spec, BusConfiguration& c) {
  const auto& l = spec.launcher;
  const auto& sz = spec.sizing;
  c.square_side = l.fairing.usable_diameter / std::sqrt(2.0);
  note(c, "fairing largest square section", c.square_side, "m", "D_usable / sqrt(2)");
  c.size.x() = c.square_side - 2 * sz.stowed_clearance.x();
  c.size.y() = c.square_side - 2 * sz.stowed_clearance.y();
  if (!(c.size.x() > 0 && c.size.y() > 0))
    throw InputError(l.where_fairing, mm(c.square_side),
                     "the stowed clearances leave no bus box inside the fairing's largest square section");
  note(c, "bus size x", c.size.x(), "m", "square side - 2 * stowed clearance on the +-X walls (antennas)");
  note(c, "bus size y", c.size.y(), "m", "square side - 2 * stowed clearance on the +-Y walls (solar arrays)");
  c.floor_outline = c.size.head<2>() - Eigen::Vector2d::Constant(2 * spec.structure.wall_thickness);
  note(c, "floor outline x", c.floor_outline.x(), "m", "bus size x - 2 * wall thickness");
  note(c, "floor outline y", c.floor_outline.y(), "m", "bus size y - 2 * wall thickness");
}

// Central cylinder around the largest tank; tanks stacked on the axis.
void stack_the_tanks(const BusSpec& spec, BusConfiguration& c) {
  const auto& sz = spec.sizing;
  const auto& st = spec.structure;
  double r_tank = 0;
  for (const auto& t : spec.tanks) r_tank = std::max(r_tank, t.radius);
  c.cylinder_radius = r_tank + sz.tank_clearance + st.cylinder_thickness;
  note(c, "central cylinder outer radius", c.cylinder_radius, "m",
       "largest tank radius + radial tank clearance + cylinder wall thickness");
  const double width = std::min(c.floor_outline.x(), c.floor_outline.y());
  for (const auto& t : spec.tanks)
    if (2 * (t.radius + sz.tank_clearance + st.cylinder_thickness) >= width)
      throw InputError(t.where, mm(t.radius),
                       fmt::format("tanks do not fit the fairing: the central cylinder around tank {} ({} across) "
                                   "leaves no floor inside the {} wide bus that the fairing's largest square "
                                   "section allows",
                                   t.name, mm(2 * c.cylinder_radius), mm(width)));
  double z = st.plate_thickness + sz.tank_gap;
  for (const auto& t : spec.tanks) {
    const double sphere = 4.0 / 3.0 * kPi * t.radius * t.radius * t.radius;
    if (t.volume < sphere)
      throw InputError(t.where, mm(t.radius),
                       fmt::format("tank {}: a sphere of this radius already holds {:.4g} L > {:.4g} L; pick a "
                                   "smaller radius",
                                   t.name, 1e3 * sphere, 1e3 * t.volume));
    TankPlacement p;
    p.tank = t;
    p.length = 2 * t.radius + (t.volume - sphere) / (kPi * t.radius * t.radius);
    p.center_z = z + 0.5 * p.length;
    z += p.length + sz.tank_gap;
    note(c, "tank " + t.name + " length", p.length, "m",
         "2 r + (V - 4/3 pi r^3) / (pi r^2) (cylinder with hemispherical ends)");
    note(c, "tank " + t.name + " centre z", p.center_z, "m", "stacked from the base plate face + tank gap");
    c.tanks.push_back(p);
  }
  c.stack_height = z;
  note(c, "tank stack top", c.stack_height, "m", "base plate + gaps + tank lengths");
  if (c.stack_height > spec.launcher.fairing.cylinder_height)
    throw InputError(spec.tanks.back().where, mm(c.stack_height),
                     fmt::format("tanks do not fit the fairing: the tank stack reaches {} above the separation plane, "
                                 "the fairing's cylindrical section ends at {}",
                                 mm(c.stack_height), mm(spec.launcher.fairing.cylinder_height)));
}

// The tallest floor unit pinned to each floor (the tallest free unit where
// none is pinned), with its name: what sets the spacing above the floor.
struct TallestUnits {
  std::vector<double> height;
  std::vector<std::string> name;
};

TallestUnits tallest_units(const BusSpec& spec) {
  const auto n = static_cast<std::size_t>(spec.sizing.floors);
  TallestUnits t{std::vector<double>(n, 0.0), std::vector<std::string>(n)};
  double tallest_free = 0;
  std::string tallest_free_name;
  for (const auto& e : spec.equipment) {
    if (e.mount != Mount::floor) continue;
    const int pin = pinned_floor(spec, e);
    if (pin > 0) {
      auto& h = t.height[static_cast<std::size_t>(pin - 1)];
      if (e.part_height() > h) {
        h = e.part_height();
        t.name[static_cast<std::size_t>(pin - 1)] = e.name;
      }
    } else if (e.part_height() > tallest_free) {
      tallest_free = e.part_height();
      tallest_free_name = e.name;
    }
  }
  for (std::size_t j = 0; j < n; ++j)
    if (t.height[j] == 0) {  // nothing pinned: leave room for the tallest free unit
      t.height[j] = tallest_free;
      t.name[j] = tallest_free_name;
    }
  return t;
}

// Floors: each spacing from the tallest unit pinned to the floor below it;
// the bus height from the top floor's units and the tank stack.
void space_the_floors(const BusSpec& spec, BusConfiguration& c) {
  const auto& sz = spec.sizing;
  const auto& st = spec.structure;
  const int n = sz.floors;
  const TallestUnits tallest = tallest_units(spec);
  const double hole = kPi * c.cylinder_radius * c.cylinder_radius;
  double h = 0;
  for (int j = 0; j < n; ++j) {
    FloorLevel f;
    f.number = j + 1;
    f.plate_z = h;
    f.face_z = h + st.plate_thickness;
    f.area = c.floor_outline.x() * c.floor_outline.y() - hole;
    f.governed_by = tallest.name[static_cast<std::size_t>(j)];
    const double need = f.face_z + tallest.height[static_cast<std::size_t>(j)] + sz.part_clearance;
    if (j + 1 < n) {
      h = ceil_to(need, sz.height_step);
      note(c, fmt::format("floor {} height", j + 2), h, "m",
           fmt::format("ceil(H{} + D_t + h({}) + part clearance, height step)", j + 1, f.governed_by));
    } else {
      const double deck = std::max(need, c.stack_height);
      c.size.z() = ceil_to(deck + st.plate_thickness, sz.height_step);
      note(c, "bus height", c.size.z(), "m",
           fmt::format("ceil(max(H{} + D_t + h({}) + part clearance, tank stack top) + deck thickness, height step)",
                       n, f.governed_by));
      h = c.size.z() - st.plate_thickness;
    }
    c.floors.push_back(f);
  }
  for (int j = 0; j < n; ++j) {
    auto& f = c.floors[static_cast<std::size_t>(j)];
    const double next = j + 1 < n ? c.floors[static_cast<std::size_t>(j + 1)].plate_z : c.size.z() - st.plate_thickness;
    f.clear_height = next - f.face_z;
    note(c, fmt::format("floor {} clear height", j + 1), f.clear_height, "m", "next plate bottom (or deck) - face");
    note(c, fmt::format("floor {} area", j + 1), f.area, "m^2", "floor outline area - central hole");
  }
}

// The bus fits the fairing's cylinder and every floor unit its floor.
void check_heights(const BusSpec& spec, const BusConfiguration& c) {
  const auto& l = spec.launcher;
  if (c.size.z() > l.fairing.cylinder_height)
    throw InputError(l.where_fairing, mm(c.size.z()),
                     fmt::format("the bus ({} high) does not fit the fairing's cylindrical section ({})",
                                 mm(c.size.z()), mm(l.fairing.cylinder_height)));
  double largest_clear = 0;
  for (const auto& f : c.floors) largest_clear = std::max(largest_clear, f.clear_height);
  for (const auto& e : spec.equipment) {
    if (e.mount != Mount::floor) continue;
    const int pin = pinned_floor(spec, e);
    const double room = pin > 0 ? c.floors[static_cast<std::size_t>(pin - 1)].clear_height : largest_clear;
    if (e.part_height() > room)
      throw InputError(e.where, mm(e.part_height()),
                       pin > 0 ? fmt::format("unit {} is taller than the clear height {} of floor {} it is pinned to",
                                             e.name, mm(room), pin)
                               : fmt::format("unit {} is taller than every floor spacing (largest clear height {})",
                                             e.name, mm(largest_clear)));
  }
}

// Walls, floor plates, deck and central cylinder as parts.
void build_the_structure(const BusSpec& spec, BusConfiguration& c) {
  const auto& st = spec.structure;
  const double H = c.size.z(), a = c.size.x(), b = c.size.y();
  c.structure_parts.push_back(wall_panel("wall_plus_x", b, H, st.wall_areal_mass, {0.5 * a, 0, 0.5 * H}, true));
  c.structure_parts.push_back(wall_panel("wall_minus_x", b, H, st.wall_areal_mass, {-0.5 * a, 0, 0.5 * H}, true));
  c.structure_parts.push_back(wall_panel("wall_plus_y", a, H, st.wall_areal_mass, {0, 0.5 * b, 0.5 * H}, false));
  c.structure_parts.push_back(wall_panel("wall_minus_y", a, H, st.wall_areal_mass, {0, -0.5 * b, 0.5 * H}, false));
  for (const auto& f : c.floors)
    c.structure_parts.push_back(plate_with_hole(fmt::format("floor{}-plate", f.number), c.floor_outline.x(),
                                                c.floor_outline.y(), c.cylinder_radius, st.floor_areal_mass,
                                                f.plate_z + 0.5 * st.plate_thickness));
  c.structure_parts.push_back(plate_with_hole("deck", a, b, 0, st.deck_areal_mass, H - 0.5 * st.plate_thickness));
  Part cyl;
  cyl.name = "central-cylinder";
  cyl.shape = HollowCylinder{c.cylinder_radius, c.cylinder_radius - st.cylinder_thickness, H};
  cyl.mass = st.cylinder_areal_mass * 2 * kPi * c.cylinder_radius * H;
  cyl.position_B = Eigen::Vector3d(0, 0, 0.5 * H);
  c.structure_parts.push_back(cyl);
}

// Mass budget against the launcher's capacity less its margin.
void budget_the_mass(const BusSpec& spec, BusConfiguration& c) {
  const auto& l = spec.launcher;
  auto& m = c.budget;
  m.structure = sum_mass(c.structure_parts);
  for (const auto& e : spec.equipment) m.equipment += e.mass;
  m.other = sum_mass(spec.other_masses);
  m.arrays = spec.arrays.mass;
  for (const auto& t : spec.tanks) {
    m.tank_shells += t.shell_mass;
    m.propellant += t.propellant_mass;
  }
  m.dry = m.structure + m.equipment + m.other + m.arrays + m.tank_shells;
  m.wet = m.dry + m.propellant;
  m.capacity = l.capacity;
  m.required_margin = l.mass_margin;
  m.margin = (m.capacity - m.wet) / m.capacity;
  note(c, "structure mass", m.structure, "kg", "areal masses x areas of walls, floors, deck, central cylinder");
  note(c, "dry mass", m.dry, "kg", "structure + units + other masses + arrays + tank shells");
  note(c, "wet mass", m.wet, "kg", "dry mass + propellant");
  note(c, "mass margin", m.margin, "", "(launcher capacity - wet mass) / capacity");
  if (m.margin < m.required_margin)
    throw InputError(l.where_capacity, fmt::format("{:.1f} kg", m.capacity),
                     fmt::format("mass over the launcher's capacity: wet mass {:.1f} kg leaves a margin of {:.1f} % "
                                 "of the capacity, {:.1f} % required",
                                 m.wet, 100 * m.margin, 100 * m.required_margin));
}

}  // namespace

BusConfiguration design_configuration(const BusSpec& spec) {
  validate(spec);
  BusConfiguration c;
  size_the_box(spec, c);
  stack_the_tanks(spec, c);
  space_the_floors(spec, c);
  check_heights(spec, c);
  build_the_structure(spec, c);
  budget_the_mass(spec, c);
  return c;
}

std::vector<Part> tank_parts(const BusConfiguration& config, bool with_propellant) {
  return tank_parts(config, with_propellant ? 1.0 : 0.0);
}

std::vector<Part> tank_parts(const BusConfiguration& config, double fill) {
  std::vector<Part> parts;
  for (const auto& t : config.tanks) {
    // Shell: a thin cylinder of the tank's radius and length (ends smeared in).
    Part shell;
    shell.name = t.tank.name + "-shell";
    shell.shape = HollowCylinder{t.tank.radius, 0.98 * t.tank.radius, t.length};
    shell.mass = t.tank.shell_mass;
    shell.position_B = Eigen::Vector3d(0, 0, t.center_z);
    parts.push_back(shell);
    if (fill > 0 && t.tank.propellant_mass > 0) {
      // Full tank: a solid cylinder of the same volume and length. Part-full:
      // the same radius, fill x the length, settled at the tank's -Z end
      // (against the apogee engine's thrust along +Z).
      const double length = fill * t.length;
      Part prop;
      prop.name = t.tank.name + "-propellant";
      prop.shape = SolidCylinder{std::sqrt(t.tank.volume / (kPi * t.length)), length};
      prop.mass = fill * t.tank.propellant_mass;
      prop.position_B = Eigen::Vector3d(0, 0, t.center_z - 0.5 * t.length + 0.5 * length);
      parts.push_back(prop);
    }
  }
  return parts;
}

std::vector<Part> array_parts(const BusSpec& spec, const BusConfiguration& config, bool deployed) {
  const ArrayWing& w = deployed ? spec.arrays.deployed : spec.arrays.stowed;
  std::vector<Part> parts;
  for (int side : {+1, -1}) {
    Part p;
    p.name = fmt::format("array{}-{}", side > 0 ? "_plus_y" : "_minus_y", deployed ? "deployed" : "stowed");
    p.shape = SolidBox{w.size};
    p.mass = 0.5 * spec.arrays.mass;
    p.position_B = Eigen::Vector3d(0, side * (0.5 * config.size.y() + w.offset), w.center_z);
    parts.push_back(p);
  }
  return parts;
}

std::vector<Part> wall_unit_parts(const BusSpec& spec) {
  std::vector<Part> parts;
  for (const auto& e : spec.equipment) {
    if (e.mount != Mount::wall) continue;
    Part p;
    p.name = e.name;
    p.mass = e.mass;
    p.position_B = e.position_B;
    if (e.point)
      p.shape = PointMass{};
    else if (e.shape == layout::ComponentShape::box)
      p.shape = SolidBox{e.size};
    else
      p.shape = SolidCylinder{e.radius, e.height};
    parts.push_back(p);
  }
  return parts;
}

}  // namespace satlayout::bus
