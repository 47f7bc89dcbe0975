#include "thrusters_simulate_command.hpp"

#include "satlayout/attitude/maneuver_reader.hpp"
#include "satlayout/attitude/monte_carlo.hpp"
#include "satlayout/attitude/simulation.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/progress.hpp"
#include "satlayout/io/atomic_file.hpp"
#include "satlayout/report/attitude_report.hpp"
#include "satlayout/report/attitude_svg.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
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
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  run.result = simulate(run.config, maneuver, plant, o);
  run.cpu = cpu_seconds() - c0;
  run.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  progress.finish();
  return run;
}

// The files of one run, rendered before anything is written.
std::vector<std::pair<std::string, std::string>> run_files(const Run& run, const Maneuver& m, const RunLabel& label,
                                                           const fs::path& dir) {
  const std::string what = fmt::format("{} on {}", m.name.empty() ? "manoeuvre" : m.name, run.config.name);
  return {{(dir / "summary.json").string(), summary_to_json(run.config, m, run.result, label).dump(2) + "\n"},
          {(dir / "timeseries.csv").string(), timeseries_csv(run.config, run.result)},
          {(dir / "error.svg").string(), error_svg(run.config, run.result, "Pointing error: " + what)},
          {(dir / "rates.svg").string(), rates_svg(run.result, "Body rates: " + what)},
          {(dir / "firing.svg").string(), firing_svg(run.config, run.result, "Firing timeline: " + what)}};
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
    nominal_plant(c, maneuver);
    if (!options.compare_file.empty()) {
      const auto o = thrusters::read_thruster_config_file(options.compare_file);
      maneuver.validate(o);
      nominal_plant(o, maneuver);
    }
  }
  const fs::path out = options.out_dir;
  std::vector<std::pair<std::string, std::string>> files;
  nlohmann::json timing;

  const Run main_run = simulate_one(options.config_file, maneuver, options.quiet);
  files = run_files(main_run, maneuver, {options.config_file, options.maneuver_file}, out);
  const auto timing_of = [](const Run& r) {
    return nlohmann::json{{"config", r.config.name},
                          {"simulated_time", r.result.simulated_time},
                          {"wall_time", r.wall},
                          {"cpu_time", r.cpu},
                          {"real_time_factor", r.wall > 0 ? r.result.simulated_time / r.wall : 0.0}};
  };
  timing["runs"] = nlohmann::json::array({timing_of(main_run)});

  std::string table;
  if (!options.compare_file.empty()) {
    const Run other = simulate_one(options.compare_file, maneuver, options.quiet);
    for (auto& f : run_files(other, maneuver, {options.compare_file, options.maneuver_file}, out / "compare"))
      files.push_back(std::move(f));
    table = comparison_table(main_run.config, main_run.result, other.config, other.result);
    files.emplace_back((out / "compare.txt").string(), table);
    files.emplace_back((out / "compare.json").string(),
                       comparison_to_json(main_run.config, main_run.result, other.config, other.result).dump(2) + "\n");
    files.emplace_back((out / "compare_error.svg").string(),
                       error_comparison_svg(main_run.config.name, main_run.result, other.config.name, other.result,
                                            fmt::format("Pointing error, {}: {} vs {}", maneuver.name,
                                                        main_run.config.name, other.config.name)));
    timing["runs"].push_back(timing_of(other));
  }

  if (options.monte_carlo > 0) {
    Progress progress(fmt::format("monte carlo {}", main_run.config.name), static_cast<std::size_t>(options.monte_carlo),
                      progress_wanted(options.quiet));
    MonteCarloOptions mo;
    mo.cases = options.monte_carlo;
    mo.seed = options.seed;
    mo.threads = options.threads;
    mo.on_progress = [&](int done) { progress.update(static_cast<std::size_t>(done)); };
    const auto w0 = std::chrono::steady_clock::now();
    const auto mc = run_monte_carlo(main_run.config, maneuver, mo);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    progress.finish();
    const RunLabel label{options.config_file, options.maneuver_file};
    files.emplace_back((out / "monte_carlo.json").string(),
                       monte_carlo_to_json(main_run.config, maneuver, mc, label).dump(2) + "\n");
    files.emplace_back((out / "monte_carlo.csv").string(), monte_carlo_csv(mc));
    std::vector<double> fuel_g, max_deg;
    for (const auto& c : mc.cases) {
      fuel_g.push_back(c.fuel * 1e3);
      max_deg.push_back(c.max_error_run * 180 / 3.141592653589793);
    }
    files.emplace_back((out / "monte_carlo_fuel.svg").string(),
                       histogram_svg(fuel_g, mc.fuel.p99 * 1e3,
                                     fmt::format("Fuel, {} cases, seed {}: {} on {}", mc.cases.size(), mc.seed,
                                                 maneuver.name, main_run.config.name),
                                     "fuel [g]"));
    files.emplace_back((out / "monte_carlo_pointing.svg").string(),
                       histogram_svg(max_deg, mc.max_error_run.p99 * 180 / 3.141592653589793,
                                     fmt::format("Max pointing error over the run, {} cases: {} on {}",
                                                 mc.cases.size(), maneuver.name, main_run.config.name),
                                     "max error over the run [deg]"));
    timing["monte_carlo"] = {{"cases", mc.cases.size()}, {"threads", options.threads}, {"wall_time", wall}};
  }
  files.emplace_back((out / "timing.json").string(), timing.dump(2) + "\n");

  fs::create_directories(out);
  if (!options.compare_file.empty()) fs::create_directories(out / "compare");
  for (const auto& [path, text] : files) write_file_atomically(path, text);
  if (!options.quiet) {
    const auto& r = main_run.result;
    fmt::print("{}: fuel {:.4g} g, on-time {:.4g} s, {} pulses, final error {:.4g} deg -> {}\n", main_run.config.name,
               r.fuel * 1e3, r.total_on_time, r.pulses, r.final_error * 180 / 3.141592653589793, out.string());
    if (!table.empty()) fmt::print("{}", table);
  }
  return 0;
}

}  // namespace satlayout::cli
