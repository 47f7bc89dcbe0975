#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "command_support.hpp"

namespace satlayout::cli {

struct LayoutOptimizeOptions {
  std::string spec_file;
  std::optional<std::uint64_t> seed;  // overrides optimizer.seed
  std::optional<int> runs;            // overrides optimizer.runs
  std::optional<double> time_limit;   // overrides optimizer.time_limit [s]
  std::optional<long long> max_evaluations;  // overrides optimizer.max_evaluations
  std::optional<int> stall_window;    // overrides optimizer.stall_window
  std::optional<double> stall_tolerance;     // overrides optimizer.stall_tolerance
  int threads = 0;                    // worker threads (0: all); results do not depend on it
  std::string out_dir = ".";
  bool circles = false;               // draw the finite circles in the SVG plans
  bool quiet = false;
};

struct LayoutCheckOptions {
  std::string result_file;
  bool quiet = false;  // only the verdict line
};

// Exit status: 0 the (best) layout is exactly feasible, 3 it is not, 130
// interrupted (core/interrupt.hpp; the finished runs are written).
int run_layout_optimize(const LayoutOptimizeOptions& options);
int run_layout_check(const LayoutCheckOptions& options);

}  // namespace satlayout::cli
