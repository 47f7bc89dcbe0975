#include "satlayout/attitude/maneuver_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace satlayout::attitude {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

const MapDef& attitude_fields() {
  static const MapDef def{
      "attitude",
      "an attitude body -> inertial: Euler angles with their sequence, or a quaternion",
      {opt("euler_deg",
           fields::list(fields::angle_deg())
               .items(3, 3, "must be three angles [a1, a2, a3] (deg unless a unit is given)"),
           "three angles [a1, a2, a3] [deg unless a unit is given]"),
       opt("sequence", fields::text(), "intrinsic sequence of three axes: ZYX, XYZ, 313, ... (no two neighbours equal)"),
       opt("quaternion", fields::list(fields::quantity(dim::none)).items(4, 4, "must be [w, x, y, z] (scalar first)"),
           "unit quaternion [w, x, y, z], scalar first")}};
  return def;
}

const MapDef& initial_fields() {
  static const MapDef def{"initial_state",
                          "the state at t = 0",
                          {opt("attitude", fields::map(attitude_fields()), "attitude; default identity"),
                           opt("rates", fields::vec3(dim::angular_rate), "body rates [rad/s]; default 0")}};
  return def;
}

FieldType per_axis(const Dimension& d, Bounds b) {
  return fields::one_of({fields::quantity(d).with_bounds(b), fields::vec3(d).with_bounds(b)});
}

const MapDef& controller_fields() {
  static const MapDef def{
      "controller",
      "the PD controller: one of preset, natural_frequency, proportional_gain",
      {opt("preset", fields::choice({"study_t"}), "study T's gains"),
       opt("natural_frequency", fields::quantity(dim::angular_rate).positive(), "omega_n [rad/s]"),
       opt("proportional_gain",
           per_axis(dim::torque_per_angle, {0.0, std::nullopt, true, false, "must be positive on every axis (N*m/rad)"}),
           "K [N*m/rad], one or per axis [Kx, Ky, Kz]"),
       opt("derivative_gain",
           per_axis(dim::torque_per_rate, {0.0, std::nullopt, false, false, "must not be negative (N*m*s/rad)"}),
           "K_d [N*m*s/rad], one or per axis (with proportional_gain)"),
       opt("damping_ratio", fields::number().at_least(0, "must not be negative"), "zeta; default 0.7"),
       opt("dead_band", fields::quantity(dim::angle).non_negative(), "attitude error dead band [rad]"),
       opt("allocation", fields::choice_of<thrusters::AllocationMethod>(), "allocation method"),
       opt("min_on_time", fields::choice_of<thrusters::MinOnTimePolicy>(), "minimum-on-time policy"),
       opt("period", fields::quantity(dim::time).positive(), "control period [s]; default the configuration's")}};
  return def;
}

const MapDef& solar_pressure_fields() {
  static const MapDef def{
      "solar_pressure",
      "solar radiation pressure on the body and appendages",
      {opt("reflectivity", fields::number().in(0, 1, "must be in [0, 1] (specular reflectivity)"), "specular reflectivity"),
       opt("sun_declination", fields::quantity(dim::angle).in(-23.5 * kDeg, 23.5 * kDeg, "must be within +-23.5 deg"),
           "sun declination [rad; \"10 deg\"]"),
       opt("sun_angle", fields::quantity(dim::angle), "sun's initial angle in the orbit plane [rad]")}};
  return def;
}

const MapDef& thruster_error_fields() {
  static const MapDef def{
      "thruster_error",
      "a thruster's misalignment and thrust error",
      {req("name", fields::name(), "the thruster"),
       opt("tilt", fields::vec3(dim::angle), "rotation vector of the misalignment [rad]"),
       opt("thrust_error", fields::number().above(-1, "must be above -1 (relative thrust error)"),
           "relative thrust error")}};
  return def;
}

const MapDef& disturbances_fields() {
  static const MapDef def{
      "disturbances",
      "the disturbance torques",
      {opt("gravity_gradient", fields::boolean(), "gravity gradient at GEO; default false"),
       opt("solar_pressure", fields::one_of({fields::boolean(), fields::map(solar_pressure_fields())}),
           "true, false or the solar-pressure settings"),
       opt("constant_torque", fields::vec3(dim::torque), "a constant torque in body axes [N*m]"),
       opt("thruster_errors", fields::list(fields::map(thruster_error_fields())), "per-thruster errors")}};
  return def;
}

const MapDef& segment_fields() {
  static const MapDef def{
      "segment",
      "one segment of the manoeuvre",
      {req("type", fields::choice_of<SegmentType>(), "slew, hold, damp or coast"),
       req("duration", fields::quantity(dim::time).positive(), "duration [s]"),
       opt("target", fields::map(attitude_fields()), "target attitude (slew only)"),
       opt("label", fields::text(), "label in reports; default the type")}};
  return def;
}

