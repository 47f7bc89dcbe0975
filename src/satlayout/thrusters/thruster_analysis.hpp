#pragma once
// Analysis of a thruster configuration about each of its CoMs (SPEC §2.3,
// §2.4): precision (e_min, minimum impulse bits), capability (positive
// spanning, AMS volume, maximum pure torques, capability radius), the
// parasitic force while producing the maximum pure torques, and the
// capability again with each single thruster failed (F_max = 0).

#include "satlayout/thrusters/thruster_config.hpp"

#include <array>
#include <string>
#include <vector>

namespace satlayout::thrusters {

// Order of the six body-axis directions everywhere: +x, -x, +y, -y, +z, -z.
inline constexpr std::array<const char*, 6> kAxisNames{"+x", "-x", "+y", "-y", "+z", "-z"};
Eigen::Vector3d axis_direction(int k);  //!< unit vector of kAxisNames[k]

struct Capability {
  bool positive_spanning = false;
  double ams_volume = 0;                  //!< [(N*m)^3]
  std::array<double, 6> max_torque{};     //!< [N*m] along kAxisNames
  double capability_radius = 0;           //!< [N*m]
};

struct ParasiticForce {
  int axis = 0;                                         //!< index into kAxisNames
  Eigen::Vector3d demand = Eigen::Vector3d::Zero();     //!< [N*m] the maximum pure torque along the axis
  Eigen::VectorXd thrust;                               //!< [N] fuel-optimal allocation of it
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();    //!< [N] D F
};

struct SingleFailure {
  std::string failed;  //!< thruster name
  Capability capability;
};

struct ComAnalysis {
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();  //!< [m]
  Eigen::Matrix3Xd torque_matrix;                    //!< A [N*m/N]
  Eigen::Matrix3Xd force_matrix;                     //!< D [-]
  Capability capability;
  std::vector<double> e_min;           //!< [rad] F_max |a_i| t_min / (t_s K) per thruster
  double e_min_worst = 0;              //!< [rad]
  std::string e_min_worst_thruster;
  std::vector<double> impulse_bit;         //!< [N*s] F_max t_min
  std::vector<double> torque_impulse_bit;  //!< [N*m*s] F_max |a_i| t_min
  std::vector<ParasiticForce> parasitic;   //!< one per axis with a non-zero maximum torque
  std::vector<SingleFailure> single_failure;
};

// Study T's eq. 10/16 for one thruster: e_min = F_max |a_i| t_min / (t_s K),
// arm = |a_i| [m], period t_s [s], gain K [N*m/rad]. [rad]
double minimum_attitude_error(const Thruster& thruster, double arm, double period, double gain);

Capability capability_of(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max);
ComAnalysis analyze_about(const ThrusterConfig& config, const Eigen::Vector3d& com_B);
// One entry per CoM in config.com_B, nominal first.
std::vector<ComAnalysis> analyze(const ThrusterConfig& config);

}  // namespace satlayout::thrusters
