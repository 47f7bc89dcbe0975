#include "satlayout/optimize/bus_design.hpp"

#include "satlayout/optimize/bus_assignment.hpp"

#include <algorithm>
#include <chrono>
#include <set>

namespace satlayout::bus {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Floors (0-based) whose units take part in a violated constraint of the run;
// when the violation names no unit (none in practice: CoM box), the fullest floor.
std::set<int> failed_floors(const layout::LayoutSpec& ls, const layout::LayoutRun& run, const AssignmentProblem& p,
                            const Assignment& a) {
  std::set<int> floors;
  for (const auto& c : run.report.constraints)
    if (!c.satisfied)
      for (const std::size_t i : c.components) floors.insert(static_cast<int>(ls.components[i].domain));
  if (floors.empty()) {
    const auto s = p.used_area(a.floor_of);
    std::size_t fullest = 0;
    for (std::size_t j = 1; j < s.size(); ++j)
      if (s[j] / p.floors[j].area > s[fullest] / p.floors[fullest].area) fullest = j;
    floors.insert(static_cast<int>(fullest));
  }
  return floors;
}

}  // namespace

Assignment solve_assignment(const BusSpec& spec, const AssignmentProblem& problem, std::uint64_t seed,
                            bool other_method) {
  const bool pso = (spec.primary.method == AssignmentMethod::pso) != other_method;
  if (!pso) return solve_assignment_milp(problem);
  PsoSettings s;
  s.generations = spec.primary.pso_generations;
  s.population = spec.primary.pso_population;
  s.seed = seed;
  return solve_assignment_pso(problem, s);
}

BusDesign design_bus(const BusSpec& spec, const BusDesignOptions& options) {
  if (options.runs < 1) throw std::invalid_argument("design_bus: at least one run");
  BusDesign d;
  d.config = design_configuration(spec);
  const double gamma_max = spec.primary.gamma0 + 0.2;
  std::vector<double> gamma(d.config.floors.size(), gamma_max);
  for (int attempt = 0; attempt <= spec.primary.retries; ++attempt) {
    DesignAttempt at;
    at.gamma = gamma;
    const AssignmentProblem problem = assignment_problem(spec, d.config, gamma);
    auto t0 = std::chrono::steady_clock::now();
    try {
      at.assignment = solve_assignment(spec, problem, options.seed);
    } catch (const InfeasibleDesign& e) {
      if (attempt == 0) throw;
      // The tightened γ admits no assignment: keep the previous attempt.
      d.stop_reason = std::string("tightened gamma leaves no admissible assignment: ") + e.what();
      d.attempts.back().tightened.clear();
      break;
    }
    d.primary_seconds += seconds_since(t0);

    d.layout = detail_layout_spec(spec, d.config, at.assignment);
    layout::OptimizerSettings settings = spec.settings;
    settings.seed = options.seed;
    settings.runs = options.runs;
    const layout::LayoutProblem lp(d.layout);
    d.layout_settings = layout::resolve(settings, lp);
    d.runs.clear();
    t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < options.runs; ++k) {
      layout::RunProgress progress;
      if (options.progress)
        progress = [&, k, attempt](int step, double merit) { return options.progress(attempt, k, step, merit); };
      d.runs.push_back(layout::optimize_layout_run(lp, d.layout_settings, options.seed + static_cast<std::uint64_t>(k), progress));
    }
    d.detail_seconds += seconds_since(t0);
    d.statistics = layout::run_statistics(d.runs);
    at.feasible_runs = d.statistics.feasible;
    d.assignment = at.assignment;
    d.feasible = d.best().report.feasible;
    if (d.feasible || attempt == spec.primary.retries) {
      d.stop_reason = d.feasible ? "exactly feasible" : "retries exhausted";
      d.attempts.push_back(at);
      break;
    }
    bool changed = false;
    for (const int j : failed_floors(d.layout, d.best(), problem, at.assignment)) {
      const double g = std::max(spec.primary.gamma0, gamma[static_cast<std::size_t>(j)] - spec.primary.gamma_step);
      if (g < gamma[static_cast<std::size_t>(j)] - 1e-12) {
        gamma[static_cast<std::size_t>(j)] = g;
        at.tightened.push_back(j + 1);
        changed = true;
      }
    }
    d.attempts.push_back(at);
    if (!changed) {  // every failing floor already at γ0
      d.stop_reason = "every failing floor is at gamma0";
      break;
    }
  }
  // The other method on the final γ, for the comparison in the report.
  // The design is the last attempt's (its γ, assignment, layout and runs).
  d.problem = assignment_problem(spec, d.config, d.attempts.back().gamma);
  auto t0 = std::chrono::steady_clock::now();
  try {
    d.alternative = solve_assignment(spec, d.problem, options.seed, true);
  } catch (const InfeasibleDesign& e) {
    d.alternative.method = e.what();
  }
  d.alternative_seconds = seconds_since(t0);
  d.conditions = evaluate_conditions(spec, d.config, d.layout, d.best().pose);
  return d;
}

}  // namespace satlayout::bus
