#include "satlayout/attitude/maneuver.hpp"

#include "satlayout/attitude/simulation.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/physical_limits.hpp"
#include "satlayout/core/validation.hpp"
#include "satlayout/io/spec_locate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace satlayout::attitude {
namespace {

void add(Violations& v, const std::string& key, double value, const std::string& rule) {
  v.add(key, fmt::format("{}", value), rule);
}

}  // namespace

long periods_in(double duration, double period) {
  // A duration within 1e-9 of a whole number of periods is that number.
  return static_cast<long>(std::ceil(duration / period - 1e-9));
}

double Maneuver::duration() const {
  double d = 0;
  for (const auto& s : segments) d += s.duration;
  return d;
}

double Maneuver::control_period(const thrusters::ThrusterConfig& config) const {
  return controller.period.value_or(config.control_period);
}

long Maneuver::control_periods(double period) const {
  long total = 0;
  for (const auto& s : segments) total += periods_in(s.duration, period);
  return total;
}

void Maneuver::throw_located(const Violations& v) const {
  // An issue that names this file without a line is placed at its key's node.
  if (source) check_at_source(*source, [&] { v.throw_if_any(); });
  v.throw_if_any();
}

void Maneuver::fail(const std::string& key, const std::string& value, const std::string& rule) const {
  Violations v(file.empty() ? name : file);
  v.add(key, value, rule);
  throw_located(v);
  throw std::logic_error("Maneuver::fail: not thrown");  // unreachable: v holds an issue
}

void Maneuver::validate(const thrusters::ThrusterConfig& config) const {
  Violations v(file.empty() ? name : file);
  const auto unit = [&](const std::string& key, const Quaternion& q) {
    if (!q.allFinite() || std::abs(q.norm() - 1) > 1e-9) add(v, key, q.norm(), "must be a unit quaternion [w, x, y, z]");
  };
  unit("initial.attitude", initial_attitude);
  if (!initial_rates_B.allFinite()) add(v, "initial.rates", initial_rates_B.norm(), "must be finite (rad/s)");
  else if (!(initial_rates_B.norm() <= kMaxInitialRate))
    add(v, "initial.rates", initial_rates_B.norm(),
        fmt::format("|rates| must be at most {} rad/s (57 deg/s): no attitude manoeuvre starts faster", kMaxInitialRate));
  if (segments.empty()) add(v, "sequence", 0, "needs at least one segment");
  bool durations_ok = true;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& s = segments[i];
    const std::string key = fmt::format("sequence[{}]", i);
    if (!(s.duration > 0) || !std::isfinite(s.duration)) {
      add(v, key + ".duration", s.duration, "must be positive (s)");
      durations_ok = false;
    } else if (!(s.duration <= kMaxTime)) {
      add(v, key + ".duration", s.duration, fmt::format("must be at most {:g} s", kMaxTime));
      durations_ok = false;
    }
    if ((s.type == SegmentType::slew) != s.target.has_value())
      add(v, key + ".target", 0, "a slew needs a target attitude, other segments take none");
    if (s.target) unit(key + ".target", *s.target);
    if (!controller.enabled && s.type != SegmentType::coast)
      add(v, key + ".type", 0, "with `controller: none` every segment must be a coast");
  }
  validate_controller(v);
  const double period = control_period(config);
  const std::string period_from =
      controller.period ? "" : fmt::format(" (the control.period of configuration '{}')", config.name);
  const bool period_ok = period >= kMinControlPeriod && period <= kMaxTime;
  if (!(period > 0)) add(v, "controller.period", period, "must be positive (s)" + period_from);
  else if (!period_ok)
    add(v, "controller.period", period,
        fmt::format("must lie in [{:g}, {:g}] s{}: no thruster control loop runs faster than 1 kHz", kMinControlPeriod,
                    kMaxTime, period_from));
  bool step_ok = true;
  if (integration_step && !(*integration_step > 0)) {
    add(v, "integration_step", *integration_step, "must be positive (s)");
    step_ok = false;
  } else if (integration_step && !(*integration_step >= kMinIntegrationStep)) {
    add(v, "integration_step", *integration_step,
        fmt::format("must be at least {:g} s (the body's motion needs no finer step at up to {} rad/s)",
                    kMinIntegrationStep, kRunawayRate));
    step_ok = false;
  }
  if (sample_interval && !(*sample_interval >= period))
    add(v, "sample_interval", *sample_interval, fmt::format("must be at least the control period {} s", period));
  if (!(settling_band > 0)) add(v, "settling_band", settling_band, "must be positive (rad)");
  else if (!(settling_band <= std::numbers::pi)) add(v, "settling_band", settling_band, "must be at most 180 deg");
  if (!(rate_band > 0)) add(v, "rate_band", rate_band, "must be positive (rad/s)");
  else if (!(rate_band <= kRunawayRate)) add(v, "rate_band", rate_band, fmt::format("must be at most {} rad/s", kRunawayRate));
  validate_disturbances(config, v);
  // The work of a run, once the values it depends on are in range.
  if (durations_ok && period_ok && step_ok && !segments.empty()) validate_work(period, period_from, v);
  const auto& m = monte_carlo;
  if (!(m.inertia >= 0 && m.inertia < 0.3)) add(v, "monte_carlo.inertia", m.inertia, "must be in [0, 0.3) (relative 1 sigma)");
  if (!(m.com >= 0)) add(v, "monte_carlo.com", m.com, "must not be negative (m)");
  else if (!(m.com <= kMaxComSigma))
    add(v, "monte_carlo.com", m.com, fmt::format("must be at most {} m (1 sigma of the CoM knowledge)", kMaxComSigma));
  if (!(m.misalignment >= 0)) add(v, "monte_carlo.misalignment", m.misalignment, "must not be negative (rad)");
  else if (!(m.misalignment <= kMaxTiltSigma))
    add(v, "monte_carlo.misalignment", m.misalignment, "must be at most 10 deg (1 sigma of a mounting error)");
  if (!(m.thrust >= 0 && m.thrust < 0.3)) add(v, "monte_carlo.thrust", m.thrust, "must be in [0, 0.3) (relative 1 sigma)");
  throw_located(v);
}

