#include "schema_command.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/design/input_kinds.hpp"
#include "satlayout/io/atomic_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <vector>

namespace satlayout::cli {

int run_schema(const SchemaOptions& options) {
  const auto kinds = design::input_kinds();
  if (options.list) {
    std::string text;
    for (const auto& k : kinds) text += fmt::format("{:<16} {} (read by: {})\n", k.name, k.title, k.read_by);
    write_output(options.out, text);
    return 0;
  }
  const design::InputKind* kind = design::find_input_kind(options.kind);
  if (!kind) {
    std::vector<std::string_view> names;
    for (const auto& k : kinds) names.push_back(k.name);
    throw UsageError(fmt::format("schema {}: no such input kind (one of: {}; see --list)",
                                 options.kind.empty() ? "(none)" : options.kind, fmt::join(names, ", ")));
  }
  write_output(options.out, design::input_kind_schema(*kind));
  return 0;
}

}  // namespace satlayout::cli
