#include "satlayout/propulsion/mission_profile_reader.hpp"

#include "satlayout/core/vector_math.hpp"
#include "satlayout/io/spec_locate.hpp"
#include "satlayout/propulsion/geo_orbit.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace satlayout::propulsion {
namespace {

double fraction_or(const SpecNode& n, std::string_view key, double fallback) {
  const auto v = n.find(key);
  return v ? v->number() : fallback;
}

// An Isp in seconds ("321 s", times g0) or an exhaust velocity ("3148 m/s",
// "3148 N*s/kg"); a bare number is an exhaust velocity in m/s. [m/s]
double read_isp(const SpecNode& n) {
  const std::string text = n.text();
  try {
    return parse_quantity(text, dim::velocity);
  } catch (const std::invalid_argument&) {
  }
  try {
    return parse_quantity(text, dim::time) * kStandardGravity;
  } catch (const std::invalid_argument&) {
  }
  n.fail("must be an Isp in s (\"321 s\") or an exhaust velocity in m/s or N*s/kg");
}

// --- field definitions (io/spec_fields.hpp): the reader and the JSON Schema

FieldType fraction() { return fields::number(); }  // bounded in validate(), with the key's own message
FieldType isp_type() { return fields::one_of({fields::quantity(dim::velocity), fields::quantity(dim::time)}); }

const MapDef& box_fields() {
  static const MapDef def{"station_keeping_box",
                          "the station-keeping box",
                          {opt("longitude", fields::quantity(dim::angle), "half-width in longitude [rad]; default 0.05 deg"),
                           opt("inclination", fields::quantity(dim::angle), "largest inclination [rad]; default 0.05 deg")}};
  return def;
}

const MapDef& north_south_fields() {
  static const MapDef def{
      "north_south",
      "north-south station keeping (inclination control)",
      {opt("thrust", fields::choice_of<NorthSouthThrust>(), "which side burns: alternate (first north), north, south"),
       opt("cycle", fields::quantity(dim::time).positive(), "time between burns [s]; default from the box"),
       opt("margin", fraction(), "ΔV margin, a fraction in [0, 1]")}};
  return def;
}

const MapDef& east_west_fields() {
  static const MapDef def{"east_west",
                          "east-west station keeping (longitude drift and eccentricity control)",
                          {opt("cycle", fields::quantity(dim::time).positive(), "time between burn pairs [s]; default from the box"),
                           opt("margin", fraction(), "ΔV margin, a fraction in [0, 1]")}};
  return def;
}

const MapDef& solar_pressure_fields() {
  static const MapDef def{"solar_pressure_area",
                          "solar radiation pressure on the satellite, for the eccentricity drift",
                          {req("area", fields::quantity(dim::area).non_negative(), "area facing the Sun [m^2]"),
                           opt("coefficient", fraction(), "reflectivity coefficient C_R in [1, 2]; default 1.3")}};
  return def;
}

const MapDef& station_keeping_fields() {
  static const MapDef def{
      "station_keeping",
      "GEO station keeping",
      {req("longitude", fields::quantity(dim::angle), "the station's longitude, east positive [rad]"),
       opt("box", fields::map(box_fields()), "the dead-band box"),
       opt("inclination_drift", fields::one_of({fields::choice({"luni_solar"}), fields::quantity(dim::angular_rate)}),
           "luni_solar (with epoch), or a constant rate [rad/s; deg/yr]"),
       opt("epoch", fields::number(), "the mission's start as a calendar year (luni_solar drift: the Moon's node)"),
       opt("north_south", fields::map(north_south_fields()), "north-south control"),
       opt("east_west", fields::map(east_west_fields()), "east-west control"),
       opt("solar_pressure", fields::map(solar_pressure_fields()), "solar pressure for the eccentricity control"),
       opt("eccentricity_max", fields::number(), "eccentricity radius kept; default a quarter of the longitude box")}};
  return def;
}

// The burns' minimum-on-time policies: `reallocate` re-allocates a torque
// demand (thrusters::allocate_and_fire); the 6-row burn allocation has no such step.
const std::vector<std::string_view>& burn_policies() {
  static const std::vector<std::string_view> words{"drop", "round_up", "carry"};
  return words;
}

const MapDef& burns_fields() {
  static const MapDef def{
      "burns",
      "how the thrusters fly the burns",
      {opt("min_on_time", fields::choice(burn_policies()), "minimum-on-time policy of the off-pulsing"),
       opt("max_parasitic_ratio", fraction(), "largest force across the burn direction, per unit along it"),
       opt("samples", fields::integer().in(2, 33, "must be 2 to 33 fill samples"),
           "fill samples of the CoM path at which the burns are allocated")}};
  return def;
}

const MapDef& torque_line_fields() {
  static const MapDef def{
      "torque_line",
      "a thruster line sized by angular momentum (wheel unloading, attitude manoeuvres)",
      {req("momentum_per_day", fields::quantity(dim::angular_momentum).non_negative(), "momentum a day [N*m*s]"),
       req("lever_arm", fields::one_of({fields::choice({"auto"}), fields::quantity(dim::length).positive()}),
           "lever arm [m], or auto: from the allocation about the CoM along `axis`"),
       opt("axis", fields::vec3(dim::none), "the momentum's axis in body axes (lever_arm: auto)"),
       opt("isp", isp_type(), "Isp [s] or exhaust velocity [m/s]; default the thrusters'"),
       opt("efficiency", fraction(), "allocation efficiency in (0, 1]; default 1"),
       opt("threshold", fields::quantity(dim::angular_momentum).positive(), "momentum at which an unloading starts [N*m*s]"),
       opt("margin", fraction(), "momentum margin, a fraction in [0, 1]")}};
  return def;
}

const MapDef& maneuver_fields() {
  static const MapDef def{
      "delta_v_maneuver",
      "a ΔV manoeuvre flown by the thrusters",
      {req("name", fields::name(), "its name"),
       req("delta_v", fields::quantity(dim::velocity).non_negative(), "ΔV [m/s]"),
       req("direction", fields::choice_of<BurnDirection>(), "burn direction"),
       req("at", fields::quantity(dim::time).non_negative(), "time from the start of the mission [s]"),
       opt("margin", fraction(), "ΔV margin, a fraction in [0, 1]")}};
  return def;
}

const MapDef& densities_fields() {
  static const MapDef def{"propellant_densities",
                          "propellant densities",
                          {opt("oxidiser", fields::quantity(dim::density), "oxidiser density [kg/m^3]; default MON-3 1440"),
                           opt("fuel", fields::quantity(dim::density), "fuel density [kg/m^3]; default MMH 875")}};
  return def;
}

const MapDef& tank_count_fields() {
  static const MapDef def{"tank_counts",
                          "tanks per propellant",
                          {opt("oxidiser", fields::integer(), "oxidiser tanks; default 1"),
                           opt("fuel", fields::integer(), "fuel tanks; default 1")}};
  return def;
}

const MapDef& propellant_fields() {
  static const MapDef def{
      "propellant",
      "the bipropellant and its tanks",
      {opt("mixture_ratio", fields::number(), "oxidiser-to-fuel mass ratio; default 1.65"),
       opt("density", fields::map(densities_fields()), "densities"),
       opt("ullage", fraction(), "ullage, a fraction of the tank volume"),
       opt("residual", fraction(), "residual, a fraction of the loaded propellant"),
       opt("tanks", fields::map(tank_count_fields()), "how many tanks of each")}};
  return def;
}

const MapDef& com_tank_fields() {
  static const MapDef def{"com_tank",
                          "a tank of the CoM model",
                          {req("name", fields::name(), "its name"),
                           req("position", fields::vec3(dim::length), "its CoM in the body frame [m]"),
                           req("load", fields::quantity(dim::mass).non_negative(), "propellant it holds when full [kg]")}};
  return def;
}

const MapDef& center_of_mass_fields() {
  static const MapDef def{
      "center_of_mass_model",
      "the CoM as the tanks empty",
      {req("dry", fields::vec3(dim::length), "the dry satellite's CoM in the body frame [m]"),
       req("tanks", fields::list(fields::map(com_tank_fields())).items(1, std::nullopt, "must be a non-empty list of {name, position, load}"),
           "the tanks")}};
  return def;
}

const MapDef& apogee_fields() {
  static const MapDef def{"apogee_raise",
                          "the GTO-to-GEO apogee raise with the apogee engine",
                          {req("delta_v", fields::quantity(dim::velocity).non_negative(), "ΔV [m/s]"),
                           req("isp", isp_type(), "the engine's Isp [s] or exhaust velocity [m/s]"),
                           opt("efficiency", fraction(), "efficiency in (0, 1]; default 1"),
                           opt("margin", fraction(), "ΔV margin, a fraction in [0, 1]")}};
  return def;
}

const MapDef& disposal_fields() {
  static const MapDef def{"disposal",
                          "the end-of-life disposal above GEO",
                          {req("raise", fields::quantity(dim::length).with_magnitude_limit(kMaxOrbitRaise),
                               "orbit raise above GEO [m], e.g. \"300 km\""),
                           opt("margin", fraction(), "ΔV margin, a fraction in [0, 1]")}};
  return def;
}

const MapDef& mission_profile_fields_def() {
  static const MapDef def{
      "mission_profile",
      "a propulsion mission profile: the input of the lifetime propellant budget (docs/propulsion.md)",
      {opt("name", fields::name(), "the mission's name"),
       req("lifetime", fields::quantity(dim::time).positive(), "mission lifetime on station [s; years]"),
       req("dry_mass", fields::quantity(dim::mass).positive(), "the dry mass [kg]"),
       req("station_keeping", fields::map(station_keeping_fields()), "GEO station keeping"),
       opt("burns", fields::map(burns_fields()), "how the thrusters fly the burns"),
       opt("apogee_raise", fields::map(apogee_fields()), "the apogee raise"),
       opt("disposal", fields::map(disposal_fields()), "the end-of-life disposal"),
       opt("unloading", fields::map(torque_line_fields()), "wheel momentum unloading"),
       opt("attitude", fields::map(torque_line_fields()), "attitude manoeuvres"),
       opt("maneuvers", fields::list(fields::map(maneuver_fields())), "other ΔV manoeuvres"),
       opt("propellant", fields::map(propellant_fields()), "the bipropellant and its tanks"),
       opt("center_of_mass", fields::map(center_of_mass_fields()), "the CoM as the tanks empty")}};
  return def;
}

// --- reading

void read_box(const SpecNode& n, StationKeepingSpec& s) {
  n.allow_keys(box_fields());
  s.longitude_box = n.quantity_or("longitude", dim::angle, s.longitude_box);
  s.inclination_box = n.quantity_or("inclination", dim::angle, s.inclination_box);
}

void read_inclination_drift(const SpecNode& sk, StationKeepingSpec& s) {
  auto& d = s.inclination_drift;
  const auto drift = sk.find("inclination_drift");
  if (drift && drift->is_scalar() && drift->text() != "luni_solar") {
    d.model = InclinationDriftModel::constant;
    d.rate = drift->quantity(dim::angular_rate);
    if (sk.has("epoch")) sk.at("epoch").fail("only the luni_solar inclination drift takes an epoch");
    return;
  }
  if (drift) drift->choice({"luni_solar"});
  d.model = InclinationDriftModel::luni_solar;
  d.epoch_year = sk.at("epoch").number();  // the Moon's node: the 18.6-year cycle's phase
}

void read_station_keeping(const SpecNode& n, StationKeepingSpec& s) {
  n.allow_keys(station_keeping_fields());
  s.longitude = n.quantity("longitude", dim::angle);
  if (const auto b = n.find("box")) read_box(*b, s);
  read_inclination_drift(n, s);
  if (const auto ns = n.find("north_south")) {
    ns->allow_keys(north_south_fields());
    if (const auto t = ns->find("thrust")) s.north_south_thrust = t->choice_of<NorthSouthThrust>();
    if (ns->has("cycle")) s.north_south_cycle = ns->positive("cycle", dim::time);
    s.north_south_margin = fraction_or(*ns, "margin", 0);
  }
  if (const auto ew = n.find("east_west")) {
    ew->allow_keys(east_west_fields());
    if (ew->has("cycle")) s.east_west_cycle = ew->positive("cycle", dim::time);
    s.east_west_margin = fraction_or(*ew, "margin", 0);
  }
  if (const auto sp = n.find("solar_pressure")) {
    sp->allow_keys(solar_pressure_fields());
    s.srp_area = sp->non_negative("area", dim::area);
    s.srp_coefficient = fraction_or(*sp, "coefficient", s.srp_coefficient);
  }
  if (const auto e = n.find("eccentricity_max")) s.eccentricity_max = e->number();
}

void read_burns(const SpecNode& n, MissionProfile& m) {
  n.allow_keys(burns_fields());
  if (const auto p = n.find("min_on_time"))
    m.min_on_time = parse_enum<thrusters::MinOnTimePolicy>(p->choice(burn_policies()));
  m.max_parasitic_ratio = fraction_or(n, "max_parasitic_ratio", m.max_parasitic_ratio);
  if (const auto s = n.find("samples")) m.allocation_samples = static_cast<int>(s->integer());
}

TorqueLine read_torque_line(const SpecNode& n) {
  n.allow_keys(torque_line_fields());
  TorqueLine t;
  t.momentum_per_day = n.non_negative("momentum_per_day", dim::angular_momentum);
  const auto arm = n.at("lever_arm");
  if (arm.is_scalar() && arm.text() == "auto") {
    arm.choice({"auto"});
    const auto axis = n.at("axis");
    const auto u = safe_normalized(axis.vec3(dim::none), 1e-9);
    if (!u) axis.fail("the axis must not be a zero-length vector");
    t.axis_B = *u;
  } else {
    t.lever_arm = n.positive("lever_arm", dim::length);
    if (n.has("axis")) n.at("axis").fail("an axis goes with lever_arm: auto only");
  }
  if (const auto isp = n.find("isp")) t.exhaust_velocity = read_isp(*isp);
  t.efficiency = fraction_or(n, "efficiency", 1);
  if (n.has("threshold")) t.threshold = n.positive("threshold", dim::angular_momentum);
  t.margin = fraction_or(n, "margin", 0);
  return t;
}

DeltaVManeuver read_maneuver(const SpecNode& n) {
  n.allow_keys(maneuver_fields());
  DeltaVManeuver v;
  v.name = n.at("name").name();
  v.delta_v = n.non_negative("delta_v", dim::velocity);
  v.direction = n.at("direction").choice_of<BurnDirection>();
  v.time = n.non_negative("at", dim::time);
  v.margin = fraction_or(n, "margin", 0);
  return v;
}

void read_propellant(const SpecNode& n, PropellantSpec& p) {
  n.allow_keys(propellant_fields());
  p.mixture_ratio = fraction_or(n, "mixture_ratio", p.mixture_ratio);
  if (const auto d = n.find("density")) {
    d->allow_keys(densities_fields());
    p.oxidiser_density = d->quantity_or("oxidiser", dim::density, p.oxidiser_density);
    p.fuel_density = d->quantity_or("fuel", dim::density, p.fuel_density);
  }
  p.ullage = fraction_or(n, "ullage", p.ullage);
  p.residual = fraction_or(n, "residual", p.residual);
  if (const auto t = n.find("tanks")) {
    t->allow_keys(tank_count_fields());
    if (const auto o = t->find("oxidiser")) p.oxidiser_tanks = static_cast<int>(o->integer());
    if (const auto f = t->find("fuel")) p.fuel_tanks = static_cast<int>(f->integer());
  }
}

TankComModel read_center_of_mass(const SpecNode& n) {
  n.allow_keys(center_of_mass_fields());
  TankComModel c;
  c.dry_com_B = n.at("dry").vec3(dim::length);
  for (const auto& t : n.at("tanks").items()) {
    t.allow_keys(com_tank_fields());
    c.tanks.push_back({t.at("name").name(), t.at("position").vec3(dim::length), t.non_negative("load", dim::mass)});
  }
  return c;
}

}  // namespace