void Maneuver::validate_controller(Violations& v) const {
  const auto& c = controller;
  if (!c.enabled) return;
  if (!(c.damping_ratio >= 0) || !std::isfinite(c.damping_ratio))
    add(v, "controller.damping_ratio", c.damping_ratio, "must not be negative");
  else if (!(c.damping_ratio <= kMaxDampingRatio))
    add(v, "controller.damping_ratio", c.damping_ratio, fmt::format("must be at most {}", kMaxDampingRatio));
  if (c.gain_mode == GainMode::natural_frequency) {
    if (!(c.natural_frequency > 0))
      add(v, "controller.natural_frequency", c.natural_frequency, "must be positive (rad/s)");
    else if (!(c.natural_frequency >= kMinNaturalFrequency && c.natural_frequency <= kMaxNaturalFrequency))
      add(v, "controller.natural_frequency", c.natural_frequency,
          fmt::format("must lie in [{:g}, {:g}] rad/s", kMinNaturalFrequency, kMaxNaturalFrequency));
  } else {
    const Eigen::Vector3d& k = c.proportional_gain;
    if (!(k.minCoeff() > 0))
      add(v, "controller.proportional_gain", k.minCoeff(), "must be positive on every axis (N*m/rad)");
    else if (!(k.minCoeff() >= kMinGain && k.maxCoeff() <= kMaxGain))
      add(v, "controller.proportional_gain", k.minCoeff() < kMinGain ? k.minCoeff() : k.maxCoeff(),
          fmt::format("must lie in [{:g}, {:g}] N*m/rad on every axis", kMinGain, kMaxGain));
  }
  if (c.gain_mode == GainMode::direct) {
    if (!(c.derivative_gain.minCoeff() >= 0))
      add(v, "controller.derivative_gain", c.derivative_gain.minCoeff(), "must not be negative (N*m*s/rad)");
    else if (!(c.derivative_gain.maxCoeff() <= kMaxGain))
      add(v, "controller.derivative_gain", c.derivative_gain.maxCoeff(),
          fmt::format("must be at most {:g} N*m*s/rad on every axis", kMaxGain));
  }
  if (!(c.dead_band >= 0)) add(v, "controller.dead_band", c.dead_band, "must not be negative (rad)");
  else if (!(c.dead_band <= std::numbers::pi)) add(v, "controller.dead_band", c.dead_band, "must be at most 180 deg");
}

