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

// A quantity read without the global magnitude bound of its dimension (an
// orbit raise of hundreds of km exceeds the 1 km bound of lengths on the
// body): validate() bounds it instead.
double unbounded_quantity(const SpecNode& n, const Dimension& d) {
  try {
    return parse_quantity(n.text(), d);
  } catch (const std::invalid_argument& e) {
    n.fail(e.what());
  }
}

void read_box(const SpecNode& n, StationKeepingSpec& s) {
  n.allow_keys({"longitude", "inclination"});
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
  n.allow_keys({"longitude", "box", "inclination_drift", "epoch", "north_south", "east_west", "solar_pressure",
                "eccentricity_max"});
  s.longitude = n.quantity("longitude", dim::angle);
  if (const auto b = n.find("box")) read_box(*b, s);
  read_inclination_drift(n, s);
  if (const auto ns = n.find("north_south")) {
    ns->allow_keys({"thrust", "cycle", "margin"});
    if (const auto t = ns->find("thrust")) {
      const std::string c = t->choice({"alternate", "north", "south"});
      s.north_south_thrust = c == "north" ? NorthSouthThrust::north
                             : c == "south" ? NorthSouthThrust::south
                                            : NorthSouthThrust::alternate;
    }
    if (ns->has("cycle")) s.north_south_cycle = ns->positive("cycle", dim::time);
    s.north_south_margin = fraction_or(*ns, "margin", 0);
  }
  if (const auto ew = n.find("east_west")) {
    ew->allow_keys({"cycle", "margin"});
    if (ew->has("cycle")) s.east_west_cycle = ew->positive("cycle", dim::time);
    s.east_west_margin = fraction_or(*ew, "margin", 0);
  }
  if (const auto sp = n.find("solar_pressure")) {
    sp->allow_keys({"area", "coefficient"});
    s.srp_area = sp->non_negative("area", dim::area);
    s.srp_coefficient = fraction_or(*sp, "coefficient", s.srp_coefficient);
  }
  if (const auto e = n.find("eccentricity_max")) s.eccentricity_max = e->number();
}

void read_burns(const SpecNode& n, MissionProfile& m) {
  n.allow_keys({"min_on_time", "max_parasitic_ratio", "samples"});
  if (const auto p = n.find("min_on_time"))
    m.min_on_time = thrusters::parse_min_on_time_policy(p->choice({"drop", "round_up", "carry"}));
  m.max_parasitic_ratio = fraction_or(n, "max_parasitic_ratio", m.max_parasitic_ratio);
  if (const auto s = n.find("samples")) {
    const long long k = s->integer();
    if (k < 2 || k > 33) s->fail("must be 2 to 33 fill samples");
    m.allocation_samples = static_cast<int>(k);
  }
}

TorqueLine read_torque_line(const SpecNode& n) {
  n.allow_keys({"momentum_per_day", "lever_arm", "axis", "isp", "efficiency", "threshold", "margin"});
  TorqueLine t;
  t.momentum_per_day = n.non_negative("momentum_per_day", dim::angular_momentum);
  const auto arm = n.at("lever_arm");
  if (arm.is_scalar() && arm.text() == "auto") {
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
  n.allow_keys({"name", "delta_v", "direction", "at", "margin"});
  DeltaVManeuver v;
  v.name = n.at("name").name();
  v.delta_v = n.non_negative("delta_v", dim::velocity);
  v.direction = parse_burn_direction(n.at("direction").choice({"east", "west", "north", "south"}));
  v.time = n.non_negative("at", dim::time);
  v.margin = fraction_or(n, "margin", 0);
  return v;
}

void read_propellant(const SpecNode& n, PropellantSpec& p) {
  n.allow_keys({"mixture_ratio", "density", "ullage", "residual", "tanks"});
  p.mixture_ratio = fraction_or(n, "mixture_ratio", p.mixture_ratio);
  if (const auto d = n.find("density")) {
    d->allow_keys({"oxidiser", "fuel"});
    p.oxidiser_density = d->quantity_or("oxidiser", dim::density, p.oxidiser_density);
    p.fuel_density = d->quantity_or("fuel", dim::density, p.fuel_density);
  }
  p.ullage = fraction_or(n, "ullage", p.ullage);
  p.residual = fraction_or(n, "residual", p.residual);
  if (const auto t = n.find("tanks")) {
    t->allow_keys({"oxidiser", "fuel"});
    if (const auto o = t->find("oxidiser")) p.oxidiser_tanks = static_cast<int>(o->integer());
    if (const auto f = t->find("fuel")) p.fuel_tanks = static_cast<int>(f->integer());
  }
}

TankComModel read_center_of_mass(const SpecNode& n) {
  n.allow_keys({"dry", "tanks"});
  TankComModel c;
  c.dry_com_B = n.at("dry").vec3(dim::length);
  const auto list = n.at("tanks");
  if (!list.is_sequence() || list.size() == 0) list.fail("must be a non-empty list of {name, position, load}");
  for (const auto& t : list.items()) {
    t.allow_keys({"name", "position", "load"});
    c.tanks.push_back({t.at("name").name(), t.at("position").vec3(dim::length), t.non_negative("load", dim::mass)});
  }
  return c;
}

}  // namespace

MissionProfile read_mission_profile(const SpecNode& root) {
  if (!root.is_map()) root.fail("a mission profile must be a map");
  root.allow_keys({"name", "lifetime", "dry_mass", "station_keeping", "burns", "apogee_raise", "disposal", "unloading",
                   "attitude", "maneuvers", "propellant", "center_of_mass"});
  MissionProfile m;
  m.name = root.string_or("name", "");
  m.lifetime = root.positive("lifetime", dim::time);
  m.dry_mass = root.positive("dry_mass", dim::mass);
  read_station_keeping(root.at("station_keeping"), m.station_keeping);
  if (const auto b = root.find("burns")) read_burns(*b, m);
  if (const auto a = root.find("apogee_raise")) {
    a->allow_keys({"delta_v", "isp", "efficiency", "margin"});
    m.apogee_raise = ApogeeRaise{a->non_negative("delta_v", dim::velocity), read_isp(a->at("isp")),
                                 fraction_or(*a, "efficiency", 1), fraction_or(*a, "margin", 0)};
  }
  if (const auto d = root.find("disposal")) {
    d->allow_keys({"raise", "margin"});
    m.disposal = Disposal{unbounded_quantity(d->at("raise"), dim::length), fraction_or(*d, "margin", 0)};
  }
  if (const auto u = root.find("unloading")) m.unloading = read_torque_line(*u);
  if (const auto a = root.find("attitude")) m.attitude = read_torque_line(*a);
  if (const auto list = root.find("maneuvers")) {
    if (!list->is_sequence()) list->fail("must be a list of {name, delta_v, direction, at, margin}");
    for (const auto& v : list->items()) m.maneuvers.push_back(read_maneuver(v));
  }
  if (const auto p = root.find("propellant")) read_propellant(*p, m.propellant);
  if (const auto c = root.find("center_of_mass")) m.center_of_mass = read_center_of_mass(*c);
  check_at_source(root, [&] { validate(m); });
  return m;
}

MissionProfile read_mission_profile_file(const std::string& path) {
  return read_mission_profile(load_spec_file(path));
}

}  // namespace satlayout::propulsion
