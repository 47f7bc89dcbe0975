#pragma once
// Study T's satellite with the reference thruster set, and manoeuvres built in code.
#include "satlayout/attitude/maneuver.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <string>

namespace satlayout::attitude_testing {

inline thrusters::ThrusterConfig study_t_reference() {
  return thrusters::read_thruster_config_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/reference-6.yaml");
}

// Free motion for `duration` from the given rates, RK4 steps of `step`.
inline attitude::Maneuver free_motion(const Eigen::Vector3d& rates, double duration, double step) {
  attitude::Maneuver m;
  m.name = "free";
  m.initial_rates_B = rates;
  m.controller.enabled = false;
  m.integration_step = step;
  m.segments.push_back({attitude::SegmentType::coast, duration, std::nullopt, "coast"});
  return m;
}

// A slew to `angle` about body X with PD gains from ω_n, ζ.
inline attitude::Maneuver slew_about_x(double angle, double wn, double zeta, double duration) {
  attitude::Maneuver m;
  m.name = "slew";
  m.controller.natural_frequency = wn;
  m.controller.damping_ratio = zeta;
  m.controller.min_on_time_policy = thrusters::MinOnTimePolicy::carry;
  m.segments.push_back(
      {attitude::SegmentType::slew, duration, axis_angle(Eigen::Vector3d::UnitX(), angle), "slew"});
  return m;
}

}  // namespace satlayout::attitude_testing
