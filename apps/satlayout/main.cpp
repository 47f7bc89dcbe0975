// satlayout command-line program: parse -> validate -> run -> write.
// The only translation unit that includes CLI11 (its headers are slow).

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>

#include "design_command.hpp"
#include "layout_command.hpp"
#include "layout_design_command.hpp"
#include "massprops_command.hpp"
#include "schema_command.hpp"
#include "thrusters_command.hpp"
#include "thrusters_design_command.hpp"
#include "thrusters_simulate_command.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/io/atomic_file.hpp"
#include "satlayout/optimize/layout_algorithm_settings.hpp"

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

  cli::SchemaOptions schema;
  auto* schema_cmd = app.add_subcommand("schema", "JSON Schema (2020-12) of an input file kind, for editors and checks");
  schema_cmd->add_option("KIND", schema.kind, "Input kind (see --list)");
  schema_cmd->add_flag("--list", schema.list, "List the input kinds");
  schema_cmd->add_option("-o,--out", schema.out, "Output file (default: stdout), written atomically");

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
  using satlayout::layout::describe_default;  // the defaults as the code has them
  auto* layout_runs_opt = layout_opt_cmd->add_option("--runs", layout_runs,
                                                     "Independent runs; the best is written (default: the file's; " +
                                                         describe_default("runs") + ")")
                              ->check(CLI::Range(1, 10000));
  double layout_time_limit = 0, layout_stall_tolerance = 0;
  long long layout_max_evaluations = 0;
  int layout_stall_window = 0;
  auto* layout_time_opt = layout_opt_cmd->add_option("--time-limit", layout_time_limit,
      "Wall-time budget of each run's annealing [s] (0: none; makes runs machine-dependent; default: the file's, else " +
          describe_default("time_limit") + ")");
  auto* layout_evals_opt = layout_opt_cmd->add_option("--max-evaluations", layout_max_evaluations,
      "L-BFGS evaluation budget of each run's annealing (0: none; default: the file's, else " +
          describe_default("max_evaluations") + ")");
  auto* layout_stall_opt = layout_opt_cmd->add_option("--stall-window", layout_stall_window,
      "Stop a run when the best merit has not fallen by --stall-tolerance over this many steps (0: off; default: "
      "the file's, else " + describe_default("stall_window") + ")");
  auto* layout_stall_tol_opt = layout_opt_cmd->add_option("--stall-tolerance", layout_stall_tolerance,
      "Relative fall of the best merit that counts as progress (default: the file's, else " +
          describe_default("stall_tolerance") + ")");
  layout_opt_cmd->add_option("--threads", layout_opt.threads, "Worker threads for the runs (0: all; same results)");
  layout_opt_cmd->add_option("--out", layout_opt.out_dir, "Output folder (default: current folder)");
  layout_opt_cmd->add_flag("--circles", layout_opt.circles, "Draw the finite circles in the SVG plans");
  layout_opt_cmd->add_flag("--quiet", layout_opt.quiet, "No progress and no summary table");
  auto* layout_check_cmd = layout_cmd->add_subcommand("check", "Re-verify a layout result exactly (exit 3 if violated)");
  layout_check_cmd->add_option("RESULT", layout_check.result_file, "result.json of layout optimize")->required();
  layout_check_cmd->add_flag("--quiet", layout_check.quiet, "Only the verdict line");

  // --- layout design (bus configuration, primary + detail layout, issue 10) ---
  cli::LayoutDesignOptions design_opt;
  long long design_seed = 0;
  int design_runs = 0;
  auto* design_cmd = layout_cmd->add_subcommand(
      "design", "Bus configuration design, floor assignment (MILP), detail layout of all floors, two conditions; "
                "writes DIR/result.json, timing.json, bus.svg, summary.md, floor*.svg");
  design_cmd->add_option("SPEC", design_opt.spec_file, "Bus design file (YAML)")->required();
  auto* design_seed_opt = design_cmd->add_option("--seed", design_seed, "Random seed (run k uses seed + k)")
                              ->check(CLI::Range(0LL, 2000000000LL));
  auto* design_runs_opt = design_cmd->add_option("--runs", design_runs, "Detail-layout runs per attempt; the best is kept")
                              ->check(CLI::Range(1, 10000));
  design_cmd->add_option("--out", design_opt.out_dir, "Output folder (default: current folder)");
  design_cmd->add_flag("--quiet", design_opt.quiet, "No progress and no summary lines");
  auto run_design = [&] {
    if (*design_seed_opt) design_opt.seed = static_cast<std::uint64_t>(design_seed);
    if (*design_runs_opt) design_opt.runs = design_runs;
    design_opt.quiet = design_opt.quiet || quiet;
    return cli::run_layout_design(design_opt);
  };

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
      ->check(CLI::IsMember({"drop", "round_up", "carry", "reallocate"}));
  thr_allocate_cmd->add_option("--com", thr_allocate.com_index, "Index of the CoM in the file (0 = nominal)");
  thr_allocate_cmd->add_option("-o,--out", thr_allocate.out, "Output file (default: stdout), written atomically");

  // --- thrusters optimize | study | compare (thruster configuration design, issue 8) ---
  cli::ThrustersOptimizeOptions thr_optimize;
  cli::ThrustersStudyOptions thr_study;
  cli::ThrustersCompareOptions thr_compare;
  long long thr_seed = 0, thr_study_seed = 0;
  int thr_threads = 1, thr_population = 0, thr_generations = 0;
  int thr_study_threads = 1, thr_study_population = 0, thr_study_generations = 0;
  const char* thr_algorithms = "de, ga, sade, pso, cmaes (one objective), nsga2 (pareto)";
  auto* thr_opt_cmd = thrusters_cmd->add_subcommand(
      "optimize", "Design a thruster configuration; writes DIR/best.yaml, result.json, convergence.svg, config.svg, "
                  "timing.json (+ front.* for pareto, compare.json and fig5-on-time.svg with a reference)");
  thr_opt_cmd->add_option("DESIGN", thr_optimize.design_file, "Thruster design file (YAML)")->required();
  thr_opt_cmd->add_option("--algorithm", thr_optimize.algorithm, thr_algorithms)
      ->check(CLI::IsMember({"de", "ga", "sade", "pso", "cmaes", "nsga2"}));
  auto* thr_seed_opt = thr_opt_cmd->add_option("--seed", thr_seed, "Random seed")->check(CLI::Range(0LL, 9000000000000000LL));
  auto* thr_threads_opt = thr_opt_cmd->add_option("--threads", thr_threads, "Evaluation threads")->check(CLI::Range(1, 256));
  auto* thr_pop_opt = thr_opt_cmd->add_option("--population", thr_population, "Population size")->check(CLI::Range(5, 100000));
  auto* thr_gen_opt = thr_opt_cmd->add_option("--generations", thr_generations, "Generations")->check(CLI::Range(1, 1000000));
  thr_opt_cmd->add_flag("--polish", thr_optimize.polish, "NLopt derivative-free polish of the best individual");
  thr_opt_cmd->add_option("--out", thr_optimize.out_dir, "Output folder (default: current folder)");
  thr_opt_cmd->add_flag("--quiet", thr_optimize.quiet, "No progress and no summary");
  auto* thr_study_cmd = thrusters_cmd->add_subcommand(
      "study", "Study T's comparison: counts x algorithms x runs; writes DIR/study.json, study.md, fig3-time.svg, "
               "fig4-fitness.svg, timing.json");
  thr_study_cmd->add_option("DESIGN", thr_study.design_file, "Thruster design file (YAML)")->required();
  thr_study_cmd->add_option("--counts", thr_study.counts, "Thruster counts, comma-separated (default 4,6,8,12)");
  thr_study_cmd->add_option("--algorithms", thr_study.algorithms, "Algorithms, comma-separated (default de,ga)");
  thr_study_cmd->add_option("--runs", thr_study.runs, "Runs per count and algorithm (run k uses seed + k)")
      ->check(CLI::Range(1, 10000));
  auto* thr_study_seed_opt =
      thr_study_cmd->add_option("--seed", thr_study_seed, "First seed")->check(CLI::Range(0LL, 9000000000000000LL));
  auto* thr_study_threads_opt =
      thr_study_cmd->add_option("--threads", thr_study_threads, "Runs in parallel")->check(CLI::Range(1, 256));
  auto* thr_study_pop_opt =
      thr_study_cmd->add_option("--population", thr_study_population, "Population size")->check(CLI::Range(5, 100000));
  auto* thr_study_gen_opt =
      thr_study_cmd->add_option("--generations", thr_study_generations, "Generations")->check(CLI::Range(1, 1000000));
  thr_study_cmd->add_option("--out", thr_study.out_dir, "Output folder (default: current folder)");
  thr_study_cmd->add_flag("--quiet", thr_study.quiet, "No progress and no table");
  auto* thr_compare_cmd = thrusters_cmd->add_subcommand(
      "compare", "On-time of each thruster of two configurations for the same demands (study T Fig. 5); writes "
                 "DIR/compare.json, fig5-on-time.svg");
  thr_compare_cmd->add_option("FIRST", thr_compare.first, "Thruster configuration (YAML), e.g. the reference")->required();
  thr_compare_cmd->add_option("SECOND", thr_compare.second, "Thruster configuration (YAML), e.g. the optimised one")->required();
  thr_compare_cmd->add_option("--demands", thr_compare.demands, "Design file giving the demands, CoMs, allocation")->required();
  thr_compare_cmd->add_option("--out", thr_compare.out_dir, "Output folder (default: current folder)");
  auto run_thrusters_design = [&]() -> std::optional<int> {
    if (*thr_opt_cmd) {
      if (*thr_seed_opt) thr_optimize.seed = static_cast<std::uint64_t>(thr_seed);
      if (*thr_threads_opt) thr_optimize.threads = thr_threads;
      if (*thr_pop_opt) thr_optimize.population = thr_population;
      if (*thr_gen_opt) thr_optimize.generations = thr_generations;
      thr_optimize.quiet = thr_optimize.quiet || quiet;
      return cli::run_thrusters_optimize(thr_optimize);
    }
    if (*thr_study_cmd) {
      if (*thr_study_seed_opt) thr_study.seed = static_cast<std::uint64_t>(thr_study_seed);
      if (*thr_study_threads_opt) thr_study.threads = thr_study_threads;
      if (*thr_study_pop_opt) thr_study.population = thr_study_population;
      if (*thr_study_gen_opt) thr_study.generations = thr_study_generations;
      thr_study.quiet = thr_study.quiet || quiet;
      return cli::run_thrusters_study(thr_study);
    }
    if (*thr_compare_cmd) return cli::run_thrusters_compare(thr_compare);
    return std::nullopt;
  };
  // --- thrusters simulate (closed-loop attitude simulation, issue 9) ---
  cli::ThrustersSimulateOptions thr_simulate;
  long long thr_simulate_seed = 1;
  auto* thr_simulate_cmd = thrusters_cmd->add_subcommand(
      "simulate", "Closed-loop attitude simulation of a manoeuvre; writes DIR/summary.json, timeseries.csv, SVG plots");
  thr_simulate_cmd->add_option("CONFIG", thr_simulate.config_file, "Thruster configuration with mass_properties (YAML)")
      ->required();
  thr_simulate_cmd->add_option("MANEUVER", thr_simulate.maneuver_file, "Manoeuvre (YAML)")->required();
  thr_simulate_cmd->add_option("--out", thr_simulate.out_dir, "Output folder (default: current folder)");
  thr_simulate_cmd->add_option("--compare", thr_simulate.compare_file,
                               "Second configuration on the same manoeuvre (DIR/compare/, DIR/compare.txt)");
  thr_simulate_cmd->add_option("--monte-carlo", thr_simulate.monte_carlo, "Monte Carlo cases (DIR/monte_carlo.*)")
      ->check(CLI::Range(1, 1000000));
  thr_simulate_cmd->add_option("--seed", thr_simulate_seed, "Monte Carlo seed")
      ->check(CLI::Range(0LL, 9000000000000000LL));
  thr_simulate_cmd->add_option("--threads", thr_simulate.threads, "Monte Carlo threads (0 = all cores)")
      ->check(CLI::Range(0, 1024));
  thr_simulate_cmd->add_flag("--quiet", thr_simulate.quiet, "No progress and no summary line");

  // --- design (the whole pipeline on one mission file, issue 12) ---
  cli::DesignOptions mission_design;
  long long mission_design_seed = 0;
  auto* mission_design_cmd = app.add_subcommand(
      "design", "The whole chain on one mission file: bus, layout, CoM path, thrusters, closed loop, one HTML report");
  mission_design_cmd->add_option("MISSION", mission_design.mission_file, "Mission file (YAML)")->required();
  auto* mission_design_seed_opt = mission_design_cmd->add_option("--seed", mission_design_seed, "Random seed (overrides the mission's)")
                                      ->check(CLI::Range(0LL, 2000000000LL));
  mission_design_cmd->add_option("--out", mission_design.out_dir, "Output folder; the stage cache lives here (default: out/design)");
  mission_design_cmd->add_flag("--quiet", mission_design.quiet, "No progress and no summary; only where the report is");
  const auto run_mission_design = [&]() {
    if (*mission_design_seed_opt) mission_design.seed = static_cast<std::uint64_t>(mission_design_seed);
    mission_design.quiet = mission_design.quiet || quiet;
    return cli::run_design(mission_design);
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (*mission_design_cmd) return run_mission_design();
    if (*massprops_cmd) return cli::run_massprops(massprops);
    if (*schema_cmd) return cli::run_schema(schema);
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
    if (*design_cmd) return run_design();
    if (*thr_analyze_cmd) return cli::run_thrusters_analyze(thr_analyze);
    if (*thr_allocate_cmd) return cli::run_thrusters_allocate(thr_allocate);
    if (const auto code = run_thrusters_design()) return *code;
    if (*thr_simulate_cmd) {
      thr_simulate.seed = static_cast<std::uint64_t>(thr_simulate_seed);
      thr_simulate.quiet = thr_simulate.quiet || quiet;
      return cli::run_thrusters_simulate(thr_simulate);
    }
    return kExitBadInput;
  } catch (const InputError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const UsageError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const OutputPathError& e) {  // an unusable --out, for every command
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
