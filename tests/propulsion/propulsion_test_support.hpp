#pragma once
// Thruster configurations for the propulsion tests: a canted north pair
// built in code and the examples.

#include "satlayout/thrusters/thruster_config.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <cmath>
#include <string>

namespace satlayout::testing {

// Two 10 N thrusters (3.5 g/s, 3 ms) on the east and west walls of the 2 m
// cube at y = 0.5, z = 0, each canted by theta from the north (-Y) axis
// toward the other wall: a north burn at efficiency cos(theta), no torque
// about the centre.
inline thrusters::ThrusterConfig canted_north_pair(double theta) {
  thrusters::ThrusterConfig c;
  c.name = "canted-pair";
  for (const double side : {-1.0, 1.0}) {
    thrusters::Thruster t;
    t.name = side < 0 ? "W" : "E";
    t.position_B = Eigen::Vector3d(side, 0.5, 0);
    t.direction_B = Eigen::Vector3d(-side * std::sin(theta), -std::cos(theta), 0);
    t.max_thrust = 10;
    t.isp = 10 / 3.5e-3;
    t.min_on_time = 3e-3;
    c.thrusters.push_back(t);
  }
  thrusters::validate(c);
  return c;
}

inline thrusters::ThrusterConfig example_thrusters(const std::string& file) {
  return thrusters::read_thruster_config_file(std::string(SATLAYOUT_SOURCE_DIR) + "/examples/thrusters/" + file);
}

}  // namespace satlayout::testing
