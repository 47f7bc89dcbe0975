#include "satlayout/report/thruster_report.hpp"

#include "satlayout/io/text_table.hpp"

#include <fmt/format.h>

namespace satlayout::thrusters {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

template <class V>
json list(const V& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(v.size()); ++i) a.push_back(v[i]);
  return a;
}

json rows(const Eigen::Matrix3Xd& m) {
  json a = json::array();
  for (int r = 0; r < 3; ++r) a.push_back(list(Eigen::VectorXd(m.row(r).transpose())));
  return a;
}

json axes(const std::array<double, 6>& v) {
  json o = json::object();
  for (std::size_t k = 0; k < 6; ++k) o[kAxisNames[k]] = v[k];
  return o;
}

json capability_json(const Capability& c) {
  return {{"positive_spanning", c.positive_spanning},
          {"ams_volume", c.ams_volume},
          {"max_torque", axes(c.max_torque)},
          {"capability_radius", c.capability_radius}};
}

const char* frame_text(const ThrusterConfig& c) {
  return c.frame_origin == FrameOrigin::body_centre
             ? "body frame B, origin at the body box's geometric centre (study T); +Z long axis"
             : "body frame B, origin at the centre of the launcher-interface cross-section (study L); +Z long axis";
}

json com_json(const ComAnalysis& a) {
  json j = capability_json(a.capability);
  j["com"] = vec(a.com_B);
  j["torque_matrix"] = rows(a.torque_matrix);
  j["force_matrix"] = rows(a.force_matrix);
  j["e_min"] = {{"per_thruster", a.e_min},
                {"worst", a.e_min_worst},
                {"worst_thruster", a.e_min_worst_thruster},
                {"formula", "F_max |a_i| t_min / (t_s K) (study T eq. 10/16)"}};
  j["minimum_impulse_bit"] = {{"per_thruster", a.impulse_bit}, {"torque_impulse", a.torque_impulse_bit}};
  json par = json::array();
  for (const auto& p : a.parasitic)
    par.push_back({{"axis", kAxisNames[static_cast<std::size_t>(p.axis)]},
                   {"demand", vec(p.demand)},
                   {"thrust", list(p.thrust)},
                   {"force", vec(p.force_B)},
                   {"force_norm", p.force_B.norm()}});
  j["parasitic_force"] = par;
  json sf = json::array();
  for (const auto& f : a.single_failure) {
    json e = capability_json(f.capability);
    e["failed"] = f.failed;
    sf.push_back(e);
  }
  j["single_failure"] = sf;
  j["single_failure_tolerant"] =
      std::all_of(a.single_failure.begin(), a.single_failure.end(),
                  [](const SingleFailure& f) { return f.capability.positive_spanning; });
  return j;
}

std::string num(double v) { return fmt::format("{:.6g}", v + 0.0); }  // + 0.0: no "-0"

}  // namespace

json analysis_to_json(const ThrusterConfig& config, const std::vector<ComAnalysis>& analyses) {
  json j = com_json(analyses.front());
  j["name"] = config.name;
  j["source"] = config.source;
  j["frame"] = frame_text(config);
  j["units"] = "SI: m, N, N*m, N*s, kg, s, rad; torques about the CoM in body axes";
  j["body_size"] = vec(config.body_size);
  j["control_period"] = config.control_period;
  j["gain"] = config.gain;
  json th = json::array();
  for (const auto& t : config.thrusters)
    th.push_back({{"name", t.name},
                  {"position", vec(t.position_B)},
                  {"direction", vec(t.direction_B)},
                  {"max_thrust", t.max_thrust},
                  {"isp", t.isp},
                  {"mass_flow", t.mass_flow()},
                  {"min_on_time", t.min_on_time}});
  j["thrusters"] = th;
  json per = json::array();
  for (const auto& a : analyses) per.push_back(com_json(a));
  j["per_com"] = per;
  return j;
}

