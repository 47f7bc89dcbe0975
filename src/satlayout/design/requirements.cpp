#include "satlayout/design/requirements.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace satlayout::design {

Requirement requirement(std::string stage, std::string name, double value, std::string relation, double limit,
                        std::string unit) {
  Requirement r{std::move(stage), std::move(name), value, limit, 0, relation, std::move(unit), false};
  r.margin = relation == ">=" || relation == ">" ? value - limit : limit - value;
  r.satisfied = relation == ">" || relation == "<" ? r.margin > 0 : r.margin >= 0;
  return r;
}

std::vector<Requirement> collect_requirements(const BusStageData& b, const ThrusterStageData& t,
                                              const AnalyzeStageData& a, const SimulateStageData& s, double pointing) {
  std::vector<Requirement> q;
  q.push_back(requirement("bus", "launch mass margin", b.margin, ">=", b.required_margin, "-"));
  q.push_back(requirement("bus", "first lateral frequency (launch)", b.lateral_hz, ">", b.lateral_min_hz, "Hz"));
  q.push_back(requirement("bus", "first axial frequency (launch)", b.axial_hz, ">", b.axial_min_hz, "Hz"));
  q.push_back(requirement("bus", "exactly feasible detail-layout runs", b.feasible_runs, ">=", 1, "runs"));
  for (const auto& g : b.stability)
    q.push_back(requirement("bus", fmt::format("stability {} (end of life)", g.name), g.value, "<=", g.limit, "kg*m^2"));
  for (const auto& c : t.constraints) {
    std::string name = c.name;
    if (c.com >= 0 && static_cast<std::size_t>(c.com) < b.path.size())
      name += fmt::format(" (CoM {}: {})", c.com, b.path[static_cast<std::size_t>(c.com)].label);
    q.push_back(requirement("thrusters", name, c.value, c.relation, c.limit, c.unit));
    q.back().commanded = c.commanded_value;
  }
  for (const auto& e : a.ends) {
    q.push_back(requirement("analyze", "positive spanning (" + e.label + ")", e.positive_spanning ? 1 : 0, ">=", 1,
                            "1 = yes"));
    q.push_back(requirement("analyze", "capability radius >= largest demand (" + e.label + ")", e.capability_radius,
                            ">=", t.max_demand, "N*m"));
  }
  for (const auto& r : s.runs) {
    // A run that never settles fails: infinite error against the budget.
    const double value = r.max_error_after_settling.value_or(std::numeric_limits<double>::infinity());
    q.push_back(requirement("simulate", "max pointing error after settling, " + r.name, value, "<=", pointing, "rad"));
  }
  return q;
}

nlohmann::json requirements_json(const std::vector<Requirement>& requirements) {
  nlohmann::json req = nlohmann::json::array();
  for (const auto& r : requirements) {
    req.push_back({{"stage", r.stage},
                   {"name", r.name},
                   {"value", std::isfinite(r.value) ? nlohmann::json(r.value) : nlohmann::json("never settled")},
                   {"relation", r.relation},
                   {"limit", r.limit},
                   {"margin", std::isfinite(r.margin) ? nlohmann::json(r.margin) : nlohmann::json()},
                   {"unit", r.unit},
                   {"verdict", r.satisfied ? "pass" : "fail"}});
    if (r.commanded) req.back()["commanded_value"] = *r.commanded;
  }
  return req;
}

}  // namespace satlayout::design
