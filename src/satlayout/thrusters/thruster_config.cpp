#include "satlayout/thrusters/thruster_config.hpp"

namespace satlayout::thrusters {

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
