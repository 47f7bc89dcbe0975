#include "satlayout/api/thrusters_simulate.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/report/attitude_report.hpp"
#include "satlayout/report/attitude_svg.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <ctime>
#include <numbers>

namespace satlayout::api {
namespace {

using namespace satlayout::attitude;
using Files = std::vector<std::pair<std::string, std::string>>;

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
// Degrees for the pictures, x * 180 / pi in that order (the bytes of the SVGs depend on it).
double deg(double rad) { return rad * 180 / std::numbers::pi; }

SimulatedRun simulate_one(const thrusters::ThrusterConfig& config, const std::string& file, const Maneuver& maneuver,
                          const RunHooks& hooks) {
  SimulatedRun run{config, file, {}, 0, 0};
  const Plant plant = nominal_plant(config, maneuver);
  const std::string stage = fmt::format("simulate {}", config.name);
  const auto total = static_cast<std::size_t>(maneuver.duration());
  SimulationOptions o;
  o.on_progress = [&](double t) { hooks.report(stage, static_cast<std::size_t>(t), total); };
  o.should_stop = [&] { return hooks.stop_requested(); };  // keeps the simulated time reached
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  run.result = simulate(config, maneuver, plant, o);
  run.cpu_seconds = cpu_seconds() - c0;
  run.wall_seconds = seconds_since(w0);
  hooks.finish(stage);
  return run;
}

MonteCarloRun monte_carlo_of(const SimulateRequest& request, const RunHooks& hooks) {
  const std::string stage = fmt::format("monte carlo {}", request.config.name);
  MonteCarloOptions mo;
  mo.cases = request.monte_carlo;
  mo.seed = request.seed;
  mo.threads = request.threads;
  mo.should_stop = [&] { return hooks.stop_requested(); };  // keeps the finished cases
  mo.on_progress = [&](int done) {
    hooks.report(stage, static_cast<std::size_t>(done), static_cast<std::size_t>(request.monte_carlo));
  };
  const auto w0 = std::chrono::steady_clock::now();
  MonteCarloRun mc{run_monte_carlo(request.config, request.maneuver, mo), request.threads, 0};
  mc.wall_seconds = seconds_since(w0);
  hooks.finish(stage);
  return mc;
}

// The files of one run, under `prefix`. `interrupted`: the mark of the main summary.
Files run_files(const SimulatedRun& run, const SimulateResult& r, const std::string& prefix,
                std::optional<bool> interrupted = std::nullopt) {
  const Maneuver& m = r.maneuver;
  const std::string what = fmt::format("{} on {}", m.name.empty() ? "manoeuvre" : m.name, run.config.name);
  auto summary = summary_to_json(run.config, m, run.result, RunLabel{run.config_file, r.maneuver_file});
  if (interrupted) summary["interrupted"] = *interrupted;
  return {{prefix + "summary.json", dump_checked_json(summary, "the simulation summary")},
          {prefix + "timeseries.csv", timeseries_csv(run.config, run.result)},
          {prefix + "error.svg", error_svg(run.config, run.result, "Pointing error: " + what)},
          {prefix + "rates.svg", rates_svg(run.result, "Body rates: " + what)},
          {prefix + "firing.svg", firing_svg(run.config, run.result, "Firing timeline: " + what)}};
}

void add_comparison_files(const SimulateResult& r, const std::string& prefix, Files& files) {
  const SimulatedRun& a = r.main;
  const SimulatedRun& b = *r.compare;
  files.emplace_back(prefix + "compare.txt", simulation_comparison_table(r));
  files.emplace_back(prefix + "compare.json",
                     dump_checked_json(comparison_to_json(a.config, a.result, b.config, b.result), "the comparison"));
  files.emplace_back(prefix + "compare_error.svg",
                     error_comparison_svg(a.config.name, a.result, b.config.name, b.result,
                                          fmt::format("Pointing error, {}: {} vs {}", r.maneuver.name, a.config.name,
                                                      b.config.name)));
}

void add_monte_carlo_files(const SimulateResult& r, const std::string& prefix, Files& files) {
  const MonteCarloResult& mc = r.monte_carlo->result;
  const auto& name = r.main.config.name;
  auto mc_json = monte_carlo_to_json(r.main.config, r.maneuver, mc, RunLabel{r.main.config_file, r.maneuver_file});
  mc_json["interrupted"] = mc.stopped;
  files.emplace_back(prefix + "monte_carlo.json", dump_checked_json(mc_json, "the Monte Carlo summary"));
  files.emplace_back(prefix + "monte_carlo.csv", monte_carlo_csv(mc));
  std::vector<double> fuel_g, max_deg;
  for (const auto& c : mc.cases) {
    fuel_g.push_back(c.fuel * 1e3);
    max_deg.push_back(deg(c.max_error_run));
  }
  files.emplace_back(prefix + "monte_carlo_fuel.svg",
                     histogram_svg(fuel_g, mc.fuel.p99 * 1e3,
                                   fmt::format("Fuel, {} cases, seed {}: {} on {}", mc.cases.size(), mc.seed,
                                               r.maneuver.name, name),
                                   "fuel [g]"));
  files.emplace_back(prefix + "monte_carlo_pointing.svg",
                     histogram_svg(max_deg, deg(mc.max_error_run.p99),
                                   fmt::format("Max pointing error over the run, {} cases: {} on {}", mc.cases.size(),
                                               r.maneuver.name, name),
                                   "max error over the run [deg]"));
}

std::string timing_text(const SimulateResult& r) {
  const auto timing_of = [](const SimulatedRun& run) {
    return nlohmann::json{{"config", run.config.name},
                          {"simulated_time", run.result.simulated_time},
                          {"wall_time", run.wall_seconds},
                          {"cpu_time", run.cpu_seconds},
                          {"real_time_factor", run.wall_seconds > 0 ? run.result.simulated_time / run.wall_seconds : 0.0}};
  };
  nlohmann::json timing;
  timing["runs"] = nlohmann::json::array({timing_of(r.main)});
  if (r.compare) timing["runs"].push_back(timing_of(*r.compare));
  if (r.monte_carlo)
    timing["monte_carlo"] = {{"cases", r.monte_carlo->result.cases.size()},
                             {"threads", r.monte_carlo->threads},
                             {"wall_time", r.monte_carlo->wall_seconds}};
  return dump_checked_json(timing, "the timing");
}

}  // namespace

void SimulateRequest::validate() const {
  Violations v;
  for (const auto* c : {&config, compare ? &*compare : nullptr}) {
    if (!c) continue;
    const std::size_t before = v.issues().size();
    v.absorb([&] { maneuver.validate(*c); });
    if (v.issues().size() == before) v.absorb([&] { (void)nominal_plant(*c, maneuver); });  // the plant of a valid pair
  }
  // The Monte Carlo's work is bounded on a valid pair only (it counts its control periods).
  if (v.require_at_least("monte_carlo", monte_carlo, 0) && monte_carlo > 0 && v.empty())
    v.absorb([&] { attitude::check_monte_carlo_work(config, maneuver, monte_carlo); });
  v.require_at_least("threads", threads, 0);
  v.throw_if_any();
}

SimulateResult run_simulation(const SimulateRequest& request, const RunHooks& hooks) {
  request.validate();  // everything before the first (long) run
  SimulateResult r;
  r.maneuver = request.maneuver;
  r.maneuver_file = request.maneuver_file;
  r.monte_carlo_requested = request.monte_carlo;
  // A stop ends the run under way at its next control period (kept as far
  // as it got) and skips the later ones.
  r.main = simulate_one(request.config, request.config_file, request.maneuver, hooks);
  r.interrupted = r.main.result.stopped;
  if (request.compare && !r.interrupted) {
    r.compare = simulate_one(*request.compare, request.compare_file, request.maneuver, hooks);
    r.interrupted = r.compare->result.stopped;
  }
  if (request.monte_carlo > 0 && !r.interrupted) {
    r.monte_carlo = monte_carlo_of(request, hooks);
    r.interrupted = r.monte_carlo->result.stopped;
  }
  return r;
}

std::string simulation_comparison_table(const SimulateResult& r) {
  // No comparison against a run cut short.
  if (!r.compare || r.compare->result.stopped) return {};
  return comparison_table(r.main.config, r.main.result, r.compare->config, r.compare->result);
}

std::vector<std::pair<std::string, std::string>> simulation_files(const SimulateResult& r, const std::string& prefix) {
  Files files;
  if (r.compare) {
    for (auto& f : run_files(*r.compare, r, prefix + "compare/")) files.push_back(std::move(f));
    if (!r.compare->result.stopped) add_comparison_files(r, prefix, files);
  }
  if (r.monte_carlo && !r.monte_carlo->result.cases.empty()) add_monte_carlo_files(r, prefix, files);
  // The main summary carries the mark for the whole run.
  for (auto& f : run_files(r.main, r, prefix, r.interrupted)) files.push_back(std::move(f));
  files.emplace_back(prefix + "timing.json", timing_text(r));
  return files;
}

void write_simulation_files(const SimulateResult& result, OutputSet& out, const std::string& prefix) {
  for (const auto& [name, text] : simulation_files(result, prefix)) out.add(name, text);
}

}  // namespace satlayout::api
