#include "satlayout/attitude/maneuver.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace satlayout::attitude {

double Maneuver::duration() const {
  double d = 0;
  for (const auto& s : segments) d += s.duration;
  return d;
}

void Maneuver::validate(const thrusters::ThrusterConfig& config) const {
  Violations v(file.empty() ? name : file);
  const auto fail = [&](const std::string& key, double value, const std::string& rule) {
    v.add(key, fmt::format("{}", value), rule);
  };
  const auto unit = [&](const std::string& key, const Quaternion& q) {
    if (!q.allFinite() || std::abs(q.norm() - 1) > 1e-9) fail(key, q.norm(), "must be a unit quaternion [w, x, y, z]");
  };
  unit("initial.attitude", initial_attitude);
  if (!initial_rates_B.allFinite()) fail("initial.rates", initial_rates_B.norm(), "must be finite (rad/s)");
  if (segments.empty()) fail("sequence", 0, "needs at least one segment");
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& s = segments[i];
    const std::string key = fmt::format("sequence[{}]", i);
    if (!(s.duration > 0) || !std::isfinite(s.duration)) fail(key + ".duration", s.duration, "must be positive (s)");
    if ((s.type == SegmentType::slew) != s.target.has_value())
      fail(key + ".target", 0, "a slew needs a target attitude, other segments take none");
    if (s.target) unit(key + ".target", *s.target);
    if (!controller.enabled && s.type != SegmentType::coast)
      fail(key + ".type", 0, "with `controller: none` every segment must be a coast");
  }
  const auto& c = controller;
  if (c.enabled) {
    if (!(c.damping_ratio >= 0) || !std::isfinite(c.damping_ratio))
      fail("controller.damping_ratio", c.damping_ratio, "must not be negative");
    if (c.gain_mode == GainMode::natural_frequency && !(c.natural_frequency > 0))
      fail("controller.natural_frequency", c.natural_frequency, "must be positive (rad/s)");
    if (c.gain_mode != GainMode::natural_frequency && !(c.proportional_gain.minCoeff() > 0))
      fail("controller.proportional_gain", c.proportional_gain.minCoeff(), "must be positive on every axis (N*m/rad)");
    if (c.gain_mode == GainMode::direct && !(c.derivative_gain.minCoeff() >= 0))
      fail("controller.derivative_gain", c.derivative_gain.minCoeff(), "must not be negative (N*m*s/rad)");
    if (!(c.dead_band >= 0)) fail("controller.dead_band", c.dead_band, "must not be negative (rad)");
  }
  const double period = c.period.value_or(config.control_period);
  if (!(period > 0)) fail("controller.period", period, "must be positive (s)");
  if (integration_step && !(*integration_step > 0)) fail("integration_step", *integration_step, "must be positive (s)");
  if (sample_interval && !(*sample_interval >= period))
    fail("sample_interval", *sample_interval, fmt::format("must be at least the control period {} s", period));
  if (!(settling_band > 0)) fail("settling_band", settling_band, "must be positive (rad)");
  if (!(rate_band > 0)) fail("rate_band", rate_band, "must be positive (rad/s)");
  const auto& d = disturbances;
  if (!(d.reflectivity >= 0 && d.reflectivity <= 1))
    fail("disturbances.solar_pressure.reflectivity", d.reflectivity, "must be in [0, 1]");
  if (!d.constant_torque_B.allFinite()) fail("disturbances.constant_torque", 0, "must be finite (N*m)");
  for (std::size_t i = 0; i < d.thruster_errors.size(); ++i) {
    const auto& e = d.thruster_errors[i];
    const std::string key = fmt::format("disturbances.thruster_errors[{}]", i);
    if (std::none_of(config.thrusters.begin(), config.thrusters.end(),
                     [&](const thrusters::Thruster& t) { return t.name == e.name; }))
      v.add(key + ".name", e.name, fmt::format("no thruster of that name in configuration '{}'", config.name));
    if (!(e.thrust_error > -1)) fail(key + ".thrust_error", e.thrust_error, "must be above -1 (relative)");
  }
  const auto& m = monte_carlo;
  if (!(m.inertia >= 0 && m.inertia < 0.3)) fail("monte_carlo.inertia", m.inertia, "must be in [0, 0.3) (relative 1 sigma)");
  if (!(m.com >= 0)) fail("monte_carlo.com", m.com, "must not be negative (m)");
  if (!(m.misalignment >= 0)) fail("monte_carlo.misalignment", m.misalignment, "must not be negative (rad)");
  if (!(m.thrust >= 0 && m.thrust < 0.3)) fail("monte_carlo.thrust", m.thrust, "must be in [0, 0.3) (relative 1 sigma)");
  v.throw_if_any();
}

}  // namespace satlayout::attitude
