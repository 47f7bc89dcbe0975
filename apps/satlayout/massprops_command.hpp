#pragma once
#include <string>

#include "command_support.hpp"

namespace satlayout::cli {

struct MasspropsOptions {
  std::string parts_file;
  std::string out;              // empty: stdout
  std::string format = "json";  // json | table
};

int run_massprops(const MasspropsOptions& options);

}  // namespace satlayout::cli
