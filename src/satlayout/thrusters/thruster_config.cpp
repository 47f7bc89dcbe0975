#include "satlayout/thrusters/thruster_config.hpp"

#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

namespace satlayout::thrusters {

namespace {

void validate_thrusters(const ThrusterConfig& c, Violations& v) {
  const std::size_t n = c.thrusters.size();
  if (n == 0 || n > static_cast<std::size_t>(kMaxThrusters))
    v.add("thrusters", std::to_string(n) + " thrusters",
          fmt::format("must be a non-empty list of at most {} thrusters", kMaxThrusters));
  std::set<std::string> names;
  const Eigen::Vector3d half = 0.5 * c.body_size;
  for (std::size_t i = 0; i < n; ++i) {
    const Thruster& t = c.thrusters[i];
    const std::string at = fmt::format("thrusters[{}]", i);
    if (t.name.empty()) v.add(at + ".name", "''", "must not be empty");
    if (!names.insert(t.name).second) v.add(at + ".name", t.name, "duplicate thruster name");
    const bool finite_position = v.require_finite(at + ".position", t.position_B);
    if (v.require_finite(at + ".direction", t.direction_B) && !(std::abs(t.direction_B.norm() - 1) <= 1e-9))
      v.add(at + ".direction", value_text(t.direction_B), "must be a unit vector");
    v.require_positive(at + ".max_thrust", t.max_thrust, "N");
    v.require_positive(at + ".isp", t.isp, "N*s/kg");
    v.require_non_negative(at + ".min_on_time", t.min_on_time, "s");
    const Eigen::Vector3d rel = (t.position_B - c.body_center_B).cwiseAbs();
    if (finite_position && (rel - half).maxCoeff() > kBoxTolerance)
      v.add(at + ".position", value_text(t.position_B),
            fmt::format("the thruster lies outside the {} x {} x {} m body box by more than {} m", c.body_size.x(),
                        c.body_size.y(), c.body_size.z(), kBoxTolerance));
  }
}

void validate_appendages(const ThrusterConfig& c, Violations& v) {
  std::set<std::string> appendage_names;
  for (std::size_t i = 0; i < c.appendages.size(); ++i) {
    const Appendage& a = c.appendages[i];
    const std::string at = fmt::format("appendages[{}]", i);
    if (!appendage_names.insert(a.name).second) v.add(at + ".name", a.name, "duplicate appendage name");
    v.require_finite(at + ".center", a.center_B);
    const bool u_ok = v.require_finite(at + ".half_edge_u", a.half_edge_u_B);
    const bool v_ok = v.require_finite(at + ".half_edge_v", a.half_edge_v_B);
    const bool u_nonzero = a.half_edge_u_B.norm() > 0;
    const bool v_nonzero = a.half_edge_v_B.norm() > 0;
    if (!u_nonzero) v.add(at + ".half_edge_u", value_text(a.half_edge_u_B), "must not be a zero-length vector");
    if (!v_nonzero) v.add(at + ".half_edge_v", value_text(a.half_edge_v_B), "must not be a zero-length vector");
    if (u_ok && v_ok && u_nonzero && v_nonzero &&
        !(a.half_edge_u_B.cross(a.half_edge_v_B).norm() > 1e-9 * a.half_edge_u_B.norm() * a.half_edge_v_B.norm()))
      v.add(at + ".half_edge_v", value_text(a.half_edge_v_B), "the two half edges must not be parallel");
  }
}

void validate_body_and_control(const ThrusterConfig& c, Violations& v) {
  const bool finite_body = v.require_finite("body.size", c.body_size);
  if (finite_body && !(c.body_size.minCoeff() > 0))
    v.add("body.size", value_text(c.body_size), "every edge of the body box must be positive (m)");
  if (c.com_B.empty()) v.add("com", "[]", "must be a point [x, y, z] or a non-empty list of points");
  for (std::size_t k = 0; k < c.com_B.size(); ++k) {
    const std::string key = c.com_B.size() == 1 ? std::string("com") : fmt::format("com[{}]", k);
    if (!v.require_finite(key, c.com_B[k])) continue;
    if (const auto rule = com_rule_violation(c, c.com_B[k])) v.add(key, value_text(c.com_B[k]), *rule);
  }
  if (!(c.plume_half_angle >= 0 && c.plume_half_angle < 0.5 * std::numbers::pi))
    v.add("plume_half_angle", value_text(c.plume_half_angle) + " rad", "must be in [0, 90) deg");
  if (v.require_positive("control.period", c.control_period, "s") && !(c.control_period >= kMinControlPeriod))
    v.add("control.period", value_text(c.control_period) + " s",
          fmt::format("must be at least {} s: no thruster control loop runs faster than 1 kHz", kMinControlPeriod));
  if (v.require_positive("control.gain", c.gain, "N*m/rad") && !(c.gain >= kMinGain && c.gain <= kMaxGain))
    v.add("control.gain", value_text(c.gain) + " N*m/rad", fmt::format("must lie in [{:g}, {:g}] N*m/rad", kMinGain, kMaxGain));
}

}  // namespace

void validate_shared_blocks(const ThrusterConfig& c, Violations& v) {
  validate_body_and_control(c, v);
  validate_appendages(c, v);
}

void validate(const ThrusterConfig& c) {
  Violations v;
  validate_body_and_control(c, v);  // in the file's order: the blocks, the thrusters, the appendages
  validate_thrusters(c, v);
  validate_appendages(c, v);
  v.throw_if_any();
}

double distance_outside_body(const ThrusterConfig& config, const Eigen::Vector3d& point_B) {
  const Eigen::Vector3d outside =
      ((point_B - config.body_center_B).cwiseAbs() - 0.5 * config.body_size).cwiseMax(0.0);
  return outside.norm();
}

std::optional<std::string> com_rule_violation(const ThrusterConfig& config, const Eigen::Vector3d& com_B) {
  const double d = distance_outside_body(config, com_B);
  if (d <= kMaxComOutsideBody) return std::nullopt;
  return fmt::format("the CoM lies {:.6g} m outside the {} x {} x {} m body box (at most {} m is accepted)", d,
                     config.body_size.x(), config.body_size.y(), config.body_size.z(), kMaxComOutsideBody);
}

Eigen::Matrix3Xd torque_matrix(const ThrusterConfig& config, const Eigen::Vector3d& com_B) {
  Eigen::Matrix3Xd A(3, static_cast<Eigen::Index>(config.thrusters.size()));
  for (std::size_t i = 0; i < config.thrusters.size(); ++i) {
    const auto& t = config.thrusters[i];
    A.col(static_cast<Eigen::Index>(i)) = (t.position_B - com_B).cross(t.direction_B);
  }
  return A;
}

Eigen::Matrix3Xd force_matrix(const ThrusterConfig& config) {
  Eigen::Matrix3Xd D(3, static_cast<Eigen::Index>(config.thrusters.size()));
  for (std::size_t i = 0; i < config.thrusters.size(); ++i)
    D.col(static_cast<Eigen::Index>(i)) = config.thrusters[i].direction_B;
  return D;
}

Eigen::VectorXd max_thrusts(const ThrusterConfig& config) {
  Eigen::VectorXd f(static_cast<Eigen::Index>(config.thrusters.size()));
  for (std::size_t i = 0; i < config.thrusters.size(); ++i) f[static_cast<Eigen::Index>(i)] = config.thrusters[i].max_thrust;
  return f;
}

}  // namespace satlayout::thrusters