const MapDef& mission_profile_fields() { return mission_profile_fields_def(); }

MissionProfile read_mission_profile(const SpecNode& file_root) {
  const SpecNode root = file_root.typed(mission_profile_fields());
  if (!root.is_map()) root.fail("a mission profile must be a map");
  root.allow_keys(mission_profile_fields());
  MissionProfile m;
  m.name = root.string_or("name", "");
  m.lifetime = root.positive("lifetime", dim::time);
  m.dry_mass = root.positive("dry_mass", dim::mass);
  read_station_keeping(root.at("station_keeping"), m.station_keeping);
  if (const auto b = root.find("burns")) read_burns(*b, m);
  if (const auto a = root.find("apogee_raise")) {
    a->allow_keys(apogee_fields());
    m.apogee_raise = ApogeeRaise{a->non_negative("delta_v", dim::velocity), read_isp(a->at("isp")),
                                 fraction_or(*a, "efficiency", 1), fraction_or(*a, "margin", 0)};
  }
  if (const auto d = root.find("disposal")) {
    d->allow_keys(disposal_fields());
    m.disposal = Disposal{d->quantity("raise", dim::length), fraction_or(*d, "margin", 0)};
  }
  if (const auto u = root.find("unloading")) m.unloading = read_torque_line(*u);
  if (const auto a = root.find("attitude")) m.attitude = read_torque_line(*a);
  if (const auto list = root.find("maneuvers"))
    for (const auto& v : list->items()) m.maneuvers.push_back(read_maneuver(v));
  if (const auto p = root.find("propellant")) read_propellant(*p, m.propellant);
  if (const auto c = root.find("center_of_mass")) m.center_of_mass = read_center_of_mass(*c);
  check_at_source(root, [&] { validate(m); });
  return m;
}

MissionProfile read_mission_profile_file(const std::string& path) {
  return read_mission_profile(load_spec_file(path));
}

}  // namespace satlayout::propulsion
