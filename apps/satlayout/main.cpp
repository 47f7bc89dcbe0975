// satlayout command-line program: parse -> validate -> run -> write.
// The only translation unit that includes CLI11 (its headers are slow).

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <exception>

#include "layout_command.hpp"
#include "massprops_command.hpp"
#include "thrusters_command.hpp"
#include "satlayout/core/error.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace satlayout;
  CLI::App app{"satlayout: configuration design of a geostationary communication satellite\n"
               "(thruster configuration and component layout)",
               "satlayout"};
  app.set_version_flag("--version", std::string("satlayout ") + SATLAYOUT_VERSION);
  app.require_subcommand(1);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "No progress output");

  cli::MasspropsOptions massprops;
  auto* massprops_cmd = app.add_subcommand("massprops", "Mass, CoM, inertia, principal axes of a parts file");
  massprops_cmd->add_option("PARTS", massprops.parts_file, "Parts file (YAML)")->required();
  massprops_cmd->add_option("-o,--out", massprops.out, "Output file (default: stdout), written atomically");
  massprops_cmd->add_option("--format", massprops.format, "Output format")
      ->check(CLI::IsMember({"json", "table"}));

  // --- layout (component detail layout, SPEC §3.3) ---
  cli::LayoutOptimizeOptions layout_opt;
  cli::LayoutCheckOptions layout_check;
  long long layout_seed = 0;
  int layout_runs = 0;
  auto* layout_cmd = app.add_subcommand("layout", "Component detail layout on the floors (finite circles, SA + L-BFGS)");
  layout_cmd->require_subcommand(1);
  auto* layout_opt_cmd = layout_cmd->add_subcommand("optimize", "Optimise a layout; writes DIR/result.json and DIR/<face>.svg");
  layout_opt_cmd->add_option("SPEC", layout_opt.spec_file, "Layout input file (YAML)")->required();
  auto* layout_seed_opt = layout_opt_cmd->add_option("--seed", layout_seed, "Random seed (run k uses seed + k)")
                              ->check(CLI::Range(0LL, 9000000000000000LL));
  auto* layout_runs_opt = layout_opt_cmd->add_option("--runs", layout_runs, "Independent runs; the best is written")
                              ->check(CLI::Range(1, 10000));
  double layout_time_limit = 0, layout_stall_tolerance = 0;
  long long layout_max_evaluations = 0;
  int layout_stall_window = 0;
  auto* layout_time_opt = layout_opt_cmd->add_option("--time-limit", layout_time_limit,
      "Wall-time budget of each run's annealing [s] (0: none; makes runs machine-dependent)");
  auto* layout_evals_opt = layout_opt_cmd->add_option("--max-evaluations", layout_max_evaluations,
      "L-BFGS evaluation budget of each run's annealing (0: none)");
  auto* layout_stall_opt = layout_opt_cmd->add_option("--stall-window", layout_stall_window,
      "Stop a run when the best merit has not fallen by --stall-tolerance over this many steps (0: off, the default)");
  auto* layout_stall_tol_opt = layout_opt_cmd->add_option("--stall-tolerance", layout_stall_tolerance,
      "Relative fall of the best merit that counts as progress (default 1e-3)");
  layout_opt_cmd->add_option("--threads", layout_opt.threads, "Worker threads for the runs (0: all; same results)");
  layout_opt_cmd->add_option("--out", layout_opt.out_dir, "Output folder (default: current folder)");
  layout_opt_cmd->add_flag("--circles", layout_opt.circles, "Draw the finite circles in the SVG plans");
  layout_opt_cmd->add_flag("--quiet", layout_opt.quiet, "No progress and no summary table");
  auto* layout_check_cmd = layout_cmd->add_subcommand("check", "Re-verify a layout result exactly (exit 3 if violated)");
  layout_check_cmd->add_option("RESULT", layout_check.result_file, "result.json of layout optimize")->required();
  layout_check_cmd->add_flag("--quiet", layout_check.quiet, "Only the verdict line");

  // thrusters analyze | allocate
  cli::ThrustersAnalyzeOptions thr_analyze;
  cli::ThrustersAllocateOptions thr_allocate;
  auto* thrusters_cmd = app.add_subcommand("thrusters", "Thruster configuration: analysis and control allocation");
  thrusters_cmd->require_subcommand(1);
  auto* thr_analyze_cmd = thrusters_cmd->add_subcommand(
      "analyze", "Torque matrix, e_min, impulse bits, positive spanning, AMS, max torques, capability radius, "
                 "parasitic force, single failures, per CoM");
  thr_analyze_cmd->add_option("CONFIG", thr_analyze.config_file, "Thruster configuration (YAML)")->required();
  thr_analyze_cmd->add_option("-o,--out", thr_analyze.out, "Output file (default: stdout), written atomically");
  thr_analyze_cmd->add_option("--format", thr_analyze.format, "Output format")->check(CLI::IsMember({"json", "table"}));
  thr_analyze_cmd->add_option("--svg", thr_analyze.svg, "Also write the configuration picture (SVG) here");
  auto* thr_allocate_cmd = thrusters_cmd->add_subcommand("allocate", "Allocate one torque demand and fire it");
  thr_allocate_cmd->add_option("CONFIG", thr_allocate.config_file, "Thruster configuration (YAML)")->required();
  thr_allocate_cmd->add_option("--torque", thr_allocate.torque, "Demand TX,TY,TZ [N*m], body axes")->required();
  thr_allocate_cmd->add_option("--method", thr_allocate.method, "Allocation method")
      ->check(CLI::IsMember({"pinv", "redistributed", "lp"}));
  thr_allocate_cmd->add_option("--lp-solver", thr_allocate.lp_solver, "Solver for --method lp")
      ->check(CLI::IsMember({"fast", "clp"}));
  thr_allocate_cmd->add_option("--min-on-time", thr_allocate.policy, "Minimum-on-time policy")
      ->check(CLI::IsMember({"drop", "round_up", "carry"}));
  thr_allocate_cmd->add_option("--com", thr_allocate.com_index, "Index of the CoM in the file (0 = nominal)");
  thr_allocate_cmd->add_option("-o,--out", thr_allocate.out, "Output file (default: stdout), written atomically");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (*massprops_cmd) return cli::run_massprops(massprops);
    if (*layout_opt_cmd) {
      if (*layout_seed_opt) layout_opt.seed = static_cast<std::uint64_t>(layout_seed);
      if (*layout_runs_opt) layout_opt.runs = layout_runs;
      if (*layout_time_opt) layout_opt.time_limit = layout_time_limit;
      if (*layout_evals_opt) layout_opt.max_evaluations = layout_max_evaluations;
      if (*layout_stall_opt) layout_opt.stall_window = layout_stall_window;
      if (*layout_stall_tol_opt) layout_opt.stall_tolerance = layout_stall_tolerance;
      layout_opt.quiet = layout_opt.quiet || quiet;
      return cli::run_layout_optimize(layout_opt);
    }
    if (*layout_check_cmd) return cli::run_layout_check(layout_check);
    if (*thr_analyze_cmd) return cli::run_thrusters_analyze(thr_analyze);
    if (*thr_allocate_cmd) return cli::run_thrusters_allocate(thr_allocate);
    return kExitBadInput;
  } catch (const InputError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const UsageError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "satlayout: failed: {}\n", e.what());
    return kExitFailure;
  } catch (...) {
    fmt::print(stderr, "satlayout: failed: unknown error\n");
    return kExitFailure;
  }
}
