#include "satlayout/thermal/thermal_spec_reader.hpp"

#include "satlayout/io/spec_locate.hpp"

#include <fmt/format.h>

namespace satlayout::thermal {
namespace {

FieldType fraction() { return fields::number().in(0, 1, "must lie in [0, 1]"); }
FieldType temperature() { return fields::quantity(dim::temperature).positive(); }

const MapDef& temperature_range_fields() {
  static const MapDef def{"temperature_range",
                          "operating temperature limits",
                          {req("min", temperature(), "lowest operating temperature [K; \"-10 degC\"]"),
                           req("max", temperature(), "highest operating temperature [K; \"50 degC\"]")}};
  return def;
}

const MapDef& surface_fields() {
  static const MapDef def{"surface",
                          "a radiator's outer surface",
                          {req("emissivity", fraction(), "infrared emissivity ε"),
                           req("absorptivity_bol", fraction(), "solar absorptivity α at the beginning of life"),
                           req("absorptivity_eol", fraction(), "solar absorptivity α at the end of life"),
                           note_field()}};
  return def;
}

const MapDef& radiator_fields() {
  static const MapDef def{
      "radiator",
      "a radiator panel",
      {req("name", fields::name(), "unique name of the panel"),
       req("face", fields::choice_of<BodyFace>(), "the body face it is on (north = -Y, south = +Y, east = +X, ...)"),
       req("size", fields::vec2(dim::length).above(0, "must be positive (m)"), "the panel's rectangle [u, v] [m]"),
       opt("area", fields::quantity(dim::area).positive(), "radiating area [m^2]; default the rectangle's"),
       req("surface", fields::map(surface_fields()), "outer surface"),
       opt("inner_emissivity", fraction(), "emissivity of the inner face (to the cavity); default 0.85"),
       req("max_temperature", temperature(), "hottest allowed panel temperature [K; \"45 degC\"]"),
       opt("spreading", fields::choice_of<Spreading>(), "heat_pipes (isothermal panel; default) or none"),
       opt("spreading_radius", fields::quantity(dim::length).non_negative(),
           "how far a unit's heat spreads around its footprint [m]; default the fin length from "
           "in_plane_conductance, else 0"),
       opt("max_flux_density", fields::quantity(dim::heat_flux).positive(),
           "limit of the smeared flux density [W/m^2]; default: the areal capacity without heat pipes, none with them"),
       opt("cells",
           fields::list(fields::integer().in(1, 64, "must be an integer in [1, 64]"))
               .items(2, 2, "must be two counts [along u, along v]"),
           "network nodes [along u, along v] (spreading: none); default [1, 1]"),
       opt("in_plane_conductance", fields::quantity(dim::thermal_conductance).positive(),
           "face sheets' k*t, per square [W/K]"),
       note_field()}};
  return def;
}

const MapDef& plate_fields() {
  static const MapDef def{"plate",
                          "a plate inside the bus (a floor, a shelf): no view to space",
                          {req("name", fields::name(), "unique name"),
                           req("area", fields::quantity(dim::area).positive(), "area of one side [m^2]"),
                           opt("inner_emissivity", fraction(), "emissivity of both sides (to the cavity); default 0.85"),
                           note_field()}};
  return def;
}

const MapDef& joint_fields() {
  static const MapDef def{
      "joint",
      "a conductive joint between two panels or plates",
      {req("between", fields::list(fields::name()).items(2, 2, "must name two panels or plates"), "[a, b]"),
       req("conductance", fields::quantity(dim::thermal_conductance).positive(), "[W/K]"), note_field()}};
  return def;
}

const MapDef& load_case_fields() {
  static const MapDef def{
      "load_case",
      "a thermal load case",
      {req("name", fields::name(), "unique name"),
       req("dissipation", fields::one_of({fields::choice({"max", "min"}), fields::name()}),
           "max or min (each unit's largest or least over its modes) or a mode's name"),
       req("life", fields::choice_of<Life>(), "bol or eol: the surfaces' absorptivity"),
       req("sun", fields::choice_of<SunCase>(), "worst (each face's worst input) or none (eclipse)"), note_field()}};
  return def;
}

const MapDef& sun_fields() {
  static const MapDef def{"sun",
                          "the Sun at GEO",
                          {opt("solar_constant", fields::quantity(dim::heat_flux).positive(),
                               "flux at 1 AU [W/m^2]; default 1367 (1322 to 1414 over the year)"),
                           opt("model", fields::choice_of<SolarInputModel>(),
                               "peak (default) or orbit_average: the daily input a capacity takes"),
                           note_field()}};
  return def;
}

const MapDef& earth_fields() {
  static const MapDef def{"earth",
                          "the Earth seen from GEO",
                          {opt("infrared", fields::quantity(dim::heat_flux).non_negative(),
                               "its outgoing infrared at the top of the atmosphere [W/m^2]; default 237"),
                           opt("albedo", fraction(), "the share of sunlight it reflects; default 0.30"),
                           note_field()}};
  return def;
}

std::vector<Field> block_field_list() {
  return {req("radiators", fields::list(fields::map(radiator_fields())).items(1, std::nullopt, "must name at least one radiator"),
              "the radiator panels"),
          opt("plates", fields::list(fields::map(plate_fields())), "plates inside the bus"),
          opt("joints", fields::list(fields::map(joint_fields())), "conductive joints"),
          opt("cavity", fields::boolean(), "a cavity node every inner surface radiates to; default true"),
          opt("space_temperature", fields::quantity(dim::temperature).non_negative(), "the sink [K]; default 3 K"),
          opt("sun", fields::map(sun_fields()), "the Sun"),
          opt("earth", fields::map(earth_fields()), "the Earth's infrared and albedo on the radiators"),
          opt("cases", fields::list(fields::map(load_case_fields())).items(1, std::nullopt, "must hold a load case"),
              "load cases; default hot (max, eol, worst) and cold (min, bol, none)")};
}

const MapDef& unit_fields() {
  static const MapDef def{"thermal_unit", "a unit of the thermal model", [] {
                            std::vector<Field> f{
                                req("name", fields::name(), "unique name"),
                                req("mount", fields::name(), "the radiator or plate it is mounted on"),
                                opt("position", fields::vec2(dim::length), "centre on its radiator (panel frame) [m]"),
                                opt("footprint", fields::vec2(dim::length).above(0, "must be positive (m)"),
                                    "footprint [a, b] along its own axes [m]"),
                                opt("rotation_deg", fields::angle_deg(), "rotation about the panel normal [deg]")};
                            for (auto& x : unit_thermal_fields()) f.push_back(std::move(x));
                            f.push_back(note_field());
                            return f;
                          }()};
  return def;
}

Radiator read_radiator(const SpecNode& n) {
  n.allow_keys(radiator_fields());
  Radiator r;
  r.name = n.at("name").name();
  r.face = n.at("face").choice_of<BodyFace>();
  r.size = n.at("size").vec2(dim::length);
  r.area = n.has("area") ? n.positive("area", dim::area) : r.size.prod();
  const SpecNode s = n.at("surface");
  s.allow_keys(surface_fields());
  r.surface = {s.at("emissivity").number(), s.at("absorptivity_bol").number(), s.at("absorptivity_eol").number()};
  if (const auto e = n.find("inner_emissivity")) r.inner_emissivity = e->number();
  r.max_temperature = n.positive("max_temperature", dim::temperature);
  if (const auto sp = n.find("spreading")) r.spreading = sp->choice_of<Spreading>();
  if (const auto c = n.find("cells")) {
    const auto items = c->items();
    r.cells = Eigen::Vector2i(static_cast<int>(items[0].integer()), static_cast<int>(items[1].integer()));
  }
  if (n.has("in_plane_conductance")) r.in_plane_conductance = n.positive("in_plane_conductance", dim::thermal_conductance);
  if (n.has("spreading_radius"))
    r.spreading_radius = n.non_negative("spreading_radius", dim::length);
  else if (r.in_plane_conductance > 0 && r.surface.emissivity > 0)
    r.spreading_radius = fin_length(r.in_plane_conductance, r.surface.emissivity, r.max_temperature);
  if (n.has("max_flux_density")) r.max_flux_density = n.positive("max_flux_density", dim::heat_flux);
  return r;
}

LoadCase read_case(const SpecNode& n) {
  n.allow_keys(load_case_fields());
  LoadCase c;
  c.name = n.at("name").name();
  const SpecNode d = n.at("dissipation");
  const std::string word = d.text();
  if (word == "max" || word == "min")
    c.dissipation.rule = d.choice({"max", "min"}) == "max" ? DissipationChoice::Rule::max : DissipationChoice::Rule::min;
  else
    c.dissipation = {DissipationChoice::Rule::mode, d.name()};
  c.life = n.at("life").choice_of<Life>();
  c.sun = n.at("sun").choice_of<SunCase>();
  return c;
}

ThermalUnit read_unit(const SpecNode& n) {
  n.allow_keys(unit_fields());
  ThermalUnit u;
  u.name = n.at("name").name();
  u.mount = n.at("mount").name();
  u.thermal = read_unit_thermal(n);
  const auto pos = n.find("position");
  const auto size = n.find("footprint");
  if (pos.has_value() != size.has_value())
    (pos ? *pos : *size).fail("position and footprint go together (a unit's place on its radiator)");
  if (pos) {
    FluxSource f;
    f.center = pos->vec2(dim::length);
    f.size = size->vec2(dim::length);
    if (const auto a = n.find("rotation_deg")) f.angle = a->angle_deg();
    u.footprint = f;
  }
  return u;
}

}  // namespace

std::vector<Field> unit_thermal_fields() {
  return {req("dissipation",
              fields::dictionary(fields::quantity(dim::power).non_negative())
                  .items(1, std::nullopt, "must give the dissipation of at least one mode"),
              "dissipation per mode [W]: {nominal: 120 W, safe: 15 W}"),
          req("operating_temperature", fields::map(temperature_range_fields()), "operating limits {min, max}"),
          req("interface_conductance", fields::quantity(dim::thermal_conductance).positive(),
              "unit to its mount [W/K]"),
          opt("emissivity", fraction(), "emissivity of its radiating surface (to the cavity); default 0"),
          opt("radiating_area", fields::quantity(dim::area).non_negative(), "area radiating to the cavity [m^2]; default 0")};
}

const MapDef& thermal_block_fields() {
  static const MapDef def{"thermal", "the thermal model: radiators, plates, joints, cavity, load cases", [] {
                            auto f = block_field_list();
                            f.push_back(note_field());
                            return f;
                          }()};
  return def;
}

const MapDef& thermal_file_fields() {
  static const MapDef def{"thermal_file", "a thermal model with its units (the bus design's thermal block, alone)", [] {
                            auto f = block_field_list();
                            f.push_back(req("units", fields::list(fields::map(unit_fields())), "the units"));
                            f.push_back(note_field());
                            return f;
                          }()};
  return def;
}

UnitThermal read_unit_thermal(const SpecNode& n) {
  UnitThermal t;
  for (const auto& [mode, value] : n.at("dissipation").entries()) t.dissipation.emplace_back(mode, value.quantity(dim::power));
  const SpecNode range = n.at("operating_temperature");
  range.allow_keys(temperature_range_fields());
  t.operating = {range.positive("min", dim::temperature), range.positive("max", dim::temperature)};
  t.interface_conductance = n.positive("interface_conductance", dim::thermal_conductance);
  if (const auto e = n.find("emissivity")) t.emissivity = e->number();
  if (n.has("radiating_area")) t.radiating_area = n.non_negative("radiating_area", dim::area);
  return t;
}

void read_thermal_block(const SpecNode& n, ThermalSpec& s) {
  for (const auto& r : n.at("radiators").items()) s.radiators.push_back(read_radiator(r));
  if (const auto list = n.find("plates"))
    for (const auto& p : list->items()) {
      p.allow_keys(plate_fields());
      Plate plate{p.at("name").name(), p.positive("area", dim::area)};
      if (const auto e = p.find("inner_emissivity")) plate.inner_emissivity = e->number();
      s.plates.push_back(plate);
    }
  if (const auto list = n.find("joints"))
    for (const auto& j : list->items()) {
      j.allow_keys(joint_fields());
      const auto ends = j.at("between").items();
      s.joints.push_back({ends[0].name(), ends[1].name(), j.positive("conductance", dim::thermal_conductance)});
    }
  s.cavity = n.boolean_or("cavity", true);
  if (n.has("space_temperature")) s.space_temperature = n.non_negative("space_temperature", dim::temperature);
  if (const auto sun = n.find("sun")) {
    sun->allow_keys(sun_fields());
    if (sun->has("solar_constant")) s.solar.solar_constant = sun->positive("solar_constant", dim::heat_flux);
    if (const auto m = sun->find("model")) s.solar.model = m->choice_of<SolarInputModel>();
  }
  if (const auto earth = n.find("earth")) {
    earth->allow_keys(earth_fields());
    if (earth->has("infrared")) s.solar.earth_infrared = earth->non_negative("infrared", dim::heat_flux);
    if (const auto a = earth->find("albedo")) s.solar.albedo = a->number();
  }
  if (const auto list = n.find("cases")) {
    s.cases.clear();
    for (const auto& c : list->items()) s.cases.push_back(read_case(c));
  }
}

ThermalSpec read_thermal(const SpecNode& file_root) {
  const SpecNode root = file_root.typed(thermal_file_fields());
  root.allow_keys(thermal_file_fields());
  ThermalSpec s;
  read_thermal_block(root, s);
  for (const auto& u : root.at("units").items()) s.units.push_back(read_unit(u));
  check_at_source(root, [&] { validate(s); });
  return s;
}

ThermalSpec read_thermal_file(const std::string& path) { return read_thermal(load_spec_file(path)); }

}  // namespace satlayout::thermal
