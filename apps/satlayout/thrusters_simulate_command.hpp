#pragma once
#include <cstdint>
#include <string>

#include "command_support.hpp"

namespace satlayout::cli {

struct ThrustersSimulateOptions {
  std::string config_file;
  std::string maneuver_file;
  std::string out_dir = ".";
  std::string compare_file;  // second configuration on the same manoeuvre; empty: none
  int monte_carlo = 0;       // cases; 0: none
  std::uint64_t seed = 1;
  int threads = 0;           // Monte Carlo threads; 0: all cores
  bool quiet = false;
};

int run_thrusters_simulate(const ThrustersSimulateOptions& options);

}  // namespace satlayout::cli