void Maneuver::validate_disturbances(const thrusters::ThrusterConfig& config, Violations& v) const {
  const auto& d = disturbances;
  if (!(d.reflectivity >= 0 && d.reflectivity <= 1))
    add(v, "disturbances.solar_pressure.reflectivity", d.reflectivity, "must be in [0, 1]");
  if (!d.constant_torque_B.allFinite()) add(v, "disturbances.constant_torque", 0, "must be finite (N*m)");
  for (std::size_t i = 0; i < d.thruster_errors.size(); ++i) {
    const auto& e = d.thruster_errors[i];
    const std::string key = fmt::format("disturbances.thruster_errors[{}]", i);
    if (std::none_of(config.thrusters.begin(), config.thrusters.end(),
                     [&](const thrusters::Thruster& t) { return t.name == e.name; }))
      v.add(key + ".name", e.name, fmt::format("no thruster of that name in configuration '{}'", config.name));
    if (!(e.thrust_error > -1)) add(v, key + ".thrust_error", e.thrust_error, "must be above -1 (relative)");
    else if (!(e.thrust_error <= kMaxThrustError))
      add(v, key + ".thrust_error", e.thrust_error,
          "must be at most 1 (relative: a thruster pushing more than twice its rated thrust is not an error of it)");
    if (!(e.tilt.allFinite() && e.tilt.norm() <= std::numbers::pi / 2))
      add(v, key + ".tilt", e.tilt.norm(), "must be at most 90 deg (a rotation vector)");
  }
}

// The work a run takes is bounded before it starts (docs/hardening.md):
// control periods, RK4 steps and timeseries rows.
void Maneuver::validate_work(double period, const std::string& period_from, Violations& v) const {
  double periods = 0;
  for (const auto& s : segments) periods += std::ceil(s.duration / period - 1e-9);
  if (!(periods <= static_cast<double>(kMaxControlPeriods)))
    add(v, "sequence", periods,
        fmt::format("the manoeuvre takes {:.4g} control periods of {:g} s{}, more than the {:g} one run may take "
                    "(a shorter sequence or a longer period)",
                    periods, period, period_from, static_cast<double>(kMaxControlPeriods)));
  const double step = std::min(period, integration_step.value_or(period));
  const double steps = periods * std::ceil(period / step - 1e-9);
  if (!(steps <= static_cast<double>(kMaxIntegrationSteps)))
    add(v, "integration_step", step,
        fmt::format("the run takes {:.4g} RK4 steps, more than the {:g} one run may take (a longer step)", steps,
                    static_cast<double>(kMaxIntegrationSteps)));
  if (sample_interval && *sample_interval >= period) {
    const double stride = std::max(1.0, static_cast<double>(std::lround(*sample_interval / period)));
    const double rows = periods / stride;
    if (!(rows <= static_cast<double>(kMaxTimeseriesRows)))
      add(v, "sample_interval", *sample_interval,
          fmt::format("gives {:.4g} timeseries rows, more than {:g} (a longer interval, or none: about {} rows)", rows,
                      static_cast<double>(kMaxTimeseriesRows), kDefaultTimeseriesRows));
  }
}

}  // namespace satlayout::attitude
