#include "satlayout/report/attitude_report.hpp"

#include "satlayout/io/text_table.hpp"
#include "satlayout/report/mass_json.hpp"

#include <fmt/format.h>

namespace satlayout::attitude {
namespace {

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

nlohmann::json segment_json(const SegmentSummary& s) {
  const bool rate = s.type == SegmentType::damp;
  return {{"type", std::string(enum_name(s.type))},
          {"label", s.label},
          {"start", s.start},
          {"duration", s.duration},
          {"settled_on", rate ? "rate" : "pointing_error"},
          {"settled", s.settled},
          {"settling_time", opt(s.settling_time)},
          {"max_after_settling", opt(s.max_after_settling)},
          {"rms_after_settling", opt(s.rms_after_settling)},
          {"max", s.max_value},
          {"rms", s.rms_value},
          {"final", s.final_value},
          {"fuel", s.fuel},
          {"on_time", s.on_time},
          {"pulses", s.pulses}};
}

nlohmann::json distribution_json(const Distribution& d) {
  return {{"count", d.count}, {"mean", d.mean}, {"std_dev", d.std_dev}, {"min", d.min},
          {"p50", d.p50},     {"p99", d.p99},   {"max", d.max}};
}

std::string g(double v) { return fmt::format("{:.6g}", v); }
std::string g(const std::optional<double>& v, double scale = 1) { return v ? g(*v * scale) : "-"; }
constexpr double kDeg = 180 / 3.141592653589793;

}  // namespace

nlohmann::json summary_to_json(const thrusters::ThrusterConfig& config, const Maneuver& maneuver,
                               const SimulationResult& r, const RunLabel& label) {
  nlohmann::json j;
  j["config"] = config.name;
  j["config_file"] = label.config_file;
  j["maneuver"] = maneuver.name;
  j["maneuver_file"] = label.maneuver_file;
  j["units"] = {{"time", "s"}, {"angle", "rad"}, {"rate", "rad/s"}, {"fuel", "kg"}, {"torque", "N*m"}};
  j["period"] = r.period;
  j["integration_step"] = r.integration_step;
  j["simulated_time"] = r.simulated_time;
  j["stopped"] = r.stopped;
  if (r.diverged) {  // only then, so every other summary keeps its bytes
    j["diverged"] = true;
    j["diverged_at"] = r.diverged_at;
  }
  j["fuel"] = r.fuel;
  j["total_on_time"] = r.total_on_time;
  j["pulses"] = r.pulses;
  j["unattainable_periods"] = r.unattainable_periods;
  j["settling_time"] = opt(r.settling_time);
  j["max_error_after_settling"] = opt(r.max_error_after_settling);
  j["rms_error_after_settling"] = opt(r.rms_error_after_settling);
  j["max_error"] = r.max_error;
  j["final_error"] = r.final_error;
  j["final_rates"] = to_json(rates_of(r.final_state));
  j["final_attitude"] = {r.final_state[0], r.final_state[1], r.final_state[2], r.final_state[3]};
  const auto& c = maneuver.controller;
  if (c.enabled) {
    const PdGains gains = pd_gains(c, config.mass_properties->inertia_C);
    j["controller"] = {{"proportional_gain", to_json(gains.kp)},
                       {"derivative_gain", to_json(gains.kd)},
                       {"dead_band", c.dead_band},
                       {"allocation", std::string(enum_name(c.allocation))},
                       {"min_on_time", std::string(enum_name(c.min_on_time_policy))}};
  } else {
    j["controller"] = "none";
  }
  const auto& d = maneuver.disturbances;
  j["disturbances"] = {{"gravity_gradient", d.gravity_gradient},
                       {"solar_pressure", d.solar_pressure},
                       {"reflectivity", d.reflectivity},
                       {"sun_declination", d.sun.declination},
                       {"sun_angle", d.sun.initial_angle},
                       {"constant_torque", to_json(d.constant_torque_B)},
                       {"thruster_errors", static_cast<int>(d.thruster_errors.size())}};
  j["mass_properties"] = to_json(*config.mass_properties);
  j["segments"] = nlohmann::json::array();
  for (const auto& s : r.segments) j["segments"].push_back(segment_json(s));
  j["thrusters"] = nlohmann::json::array();
  for (std::size_t i = 0; i < config.thrusters.size(); ++i)
    j["thrusters"].push_back({{"name", config.thrusters[i].name},
                              {"on_time", r.per_thruster[i].on_time},
                              {"pulses", r.per_thruster[i].pulses},
                              {"fuel", r.per_thruster[i].fuel}});
  return j;
}

std::string timeseries_csv(const thrusters::ThrusterConfig& config, const SimulationResult& r) {
  std::string out = "t,qw,qx,qy,qz,wx,wy,wz,error";
  for (const auto& t : config.thrusters) out += ",on_" + t.name;
  out += '\n';
  const std::size_t n = config.thrusters.size();
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    const auto& x = r.state[k];
    out += fmt::format("{},{},{},{},{},{},{},{},{}", r.time[k], x[0], x[1], x[2], x[3], x[4], x[5], x[6], r.error[k]);
    for (std::size_t i = 0; i < n; ++i) out += fmt::format(",{}", r.on_time[k * n + i]);
    out += '\n';
  }
  return out;
}

