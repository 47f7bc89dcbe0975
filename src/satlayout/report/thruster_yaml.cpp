#include "satlayout/report/thruster_yaml.hpp"

#include <fmt/format.h>

namespace satlayout {
namespace {

std::string vec(const Eigen::Vector3d& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

// YAML double-quoted scalar.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string thruster_config_yaml(const thrusters::ThrusterConfig& c, const std::vector<std::string>& header) {
  std::string y;
  for (const auto& line : header) y += "# " + line + "\n";
  y += fmt::format("name: {}\n", quoted(c.name));
  if (!c.source.empty()) y += fmt::format("source: {}\n", quoted(c.source));
  y += "body:\n";
  y += fmt::format("  size: {}  # m\n", vec(c.body_size));
  y += fmt::format("  frame_origin: {}\n",
                   c.frame_origin == thrusters::FrameOrigin::body_centre ? "body_centre" : "interface_centre");
  y += "com:  # m\n";
  for (const auto& p : c.com_B) y += fmt::format("  - {}\n", vec(p));
  y += "control:\n";
  y += fmt::format("  period: {}  # s\n", c.control_period);
  y += fmt::format("  gain: {}  # N*m/rad\n", c.gain);
  y += fmt::format("plume_half_angle: {}  # rad\n", c.plume_half_angle);
  y += "thrusters:  # position m, direction unit (force on the body), max_thrust N, isp N*s/kg, min_on_time s\n";
  for (const auto& t : c.thrusters)
    y += fmt::format("  - {{name: {}, position: {}, direction: {}, max_thrust: {}, isp: {}, min_on_time: {}}}\n",
                     quoted(t.name), vec(t.position_B), vec(t.direction_B), t.max_thrust, t.isp, t.min_on_time);
  if (!c.appendages.empty()) {
    y += "appendages:  # m\n";
    for (const auto& a : c.appendages)
      y += fmt::format("  - {{name: {}, center: {}, half_edge_u: {}, half_edge_v: {}}}\n", quoted(a.name),
                       vec(a.center_B), vec(a.half_edge_u_B), vec(a.half_edge_v_B));
  }
  return y;
}

}  // namespace satlayout
