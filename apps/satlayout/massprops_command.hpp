#pragma once
#include <string>

namespace satlayout::cli {

struct MasspropsOptions {
  std::string parts_file;
  std::string out;              // empty: stdout
  std::string format = "json";  // json | table
};

int run_massprops(const MasspropsOptions& options);

}  // namespace satlayout::cli
