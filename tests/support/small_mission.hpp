#pragma once
// A small mission for the design tests: study L's bus with a short
// annealing budget, 8 thrusters optimised briefly (judged on the fired
// pulses, re-allocated without those below t_min, as examples/geo-comsat.yaml),
// one manoeuvre.
#include <string>

#include "run_command.hpp"

namespace satlayout::testing {

inline std::string small_mission_text(const std::string& name, int bus_iterations, int generations,
                                      const std::string& maneuver_file, const std::string& pointing = "0.2 deg") {
  return "name: " + name + "\nseed: 2\n"
         "bus: " + source_path("examples/layout/geo-comsat.yaml") + "\n"
         "budget: {bus_runs: 1, bus_iterations: " + std::to_string(bus_iterations) + "}\n"
         "com_points: 3\n"
         "thrusters:\n"
         "  name: small-8\n"
         "  control: {period: 0.2 s, gain: 600}\n"
         "  plume_half_angle: 15 deg\n"
         "  thruster_defaults: {max_thrust: 10 N, mass_flow: 3.5 g/s, min_on_time: 3 ms}\n"
         "  design:\n"
         "    thrusters: 8\n"
         "    faces: ['+x', '-x', '+z', '-z']\n"
         "    edge_margin: 0.1 m\n"
         "    max_exhaust_angle: 60 deg\n"
         "    demands: {axes_and_diagonals: 2 N*m}\n"
         "    objective: fuel\n"
         "    min_on_time: reallocate\n"
         "    constraints: {demand_tolerance: 1e-6 N*m, positive_spanning: true}\n"
         "    optimizer: {algorithm: de, population: 12, generations: " + std::to_string(generations) + "}\n"
         "maneuvers:\n"
         "  - " + source_path("examples/maneuvers/" + maneuver_file) + "\n"
         "requirements: {pointing_after_settling: " + pointing + "}\n";
}

}  // namespace satlayout::testing
