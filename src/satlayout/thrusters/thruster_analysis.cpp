#include "satlayout/thrusters/thruster_analysis.hpp"

#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/capability.hpp"

namespace satlayout::thrusters {

Eigen::Vector3d axis_direction(int k) {
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  u[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
  return u;
}

double minimum_attitude_error(const Thruster& thruster, double arm, double period, double gain) {
  return thruster.max_thrust * arm * thruster.min_on_time / (period * gain);
}

Capability capability_of(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max) {
  Capability c;
  c.positive_spanning = positively_spans(A, f_max);
  c.ams_volume = ams_volume(A, f_max);
  for (int k = 0; k < 6; ++k) c.max_torque[static_cast<std::size_t>(k)] = max_torque_along(A, f_max, axis_direction(k));
  c.capability_radius = capability_radius(A, f_max);
  return c;
}

ComAnalysis analyze_about(const ThrusterConfig& config, const Eigen::Vector3d& com_B) {
  ComAnalysis r;
  r.com_B = com_B;
  r.torque_matrix = torque_matrix(config, com_B);
  r.force_matrix = force_matrix(config);
  const Eigen::VectorXd f_max = max_thrusts(config);
  r.capability = capability_of(r.torque_matrix, f_max);

  for (std::size_t i = 0; i < config.thrusters.size(); ++i) {
    const auto& t = config.thrusters[i];
    const double arm = r.torque_matrix.col(static_cast<Eigen::Index>(i)).norm();
    r.impulse_bit.push_back(t.max_thrust * t.min_on_time);
    r.torque_impulse_bit.push_back(t.max_thrust * arm * t.min_on_time);
    r.e_min.push_back(minimum_attitude_error(t, arm, config.control_period, config.gain));
    if (r.e_min.back() > r.e_min_worst || r.e_min_worst_thruster.empty()) {
      r.e_min_worst = r.e_min.back();
      r.e_min_worst_thruster = t.name;
    }
  }

  // Parasitic force at each maximum pure torque, allocated fuel-optimally. The
  // demand is pulled in by 1e-9 so round-off cannot put it outside the AMS.
  const auto lp = make_allocator(AllocationMethod::lp, r.torque_matrix, f_max);
  for (int k = 0; k < 6; ++k) {
    const double tmax = r.capability.max_torque[static_cast<std::size_t>(k)];
    if (!(tmax > 0)) continue;
    ParasiticForce p;
    p.axis = k;
    p.demand = tmax * (1 - 1e-9) * axis_direction(k);
    const AllocationResult a = lp->allocate(p.demand);
    p.thrust = a.thrust;
    p.force_B = r.force_matrix * p.thrust;
    r.parasitic.push_back(std::move(p));
  }

  for (std::size_t i = 0; i < config.thrusters.size(); ++i) {
    Eigen::VectorXd failed = f_max;
    failed[static_cast<Eigen::Index>(i)] = 0;
    r.single_failure.push_back({config.thrusters[i].name, capability_of(r.torque_matrix, failed)});
  }
  return r;
}

std::vector<ComAnalysis> analyze(const ThrusterConfig& config) {
  std::vector<ComAnalysis> out;
  for (const auto& c : config.com_B) out.push_back(analyze_about(config, c));
  return out;
}

}  // namespace satlayout::thrusters
