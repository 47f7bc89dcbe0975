#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "command_support.hpp"

namespace satlayout::cli {

struct DesignOptions {
  std::string mission_file;
  std::optional<std::uint64_t> seed;  // overrides the mission's seed
  std::string out_dir = "out/design";
  bool quiet = false;
};

// The whole design pipeline on one mission file (docs/design-pipeline.md).
// Exit status: 0 every requirement met, 3 one or more not met (the report
// shows which), 2 bad input (the message names the stage and the file).
int run_design(const DesignOptions& options);

}  // namespace satlayout::cli
