#include "satlayout/bus/bus_spec_reader.hpp"

#include "satlayout/core/name_rule.hpp"
#include "satlayout/core/input_file.hpp"
#include "satlayout/io/spec_locate.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/mass/parts_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace satlayout::bus {
namespace {

using layout::ComponentShape;

// An integer or number whose bounds are declared: [lo, hi] with the bus
// reader's wording.
FieldType integer_in(long long lo, long long hi) {
  return fields::integer().in(static_cast<double>(lo), static_cast<double>(hi),
                              fmt::format("must be an integer in [{}, {}]", lo, hi));
}
FieldType fraction(double lo, double hi) { return fields::number().in(lo, hi, fmt::format("must lie in [{}, {}]", lo, hi)); }

FieldType length() { return fields::quantity(dim::length); }

const MapDef& fairing_fields() {
  static const MapDef def{"fairing",
                          "the launcher's fairing envelope",
                          {req("usable_diameter", length().positive(), "usable diameter [m]"),
                           req("cylinder_height", length().positive(), "height of its cylinder [m]"),
                           req("total_height", length().positive(), "height to the cone tip [m], >= cylinder_height"),
                           note_field()}};
  return def;
}

const MapDef& launcher_fields() {
  static const MapDef def{
      "launcher",
      "the launcher: capacity, first frequencies, fairing",
      {opt("name", fields::text(), "name of the launcher"),
       req("capacity", fields::quantity(dim::mass).positive(), "mass to the transfer orbit [kg]"),
       opt("mass_margin", fraction(0, 0.99), "share of the capacity kept as margin; default 0"),
       req("first_lateral_min", fields::quantity(dim::frequency).positive(), "least first lateral frequency [Hz]"),
       req("first_axial_min", fields::quantity(dim::frequency).positive(), "least first axial frequency [Hz]"),
       req("fairing", fields::map(fairing_fields()), "the fairing"),
       note_field()}};
  return def;
}

const MapDef& sizing_fields() {
  static const MapDef def{
      "bus_sizing",
      "how the bus box and its floors are sized",
      {req("floors", integer_in(1, 8), "number of floors"),
       req("stowed_clearance", fields::vec2(dim::length).at_least(0, "must not be negative (m)"),
           "clearance to the fairing, stowed [radial, top] [m]"),
       req("part_clearance", length().non_negative(), "clearance between parts [m]"),
       req("height_step", length().positive(), "step of the floor heights [m]"),
       req("tank_clearance", length().non_negative(), "clearance around the tanks [m]"),
       req("tank_gap", length().non_negative(), "gap between tanks [m]"),
       note_field()}};
  return def;
}

const MapDef& structure_fields() {
  const auto areal = [] { return fields::quantity(dim::mass / dim::area).non_negative(); };
  static const MapDef def{
      "structure",
      "the structure's areal masses, thicknesses and modulus",
      {req("wall_areal_mass", areal(), "walls [kg/m^2]"), req("floor_areal_mass", areal(), "floors [kg/m^2]"),
       req("deck_areal_mass", areal(), "decks [kg/m^2]"), req("cylinder_areal_mass", areal(), "central cylinder [kg/m^2]"),
       req("plate_thickness", length().non_negative(), "floor plate thickness [m]"),
       req("wall_thickness", length().non_negative(), "wall thickness [m]"),
       req("cylinder_thickness", length().positive(), "central cylinder wall thickness [m]"),
       req("young_modulus", fields::quantity(dim::pressure).positive(), "Young's modulus of the cylinder [Pa]"),
       note_field()}};
  return def;
}

const MapDef& tank_fields() {
  static const MapDef def{
      "tank",
      "a propellant tank on the central axis",
      {req("name", fields::name(), "name of the tank (A-Z a-z 0-9 _ . -)"),
       req("volume", fields::quantity(dim::volume).positive(), "volume [m^3; \"749 L\"]"),
       opt("propellant_mass", fields::quantity(dim::mass).non_negative(), "propellant [kg]; or density"),
       opt("density", fields::quantity(dim::density).positive(), "propellant density [kg/m^3]; or propellant_mass"),
       req("shell_mass", fields::quantity(dim::mass).non_negative(), "empty tank [kg]"),
       req("radius", length().positive(), "radius [m]"),
       note_field()}};
  return def;
}

const MapDef& equipment_fields() {
  static const MapDef def{
      "equipment",
      "a unit of the equipment list (count > 1 gives name1, name2, ...)",
      {req("name", fields::name(), "name of the unit (A-Z a-z 0-9 _ . -)"), opt("subsystem", fields::text(), "subsystem"),
       opt("count", integer_in(1, 1000), "number of such units; default 1"),
       req("shape", fields::choice({"box", "cylinder", "point"}), "box, cylinder or point (a wall unit only)"),
       opt("size", fields::vec3(dim::length).above(0, "every side must be positive (m)"), "box [a, b, h] [m]"),
       opt("radius", length().positive(), "cylinder radius [m]"), opt("height", length().positive(), "cylinder height [m]"),
       req("mass", fields::quantity(dim::mass).non_negative(), "mass of one unit [kg]"),
       opt("mount", fields::choice_of<Mount>(), "floor (placed by the layout) or wall (at its position); default floor"),
       opt("floor", integer_in(1, 8), "floor it is pinned to"),
       opt("position", fields::vec3(dim::length), "a wall unit's CoM [m]"),
       opt("positions", fields::list(fields::vec3(dim::length)), "each wall unit's CoM [m] (count > 1)"),
       note_field()}};
  return def;
}

const MapDef& wing_fields() {
  static const MapDef def{"array_wing",
                          "one solar-array wing as a box",
                          {req("size", fields::vec3(dim::length).above(0, "every side must be positive (m)"),
                               "[x, y, z] [m]"),
                           req("offset", length().non_negative(), "distance from the wall [m]"),
                           req("z", length(), "height of its centre [m]"), note_field()}};
  return def;
}

const MapDef& arrays_fields() {
  static const MapDef def{"solar_arrays",
                          "the two solar-array wings, stowed and deployed",
                          {req("mass", fields::quantity(dim::mass).non_negative(), "mass of both wings [kg]"),
                           req("stowed", fields::map(wing_fields()), "a wing stowed"),
                           req("deployed", fields::map(wing_fields()), "a wing deployed"), note_field()}};
  return def;
}

const MapDef& pin_fields() {
  static const MapDef def{"pin",
                          "a subsystem pinned to a floor",
                          {req("subsystem", fields::text(), "the subsystem"), req("floor", integer_in(1, 8), "its floor"),
                           note_field()}};
  return def;
}

const MapDef& pso_fields() {
  static const MapDef def{"assignment_pso",
                          "the floor-assignment PSO's budget",
                          {opt("generations", integer_in(1, 100000), "generations"),
                           opt("population", integer_in(2, 10000), "population"), note_field()}};
  return def;
}

const MapDef& primary_fields() {
  static const MapDef def{
      "primary_layout",
      "which unit goes on which floor (study L eq. 1-3)",
      {req("expected_com_z", length(), "expected CoM height z_e, launch [m]"),
       req("gamma0", fraction(0.01, 0.8), "first tolerance on the floor masses"),
       opt("gamma_step", fraction(0.001, 0.2), "tolerance step of a retry"),
       opt("retries", integer_in(0, 20), "retries"),
       opt("method", fields::choice_of<AssignmentMethod>(), "milp (CBC) or pso; default milp"),
       opt("pins", fields::list(fields::map(pin_fields())), "subsystems pinned to a floor"),
       opt("pso", fields::map(pso_fields()), "the PSO's budget"), note_field()}};
  return def;
}

const MapDef& bus_wall_rule_fields() {
  static const MapDef def{
      "bus_wall_rule",
      "a unit's centre within a distance of a wall of its floor",
      {req("part", fields::text(), "the unit"),
       req("wall", fields::choice({"+x", "-x", "+y", "-y", "north", "south"}), "+x, -x, +y (north), -y (south)"),
       req("distance", length().positive(), "largest distance centre-wall [m]"), note_field()}};
  return def;
}

const MapDef& bus_optimizer_fields() {
  static const MapDef def{
      "bus_layout_optimizer",
      "the detail layout's optimiser settings",
      {opt("seed", integer_in(0, 2000000000), "first run's seed"), opt("runs", integer_in(1, 10000), "runs per attempt; default 1"),
       opt("circle_accuracy", length().positive(), "largest bulge of the circles beyond a box [m]"),
       opt("iterations", integer_in(0, 100000000), "annealing iterations"),
       opt("patience", fields::integer_or_auto(1, 100000000, "must lie in [1, 100000000] or be auto"), "patience"),
       opt("local_evaluations", fields::integer_or_auto(10, 100000000, "must lie in [10, 100000000] or be auto"),
           "evaluations of a local solve"),
       note_field()}};
  return def;
}

const MapDef& detail_fields() {
  static const MapDef def{
      "detail_layout",
      "the detail layout of all floors (Table 7's rules)",
      {req("com_tolerance", fields::vec2(dim::length).above(0, "both tolerances must be positive (m)"),
           "CoM box tolerance [dx, dy] [m]"),
       opt("near", fields::list(fields::map(layout::pair_rule_fields())), "unit pairs at most distance apart"),
       opt("far", fields::list(fields::map(layout::pair_rule_fields())), "unit pairs at least distance apart"),
       opt("near_wall", fields::list(fields::map(bus_wall_rule_fields())), "units near a wall"),
       opt("stability_region", fields::choice_of<layout::StabilityRegion>(), "none, A or B"),
       opt("optimizer", fields::map(bus_optimizer_fields()), "optimiser settings"), note_field()}};
  return def;
}

Launcher read_launcher(const SpecNode& n) {
  n.allow_keys(launcher_fields());
  Launcher l;
  l.name = n.string_or("name", "");
  l.capacity = n.positive("capacity", dim::mass);
  l.where_capacity = n.at("capacity").location();
  l.mass_margin = n.find("mass_margin") ? n.at("mass_margin").number() : 0.0;
  l.min_lateral_hz = n.positive("first_lateral_min", dim::frequency);
  l.min_axial_hz = n.positive("first_axial_min", dim::frequency);
  const auto f = n.at("fairing");
  f.allow_keys(fairing_fields());
  l.fairing.usable_diameter = f.positive("usable_diameter", dim::length);
  l.fairing.cylinder_height = f.positive("cylinder_height", dim::length);
  l.fairing.total_height = f.positive("total_height", dim::length);
  l.where_fairing = f.location();
  if (l.fairing.total_height < l.fairing.cylinder_height)
    f.at("total_height").fail("must not be below cylinder_height");
  return l;
}

Tank read_tank(const SpecNode& n) {
  n.allow_keys(tank_fields());
  Tank t;
  t.name = n.at("name").name();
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
  n.allow_keys(equipment_fields());
  Equipment e;
  const std::string name = n.at("name").name();
  e.subsystem = n.string_or("subsystem", "");
  const int count = n.find("count") ? static_cast<int>(n.at("count").integer()) : 1;
  e.mount = n.find("mount") ? n.at("mount").choice_of<Mount>() : Mount::floor;
  const std::string shape = n.at("shape").choice({"box", "cylinder", "point"});
  if (shape == "box") {
    e.size = n.at("size").vec3(dim::length);  // every side positive: the declared bound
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
    e.floor = static_cast<int>(f->integer());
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
    if (const auto rule = broken_name_rule(u.name)) n.at("name").fail(fmt::format("{} (the unit {} of count {})", *rule, k + 1, count));
    if (e.mount == Mount::wall) u.position_B = positions[static_cast<std::size_t>(k)];
    units.push_back(u);
  }
  return units;
}

ArrayWing read_wing(const SpecNode& n) {
  n.allow_keys(wing_fields());
  ArrayWing w;
  w.size = n.at("size").vec3(dim::length);  // every side positive: the declared bound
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
  n.allow_keys(detail_fields());
  std::map<std::string, std::size_t> floor_units;
  for (std::size_t i = 0; i < spec.equipment.size(); ++i)
    if (spec.equipment[i].mount == Mount::floor) floor_units.emplace(spec.equipment[i].name, i);
  spec.com_tolerance = n.at("com_tolerance").vec2(dim::length);  // positive: the declared bound
  auto pairs = [&](const char* key, std::vector<layout::PairRule>& out) {
    const auto list = n.find(key);
    if (!list) return;
    for (const auto& item : list->items()) {
      item.allow_keys(layout::pair_rule_fields());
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
      item.allow_keys(bus_wall_rule_fields());
      layout::WallRule r;
      r.component = unit_index(item.at("part"), floor_units);
      const std::string w = item.at("wall").choice({"+x", "-x", "+y", "-y", "north", "south"});
      r.wall = parse_enum<layout::Wall>(w == "north" ? "+y" : w == "south" ? "-y" : w);
      r.distance = item.positive("distance", dim::length);
      spec.near_wall.push_back(r);
    }
  if (const auto s = n.find("stability_region")) spec.stability.region = s->choice_of<layout::StabilityRegion>();
  if (const auto o = n.find("optimizer")) {
    o->allow_keys(bus_optimizer_fields());
    auto& st = spec.settings;
    if (const auto v = o->find("seed")) st.seed = static_cast<std::uint64_t>(v->integer());
    if (const auto v = o->find("runs")) st.runs = static_cast<int>(v->integer());
    if (const auto v = o->find("circle_accuracy")) spec.circle_accuracy = v->quantity(dim::length);
    if (const auto v = o->find("iterations")) st.iterations = static_cast<int>(v->integer());
    st.patience = layout::read_count_or_auto(*o, "patience", st.patience, 1, 100000000);
    st.local_evaluations = layout::read_count_or_auto(*o, "local_evaluations", st.local_evaluations, 10, 100000000);
  }
}

void read_primary(const SpecNode& p, BusSpec& spec) {
  p.allow_keys(primary_fields());
  auto& pr = spec.primary;
  pr.expected_com_z = p.quantity("expected_com_z", dim::length);
  pr.gamma0 = p.at("gamma0").number();
  if (const auto v = p.find("gamma_step")) pr.gamma_step = v->number();
  if (const auto v = p.find("retries")) pr.retries = static_cast<int>(v->integer());
  if (const auto v = p.find("method")) pr.method = v->choice_of<AssignmentMethod>();
  if (const auto pins = p.find("pins"))
    for (const auto& item : pins->items()) {
      item.allow_keys(pin_fields());
      const auto floor = item.at("floor");
      const int f = static_cast<int>(floor.integer());  // in [1, 8]: the declared bound; then the bus's
      if (f > spec.sizing.floors) floor.fail(fmt::format("must be an integer in [1, {}]", spec.sizing.floors));
      const std::string subsystem = item.at("subsystem").string();
      if (std::none_of(spec.equipment.begin(), spec.equipment.end(),
                       [&](const Equipment& e) { return e.subsystem == subsystem; }))
        item.at("subsystem").fail("no unit of the equipment list belongs to this subsystem");
      pr.pins.push_back({subsystem, f});
    }
  if (const auto v = p.find("pso")) {
    v->allow_keys(pso_fields());
    if (const auto g = v->find("generations")) pr.pso_generations = static_cast<int>(g->integer());
    if (const auto g = v->find("population")) pr.pso_population = static_cast<int>(g->integer());
  }
}

}  // namespace

const MapDef& bus_file_fields() {
  static const MapDef def{
      "bus_design_file",
      "a bus design file (satlayout layout design)",
      {opt("description", fields::text(), "free text"),
       opt("reference", fields::choice_of<ReferenceStudy>(),
           "a published study this input reproduces; its values are printed beside the design's (default none)"),
       req("launcher", fields::map(launcher_fields()), "the launcher"),
       req("bus", fields::map(sizing_fields()), "the bus box and floors"),
       req("structure", fields::map(structure_fields()), "the structure"),
       req("tanks", fields::list(fields::map(tank_fields())).items(1, std::nullopt, "must list at least one tank"),
           "the propellant tanks"),
       req("equipment", fields::list(fields::map(equipment_fields())).items(1, std::nullopt, "must list the equipment"),
           "the equipment list"),
       opt("other_masses", parts_list_type(), "other masses, as in a parts file"),
       req("solar_arrays", fields::map(arrays_fields()), "the solar arrays"),
       req("primary_layout", fields::map(primary_fields()), "floor assignment"),
       req("detail_layout", fields::map(detail_fields()), "detail layout of the floors")}};
  return def;
}

BusSpec read_bus_spec(const SpecNode& file_root) {
  const SpecNode root = file_root.typed(bus_file_fields());
  if (!root.is_map()) root.fail("a bus design file must be a map");
  root.allow_keys(bus_file_fields());
  BusSpec spec;
  spec.source = root.file();
  spec.description = root.string_or("description", "");
  if (const auto r = root.find("reference")) spec.reference = r->choice_of<ReferenceStudy>();
  spec.launcher = read_launcher(root.at("launcher"));

  const auto b = root.at("bus");
  b.allow_keys(sizing_fields());
  spec.sizing.floors = static_cast<int>(b.at("floors").integer());
  spec.sizing.stowed_clearance = b.at("stowed_clearance").vec2(dim::length);  // not negative: the declared bound
  spec.sizing.part_clearance = b.non_negative("part_clearance", dim::length);
  spec.sizing.height_step = b.positive("height_step", dim::length);
  spec.sizing.tank_clearance = b.non_negative("tank_clearance", dim::length);
  spec.sizing.tank_gap = b.non_negative("tank_gap", dim::length);

  const auto s = root.at("structure");
  s.allow_keys(structure_fields());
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
  for (const auto& t : tn.items()) {
    spec.tanks.push_back(read_tank(t));
    for (std::size_t k = 0; k + 1 < spec.tanks.size(); ++k)
      if (spec.tanks[k].name == spec.tanks.back().name) t.at("name").fail("duplicate tank name");
  }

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
  a.allow_keys(arrays_fields());
  spec.arrays.mass = a.non_negative("mass", dim::mass);
  spec.arrays.stowed = read_wing(a.at("stowed"));
  spec.arrays.deployed = read_wing(a.at("deployed"));

  read_primary(root.at("primary_layout"), spec);
  for (const auto& e : spec.equipment)
    if (e.mount == Mount::floor && pinned_floor(spec, e) > spec.sizing.floors)
      throw InputError(e.where, std::to_string(pinned_floor(spec, e)),
                       fmt::format("unit {} is pinned to a floor the bus does not have (floors: {})", e.name,
                                   spec.sizing.floors));

  read_detail_layout(root.at("detail_layout"), spec);
  check_at_source(root, [&] { validate(spec); });
  return spec;
}

BusSpec read_bus_spec_text(const std::string& text, const std::string& file) {
  BusSpec spec = read_bus_spec(load_spec_text(text, file));
  spec.input_text = text;
  return spec;
}

BusSpec read_bus_spec_file(const std::string& path) { return read_bus_spec_text(read_input_file(path), path); }

}  // namespace satlayout::bus
