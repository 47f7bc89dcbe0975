#include "satlayout/io/json_output.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace satlayout {
namespace {

std::optional<std::string> find_non_finite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float()) {
    if (!std::isfinite(j.get<double>())) return path.empty() ? std::string("(top level)") : path;
    return std::nullopt;
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (auto hit = find_non_finite(it.value(), path.empty() ? it.key() : path + "." + it.key())) return hit;
  } else if (j.is_array()) {
    for (std::size_t k = 0; k < j.size(); ++k)
      if (auto hit = find_non_finite(j[k], fmt::format("{}[{}]", path, k))) return hit;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> first_non_finite_field(const nlohmann::json& j) { return find_non_finite(j, ""); }

void require_finite_json(const nlohmann::json& j, const std::string& what) {
  if (const auto field = first_non_finite_field(j))
    throw std::logic_error(
        fmt::format("refusing to write {}: the field '{}' is not a finite number (a bug: please report the input)",
                    what, *field));
}

std::string dump_checked_json(const nlohmann::json& j, const std::string& what) {
  require_finite_json(j, what);
  return j.dump(2) + "\n";
}

}  // namespace satlayout
