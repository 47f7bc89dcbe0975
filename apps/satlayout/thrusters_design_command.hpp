#pragma once
// `satlayout thrusters optimize | study | compare` (issue 8): thruster
// configuration design. Contract in docs/thruster-design.md.

#include <cstdint>
#include <optional>
#include <string>

#include "command_support.hpp"

namespace satlayout::cli {

struct ThrustersOptimizeOptions {
  std::string design_file;
  std::string algorithm;               // empty: the design file's
  std::optional<std::uint64_t> seed;   // empty: the design file's
  std::optional<int> threads, population, generations;
  bool polish = false;                 // also polish when the file does not ask for it
  std::string out_dir = ".";
  bool quiet = false;
};

struct ThrustersStudyOptions {
  std::string design_file;
  std::string counts = "4,6,8,12";
  std::string algorithms = "de,ga";
  int runs = 10;
  std::optional<int> threads, population, generations;
  std::optional<std::uint64_t> seed;
  std::string out_dir = ".";
  bool quiet = false;
};

struct ThrustersCompareOptions {
  std::string first, second;  // thruster files
  std::string demands;        // design file whose demands, CoMs, allocation and firing are used
  std::string out_dir = ".";
};

// Exit 0, or 3 when no design met every constraint (the most violated one is named).
int run_thrusters_optimize(const ThrustersOptimizeOptions& options);
int run_thrusters_study(const ThrustersStudyOptions& options);
int run_thrusters_compare(const ThrustersCompareOptions& options);

}  // namespace satlayout::cli
