#include "satlayout/design/stage_data.hpp"

#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <set>

namespace satlayout::design {
namespace {

void require_finite_all(const std::string& field, std::initializer_list<double> values) {
  for (double v : values) require_finite(field, v);
}

void validate_point(const std::string& field, const CoMPoint& p) {
  require_positive(field + ".mass", p.mass, "kg");
  if (!(p.fill >= 0 && p.fill <= 1)) invalid_field(field + ".fill", value_text(p.fill), "must lie in [0, 1]");
  if (p.arrays != "stowed" && p.arrays != "deployed")
    invalid_field(field + ".arrays", p.arrays, "must be stowed or deployed");
  for (int r = 0; r < 3; ++r) {
    require_finite(field + ".com", p.com[static_cast<std::size_t>(r)]);
    for (double v : p.inertia[static_cast<std::size_t>(r)]) require_finite(field + ".inertia", v);
  }
}

}  // namespace

void BusStageData::validate() const {
  require_at_least("floors", floors, 1);
  require_at_least("runs", runs, 1);
  if (feasible_runs < 0 || feasible_runs > runs)
    invalid_field("feasible_runs", std::to_string(feasible_runs), fmt::format("must lie in [0, runs = {}]", runs));
  for (double s : size) require_positive("size", s, "m");
  require_finite_all("bus figures", {wet_mass, capacity, margin, required_margin, lateral_hz, lateral_min_hz, axial_hz,
                                     axial_min_hz});
  require_at_least("plans", static_cast<long long>(plans.size()), 1);
  for (const auto& s : stability) require_finite_all("stability." + s.name, {s.value, s.limit});
  // Launch, then at least two orbit points (com_points >= 2), end of life last.
  require_at_least("path", static_cast<long long>(path.size()), 3);
  if (path.front().label != "launch") invalid_field("path[0].label", path.front().label, "must be launch");
  if (path.back().label != "end of life") invalid_field(fmt::format("path[{}].label", path.size() - 1), path.back().label, "must be end of life");
  for (std::size_t k = 0; k < path.size(); ++k) validate_point(fmt::format("path[{}]", k), path[k]);
}

void ThrusterStageData::validate() const {
  require_at_least("thrusters", thrusters, 1);
  require_at_least("generations", generations, 0);
  require_at_least("population", population, 1);
  require_at_least("evaluations", evaluations, 0);
  require_positive("max_demand", max_demand, "N*m");
  require_finite_all("thruster figures", {objective, total_on_time, e_min});
  require_at_least("constraints", static_cast<long long>(constraints.size()), 1);
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    const auto& c = constraints[k];
    if (c.relation != "<=" && c.relation != ">=" && c.relation != ">")
      invalid_field(fmt::format("constraints[{}].relation", k), c.relation, "must be <=, >= or >");
    require_finite_all(fmt::format("constraints[{}]", k), {c.value, c.limit});
  }
}

void AnalyzeStageData::validate() const {
  if (ends.size() != 2) invalid_field("ends", std::to_string(ends.size()), "must hold the two ends (launch, end of life)");
  for (std::size_t k = 0; k < ends.size(); ++k) {
    require_non_negative(fmt::format("ends[{}].capability_radius", k), ends[k].capability_radius, "N*m");
    for (double v : ends[k].com) require_finite(fmt::format("ends[{}].com", k), v);
  }
}

void SimulateStageData::validate() const {
  require_at_least("runs", static_cast<long long>(runs.size()), 1);
  std::set<std::string> names;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto& r = runs[k];
    const std::string field = fmt::format("runs[{}]", k);
    if (!names.insert(r.name).second) invalid_field(field + ".name", r.name, "must be unique");
    require_non_negative(field + ".fuel", r.fuel, "kg");
    require_non_negative(field + ".max_error", r.max_error, "rad");
    require_at_least(field + ".pulses", r.pulses, 0);
    if (r.max_error_after_settling) require_non_negative(field + ".max_error_after_settling", *r.max_error_after_settling, "rad");
    require_finite_all(field, {r.total_on_time, r.final_error});
  }
}

}  // namespace satlayout::design
