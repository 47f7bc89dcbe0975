#include "satlayout/bus/bus_spec_reader.hpp"

#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/mass/parts_reader.hpp"

#include <fmt/format.h>

#include <map>

namespace satlayout::bus {
namespace {

using layout::ComponentShape;

Eigen::Vector2d vec2(const SpecNode& n, const Dimension& d) {
  if (!n.is_sequence() || n.size() != 2) n.fail("must be a list of 2 values [x, y]");
  const auto v = n.quantities(d);
  return {v[0], v[1]};
}

int integer_in(const SpecNode& n, long long lo, long long hi) {
  const long long v = n.integer();
  if (v < lo || v > hi) n.fail(fmt::format("must be an integer in [{}, {}]", lo, hi));
  return static_cast<int>(v);
}

double fraction(const SpecNode& n, double lo, double hi) {
  const double v = n.number();
  if (!(v >= lo && v <= hi)) n.fail(fmt::format("must lie in [{}, {}]", lo, hi));
  return v;
}

Launcher read_launcher(const SpecNode& n) {
  n.allow_keys({"name", "capacity", "mass_margin", "first_lateral_min", "first_axial_min", "fairing", "note"});
  Launcher l;
  l.name = n.string_or("name", "");
  l.capacity = n.positive("capacity", dim::mass);
  l.where_capacity = n.at("capacity").location();
  l.mass_margin = n.find("mass_margin") ? fraction(n.at("mass_margin"), 0, 0.99) : 0.0;
  l.min_lateral_hz = n.positive("first_lateral_min", dim::frequency);
  l.min_axial_hz = n.positive("first_axial_min", dim::frequency);
  const auto f = n.at("fairing");
  f.allow_keys({"usable_diameter", "cylinder_height", "total_height", "note"});
  l.fairing.usable_diameter = f.positive("usable_diameter", dim::length);
  l.fairing.cylinder_height = f.positive("cylinder_height", dim::length);
  l.fairing.total_height = f.positive("total_height", dim::length);
  l.where_fairing = f.location();
  if (l.fairing.total_height < l.fairing.cylinder_height)
    f.at("total_height").fail("must not be below cylinder_height");
  return l;
}

Tank read_tank(const SpecNode& n) {
  n.allow_keys({"name", "volume", "propellant_mass", "density", "shell_mass", "radius", "note"});
  Tank t;
  t.name = n.at("name").string();
  t.volume = n.positive("volume", dim::volume);
  if (n.has("propellant_mass") == n.has("density")) n.fail("give exactly one of propellant_mass and density");
  t.propellant_mass = n.has("density") ? n.positive("density", dim::density) * t.volume
                                       : n.non_negative("propellant_mass", dim::mass);
  t.shell_mass = n.non_negative("shell_mass", dim::mass);
  t.radius = n.positive("radius", dim::length);
  t.where = n.at("radius").location();
  return t;
}

std::vector<Equipment> read_equipment(const SpecNode& n) {
  n.allow_keys({"name", "subsystem", "count", "shape", "size", "radius", "height", "mass", "mount", "floor",
                "position", "positions", "note"});
  Equipment e;
  const std::string name = n.at("name").string();
  if (name.empty() || name.find_first_of(" /\\") != std::string::npos) n.at("name").fail("must be a name without spaces");
  e.subsystem = n.string_or("subsystem", "");
  const int count = n.find("count") ? integer_in(n.at("count"), 1, 1000) : 1;
  e.mount = n.find("mount") && n.at("mount").choice({"floor", "wall"}) == "wall" ? Mount::wall : Mount::floor;
  const std::string shape = n.at("shape").choice({"box", "cylinder", "point"});
  if (shape == "box") {
    e.size = n.at("size").vec3(dim::length);
    if (!(e.size.minCoeff() > 0)) n.at("size").fail("every side must be positive (m)");
  } else if (shape == "cylinder") {
    e.shape = ComponentShape::cylinder;
    e.radius = n.positive("radius", dim::length);
    e.height = n.positive("height", dim::length);
  } else {
    e.point = true;
  }
  if (shape == "point" && e.mount == Mount::floor) n.at("shape").fail("a floor unit must be a box or a cylinder");
  e.mass = n.non_negative("mass", dim::mass);
  e.where = n.location();
  if (const auto f = n.find("floor")) {
    if (e.mount == Mount::wall) f->fail("a wall unit has no floor");
    e.floor = integer_in(*f, 1, 8);
  }
  std::vector<Eigen::Vector3d> positions;
  if (e.mount == Mount::wall) {
    if (count == 1 && n.has("position")) {
      positions.push_back(n.at("position").vec3(dim::length));
    } else {
      const auto pn = n.at("positions");
      if (!pn.is_sequence() || static_cast<int>(pn.size()) != count)
        pn.fail(fmt::format("a wall unit needs one position per unit ({})", count));
      for (const auto& p : pn.items()) positions.push_back(p.vec3(dim::length));
    }
  } else if (n.has("position") || n.has("positions")) {
    n.fail("floor units are placed by the layout: no position");
  }
  std::vector<Equipment> units;
  for (int k = 0; k < count; ++k) {
    Equipment u = e;
    u.name = count == 1 ? name : name + std::to_string(k + 1);
    if (e.mount == Mount::wall) u.position_B = positions[static_cast<std::size_t>(k)];
    units.push_back(u);
  }
  return units;
}

ArrayWing read_wing(const SpecNode& n) {
  n.allow_keys({"size", "offset", "z", "note"});
  ArrayWing w;
  w.size = n.at("size").vec3(dim::length);
  if (!(w.size.minCoeff() > 0)) n.at("size").fail("every side must be positive (m)");
  w.offset = n.non_negative("offset", dim::length);
  w.center_z = n.quantity("z", dim::length);
  return w;
}

std::size_t unit_index(const SpecNode& n, const std::map<std::string, std::size_t>& floor_units) {
  const auto it = floor_units.find(n.string());
  if (it == floor_units.end()) n.fail("not a floor unit of the equipment list (after counts are expanded)");
  return it->second;
}

void read_detail_layout(const SpecNode& n, BusSpec& spec) {
  n.allow_keys({"com_tolerance", "near", "far", "near_wall", "stability_region", "optimizer", "note"});
  std::map<std::string, std::size_t> floor_units;
  for (std::size_t i = 0; i < spec.equipment.size(); ++i)
    if (spec.equipment[i].mount == Mount::floor) floor_units.emplace(spec.equipment[i].name, i);
  spec.com_tolerance = vec2(n.at("com_tolerance"), dim::length);
  if (!(spec.com_tolerance.minCoeff() > 0)) n.at("com_tolerance").fail("both tolerances must be positive (m)");
  auto pairs = [&](const char* key, std::vector<layout::PairRule>& out) {
    const auto list = n.find(key);
    if (!list) return;
    for (const auto& item : list->items()) {
      item.allow_keys({"a", "b", "distance", "note"});
      layout::PairRule r;
      r.a = unit_index(item.at("a"), floor_units);
      r.b = unit_index(item.at("b"), floor_units);
      if (r.a == r.b) item.at("b").fail("a pair needs two different units");
      r.distance = item.positive("distance", dim::length);
      out.push_back(r);
    }
  };
  pairs("near", spec.near);
  pairs("far", spec.far);
  if (const auto list = n.find("near_wall"))
    for (const auto& item : list->items()) {
      item.allow_keys({"part", "wall", "distance", "note"});
      layout::WallRule r;
      r.component = unit_index(item.at("part"), floor_units);
      const std::string w = item.at("wall").choice({"+x", "-x", "+y", "-y", "north", "south"});
      r.wall = w == "+x" ? layout::Wall::plus_x
             : w == "-x" ? layout::Wall::minus_x
             : (w == "+y" || w == "north") ? layout::Wall::plus_y
                                          : layout::Wall::minus_y;
      r.distance = item.positive("distance", dim::length);
      spec.near_wall.push_back(r);
    }
  if (const auto s = n.find("stability_region")) {
    const std::string region = s->choice({"none", "A", "B"});
    spec.stability.region = region == "A" ? layout::StabilityRegion::a
                          : region == "B" ? layout::StabilityRegion::b
                                          : layout::StabilityRegion::none;
  }
  if (const auto o = n.find("optimizer")) {
    o->allow_keys({"seed", "runs", "circle_accuracy", "iterations", "patience", "local_evaluations", "note"});
    auto& st = spec.settings;
    if (const auto v = o->find("seed")) st.seed = static_cast<std::uint64_t>(integer_in(*v, 0, 2000000000));
    if (const auto v = o->find("runs")) st.runs = integer_in(*v, 1, 10000);
    if (const auto v = o->find("circle_accuracy")) {
      spec.circle_accuracy = v->quantity(dim::length);
      if (!(spec.circle_accuracy > 0)) v->fail("must be positive (m)");
    }
    if (const auto v = o->find("iterations")) st.iterations = integer_in(*v, 0, 100000000);
    st.patience = layout::read_count_or_auto(*o, "patience", st.patience, 1, 100000000);
    st.local_evaluations = layout::read_count_or_auto(*o, "local_evaluations", st.local_evaluations, 10, 100000000);
  }
}

}  // namespace

BusSpec read_bus_spec(const SpecNode& root) {
  if (!root.is_map()) root.fail("a bus design file must be a map");
  root.allow_keys({"description", "launcher", "bus", "structure", "tanks", "equipment", "other_masses",
                   "solar_arrays", "primary_layout", "detail_layout"});
  BusSpec spec;
  spec.source = root.file();
  spec.description = root.string_or("description", "");
  spec.launcher = read_launcher(root.at("launcher"));

  const auto b = root.at("bus");
  b.allow_keys({"floors", "stowed_clearance", "part_clearance", "height_step", "tank_clearance", "tank_gap", "note"});
  spec.sizing.floors = integer_in(b.at("floors"), 1, 8);
  spec.sizing.stowed_clearance = vec2(b.at("stowed_clearance"), dim::length);
  if (!(spec.sizing.stowed_clearance.minCoeff() >= 0)) b.at("stowed_clearance").fail("must not be negative (m)");
  spec.sizing.part_clearance = b.non_negative("part_clearance", dim::length);
  spec.sizing.height_step = b.positive("height_step", dim::length);
  spec.sizing.tank_clearance = b.non_negative("tank_clearance", dim::length);
  spec.sizing.tank_gap = b.non_negative("tank_gap", dim::length);

  const auto s = root.at("structure");
  s.allow_keys({"wall_areal_mass", "floor_areal_mass", "deck_areal_mass", "cylinder_areal_mass", "plate_thickness",
                "wall_thickness", "cylinder_thickness", "young_modulus", "note"});
  const Dimension areal = dim::mass / dim::area;
  auto& st = spec.structure;
  st.wall_areal_mass = s.non_negative("wall_areal_mass", areal);
  st.floor_areal_mass = s.non_negative("floor_areal_mass", areal);
  st.deck_areal_mass = s.non_negative("deck_areal_mass", areal);
  st.cylinder_areal_mass = s.non_negative("cylinder_areal_mass", areal);
  st.plate_thickness = s.non_negative("plate_thickness", dim::length);
  st.wall_thickness = s.non_negative("wall_thickness", dim::length);
  st.cylinder_thickness = s.positive("cylinder_thickness", dim::length);
  st.young_modulus = s.positive("young_modulus", dim::pressure);

  const auto tn = root.at("tanks");
  if (!tn.is_sequence() || tn.size() == 0) tn.fail("must list at least one tank");
  for (const auto& t : tn.items()) spec.tanks.push_back(read_tank(t));

  const auto en = root.at("equipment");
  if (!en.is_sequence() || en.size() == 0) en.fail("must list the equipment");
  std::map<std::string, SpecNode> seen;
  for (const auto& item : en.items())
    for (auto& u : read_equipment(item)) {
      if (!seen.emplace(u.name, item).second) item.at("name").fail("duplicate unit name '" + u.name + "'");
      spec.equipment.push_back(std::move(u));
    }
  for (const auto& t : spec.tanks)
    if (seen.count(t.name)) tn.fail("tank '" + t.name + "' has the name of a unit");
  if (const auto o = root.find("other_masses")) spec.other_masses = read_parts(*o);

  const auto a = root.at("solar_arrays");
  a.allow_keys({"mass", "stowed", "deployed", "note"});
  spec.arrays.mass = a.non_negative("mass", dim::mass);
  spec.arrays.stowed = read_wing(a.at("stowed"));
  spec.arrays.deployed = read_wing(a.at("deployed"));

  const auto p = root.at("primary_layout");
  p.allow_keys({"expected_com_z", "gamma0", "gamma_step", "retries", "method", "pins", "pso", "note"});
  auto& pr = spec.primary;
  pr.expected_com_z = p.quantity("expected_com_z", dim::length);
  pr.gamma0 = fraction(p.at("gamma0"), 0.01, 0.8);
  if (const auto v = p.find("gamma_step")) pr.gamma_step = fraction(*v, 0.001, 0.2);
  if (const auto v = p.find("retries")) pr.retries = integer_in(*v, 0, 20);
  if (const auto v = p.find("method")) pr.method = v->choice({"milp", "pso"}) == "pso" ? AssignmentMethod::pso : AssignmentMethod::milp;
  if (const auto pins = p.find("pins"))
    for (const auto& item : pins->items()) {
      item.allow_keys({"subsystem", "floor", "note"});
      pr.pins.push_back({item.at("subsystem").string(), integer_in(item.at("floor"), 1, spec.sizing.floors)});
    }
  if (const auto v = p.find("pso")) {
    v->allow_keys({"generations", "population", "note"});
    if (const auto g = v->find("generations")) pr.pso_generations = integer_in(*g, 1, 100000);
    if (const auto g = v->find("population")) pr.pso_population = integer_in(*g, 2, 10000);
  }
  for (const auto& e : spec.equipment)
    if (e.mount == Mount::floor && pinned_floor(spec, e) > spec.sizing.floors)
      throw InputError(e.where, std::to_string(pinned_floor(spec, e)),
                       fmt::format("unit {} is pinned to a floor the bus does not have (floors: {})", e.name,
                                   spec.sizing.floors));

  read_detail_layout(root.at("detail_layout"), spec);
  validate(spec);
  return spec;
}

BusSpec read_bus_spec_file(const std::string& path) { return read_bus_spec(load_spec_file(path)); }

}  // namespace satlayout::bus
