#include "satlayout/attitude/maneuver_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace satlayout::attitude {
namespace {

// {euler_deg: [a1, a2, a3], sequence: ZYX} or {quaternion: [w, x, y, z]}.
Quaternion read_attitude(const SpecNode& n) {
  n.allow_keys({"euler_deg", "sequence", "quaternion"});
  if (const auto q = n.find("quaternion")) {
    if (n.has("euler_deg") || n.has("sequence")) q->fail("give either quaternion or euler_deg with sequence, not both");
    const auto v = q->quantities(dim::none);
    if (v.size() != 4) q->fail("must be [w, x, y, z] (scalar first)");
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
  n.allow_keys({"preset", "natural_frequency", "proportional_gain", "derivative_gain", "damping_ratio", "dead_band",
                "allocation", "min_on_time", "period"});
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
    c.proportional_gain = per_axis(*kp, dim::torque_per_angle);
    if (!(c.proportional_gain.minCoeff() > 0)) kp->fail("must be positive on every axis (N*m/rad)");
    c.gain_mode = GainMode::proportional_gain;
  }
  if (const auto kd = n.find("derivative_gain")) {
    if (!kp) kd->fail("derivative_gain goes with proportional_gain (direct gains)");
    if (n.has("damping_ratio")) kd->fail("give either derivative_gain or damping_ratio, not both");
    c.gain_mode = GainMode::direct;
    c.derivative_gain = per_axis(*kd, dim::torque_per_rate);
    if (!(c.derivative_gain.minCoeff() >= 0)) kd->fail("must not be negative (N*m*s/rad)");
  }
  if (const auto z = n.find("damping_ratio")) {
    c.damping_ratio = z->number();
    if (!(c.damping_ratio >= 0)) z->fail("must not be negative");
  }
  if (n.has("dead_band")) c.dead_band = n.non_negative("dead_band", dim::angle);
  if (const auto a = n.find("allocation"))
    c.allocation = thrusters::parse_allocation_method(a->choice({"pinv", "redistributed", "lp"}));
  if (const auto p = n.find("min_on_time"))
    c.min_on_time_policy = thrusters::parse_min_on_time_policy(p->choice({"drop", "round_up", "carry", "reallocate"}));
  if (n.has("period")) c.period = n.positive("period", dim::time);
}

void read_disturbances(const SpecNode& n, DisturbanceSpec& d) {
  n.allow_keys({"gravity_gradient", "solar_pressure", "constant_torque", "thruster_errors"});
  d.gravity_gradient = n.boolean_or("gravity_gradient", false);
  if (const auto s = n.find("solar_pressure")) {
    if (s->is_scalar()) {
      d.solar_pressure = s->boolean();
    } else {
      s->allow_keys({"reflectivity", "sun_declination", "sun_angle"});
      d.solar_pressure = true;
      if (const auto r = s->find("reflectivity")) {
        d.reflectivity = r->number();
        if (!(d.reflectivity >= 0 && d.reflectivity <= 1)) r->fail("must be in [0, 1] (specular reflectivity)");
      }
      if (const auto dec = s->find("sun_declination")) {
        d.sun.declination = dec->quantity(dim::angle);
        if (!(std::abs(d.sun.declination) <= 23.5 * 3.141592653589793 / 180)) dec->fail("must be within +-23.5 deg");
      }
      if (const auto a = s->find("sun_angle")) d.sun.initial_angle = a->quantity(dim::angle);
    }
  }
  if (const auto t = n.find("constant_torque")) d.constant_torque_B = t->vec3(dim::torque);
  if (const auto list = n.find("thruster_errors")) {
    if (!list->is_sequence()) list->fail("must be a list of {name, tilt, thrust_error}");
    for (const auto& e : list->items()) {
      e.allow_keys({"name", "tilt", "thrust_error"});
      ThrusterError te;
      te.name = e.at("name").string();
      if (const auto tilt = e.find("tilt")) te.tilt = tilt->vec3(dim::angle);
      if (const auto f = e.find("thrust_error")) {
        te.thrust_error = f->number();
        if (!(te.thrust_error > -1)) f->fail("must be above -1 (relative thrust error)");
      }
      d.thruster_errors.push_back(std::move(te));
    }
  }
}

Segment read_segment(const SpecNode& n) {
  n.allow_keys({"type", "duration", "target", "label"});
  Segment s;
  const std::string type = n.at("type").choice({"slew", "hold", "damp", "coast"});
  s.type = type == "slew" ? SegmentType::slew
           : type == "hold" ? SegmentType::hold
           : type == "damp" ? SegmentType::damp
                            : SegmentType::coast;
  s.duration = n.positive("duration", dim::time);
  if (const auto t = n.find("target")) {
    if (s.type != SegmentType::slew) t->fail("only a slew takes a target");
    s.target = read_attitude(*t);
  } else if (s.type == SegmentType::slew) {
    n.at("target");  // fails: required key is missing
  }
  s.label = n.string_or("label", type);
  return s;
}

}  // namespace

Maneuver read_maneuver(const SpecNode& root) {
  if (!root.is_map()) root.fail("a manoeuvre must be a map");
  root.allow_keys({"name", "initial", "controller", "disturbances", "sequence", "settling_band", "rate_band",
                   "integration_step", "sample_interval", "monte_carlo"});
  Maneuver m;
  m.file = root.file();
  m.name = root.string_or("name", "");
  if (const auto init = root.find("initial")) {
    init->allow_keys({"attitude", "rates"});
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
    mc->allow_keys({"inertia", "com", "misalignment", "thrust"});
    auto& s = m.monte_carlo;
    if (const auto v = mc->find("inertia")) {
      s.inertia = v->number();
      if (!(s.inertia >= 0 && s.inertia < 0.3)) v->fail("must be in [0, 0.3) (relative 1 sigma)");
    }
    if (mc->has("com")) s.com = mc->non_negative("com", dim::length);
    if (mc->has("misalignment")) s.misalignment = mc->non_negative("misalignment", dim::angle);
    if (const auto v = mc->find("thrust")) {
      s.thrust = v->number();
      if (!(s.thrust >= 0 && s.thrust < 0.3)) v->fail("must be in [0, 0.3) (relative 1 sigma)");
    }
  }
  return m;
}

Maneuver read_maneuver_file(const std::string& path) { return read_maneuver(load_spec_file(path)); }

}  // namespace satlayout::attitude
