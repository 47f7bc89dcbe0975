#include "satlayout/api/massprops.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/mass/parts_reader.hpp"
#include "satlayout/report/mass_json.hpp"

namespace satlayout::api {

void MassPropertiesRequest::validate() const {
  Violations v;
  if (v.require_at_least("parts", static_cast<long long>(parts.size()), 1)) {
    double mass = 0;
    for (const auto& p : parts) mass += p.mass;
    if (!(mass > 0)) v.add("parts", value_text(mass) + " kg in total", "the total mass must be positive");
  }
  v.throw_if_any();
}

MassPropertiesRequest read_massprops_request(const std::string& parts_file) {
  return {read_parts_file(parts_file), parts_file};
}

MassPropertiesResult run_mass_properties(const MassPropertiesRequest& request, const RunHooks&) {
  request.validate();
  return {compute_mass_properties(request.parts), request.parts.size(), request.source};
}

nlohmann::json massprops_json(const MassPropertiesResult& result) {
  nlohmann::json j = to_json(result.mass_properties);
  j["source"] = result.source;
  j["part_count"] = result.part_count;
  return j;
}

std::string massprops_json_text(const MassPropertiesResult& result) {
  return dump_checked_json(massprops_json(result), "the mass properties");
}

std::string massprops_table_text(const MassPropertiesResult& result) {
  // The table shows the same numbers: the guard runs for both formats.
  require_finite_json(massprops_json(result), "the mass properties");
  return mass_properties_table(result.mass_properties);
}

}  // namespace satlayout::api
