#include "satlayout/report/layout_result_check.hpp"

#include "satlayout/io/spec_locate.hpp"
#include "satlayout/report/layout_result_json.hpp"
#include "satlayout/report/mass_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

namespace satlayout::layout {
namespace {

bool same_number(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

// Compares two JSON values, numbers within the tolerance; appends what differs.
void compare(const std::string& path, const nlohmann::json& stored, const nlohmann::json& truth,
             std::vector<std::string>& out) {
  if (truth.is_number() && stored.is_number()) {
    if (!same_number(stored.get<double>(), truth.get<double>()))
      out.push_back(fmt::format("{}: the file says {}, the check finds {}", path, stored.dump(), truth.dump()));
    return;
  }
  if (truth.is_object() && stored.is_object()) {
    for (auto it = truth.begin(); it != truth.end(); ++it) {
      if (!stored.contains(it.key())) {
        out.push_back(fmt::format("{}.{}: missing from the file", path, it.key()));
        continue;
      }
      compare(path + "." + it.key(), stored[it.key()], it.value(), out);
    }
    return;
  }
  if (truth.is_array() && stored.is_array() && truth.size() == stored.size()) {
    for (std::size_t k = 0; k < truth.size(); ++k) compare(fmt::format("{}[{}]", path, k), stored[k], truth[k], out);
    return;
  }
  if (stored != truth)
    out.push_back(fmt::format("{}: the file says {}, the check finds {}", path, stored.dump(), truth.dump()));
}

}  // namespace

void check_result_claim_types(const nlohmann::json& file, const SpecNode& root) {
  if (!file.contains("format")) root.fail(fmt::format("missing key 'format' (a layout result has format: {})", kLayoutResultFormat));
  if (!file["format"].is_string() || file["format"] != kLayoutResultFormat)
    root.at("format").fail(fmt::format("must be {}", kLayoutResultFormat));
  auto require = [&](const char* key, bool ok, const char* type) {
    if (!ok) locate(root, key).fail(fmt::format("must be {}", type));
  };
  if (file.contains("feasible")) require("feasible", file["feasible"].is_boolean(), "true or false (a JSON boolean)");
  if (file.contains("interrupted"))
    require("interrupted", file["interrupted"].is_boolean(), "true or false (a JSON boolean)");
  if (file.contains("objective")) require("objective", file["objective"].is_number(), "a number [kg*m^2]");
  if (file.contains("mass_properties"))
    require("mass_properties", file["mass_properties"].is_object(), "a map (as `satlayout massprops` writes it)");
  if (file.contains("constraints")) {
    require("constraints", file["constraints"].is_array(), "a list of {name, value, limit, sense, unit, margin, satisfied}");
    for (std::size_t k = 0; k < file["constraints"].size(); ++k) {
      const auto& c = file["constraints"][k];
      const std::string at = fmt::format("constraints[{}]", k);
      if (!c.is_object() || !c.contains("name") || !c["name"].is_string())
        locate(root, at).fail("must be a map with a string `name`");
      if (c.contains("satisfied") && !c["satisfied"].is_boolean())
        locate(root, at + ".satisfied").fail("must be true or false (a JSON boolean)");
      for (const char* key : {"value", "limit", "margin"})
        if (c.contains(key) && !c[key].is_number()) locate(root, at + "." + key).fail("must be a number");
    }
  }
}

std::vector<std::string> result_disagreements(const nlohmann::json& file, const VerificationReport& report) {
  std::vector<std::string> out;
  if (file.contains("feasible") && file["feasible"].get<bool>() != report.feasible)
    out.push_back(fmt::format("the file says feasible = {}, the check finds {}", file["feasible"].get<bool>(),
                              report.feasible));
  if (file.contains("objective") && !same_number(file["objective"].get<double>(), report.objective))
    out.push_back(fmt::format("the file says objective = {}, the check finds {} kg*m^2",
                              file["objective"].get<double>(), report.objective));
  if (file.contains("mass_properties")) {
    // The quantities that are defined for every layout; principal axes (and
    // the angles to them) are not compared: with equal principal moments they
    // are arbitrary, and the constraints compare the angles that matter.
    const auto truth = to_json(report.mass_properties);
    for (const char* key : {"mass", "com", "inertia", "moments", "products", "principal_moments"}) {
      if (!file["mass_properties"].contains(key))
        out.push_back(fmt::format("mass_properties.{}: missing from the file", key));
      else
        compare(std::string("mass_properties.") + key, file["mass_properties"][key], truth[key], out);
    }
  }
  if (file.contains("constraints")) {
    std::map<std::string, const ConstraintCheck*> truth;
    for (const auto& c : report.constraints) truth[c.name] = &c;
    std::map<std::string, int> seen;
    for (const auto& stored : file["constraints"]) {
      const std::string name = stored["name"].get<std::string>();
      const auto it = truth.find(name);
      if (it == truth.end()) {
        out.push_back(fmt::format("constraint '{}': in the file, but the check has no such constraint", name));
        continue;
      }
      if (++seen[name] > 1) out.push_back(fmt::format("constraint '{}': listed more than once", name));
      compare("constraint '" + name + "'", stored, constraint_json(*it->second), out);
    }
    for (const auto& c : report.constraints)
      if (!seen.count(c.name)) out.push_back(fmt::format("constraint '{}': missing from the file", c.name));
  }
  return out;
}

}  // namespace satlayout::layout
