#include "massprops_command.hpp"

#include "satlayout/api/massprops.hpp"
#include "satlayout/io/atomic_file.hpp"

namespace satlayout::cli {

int run_massprops(const MasspropsOptions& options) {
  const auto result = api::run_mass_properties(api::read_massprops_request(options.parts_file));
  write_output(options.out,
               options.format == "table" ? api::massprops_table_text(result) : api::massprops_json_text(result));
  return kExitOk;
}

}  // namespace satlayout::cli
