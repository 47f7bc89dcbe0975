#include "satlayout/thrusters/thruster_config.hpp"

#include <fmt/format.h>

namespace satlayout::thrusters {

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
