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
  json j{{"name", c.name},        {"com", c.com < 0 ? json(nullptr) : json(c.com)},
         {"relation", c.relation}, {"value", number(c.value)},
         {"limit", number(c.limit)}, {"margin", number(c.margin)},
         {"unit", c.unit},         {"satisfied", c.satisfied}};
  // A demand's error: the fired one is judged (`value`), the commanded one shown beside it.
  if (std::isfinite(c.commanded_value)) j["commanded_value"] = c.commanded_value;
  return j;
}

json thrusters_json(const thrusters::ThrusterConfig& c) {
  json a = json::array();
  for (const auto& t : c.thrusters)
    a.push_back({{"name", t.name}, {"position", vec(t.position_B)}, {"direction", vec(t.direction_B)}});
  return a;
}

json terms_json(const td::DesignEvaluation& e) {
  return {{"fired_error", e.error},
          {"commanded_error", e.commanded_error},
          {"e_min", e.e_min},
          {"total_on_time", e.total_on_time},
          {"commanded_total_on_time", e.commanded_on_time},
          {"fuel", e.fuel},
          {"study_fitness", e.study_fitness}};
}

// Every demand at one CoM: commanded and fired side by side, judged on the fired error.
json demands_json(const td::DesignSpec& spec, const td::ComTerms& t) {
  json a = json::array();
  for (std::size_t k = 0; k < spec.demands.size(); ++k) {
    json d{{"torque", vec(spec.demands[k])},
           {"commanded_error", t.demand_commanded_error[k]},
           {"fired_error", t.demand_error[k]},
           {"attained", t.demand_error[k] <= spec.constraints.demand_tolerance}};
    if (k < t.demand_on_time.size()) {
      d["commanded_on_time"] = t.demand_commanded_on_time[k];
      d["fired_on_time"] = t.demand_on_time[k];
    }
    a.push_back(d);
  }
  return a;
}

json com_terms_json(const td::DesignSpec& spec, const td::ComTerms& t) {
  int attained = 0;
  for (double e : t.demand_error) attained += e <= spec.constraints.demand_tolerance ? 1 : 0;
  return {{"com", vec(t.com_B)},
          {"fired_error", t.error},
          {"fired_error_max", t.error_max},
          {"commanded_error", t.commanded_error},
          {"e_min", t.e_min},
          {"total_on_time", t.total_on_time},
          {"commanded_total_on_time", t.commanded_on_time},
          {"fuel", t.fuel},
          {"study_fitness", t.study_fitness},
          {"positive_spanning", t.positive_spanning},
          {"failures_breaking_spanning", t.failures_breaking_spanning},
          {"demands_attained", attained},
          {"demand_tolerance", spec.constraints.demand_tolerance},
          {"demands", demands_json(spec, t)},
          {"fired_on_time", t.on_time},
          {"commanded_on_time", t.thruster_commanded_on_time}};
}

// How every demand is allocated and fired, and the error it may leave after firing.
void firing_json(const td::DesignSpec& spec, json& j) {
  j["allocation"] = std::string(enum_name(spec.allocation));
  j["min_on_time"] = std::string(enum_name(spec.min_on_time));
  j["demand_tolerance"] = spec.constraints.demand_tolerance;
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
  for (const auto& t : e.per_com) per.push_back(com_terms_json(spec, t));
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
  firing_json(spec, j);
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
  firing_json(spec, j);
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
                      {"fuel", r.fuel}, {"fired_error", r.error}, {"commanded_error", r.commanded_error},
                      {"feasible", r.feasible}, {"evaluations", r.evaluations}});
    rows.push_back({{"count", c.count},
                    {"algorithm", c.algorithm},
                    {"best", c.best},
                    {"median", c.median},
                    {"worst", c.worst},
                    {"feasible_runs", feasible},
                    {"best_run", {{"seed", b.seed}, {"e_min", b.e_min}, {"total_on_time", b.total_on_time}, {"fuel", b.fuel},
                                  {"fired_error", b.error}, {"commanded_error", b.commanded_error}}},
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
  s += "| thrusters | algorithm | best | median | worst | feasible runs | e_min of best [rad] | on-time of best [s] | "
       "fuel of best [kg] | fired error of best [N*m] |\n";
  s += "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& c : cells) {
    const auto& b = c.runs[c.best_run];
    int feasible = 0;
    for (const auto& r : c.runs) feasible += r.feasible ? 1 : 0;
    s += fmt::format("| {} | {} | {:.4f} | {:.4f} | {:.4f} | {}/{} | {:.3e} | {:.4f} | {:.3e} | {:.2e} |\n", c.count,
                     c.algorithm, c.best, c.median, c.worst, feasible, c.runs.size(), b.e_min, b.total_on_time, b.fuel,
                     b.error);
  }
  return s;
}

json on_time_comparison_json(const td::DesignSpec& spec, const OnTimeComparison& c) {
  json j;
  json demands = json::array();
  for (const auto& d : spec.demands) demands.push_back(vec(d));
  j["demands"] = demands;
  firing_json(spec, j);
  j["com"] = vec(spec.base.com_B.front());
  json cfgs = json::array();
  for (std::size_t k = 0; k < c.labels.size(); ++k) {
    const auto& e = c.evaluations[k];
    const auto& nominal = e.per_com.front();
    cfgs.push_back({{"label", c.labels[k]},
                    {"thrusters", c.thrusters[k]},
                    {"fired_on_time", nominal.on_time},
                    {"commanded_on_time", nominal.thruster_commanded_on_time},
                    {"total_on_time", nominal.total_on_time},
                    {"commanded_total_on_time", nominal.commanded_on_time},
                    {"fuel", nominal.fuel},
                    {"fired_error", nominal.error},
                    {"commanded_error", nominal.commanded_error},
                    {"demands", demands_json(spec, nominal)},
                    {"e_min", nominal.e_min}});
  }
  j["configurations"] = cfgs;
  if (c.evaluations.size() >= 2 && c.evaluations[0].per_com.front().total_on_time > 0)
    j["on_time_saving_second_vs_first"] =
        1 - c.evaluations[1].per_com.front().total_on_time / c.evaluations[0].per_com.front().total_on_time;
  return j;
}

}  // namespace satlayout