const MapDef& monte_carlo_fields() {
  static const MapDef def{
      "monte_carlo",
      "the 1-sigma dispersions of the Monte Carlo runs",
      {opt("inertia", fields::number().in_open_right(0, 0.3, "must be in [0, 0.3) (relative 1 sigma)"),
           "relative inertia error"),
       opt("com", fields::quantity(dim::length).non_negative(), "CoM error [m]"),
       opt("misalignment", fields::quantity(dim::angle).non_negative(), "thruster misalignment [rad]"),
       opt("thrust", fields::number().in_open_right(0, 0.3, "must be in [0, 0.3) (relative 1 sigma)"),
           "relative thrust error")}};
  return def;
}

// {euler_deg: [a1, a2, a3], sequence: ZYX} or {quaternion: [w, x, y, z]}.
Quaternion read_attitude(const SpecNode& n) {
  n.allow_keys(attitude_fields());
  if (const auto q = n.find("quaternion")) {
    if (n.has("euler_deg") || n.has("sequence")) q->fail("give either quaternion or euler_deg with sequence, not both");
    const auto v = q->quantities(dim::none);  // 4 of them: the declared count
    const Quaternion qq(v[0], v[1], v[2], v[3]);
    if (std::abs(qq.norm() - 1) > 1e-6) q->fail(fmt::format("must be a unit quaternion (norm {})", qq.norm()));
    return qq.normalized();
  }
  const auto e = n.at("euler_deg");
  if (!e.is_sequence() || e.size() != 3) e.fail("must be three angles [a1, a2, a3] (deg unless a unit is given)");
  const auto items = e.items();
  const Eigen::Vector3d a(items[0].angle_deg(), items[1].angle_deg(), items[2].angle_deg());
  const auto seq = n.at("sequence");
  const std::string s = seq.string();
  if (!valid_euler_sequence(s))
    seq.fail("must be an intrinsic sequence of three axes such as ZYX, XYZ, 313 (no two neighbours equal)");
  return from_euler(s, a);
}

void read_controller(const SpecNode& n, ControllerSpec& c) {
  if (n.is_scalar()) {
    if (n.choice({"none"}) == "none") c.enabled = false;
    return;
  }
  n.allow_keys(controller_fields());
  const auto preset = n.find("preset");
  const auto wn = n.find("natural_frequency");
  const auto kp = n.find("proportional_gain");
  const int modes = (preset ? 1 : 0) + (wn ? 1 : 0) + (kp ? 1 : 0);
  if (modes != 1)
    n.fail("give exactly one of preset (study_t), natural_frequency, proportional_gain");
  const auto per_axis = [](const SpecNode& v, const Dimension& d) -> Eigen::Vector3d {
    return v.is_sequence() ? v.vec3(d) : Eigen::Vector3d::Constant(v.quantity(d));
  };
  if (preset) {
    preset->choice({"study_t"});
    c.gain_mode = GainMode::proportional_gain;
    c.proportional_gain = Eigen::Vector3d::Constant(kStudyTGain);
  } else if (wn) {
    c.gain_mode = GainMode::natural_frequency;
    c.natural_frequency = n.positive("natural_frequency", dim::angular_rate);
  } else {
    c.proportional_gain = per_axis(*kp, dim::torque_per_angle);  // positive: the declared bound
    c.gain_mode = GainMode::proportional_gain;
  }
  if (const auto kd = n.find("derivative_gain")) {
    if (!kp) kd->fail("derivative_gain goes with proportional_gain (direct gains)");
    if (n.has("damping_ratio")) kd->fail("give either derivative_gain or damping_ratio, not both");
    c.gain_mode = GainMode::direct;
    c.derivative_gain = per_axis(*kd, dim::torque_per_rate);  // not negative: the declared bound
  }
  if (const auto z = n.find("damping_ratio")) c.damping_ratio = z->number();
  if (n.has("dead_band")) c.dead_band = n.non_negative("dead_band", dim::angle);
  if (const auto a = n.find("allocation")) c.allocation = a->choice_of<thrusters::AllocationMethod>();
  if (const auto p = n.find("min_on_time")) c.min_on_time_policy = p->choice_of<thrusters::MinOnTimePolicy>();
  if (n.has("period")) c.period = n.positive("period", dim::time);
}

