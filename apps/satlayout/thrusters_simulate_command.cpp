#include "thrusters_simulate_command.hpp"

#include "satlayout/api/thrusters_simulate.hpp"
#include "satlayout/attitude/maneuver_reader.hpp"
#include "satlayout/core/interrupt.hpp"
#include "satlayout/io/output_folder.hpp"
#include "satlayout/thrusters/thruster_reader.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <numbers>

namespace satlayout::cli {

int run_thrusters_simulate(const ThrustersSimulateOptions& options) {
  api::SimulateRequest req;
  req.maneuver = attitude::read_maneuver_file(options.maneuver_file);
  req.maneuver_file = options.maneuver_file;
  req.config = thrusters::read_thruster_config_file(options.config_file);
  req.config_file = options.config_file;
  if (!options.compare_file.empty()) {
    req.compare = thrusters::read_thruster_config_file(options.compare_file);
    req.compare_file = options.compare_file;
  }
  req.monte_carlo = options.monte_carlo;
  req.seed = options.seed;
  req.threads = options.threads;
  validate_request([&] { req.validate(); }, {{"monte_carlo", "--monte-carlo"}, {"threads", "--threads"}});
  const std::filesystem::path out = options.out_dir.empty() ? "." : options.out_dir;
  const OutputFolder held(out);  // made and locked for the run: a second one fails at once

  ProgressDisplay display(options.quiet);
  // SIGINT/SIGTERM: the run under way stops at its next control period and
  // is written as far as it got; later runs are skipped (core/interrupt.hpp).
  const InterruptGuard interrupt_guard;
  const auto r = api::run_simulation(req, interruptible_hooks(display));
  // One output set (io/output_set): staged, summary.json renamed last.
  OutputSet set(out, "summary.json");
  api::write_simulation_files(r, set);
  set.commit();
  if (r.interrupted) {
    const std::size_t mc_cases = r.monte_carlo ? r.monte_carlo->result.cases.size() : 0;
    fmt::print(stderr, "satlayout: interrupted at t = {:.6g} s of {:.6g} s{}; wrote what finished to {}\n",
               r.main.result.simulated_time, r.maneuver.duration(),
               options.monte_carlo > 0 && !r.main.result.stopped
                   ? fmt::format(", {} of {} Monte Carlo cases", mc_cases, options.monte_carlo)
                   : std::string(),
               (out / "summary.json").string());
    return kExitInterrupted;
  }
  if (!options.quiet) {
    const auto& m = r.main.result;
    fmt::print("{}: fuel {:.4g} g, on-time {:.4g} s, {} pulses, final error {:.4g} deg -> {}\n", r.main.config.name,
               m.fuel * 1e3, m.total_on_time, m.pulses, m.final_error * 180 / std::numbers::pi, out.string());
    fmt::print("{}", api::simulation_comparison_table(r));
  }
  return kExitOk;
}

}  // namespace satlayout::cli
