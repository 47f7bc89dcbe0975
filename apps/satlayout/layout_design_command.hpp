#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "command_support.hpp"

namespace satlayout::cli {

struct LayoutDesignOptions {
  std::string spec_file;
  std::optional<std::uint64_t> seed;  // overrides detail_layout.optimizer.seed
  std::optional<int> runs;            // overrides detail_layout.optimizer.runs
  std::string out_dir = ".";
  bool quiet = false;
};

// Exit status: 0 an exactly feasible design, 3 none (no admissible
// assignment or no feasible detail layout after the retries), 2 bad input.
int run_layout_design(const LayoutDesignOptions& options);

}  // namespace satlayout::cli