void read_disturbances(const SpecNode& n, DisturbanceSpec& d) {
  n.allow_keys(disturbances_fields());
  d.gravity_gradient = n.boolean_or("gravity_gradient", false);
  if (const auto s = n.find("solar_pressure")) {
    if (s->is_scalar()) {
      d.solar_pressure = s->boolean();
    } else {
      s->allow_keys(solar_pressure_fields());
      d.solar_pressure = true;
      if (const auto r = s->find("reflectivity")) d.reflectivity = r->number();
      if (const auto dec = s->find("sun_declination")) d.sun.declination = dec->quantity(dim::angle);
      if (const auto a = s->find("sun_angle")) d.sun.initial_angle = a->quantity(dim::angle);
    }
  }
  if (const auto t = n.find("constant_torque")) d.constant_torque_B = t->vec3(dim::torque);
  if (const auto list = n.find("thruster_errors")) {
    if (!list->is_sequence()) list->fail("must be a list of {name, tilt, thrust_error}");
    for (const auto& e : list->items()) {
      e.allow_keys(thruster_error_fields());
      ThrusterError te;
      te.name = e.at("name").name();
      for (const auto& other : d.thruster_errors)
        if (other.name == te.name) e.at("name").fail("a second error for this thruster (give one entry per thruster)");
      if (const auto tilt = e.find("tilt")) te.tilt = tilt->vec3(dim::angle);
      if (const auto f = e.find("thrust_error")) te.thrust_error = f->number();
      d.thruster_errors.push_back(std::move(te));
    }
  }
}

Segment read_segment(const SpecNode& n) {
  n.allow_keys(segment_fields());
  Segment s;
  s.type = n.at("type").choice_of<SegmentType>();
  s.duration = n.positive("duration", dim::time);
  if (const auto t = n.find("target")) {
    if (s.type != SegmentType::slew) t->fail("only a slew takes a target");
    s.target = read_attitude(*t);
  } else if (s.type == SegmentType::slew) {
    n.at("target");  // fails: required key is missing
  }
  s.label = n.string_or("label", std::string(enum_name(s.type)));
  return s;
}

}  // namespace

const MapDef& maneuver_file_fields() {
  static const MapDef def{
      "maneuver_file",
      "a manoeuvre (satlayout thrusters simulate)",
      {opt("name", fields::name(), "name of the manoeuvre (A-Z a-z 0-9 _ . -: it names its outputs)"),
       opt("initial", fields::map(initial_fields()), "state at t = 0"),
       req("controller", fields::one_of({fields::choice({"none"}), fields::map(controller_fields())}),
           "the PD controller, or none (every segment a coast)"),
       opt("disturbances", fields::map(disturbances_fields()), "disturbance torques"),
       req("sequence", fields::list(fields::map(segment_fields())).items(1, std::nullopt, "must be a non-empty list of segments"),
           "the segments, in order"),
       opt("settling_band", fields::quantity(dim::angle).positive(), "pointing error that counts as settled [rad]"),
       opt("rate_band", fields::quantity(dim::angular_rate).positive(), "|omega| that counts as damped [rad/s]"),
       opt("integration_step", fields::quantity(dim::time).positive(), "longest RK4 step [s]; default the period"),
       opt("sample_interval", fields::quantity(dim::time).positive(), "timeseries row spacing [s]"),
       opt("monte_carlo", fields::map(monte_carlo_fields()), "dispersions of --monte-carlo runs")}};
  return def;
}

Maneuver read_maneuver(const SpecNode& file_root) {
  const SpecNode root = file_root.typed(maneuver_file_fields());
  if (!root.is_map()) root.fail("a manoeuvre must be a map");
  root.allow_keys(maneuver_file_fields());
  Maneuver m;
  m.file = root.file();
  m.source = root;  // validate() reports at the file's lines
  if (const auto name = root.find("name")) m.name = name->name();
  if (const auto init = root.find("initial")) {
    init->allow_keys(initial_fields());
    if (const auto a = init->find("attitude")) m.initial_attitude = read_attitude(*a);
    if (const auto w = init->find("rates")) m.initial_rates_B = w->vec3(dim::angular_rate);
  }
  read_controller(root.at("controller"), m.controller);
  if (const auto d = root.find("disturbances")) read_disturbances(*d, m.disturbances);
  const auto seq = root.at("sequence");
  if (!seq.is_sequence() || seq.size() == 0) seq.fail("must be a non-empty list of segments");
  for (const auto& s : seq.items()) {
    m.segments.push_back(read_segment(s));
    if (!m.controller.enabled && m.segments.back().type != SegmentType::coast)
      s.at("type").fail("with `controller: none` every segment must be a coast");
  }
  if (root.has("settling_band")) m.settling_band = root.positive("settling_band", dim::angle);
  if (root.has("rate_band")) m.rate_band = root.positive("rate_band", dim::angular_rate);
  if (root.has("integration_step")) m.integration_step = root.positive("integration_step", dim::time);
  if (root.has("sample_interval")) m.sample_interval = root.positive("sample_interval", dim::time);
  if (const auto mc = root.find("monte_carlo")) {
    mc->allow_keys(monte_carlo_fields());
    auto& s = m.monte_carlo;
    if (const auto v = mc->find("inertia")) s.inertia = v->number();
    if (mc->has("com")) s.com = mc->non_negative("com", dim::length);
    if (mc->has("misalignment")) s.misalignment = mc->non_negative("misalignment", dim::angle);
    if (const auto v = mc->find("thrust")) s.thrust = v->number();
  }
  return m;
}

Maneuver read_maneuver_file(const std::string& path) { return read_maneuver(load_spec_file(path)); }

}  // namespace satlayout::attitude
