#include "massprops_command.hpp"

#include "satlayout/io/atomic_file.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/report/mass_json.hpp"
#include "satlayout/mass/parts_reader.hpp"
#include "satlayout/mass/mass_properties.hpp"

namespace satlayout::cli {

int run_massprops(const MasspropsOptions& options) {
  const auto parts = read_parts_file(options.parts_file);
  const MassProperties mp = compute_mass_properties(parts);
  nlohmann::json j = to_json(mp);
  j["source"] = options.parts_file;
  j["part_count"] = parts.size();
  // The table shows the same numbers: the guard runs for both formats.
  require_finite_json(j, "the mass properties");
  const std::string text = options.format == "table" ? mass_properties_table(mp) : j.dump(2) + "\n";
  write_output(options.out, text);
  return 0;
}

}  // namespace satlayout::cli
