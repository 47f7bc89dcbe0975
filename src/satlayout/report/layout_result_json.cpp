#include "satlayout/report/layout_result_json.hpp"

#include "satlayout/report/mass_json.hpp"

#include <cmath>
#include <numbers>

namespace satlayout::layout {
namespace {

nlohmann::json vec2(const Eigen::Vector2d& v) { return nlohmann::json::array({v.x(), v.y()}); }

double degrees(double rad) {
  double d = std::remainder(rad, 2 * std::numbers::pi) * 180.0 / std::numbers::pi;
  if (d <= -180.0) d += 360.0;
  return d;
}

nlohmann::json nan_to_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

nlohmann::json footprint_json(const Footprint& f) {
  if (const auto* c = std::get_if<Circle>(&f)) return {{"shape", "circle"}, {"radius", c->radius}, {"center", vec2(c->center)}};
  const auto& r = std::get<Rect>(f);
  return {{"shape", "rectangle"},
          {"size", vec2(2 * r.half_size)},
          {"center", vec2(r.center)},
          {"rotation_deg", r.angle * 180.0 / std::numbers::pi}};
}

nlohmann::json constraint_json(const ConstraintCheck& c) {
  return {{"name", c.name},   {"value", c.value},         {"limit", c.limit},
          {"sense", c.at_most ? "<=" : ">="}, {"unit", c.unit}, {"margin", c.margin()},
          {"satisfied", c.satisfied}};
}

namespace {

nlohmann::json domains_json(const LayoutSpec& spec) {
  auto domains = nlohmann::json::array();
  for (const auto& d : spec.domains) {
    auto keep = nlohmann::json::array();
    for (const auto& k : d.keep_outs) keep.push_back(footprint_json(k));
    domains.push_back({{"face", d.face},
                       {"z", d.z_B},
                       {"side", d.normal_sign > 0 ? "above" : "below"},
                       {"outline", footprint_json(d.outline)},
                       {"keep_outs", keep}});
  }
  return domains;
}

nlohmann::json components_json(const LayoutSpec& spec, const Pose& q) {
  auto comps = nlohmann::json::array();
  for (std::size_t i = 0; i < spec.components.size(); ++i) {
    const auto& c = spec.components[i];
    nlohmann::json cj;
    cj["name"] = c.name;
    if (c.shape == ComponentShape::box) {
      cj["shape"] = "box";
      cj["size"] = to_json(c.size);
    } else {
      cj["shape"] = "cylinder";
      cj["radius"] = c.radius;
      cj["height"] = c.height;
    }
    cj["mass"] = c.mass;
    cj["face"] = spec.domains[c.domain].face;
    cj["position"] = {q[3 * i], q[3 * i + 1], component_z(spec, i)};
    cj["rotation_deg"] = degrees(q[3 * i + 2]);
    cj["rotation"] = enum_name(c.rotation);
    cj["fixed"] = c.position_fixed;
    comps.push_back(cj);
  }
  return comps;
}

// The constraint definitions in the input form (`constraints:`).
nlohmann::json requirements_json(const LayoutSpec& spec) {
  nlohmann::json req = nlohmann::json::object();
  if (spec.com.enabled) req["com"] = {{"expected", vec2(spec.com.expected)}, {"tolerance", vec2(spec.com.tolerance)}};
  auto pairs = [&](const std::vector<PairRule>& rules) {
    auto a = nlohmann::json::array();
    for (const auto& r : rules)
      a.push_back({{"a", spec.components[r.a].name}, {"b", spec.components[r.b].name}, {"distance", r.distance}});
    return a;
  };
  if (!spec.near.empty()) req["near"] = pairs(spec.near);
  if (!spec.far.empty()) req["far"] = pairs(spec.far);
  if (!spec.near_wall.empty()) {
    auto a = nlohmann::json::array();
    for (const auto& r : spec.near_wall)
      a.push_back({{"part", spec.components[r.component].name}, {"wall", enum_name(r.wall)}, {"distance", r.distance}});
    req["near_wall"] = a;
  }
  if (spec.inertia_angle.enabled) req["inertia_angle"] = {{"max", spec.inertia_angle.max_rad}};
  if (spec.stability.region != StabilityRegion::none) {
    auto inc = nlohmann::json::array();
    for (std::size_t k = 0; k < 5; ++k)
      if (spec.stability.include[k]) inc.push_back("g" + std::to_string(7 + k));
    req["stability"] = {{"region", spec.stability.region == StabilityRegion::a ? "A" : "B"}, {"include", inc}};
  }
  return req;
}

nlohmann::json run_json(const LayoutRun& r) {
  auto chains = nlohmann::json::array();
  for (const auto& c : r.chains) chains.push_back({{"steps", c.steps}, {"final_penalty", c.penalty}, {"merit", c.merit}});
  return {{"seed", r.seed},
          {"feasible", r.report.feasible},
          {"objective", r.report.objective},
          {"annealing_steps", r.annealing_steps},
          {"dropped_candidates", r.dropped_candidates},
          {"refine_steps", r.refine_steps},
          {"given_up_steps", r.given_up_steps},
          {"swap_tries", r.swap_tries},
          {"swaps", r.swaps},
          {"double_swaps", r.double_swaps},
          {"given_up_swaps", r.given_up_swaps},
          {"repair_steps", r.repair_steps},
          {"widened_polishes", r.widened_polishes},
          {"stop", std::string(enum_name(r.stop_reason))},
          {"local_evaluations", r.local_evaluations},
          {"final_penalty", r.final_penalty},
          {"deepest_overlap", r.report.deepest_overlap},
          {"chains", chains},
          {"best_chain", r.best_chain}};
}

}  // namespace

nlohmann::json optimizer_json(const LayoutSpec& spec, const LayoutAlgorithmSettings& s) {
  return {{"seed", s.seed},
          {"runs", s.runs},
          {"circle_accuracy", spec.circle_accuracy},
          {"tolerance", spec.tolerance},
          {"penalty_start", s.penalty_start},
          {"penalty_growth", s.penalty_growth},
          {"penalty_max", s.penalty_max},
          {"iterations", s.iterations},
          {"patience", s.patience},
          {"local_evaluations", s.local_evaluations},
          {"anneal_violation_target", s.anneal_violation_target},
          {"anneal_penalty_span", s.anneal_penalty_span},
          {"polish_rounds", s.polish_rounds},
          {"polish_evaluation_factor", s.polish_evaluation_factor},
          {"polish_margin", s.polish_margin},
          {"polish_overlap", s.polish_overlap},
          {"time_limit", s.time_limit},
          {"max_evaluations", s.max_evaluations},
          {"stall_window", s.stall_window},
          {"stall_tolerance", s.stall_tolerance},
          {"refine_evaluations", s.refine_evaluations},
          {"refine_cooling", s.refine_cooling},
          {"refine_work", s.refine_work},
          {"swap_tries", s.swap_tries},
          {"swap_similar_area", s.swap_similar_area},
          {"swap_doubles", s.swap_doubles},
          {"reject_early", s.reject_early},
          {"dense_move_share", s.dense_move_share},
          {"similar_area", s.similar_area},
          {"screen_moves", s.screen_moves},
          {"repair_iterations", s.repair_iterations},
          {"repair_patience", s.repair_patience},
          {"repair_relocations", s.repair_relocations},
          {"refine_circles", s.refine_circles},
          {"candidates", s.candidates},
          {"chains", s.chains},
          {"local_solver", std::string(enum_name(s.local_solver))}};
}

nlohmann::json layout_problem_json(const LayoutSpec& spec, const Pose& q) {
  nlohmann::json j;
  if (!spec.description.empty()) j["description"] = spec.description;
  j["domains"] = domains_json(spec);
  j["components"] = components_json(spec, q);
  auto fixed = nlohmann::json::array();
  for (const auto& p : spec.fixed_parts) fixed.push_back(to_json(p));
  if (!fixed.empty()) j["fixed_parts"] = fixed;
  j["requirements"] = requirements_json(spec);
  j["objective_terms"] = {{"products", spec.objective.w_products}, {"moments", spec.objective.w_moments}};
  return j;
}

nlohmann::json layout_spec_json(const LayoutSpec& spec, const LayoutAlgorithmSettings& settings, const Pose& q) {
  nlohmann::json j = layout_problem_json(spec, q);
  j["optimizer"] = optimizer_json(spec, settings);
  return j;
}

nlohmann::json layout_result_json(const LayoutSpec& spec, const LayoutAlgorithmSettings& settings, const Pose& pose,
                                  const VerificationReport& report, const std::vector<LayoutRun>* runs,
                                  const RunStatistics* stats) {
  nlohmann::json j;
  j["format"] = kLayoutResultFormat;
  j["source"] = spec.source;
  j["units"] = {{"length", "m"}, {"mass", "kg"}, {"inertia", "kg*m^2"}, {"angle", "rad (rotation_deg: deg)"},
                {"time", "s"}};
  j["objective"] = report.objective;
  j["feasible"] = report.feasible;
  auto cons = nlohmann::json::array();
  for (const auto& c : report.constraints) cons.push_back(constraint_json(c));
  j["constraints"] = cons;
  j["mass_properties"] = to_json(report.mass_properties);
  j.update(layout_spec_json(spec, settings, pose));
  if (runs) {
    auto a = nlohmann::json::array();
    for (const auto& r : *runs) a.push_back(run_json(r));
    j["runs"] = a;
  }
  if (stats)
    j["statistics"] = {{"runs", stats->runs},
                       {"feasible_runs", stats->feasible},
                       {"success_rate", stats->success_rate},
                       {"best_objective", nan_to_null(stats->best_objective)},
                       {"median_objective", nan_to_null(stats->median_objective)},
                       {"best_run_seed", runs ? nlohmann::json((*runs)[stats->best_run].seed) : nlohmann::json(nullptr)}};
  return j;
}

}  // namespace satlayout::layout