std::string analysis_table(const ThrusterConfig& config, const std::vector<ComAnalysis>& analyses) {
  std::string out = fmt::format("thruster configuration {} ({} thrusters); {}\n", config.name, config.thrusters.size(),
                                frame_text(config));
  for (const auto& a : analyses) {
    out += fmt::format("\nCoM [{}, {}, {}] m\n", num(a.com_B.x()), num(a.com_B.y()), num(a.com_B.z()));
    TextTable t({"thruster", "a_x [N*m/N]", "a_y", "a_z", "F_max [N]", "MIB [N*s]", "torque bit [N*m*s]", "e_min [rad]"});
    for (std::size_t i = 0; i < config.thrusters.size(); ++i) {
      const auto c = a.torque_matrix.col(static_cast<Eigen::Index>(i));
      t.add_row({config.thrusters[i].name, num(c.x()), num(c.y()), num(c.z()), num(config.thrusters[i].max_thrust),
                 num(a.impulse_bit[i]), num(a.torque_impulse_bit[i]), num(a.e_min[i])});
    }
    out += t.render();
    const auto& c = a.capability;
    out += fmt::format("e_min worst {} rad ({}); positive spanning: {}; AMS volume {} (N*m)^3; capability radius {} N*m\n",
                       num(a.e_min_worst), a.e_min_worst_thruster, c.positive_spanning ? "yes" : "no",
                       num(c.ams_volume), num(c.capability_radius));
    TextTable m({"axis", "max pure torque [N*m]", "parasitic force [N]"});
    for (std::size_t k = 0; k < 6; ++k) {
      std::string f = "-";
      for (const auto& p : a.parasitic)
        if (p.axis == static_cast<int>(k)) f = num(p.force_B.norm());
      m.add_row({kAxisNames[k], num(c.max_torque[k]), f});
    }
    out += m.render();
    TextTable s({"failed", "positive spanning", "capability radius [N*m]", "AMS volume [(N*m)^3]"});
    for (const auto& f : a.single_failure)
      s.add_row({f.failed, f.capability.positive_spanning ? "yes" : "no", num(f.capability.capability_radius),
                 num(f.capability.ams_volume)});
    out += s.render();
  }
  return out;
}

json allocation_to_json(const ThrusterConfig& config, AllocationMethod method, const Eigen::Vector3d& com_B,
                        const Eigen::Vector3d& demand, MinOnTimePolicy policy, const FiredDemand& result) {
  json names = json::array(), off = json::array();
  for (std::size_t i = 0; i < config.thrusters.size(); ++i) {
    names.push_back(config.thrusters[i].name);
    if (result.switched_off >> i & 1u) off.push_back(config.thrusters[i].name);
  }
  const auto& cmd = result.commanded;
  const auto& fired = result.fired;
  return {{"name", config.name},
          {"method", enum_name(method)},
          {"com", vec(com_B)},
          {"demand", vec(demand)},
          {"thrusters", names},
          {"thrust", list(cmd.thrust)},
          {"thrust_sum", cmd.thrust.sum()},
          {"status", enum_name(cmd.status)},
          {"min_on_time_policy", enum_name(policy)},
          {"reallocations", result.reallocations},
          {"switched_off", off},
          {"commanded_on_time", list(fired.commanded_on_time)},
          {"fired_on_time", list(fired.on_time)},
          {"commanded_total_on_time", fired.commanded_on_time.sum()},
          {"fired_total_on_time", fired.total_on_time},
          {"commanded_achieved", vec(cmd.achieved)},
          {"fired_achieved", vec(fired.achieved)},
          {"commanded_error", cmd.error},
          {"fired_error", result.fired_error},
          {"pulses", fired.pulses},
          {"fuel", fired.fuel},
          {"control_period", config.control_period},
          {"units", "SI: N, N*m (body axes, about the CoM), s, kg"}};
}

}  // namespace satlayout::thrusters
