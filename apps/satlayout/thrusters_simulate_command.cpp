#include "thrusters_simulate_command.hpp"

#include "satlayout/attitude/maneuver_reader.hpp"
#include "satlayout/attitude/monte_carlo.hpp"
#include "satlayout/attitude/simulation.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/interrupt.hpp"
#include "satlayout/core/progress.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/report/attitude_report.hpp"
#include "satlayout/report/attitude_svg.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

namespace satlayout::cli {
namespace {

using namespace satlayout::attitude;
namespace fs = std::filesystem;

struct Run {
  thrusters::ThrusterConfig config;
  SimulationResult result;
  double wall = 0, cpu = 0;  // [s]
};

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

Run simulate_one(const std::string& config_file, const Maneuver& maneuver, bool quiet) {
  Run run{thrusters::read_thruster_config_file(config_file), {}, 0, 0};
  const Plant plant = nominal_plant(run.config, maneuver);
  Progress progress(fmt::format("simulate {}", run.config.name), static_cast<std::size_t>(maneuver.duration()),
                    progress_wanted(quiet));
  SimulationOptions o;
  o.on_progress = [&](double t) { progress.update(static_cast<std::size_t>(t)); };
  o.should_stop = interrupt_requested;  // SIGINT/SIGTERM: keep the simulated time reached
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  run.result = simulate(run.config, maneuver, plant, o);
  run.cpu = cpu_seconds() - c0;
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  progress.finish();
  return run;
}

// The files of one run (names in the output set, under `prefix`), rendered
// before anything is written. `interrupted`: the mark of the command's main summary.
std::vector<std::pair<std::string, std::string>> run_files(const Run& run, const Maneuver& m, const RunLabel& label,
                                                           const std::string& prefix,
                                                           std::optional<bool> interrupted = std::nullopt) {
  const std::string what = fmt::format("{} on {}", m.name.empty() ? "manoeuvre" : m.name, run.config.name);
  auto summary = summary_to_json(run.config, m, run.result, label);
  if (interrupted) summary["interrupted"] = *interrupted;
  return {{prefix + "summary.json", dump_checked_json(summary, "the simulation summary")},
          {prefix + "timeseries.csv", timeseries_csv(run.config, run.result)},
          {prefix + "error.svg", error_svg(run.config, run.result, "Pointing error: " + what)},
          {prefix + "rates.svg", rates_svg(run.result, "Body rates: " + what)},
          {prefix + "firing.svg", firing_svg(run.config, run.result, "Firing timeline: " + what)}};
}

}  // namespace

int run_thrusters_simulate(const ThrustersSimulateOptions& options) {
  if (options.monte_carlo < 0) throw UsageError("--monte-carlo N: N must be at least 1");
  if (options.threads < 0) throw UsageError("--threads T: T must not be negative (0 = all cores)");
  const Maneuver maneuver = read_maneuver_file(options.maneuver_file);
  // Read and validate everything before the first (long) run.
  {
    const auto c = thrusters::read_thruster_config_file(options.config_file);
    maneuver.validate(c);
    if (options.monte_carlo > 0) check_monte_carlo_work(c, maneuver, options.monte_carlo);
    nominal_plant(c, maneuver);
    if (!options.compare_file.empty()) {
      const auto o = thrusters::read_thruster_config_file(options.compare_file);
      maneuver.validate(o);
      nominal_plant(o, maneuver);
    }
  }
  const fs::path out = options.out_dir;
  const OutputFolder held(out);  // made and locked for the run: a second one fails at once
  std::vector<std::pair<std::string, std::string>> files;
  nlohmann::json timing;

  // SIGINT/SIGTERM: the run under way stops at its next control period and
  // is written as far as it got; later runs are skipped (core/interrupt.hpp).
  const InterruptGuard interrupt_guard;
  const Run main_run = simulate_one(options.config_file, maneuver, options.quiet);
  bool interrupted = main_run.result.stopped;
  const auto timing_of = [](const Run& r) {
    return nlohmann::json{{"config", r.config.name},
                          {"simulated_time", r.result.simulated_time},
                          {"wall_time", r.wall},
                          {"cpu_time", r.cpu},
                          {"real_time_factor", r.wall > 0 ? r.result.simulated_time / r.wall : 0.0}};
  };
  timing["runs"] = nlohmann::json::array({timing_of(main_run)});

  std::string table;
  if (!options.compare_file.empty() && !interrupted) {
    const Run other = simulate_one(options.compare_file, maneuver, options.quiet);
    for (auto& f : run_files(other, maneuver, {options.compare_file, options.maneuver_file}, "compare/"))
      files.push_back(std::move(f));
    interrupted = other.result.stopped;
    if (!interrupted) {  // no comparison against a run cut short
      table = comparison_table(main_run.config, main_run.result, other.config, other.result);
      files.emplace_back("compare.txt", table);
      files.emplace_back("compare.json", dump_checked_json(comparison_to_json(main_run.config, main_run.result,
                                                                              other.config, other.result),
                                                           "the comparison"));
      files.emplace_back("compare_error.svg",
                         error_comparison_svg(main_run.config.name, main_run.result, other.config.name, other.result,
                                              fmt::format("Pointing error, {}: {} vs {}", maneuver.name,
                                                          main_run.config.name, other.config.name)));
    }
    timing["runs"].push_back(timing_of(other));
  }

  std::size_t mc_cases = 0;
  if (options.monte_carlo > 0 && !interrupted) {
    Progress progress(fmt::format("monte carlo {}", main_run.config.name), static_cast<std::size_t>(options.monte_carlo),
                      progress_wanted(options.quiet));
    MonteCarloOptions mo;
    mo.cases = options.monte_carlo;
    mo.seed = options.seed;
    mo.threads = options.threads;
    mo.should_stop = interrupt_requested;  // keeps the finished cases
    mo.on_progress = [&](int done) { progress.update(static_cast<std::size_t>(done)); };
    const auto w0 = std::chrono::steady_clock::now();
    const auto mc = run_monte_carlo(main_run.config, maneuver, mo);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    progress.finish();
    interrupted = mc.stopped;
    mc_cases = mc.cases.size();
    if (!mc.cases.empty()) {
      const RunLabel label{options.config_file, options.maneuver_file};
      auto mc_json = monte_carlo_to_json(main_run.config, maneuver, mc, label);
      mc_json["interrupted"] = mc.stopped;
      files.emplace_back("monte_carlo.json", dump_checked_json(mc_json, "the Monte Carlo summary"));
      files.emplace_back("monte_carlo.csv", monte_carlo_csv(mc));
      std::vector<double> fuel_g, max_deg;
      for (const auto& c : mc.cases) {
        fuel_g.push_back(c.fuel * 1e3);
        max_deg.push_back(c.max_error_run * 180 / 3.141592653589793);
      }
      files.emplace_back("monte_carlo_fuel.svg",
                         histogram_svg(fuel_g, mc.fuel.p99 * 1e3,
                                       fmt::format("Fuel, {} cases, seed {}: {} on {}", mc.cases.size(), mc.seed,
                                                   maneuver.name, main_run.config.name),
                                       "fuel [g]"));
      files.emplace_back("monte_carlo_pointing.svg",
                         histogram_svg(max_deg, mc.max_error_run.p99 * 180 / 3.141592653589793,
                                       fmt::format("Max pointing error over the run, {} cases: {} on {}",
                                                   mc.cases.size(), maneuver.name, main_run.config.name),
                                       "max error over the run [deg]"));
    }
    timing["monte_carlo"] = {{"cases", mc.cases.size()}, {"threads", options.threads}, {"wall_time", wall}};
  }
  // The main summary carries the mark for the whole command.
  for (auto& f : run_files(main_run, maneuver, {options.config_file, options.maneuver_file}, "", interrupted))
    files.push_back(std::move(f));
  files.emplace_back("timing.json", dump_checked_json(timing, "the timing"));

  // One output set (io/output_set): staged, summary.json renamed last.
  OutputSet set(out, "summary.json");
  for (const auto& [name, text] : files) set.add(name, text);
  set.commit();
  if (interrupted) {
    fmt::print(stderr, "satlayout: interrupted at t = {:.6g} s of {:.6g} s{}; wrote what finished to {}\n",
               main_run.result.simulated_time, maneuver.duration(),
               options.monte_carlo > 0 && !main_run.result.stopped
                   ? fmt::format(", {} of {} Monte Carlo cases", mc_cases, options.monte_carlo)
                   : std::string(),
               (out / "summary.json").string());
    return kExitInterrupted;
  }
  if (!options.quiet) {
    const auto& r = main_run.result;
    fmt::print("{}: fuel {:.4g} g, on-time {:.4g} s, {} pulses, final error {:.4g} deg -> {}\n", main_run.config.name,
               r.fuel * 1e3, r.total_on_time, r.pulses, r.final_error * 180 / 3.141592653589793, out.string());
    if (!table.empty()) fmt::print("{}", table);
  }
  return 0;
}

}  // namespace satlayout::cli