std::string comparison_table(const thrusters::ThrusterConfig& a, const SimulationResult& ra,
                             const thrusters::ThrusterConfig& b, const SimulationResult& rb) {
  TextTable t({"", a.name, b.name});
  t.add_row({"thrusters", std::to_string(a.thrusters.size()), std::to_string(b.thrusters.size())});
  t.add_row({"fuel [g]", g(ra.fuel * 1e3), g(rb.fuel * 1e3)});
  t.add_row({"total on-time [s]", g(ra.total_on_time), g(rb.total_on_time)});
  t.add_row({"pulses", std::to_string(ra.pulses), std::to_string(rb.pulses)});
  t.add_row({"settling time [s]", g(ra.settling_time), g(rb.settling_time)});
  t.add_row({"max error after settling [deg]", g(ra.max_error_after_settling, kDeg), g(rb.max_error_after_settling, kDeg)});
  t.add_row({"RMS error after settling [deg]", g(ra.rms_error_after_settling, kDeg), g(rb.rms_error_after_settling, kDeg)});
  t.add_row({"max error, whole run [deg]", g(ra.max_error * kDeg), g(rb.max_error * kDeg)});
  t.add_row({"final error [deg]", g(ra.final_error * kDeg), g(rb.final_error * kDeg)});
  t.add_row({"unattainable periods", std::to_string(ra.unattainable_periods), std::to_string(rb.unattainable_periods)});
  for (std::size_t k = 0; k < ra.segments.size() && k < rb.segments.size(); ++k) {
    const auto& sa = ra.segments[k];
    const auto& sb = rb.segments[k];
    t.add_row({fmt::format("[{}] {}: fuel [g]", k, sa.label), g(sa.fuel * 1e3), g(sb.fuel * 1e3)});
    t.add_row({fmt::format("[{}] {}: settling [s]", k, sa.label), g(sa.settling_time), g(sb.settling_time)});
    const bool rate = sa.type == SegmentType::damp;
    const double unit = kDeg;  // rad -> deg, rad/s -> deg/s
    t.add_row({fmt::format("[{}] {}: max / RMS {} [deg{}]", k, sa.label, rate ? "rate" : "error", rate ? "/s" : ""),
               g(sa.max_value * unit) + " / " + g(sa.rms_value * unit),
               g(sb.max_value * unit) + " / " + g(sb.rms_value * unit)});
  }
  return t.render();
}

nlohmann::json comparison_to_json(const thrusters::ThrusterConfig& a, const SimulationResult& ra,
                                  const thrusters::ThrusterConfig& b, const SimulationResult& rb) {
  const auto one = [](const thrusters::ThrusterConfig& c, const SimulationResult& r) {
    return nlohmann::json{{"config", c.name},
                          {"thrusters", c.thrusters.size()},
                          {"fuel", r.fuel},
                          {"total_on_time", r.total_on_time},
                          {"pulses", r.pulses},
                          {"settling_time", opt(r.settling_time)},
                          {"max_error_after_settling", opt(r.max_error_after_settling)},
                          {"rms_error_after_settling", opt(r.rms_error_after_settling)},
                          {"max_error", r.max_error},
                          {"final_error", r.final_error}};
  };
  return {{"units", {{"fuel", "kg"}, {"time", "s"}, {"angle", "rad"}}}, {"runs", {one(a, ra), one(b, rb)}}};
}

nlohmann::json monte_carlo_to_json(const thrusters::ThrusterConfig& config, const Maneuver& maneuver,
                                   const MonteCarloResult& mc, const RunLabel& label) {
  nlohmann::json j;
  j["config"] = config.name;
  j["config_file"] = label.config_file;
  j["maneuver"] = maneuver.name;
  j["maneuver_file"] = label.maneuver_file;
  j["seed"] = mc.seed;
  j["cases_requested"] = mc.requested;
  j["cases_run"] = mc.cases.size();
  j["stopped"] = mc.stopped;
  j["sigmas"] = {{"inertia_relative", mc.sigmas.inertia},
                 {"com", mc.sigmas.com},
                 {"misalignment", mc.sigmas.misalignment},
                 {"thrust_relative", mc.sigmas.thrust}};
  j["units"] = {{"fuel", "kg"}, {"time", "s"}, {"angle", "rad"}};
  j["unsettled_cases"] = mc.unsettled;
  if (mc.diverged > 0) j["diverged_cases"] = mc.diverged;  // only then: other results keep their bytes
  j["fuel"] = distribution_json(mc.fuel);
  j["total_on_time"] = distribution_json(mc.total_on_time);
  j["pulses"] = distribution_json(mc.pulses);
  j["max_error_after_settling"] = distribution_json(mc.max_error);
  j["rms_error_after_settling"] = distribution_json(mc.rms_error);
  j["settling_time"] = distribution_json(mc.settling_time);
  j["final_error"] = distribution_json(mc.final_error);
  j["max_error"] = distribution_json(mc.max_error_run);
  j["p99"] = {{"fuel", mc.fuel.p99},
              {"max_error", mc.max_error_run.p99},
              {"max_error_after_settling", mc.max_error.p99},
              {"rms_error_after_settling", mc.rms_error.p99},
              {"settling_time", mc.settling_time.p99}};
  return j;
}

std::string monte_carlo_csv(const MonteCarloResult& mc) {
  std::string out =
      "case,seed,inertia_scale_x,inertia_scale_y,inertia_scale_z,com_offset_x,com_offset_y,com_offset_z,"
      "max_misalignment,fuel,total_on_time,pulses,settled,settling_time,max_error_after_settling,rms_error_after_settling,max_error,final_error\n";
  const auto o = [](const std::optional<double>& v) { return v ? fmt::format("{}", *v) : std::string(); };
  for (const auto& c : mc.cases)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", c.index, c.seed, c.inertia_scale.x(),
                       c.inertia_scale.y(), c.inertia_scale.z(), c.com_offset_B.x(), c.com_offset_B.y(),
                       c.com_offset_B.z(), c.max_misalignment, c.fuel, c.total_on_time, c.pulses, c.settled ? 1 : 0,
                       o(c.settling_time), o(c.max_error), o(c.rms_error), c.max_error_run, c.final_error);
  return out;
}

}  // namespace satlayout::attitude
