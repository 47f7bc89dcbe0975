#pragma once
// Mass properties of a list of parts: what `satlayout massprops` computes.
//
//   api::MassPropertiesRequest req = api::read_massprops_request("examples/parts/geo-bus.yaml");
//   const api::MassPropertiesResult r = api::run_mass_properties(req);
//   r.mass_properties.mass;              // [kg]
//   std::string text = api::massprops_json_text(r);   // the command's JSON output

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/mass/mass_properties.hpp"
#include "satlayout/mass/part.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace satlayout::api {

struct MassPropertiesRequest {
  std::vector<Part> parts;  //!< at least one; positive total mass
  std::string source;       //!< where the parts come from (written as "source"); may be empty
  // Throws InputError naming the field, value and rule (core/validation).
  void validate() const;
};

// The parts of a parts file (mass/parts_reader; errors name file, line and key).
MassPropertiesRequest read_massprops_request(const std::string& parts_file);

struct MassPropertiesResult {
  MassProperties mass_properties;  //!< mass [kg], CoM [m], inertia about the CoM [kg*m^2], body axes
  std::size_t part_count = 0;
  std::string source;
};

MassPropertiesResult run_mass_properties(const MassPropertiesRequest& request, const RunHooks& hooks = {});

// The command's outputs (`--format json` and `--format table`); both refuse a
// non-finite number (io/json_output).
nlohmann::json massprops_json(const MassPropertiesResult& result);
std::string massprops_json_text(const MassPropertiesResult& result);
std::string massprops_table_text(const MassPropertiesResult& result);

}  // namespace satlayout::api
