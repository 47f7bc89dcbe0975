#include "satlayout/report/thruster_design_report.hpp"

#include <fmt/format.h>

#include <cmath>

namespace satlayout {
namespace {

using nlohmann::json;
namespace td = thruster_design;

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

// JSON has no infinity: an unbounded limit is written as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json constraint_json(const td::ConstraintCheck& c) {
  return json{{"name", c.name},        {"com", c.com < 0 ? json(nullptr) : json(c.com)},
              {"relation", c.relation}, {"value", number(c.value)},
              {"limit", number(c.limit)}, {"margin", number(c.margin)},
              {"unit", c.unit},         {"satisfied", c.satisfied}};
}

json thrusters_json(const thrusters::ThrusterConfig& c) {
  json a = json::array();
  for (const auto& t : c.thrusters)
    a.push_back({{"name", t.name}, {"position", vec(t.position_B)}, {"direction", vec(t.direction_B)}});
  return a;
}

json terms_json(const td::DesignEvaluation& e) {
  return {{"error", e.error},
          {"e_min", e.e_min},
          {"total_on_time", e.total_on_time},
          {"fuel", e.fuel},
          {"study_fitness", e.study_fitness}};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.empty() ? NAN : v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

json design_evaluation_json(const td::DesignSpec& spec, const thrusters::ThrusterConfig& config,
                            const td::DesignEvaluation& e) {
  json j;
  j["objective"] = std::string(enum_name(spec.objective));
  j["objective_value"] = e.objectives;
  j["feasible"] = e.feasible;
  j["terms"] = terms_json(e);
  j["com_aggregate"] = std::string(enum_name(spec.com_aggregate));
  json per = json::array();
  for (const auto& t : e.per_com) {
    per.push_back({{"com", vec(t.com_B)},
                   {"error", t.error},
                   {"error_max", t.error_max},
                   {"e_min", t.e_min},
                   {"total_on_time", t.total_on_time},
                   {"fuel", t.fuel},
                   {"study_fitness", t.study_fitness},
                   {"positive_spanning", t.positive_spanning},
                   {"failures_breaking_spanning", t.failures_breaking_spanning},
                   {"demand_error", t.demand_error},
                   {"on_time", t.on_time}});
  }
  j["per_com"] = per;
  json cs = json::array();
  for (const auto& c : e.constraints) cs.push_back(constraint_json(c));
  j["constraints"] = cs;
  j["most_violated"] = e.most_violated < 0 ? json(nullptr) : constraint_json(e.constraints[static_cast<std::size_t>(e.most_violated)]);
  j["thrusters"] = thrusters_json(config);
  return j;
}

json optimization_result_json(const td::DesignSpec& spec, const td::ThrusterDesignProblem& problem,
                              const optimize::ThrusterOptimization& run, const thrusters::ThrusterConfig& best_config,
                              const thrusters::ThrusterConfig* reference_config, const td::DesignEvaluation* reference) {
  json j;
  j["design_file"] = spec.file;
  j["name"] = spec.base.name;
  j["units"] = "SI: m, N, N*m, s, kg, rad";
  j["objective"] = std::string(enum_name(spec.objective));
  if (spec.objective == td::Objective::study)
    j["study_weights"] = {{"k1", spec.weights.k1}, {"k2", spec.weights.k2}, {"k3", spec.weights.k3}};
  j["algorithm"] = run.algorithm;
  j["seed"] = run.seed;
  j["population"] = run.population;
  j["generations"] = run.generations;
  // An interrupted run (SIGINT/SIGTERM) reports the best of the generations it completed.
  j["interrupted"] = run.interrupted;
  j["generations_completed"] = run.generations_completed;
  j["evaluations"] = run.evaluations;
  j["polish"] = {{"done", run.polished}, {"evaluations", run.polish_evaluations}, {"gain", run.polish_gain}};
  j["design_space"] = {{"thrusters", spec.count},
                       {"symmetry", std::string(enum_name(spec.symmetry))},
                       {"edge_margin", spec.edge_margin},
                       {"max_exhaust_angle", spec.max_exhaust_angle},
                       {"dimension", problem.encoding().dimension()}};
  json demands = json::array();
  for (const auto& d : spec.demands) demands.push_back(vec(d));
  j["demands"] = demands;
  json seeds = json::array();
  for (const auto& s : problem.seeds()) seeds.push_back({{"file", s.file}, {"exact", s.exact}});
  j["seeds"] = seeds;
  j["best"] = design_evaluation_json(spec, best_config, run.best);
  j["decision_vector"] = run.best_x;
  if (reference && reference_config) {
    j["reference"] = design_evaluation_json(spec, *reference_config, *reference);
    j["reference"]["file"] = spec.reference_file;
    j["on_time_saving_vs_reference"] =
        reference->total_on_time > 0 ? 1 - run.best.total_on_time / reference->total_on_time : 0.0;
  }
  json h = {{"generation", json::array()}, {"best", json::array()}, {"median", json::array()}, {"evaluations", json::array()}};
  for (const auto& r : run.history) {
    h["generation"].push_back(r.generation);
    h["best"].push_back(r.best);
    h["median"].push_back(r.median);
    h["evaluations"].push_back(r.evaluations);
  }
  j["history"] = h;
  return j;
}

json pareto_front_json(const optimize::ThrusterOptimization& run, const td::DesignEvaluation* reference) {
  json pts = json::array();
  for (const auto& p : run.front)
    pts.push_back({{"total_on_time", p.total_on_time}, {"e_min", p.e_min}, {"feasible", p.feasible}, {"x", p.x}});
  json j{{"objectives", {"total_on_time [s]", "e_min [rad]"}}, {"front", pts}};
  if (reference) j["reference"] = {{"total_on_time", reference->total_on_time}, {"e_min", reference->e_min},
                                   {"feasible", reference->feasible}};
  return j;
}

std::string pareto_front_csv(const optimize::ThrusterOptimization& run) {
  std::string s = "total_on_time_s,e_min_rad,feasible\n";
  for (const auto& p : run.front) s += fmt::format("{},{},{}\n", p.total_on_time, p.e_min, p.feasible ? 1 : 0);
  return s;
}

json study_json(const td::DesignSpec& spec, const optimize::StudyOptions& options,
                const std::vector<optimize::StudyCell>& cells) {
  json j;
  j["design_file"] = spec.file;
  j["objective"] = std::string(enum_name(spec.objective));
  j["counts"] = options.counts;
  j["algorithms"] = options.algorithms;
  j["runs"] = options.runs;
  j["population"] = spec.optimizer.population;
  j["generations"] = spec.optimizer.generations;
  j["seed"] = spec.optimizer.seed;
  json rows = json::array();
  for (const auto& c : cells) {
    const auto& b = c.runs[c.best_run];
    std::vector<double> e, t;
    int feasible = 0;
    for (const auto& r : c.runs) {
      e.push_back(r.e_min);
      t.push_back(r.total_on_time);
      feasible += r.feasible ? 1 : 0;
    }
    json runs = json::array();
    for (const auto& r : c.runs)
      runs.push_back({{"seed", r.seed}, {"fitness", r.fitness}, {"e_min", r.e_min}, {"total_on_time", r.total_on_time},
                      {"fuel", r.fuel}, {"feasible", r.feasible}, {"evaluations", r.evaluations}});
    rows.push_back({{"count", c.count},
                    {"algorithm", c.algorithm},
                    {"best", c.best},
                    {"median", c.median},
                    {"worst", c.worst},
                    {"feasible_runs", feasible},
                    {"best_run", {{"seed", b.seed}, {"e_min", b.e_min}, {"total_on_time", b.total_on_time}, {"fuel", b.fuel}}},
                    {"median_e_min", median(e)},
                    {"median_total_on_time", median(t)},
                    {"runs", runs}});
  }
  j["cells"] = rows;
  return j;
}

std::string study_markdown(const td::DesignSpec& spec, const optimize::StudyOptions& options,
                           const std::vector<optimize::StudyCell>& cells) {
  std::string s = fmt::format("# Thruster design study: {}\n\n", spec.base.name);
  s += fmt::format("Objective `{}`, {} runs per cell (seeds {}..{}), population {}, {} generations; "
                   "CPU times are in timing.json.\n\n",
                   enum_name(spec.objective), options.runs, spec.optimizer.seed,
                   spec.optimizer.seed + static_cast<std::uint64_t>(options.runs) - 1, spec.optimizer.population,
                   spec.optimizer.generations);
  s += "| thrusters | algorithm | best | median | worst | feasible runs | e_min of best [rad] | on-time of best [s] | fuel of best [kg] |\n";
  s += "|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& c : cells) {
    const auto& b = c.runs[c.best_run];
    int feasible = 0;
    for (const auto& r : c.runs) feasible += r.feasible ? 1 : 0;
    s += fmt::format("| {} | {} | {:.4f} | {:.4f} | {:.4f} | {}/{} | {:.3e} | {:.4f} | {:.3e} |\n", c.count, c.algorithm,
                     c.best, c.median, c.worst, feasible, c.runs.size(), b.e_min, b.total_on_time, b.fuel);
  }
  return s;
}

json on_time_comparison_json(const td::DesignSpec& spec, const OnTimeComparison& c) {
  json j;
  json demands = json::array();
  for (const auto& d : spec.demands) demands.push_back(vec(d));
  j["demands"] = demands;
  j["com"] = vec(spec.base.com_B.front());
  json cfgs = json::array();
  for (std::size_t k = 0; k < c.labels.size(); ++k) {
    const auto& e = c.evaluations[k];
    const auto& nominal = e.per_com.front();
    cfgs.push_back({{"label", c.labels[k]},
                    {"thrusters", c.thrusters[k]},
                    {"on_time", nominal.on_time},
                    {"total_on_time", nominal.total_on_time},
                    {"fuel", nominal.fuel},
                    {"error", nominal.error},
                    {"e_min", nominal.e_min}});
  }
  j["configurations"] = cfgs;
  if (c.evaluations.size() >= 2 && c.evaluations[0].per_com.front().total_on_time > 0)
    j["on_time_saving_second_vs_first"] =
        1 - c.evaluations[1].per_com.front().total_on_time / c.evaluations[0].per_com.front().total_on_time;
  return j;
}

}  // namespace satlayout
