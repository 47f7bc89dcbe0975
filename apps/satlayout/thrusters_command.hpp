#pragma once
#include <string>
#include <vector>

#include "command_support.hpp"

namespace satlayout::cli {

struct ThrustersAnalyzeOptions {
  std::string config_file;
  std::string out;              // empty: stdout
  std::string format = "json";  // json | table
  std::vector<std::string> svgs;  // --svg, once per CoM: picture k about CoM k (nominal first)
};

struct ThrustersAllocateOptions {
  std::string config_file;
  std::string torque;                  // "TX,TY,TZ" [N*m]
  std::string method = "redistributed";  // pinv | redistributed | lp
  std::string lp_solver = "fast";      // fast | clp
  std::string policy = "drop";         // drop | round_up | carry
  int com_index = 0;                   // which CoM of the file (0 = nominal)
  std::string out;
};

int run_thrusters_analyze(const ThrustersAnalyzeOptions& options);
int run_thrusters_allocate(const ThrustersAllocateOptions& options);

}  // namespace satlayout::cli
