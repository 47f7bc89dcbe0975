#include "satlayout/report/layout_result_check.hpp"

#include "satlayout/bus/bus_conditions.hpp"
#include "satlayout/bus/bus_layout.hpp"
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/io/spec_locate.hpp"
#include "satlayout/report/bus_result_json.hpp"
#include "satlayout/report/layout_result_json.hpp"
#include "satlayout/report/mass_json.hpp"

#include <fmt/format.h>

#include <cmath>
#include <initializer_list>
#include <map>
#include <optional>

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

// `stored` against `truth`, key by key of truth, under `path`; a missing
// key is a disagreement.
void compare_keys(const std::string& path, const nlohmann::json& stored, const nlohmann::json& truth,
                  std::initializer_list<const char*> keys, std::vector<std::string>& out) {
  for (const char* key : keys) {
    if (!truth.contains(key)) continue;
    if (!stored.is_object() || !stored.contains(key))
      out.push_back(fmt::format("{}.{}: missing from the file", path, key));
    else
      compare(path + "." + key, stored[key], truth[key], out);
  }
}

// The floors of the stored primary layout (0-based, per floor unit, in the
// order of the input's floor units) and the admission factor γ of each
// floor; nullopt (with a line in `out`) when the counts do not match the input.
struct StoredAssignment {
  bus::Assignment assignment;
  std::vector<double> gamma;
};
std::optional<StoredAssignment> stored_assignment(const nlohmann::json& primary, const SpecNode& root,
                                                  const bus::BusSpec& spec, const bus::BusConfiguration& config,
                                                  std::vector<std::string>& out) {
  const std::size_t units = bus::floor_unit_indices(spec).size(), floors = config.floors.size();
  const auto& u = primary.is_object() && primary.contains("units") ? primary["units"] : nlohmann::json();
  const auto& f = primary.is_object() && primary.contains("floors") ? primary["floors"] : nlohmann::json();
  if (!u.is_array() || u.size() != units || !f.is_array() || f.size() != floors) {
    out.push_back(fmt::format("design.primary_layout: the file lists {} units on {} floors, the input has {} floor "
                              "units on {} floors",
                              u.is_array() ? u.size() : 0, f.is_array() ? f.size() : 0, units, floors));
    return std::nullopt;
  }
  StoredAssignment s;
  for (std::size_t i = 0; i < units; ++i) {
    const auto& floor = u[i].is_object() && u[i].contains("floor") ? u[i]["floor"] : nlohmann::json();
    if (!floor.is_number_integer() || floor.get<long long>() < 1 || floor.get<long long>() > static_cast<long long>(floors))
      locate(root, fmt::format("design.primary_layout.units[{}].floor", i))
          .fail(fmt::format("must be a floor number 1..{}", floors));
    s.assignment.floor_of.push_back(static_cast<int>(floor.get<long long>() - 1));
  }
  for (std::size_t j = 0; j < floors; ++j) {
    const auto& g = f[j].is_object() && f[j].contains("gamma") ? f[j]["gamma"] : nlohmann::json();
    if (!g.is_number() || !(g.get<double>() > 0 && g.get<double>() <= 1))
      locate(root, fmt::format("design.primary_layout.floors[{}].gamma", j)).fail("must be a number in (0, 1]");
    s.gamma.push_back(g.get<double>());
  }
  return s;
}

// The layout section against the layout the input and the stored floors imply.
void compare_layout(const nlohmann::json& file, const LayoutSpec& implied, const Pose& pose,
                    std::vector<std::string>& out) {
  if (pose.size() != 3 * implied.components.size()) {
    out.push_back(fmt::format("components: the file has {} components, the design input {} floor units",
                              pose.size() / 3, implied.components.size()));
    return;
  }
  const nlohmann::json truth = layout_problem_json(implied, pose);
  for (const char* key : {"domains", "components", "fixed_parts", "requirements", "objective_terms"})
    if (truth.contains(key) || file.contains(key)) {
      if (!file.contains(key))
        out.push_back(fmt::format("{}: missing from the file", key));
      else if (!truth.contains(key))
        out.push_back(fmt::format("{}: in the file, but the design input implies none", key));
      else
        compare(key, file[key], truth[key], out);
    }
}

}  // namespace

std::vector<std::string> design_disagreements(const nlohmann::json& file, const SpecNode& root, const Pose& pose) {
  std::vector<std::string> out;
  if (!file.contains("design")) return out;
  const nlohmann::json& d = file["design"];
  if (!d.is_object()) locate(root, "design").fail("must be a map (as `layout design` writes it)");
  if (!d.contains("format") || d["format"] != bus::kBusDesignFormat)
    locate(root, "design.format").fail(fmt::format("must be {} (a design section that carries its input)", bus::kBusDesignFormat));
  const auto input = d.contains("input") ? bus::input_text(d["input"]) : std::nullopt;
  if (!input)
    locate(root, "design.input")
        .fail("must be the bus design file's text, a list of its lines: the section's claims are recomputed from it");
  const bus::BusSpec spec = bus::read_bus_spec_text(*input, root.file() + " (design.input)");
  const bus::BusConfiguration config = bus::design_configuration(spec);
  compare_keys("design", d, {{"configuration", bus::configuration_json(config)}, {"mass_budget", bus::mass_budget_json(config.budget)}},
               {"configuration", "mass_budget"}, out);
  const auto stored = stored_assignment(d.contains("primary_layout") ? d["primary_layout"] : nlohmann::json(), root,
                                        spec, config, out);
  if (!stored) return out;
  const bus::AssignmentProblem problem = bus::assignment_problem(spec, config, stored->gamma);
  const LayoutSpec implied = bus::detail_layout_spec(spec, config, stored->assignment);
  compare_keys("design.primary_layout", d["primary_layout"], bus::assignment_json(problem, stored->assignment),
               {"com_z", "units", "floors"}, out);
  compare_layout(file, implied, pose, out);
  if (pose.size() != 3 * implied.components.size()) return out;
  const bus::Conditions k = bus::evaluate_conditions(spec, config, implied, pose);
  compare_keys("design", d, {{"modal_estimate", bus::modal_estimate_json(k)}, {"conditions", bus::conditions_json(k, spec.reference == bus::ReferenceStudy::study_l)}},
               {"modal_estimate", "conditions"}, out);
  return out;
}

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
