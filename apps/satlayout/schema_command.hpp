#pragma once
#include <string>

namespace satlayout::cli {

struct SchemaOptions {
  std::string kind;  // empty with list
  std::string out;   // empty: stdout
  bool list = false;
};

// `satlayout schema KIND [--out FILE]`: the JSON Schema of an input kind;
// `satlayout schema --list`: the kinds.
int run_schema(const SchemaOptions& options);

}  // namespace satlayout::cli
