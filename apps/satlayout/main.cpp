// satlayout command-line program: parse -> build the request -> run -> write.
// The only translation unit that includes CLI11 (its headers are slow).

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "command_support.hpp"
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

using namespace satlayout;

// A sub-command and what runs it once parsed.
struct Command {
  CLI::App* app;
  std::function<int()> run;
};
using Commands = std::vector<Command>;

constexpr long long kMaxSeed = 9000000000000000LL;
const char* const kThrusterAlgorithms = "de, ga, sade, pso, cmaes (one objective), nsga2 (pareto)";

// An option stored in `target` only when given, so an absent one leaves the file's value.
template <class T, class V = T>
CLI::Option* optional_option(CLI::App* cmd, const std::string& name, std::optional<T>& target, const std::string& help) {
  return cmd->add_option_function<V>(name, [&target](const V& v) { target = static_cast<T>(v); }, help);
}

// Each command's options live as long as the program: owned here.
template <class T>
T& keep(std::vector<std::shared_ptr<void>>& store) {
  auto p = std::make_shared<T>();
  store.push_back(p);
  return *p;
}

void add_massprops(CLI::App& app, std::vector<std::shared_ptr<void>>& store, Commands& commands) {
  auto& o = keep<cli::MasspropsOptions>(store);
  auto* cmd = app.add_subcommand("massprops", "Mass, CoM, inertia, principal axes of a parts file");
  cmd->add_option("PARTS", o.parts_file, "Parts file (YAML)")->required();
  cmd->add_option("-o,--out", o.out, "Output file (default: stdout), written atomically");
  cmd->add_option("--format", o.format, "Output format")->check(CLI::IsMember({"json", "table"}));
  commands.push_back({cmd, [&o] { return cli::run_massprops(o); }});
}

void add_schema(CLI::App& app, std::vector<std::shared_ptr<void>>& store, Commands& commands) {
  auto& o = keep<cli::SchemaOptions>(store);
  auto* cmd = app.add_subcommand("schema", "JSON Schema (2020-12) of an input file kind, for editors and checks");
  cmd->add_option("KIND", o.kind, "Input kind (see --list)");
  cmd->add_flag("--list", o.list, "List the input kinds");
  cmd->add_option("-o,--out", o.out, "Output file (default: stdout), written atomically");
  commands.push_back({cmd, [&o] { return cli::run_schema(o); }});
}

void add_layout_optimize(CLI::App* layout, const bool& quiet, std::vector<std::shared_ptr<void>>& store,
                         Commands& commands) {
  auto& o = keep<cli::LayoutOptimizeOptions>(store);
  auto* cmd = layout->add_subcommand("optimize", "Optimise a layout; writes DIR/result.json and DIR/<face>.svg");
  cmd->add_option("SPEC", o.spec_file, "Layout input file (YAML)")->required();
  optional_option<std::uint64_t, long long>(cmd, "--seed", o.seed, "Random seed (run k uses seed + k)")
      ->check(CLI::Range(0LL, kMaxSeed));
  using satlayout::layout::describe_default;  // the defaults as the code has them
  optional_option(cmd, "--runs", o.runs,
                  "Independent runs; the best is written (default: the file's; " + describe_default("runs") + ")")
      ->check(CLI::Range(1, 10000));
  optional_option(cmd, "--time-limit", o.time_limit,
                  "Wall-time budget of each run's annealing [s] (0: none; makes runs machine-dependent; default: the "
                  "file's, else " + describe_default("time_limit") + ")");
  optional_option(cmd, "--max-evaluations", o.max_evaluations,
                  "L-BFGS evaluation budget of each run's annealing (0: none; default: the file's, else " +
                      describe_default("max_evaluations") + ")");
  optional_option(cmd, "--stall-window", o.stall_window,
                  "Stop a run when the best merit has not fallen by --stall-tolerance over this many steps (0: off; "
                  "default: the file's, else " + describe_default("stall_window") + ")");
  optional_option(cmd, "--stall-tolerance", o.stall_tolerance,
                  "Relative fall of the best merit that counts as progress (default: the file's, else " +
                      describe_default("stall_tolerance") + ")");
  cmd->add_option("--threads", o.threads, "Worker threads for the runs (0: all; same results)");
  cmd->add_option("--out", o.out_dir, "Output folder (default: current folder)");
  cmd->add_flag("--circles", o.circles, "Draw the finite circles in the SVG plans");
  cmd->add_flag("--quiet", o.quiet, "No progress and no summary table");
  commands.push_back({cmd, [&o, &quiet] {
                        o.quiet = o.quiet || quiet;
                        return cli::run_layout_optimize(o);
                      }});
}

void add_layout(CLI::App& app, const bool& quiet, std::vector<std::shared_ptr<void>>& store, Commands& commands) {
  auto* layout = app.add_subcommand("layout", "Component detail layout on the floors (finite circles, SA + L-BFGS)");
  layout->require_subcommand(1);
  add_layout_optimize(layout, quiet, store, commands);

  auto& check = keep<cli::LayoutCheckOptions>(store);
  auto* check_cmd = layout->add_subcommand("check", "Re-verify a layout result exactly (exit 3 if violated)");
  check_cmd->add_option("RESULT", check.result_file, "result.json of layout optimize")->required();
  check_cmd->add_flag("--quiet", check.quiet, "Only the verdict line");
  commands.push_back({check_cmd, [&check] { return cli::run_layout_check(check); }});

  auto& d = keep<cli::LayoutDesignOptions>(store);
  auto* design = layout->add_subcommand(
      "design", "Bus configuration design, floor assignment (MILP), detail layout of all floors, two conditions; "
                "writes DIR/result.json, timing.json, bus.svg, summary.md, floor*.svg");
  design->add_option("SPEC", d.spec_file, "Bus design file (YAML)")->required();
  optional_option<std::uint64_t, long long>(design, "--seed", d.seed, "Random seed (run k uses seed + k)")
      ->check(CLI::Range(0LL, 2000000000LL));
  optional_option(design, "--runs", d.runs, "Detail-layout runs per attempt; the best is kept")->check(CLI::Range(1, 10000));
  design->add_option("--out", d.out_dir, "Output folder (default: current folder)");
  design->add_flag("--quiet", d.quiet, "No progress and no summary lines");
  commands.push_back({design, [&d, &quiet] {
                        d.quiet = d.quiet || quiet;
                        return cli::run_layout_design(d);
                      }});
}

void add_thrusters_analysis(CLI::App* thrusters, std::vector<std::shared_ptr<void>>& store, Commands& commands) {
  auto& a = keep<cli::ThrustersAnalyzeOptions>(store);
  auto* analyze = thrusters->add_subcommand(
      "analyze", "Torque matrix, e_min, impulse bits, positive spanning, AMS, max torques, capability radius, "
                 "parasitic force, single failures, per CoM");
  analyze->add_option("CONFIG", a.config_file, "Thruster configuration (YAML)")->required();
  analyze->add_option("-o,--out", a.out, "Output file (default: stdout), written atomically");
  analyze->add_option("--format", a.format, "Output format")->check(CLI::IsMember({"json", "table"}));
  analyze->add_option("--svg", a.svgs,
                      "Also write the configuration picture (SVG) here; given k times, picture k is about CoM k "
                      "(nominal first)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);  // one file per --svg: a positional after it stays one
  commands.push_back({analyze, [&a] { return cli::run_thrusters_analyze(a); }});

  auto& l = keep<cli::ThrustersAllocateOptions>(store);
  auto* allocate = thrusters->add_subcommand("allocate", "Allocate one torque demand and fire it");
  allocate->add_option("CONFIG", l.config_file, "Thruster configuration (YAML)")->required();
  allocate->add_option("--torque", l.torque, "Demand TX,TY,TZ [N*m], body axes")->required();
  allocate->add_option("--method", l.method, "Allocation method")->check(CLI::IsMember({"pinv", "redistributed", "lp"}));
  allocate->add_option("--lp-solver", l.lp_solver, "Solver for --method lp")->check(CLI::IsMember({"fast", "clp"}));
  allocate->add_option("--min-on-time", l.policy, "Minimum-on-time policy")
      ->check(CLI::IsMember({"drop", "round_up", "carry", "reallocate"}));
  allocate->add_option("--com", l.com_index, "Index of the CoM in the file (0 = nominal)");
  allocate->add_option("-o,--out", l.out, "Output file (default: stdout), written atomically");
  commands.push_back({allocate, [&l] { return cli::run_thrusters_allocate(l); }});
}

// --seed, --threads, --population, --generations of the thruster optimiser.
template <class Options>
void add_optimizer_budget(CLI::App* cmd, Options& o, const std::string& seed_help, const std::string& threads_help) {
  optional_option<std::uint64_t, long long>(cmd, "--seed", o.seed, seed_help)->check(CLI::Range(0LL, kMaxSeed));
  optional_option(cmd, "--threads", o.threads, threads_help)->check(CLI::Range(1, 256));
  optional_option(cmd, "--population", o.population, "Population size")->check(CLI::Range(5, 100000));
  optional_option(cmd, "--generations", o.generations, "Generations")->check(CLI::Range(1, 1000000));
}

void add_thrusters_design(CLI::App* thrusters, const bool& quiet, std::vector<std::shared_ptr<void>>& store,
                          Commands& commands) {
  auto& o = keep<cli::ThrustersOptimizeOptions>(store);
  auto* opt = thrusters->add_subcommand(
      "optimize", "Design a thruster configuration; writes DIR/best.yaml, result.json, convergence.svg, config.svg, "
                  "timing.json (+ front.* for pareto, compare.json and fig5-on-time.svg with a reference)");
  opt->add_option("DESIGN", o.design_file, "Thruster design file (YAML)")->required();
  opt->add_option("--algorithm", o.algorithm, kThrusterAlgorithms)
      ->check(CLI::IsMember({"de", "ga", "sade", "pso", "cmaes", "nsga2"}));
  add_optimizer_budget(opt, o, "Random seed", "Evaluation threads");
  opt->add_flag("--polish", o.polish, "NLopt derivative-free polish of the best individual");
  opt->add_option("--out", o.out_dir, "Output folder (default: current folder)");
  opt->add_flag("--quiet", o.quiet, "No progress and no summary");
  commands.push_back({opt, [&o, &quiet] {
                        o.quiet = o.quiet || quiet;
                        return cli::run_thrusters_optimize(o);
                      }});

  auto& s = keep<cli::ThrustersStudyOptions>(store);
  auto* study = thrusters->add_subcommand(
      "study", "Study T's comparison: counts x algorithms x runs; writes DIR/study.json, study.md, fig3-time.svg, "
               "fig4-fitness.svg, timing.json");
  study->add_option("DESIGN", s.design_file, "Thruster design file (YAML)")->required();
  study->add_option("--counts", s.counts, "Thruster counts, comma-separated (default 4,6,8,12)");
  study->add_option("--algorithms", s.algorithms, "Algorithms, comma-separated (default de,ga)");
  study->add_option("--runs", s.runs, "Runs per count and algorithm (run k uses seed + k)")->check(CLI::Range(1, 10000));
  add_optimizer_budget(study, s, "First seed", "Runs in parallel");
  study->add_option("--out", s.out_dir, "Output folder (default: current folder)");
  study->add_flag("--quiet", s.quiet, "No progress and no table");
  commands.push_back({study, [&s, &quiet] {
                        s.quiet = s.quiet || quiet;
                        return cli::run_thrusters_study(s);
                      }});

  auto& c = keep<cli::ThrustersCompareOptions>(store);
  auto* compare = thrusters->add_subcommand(
      "compare", "On-time of each thruster of two configurations for the same demands (study T Fig. 5); writes "
                 "DIR/compare.json, fig5-on-time.svg");
  compare->add_option("FIRST", c.first, "Thruster configuration (YAML), e.g. the reference")->required();
  compare->add_option("SECOND", c.second, "Thruster configuration (YAML), e.g. the optimised one")->required();
  compare->add_option("--demands", c.demands, "Design file giving the demands, CoMs, allocation")->required();
  compare->add_option("--out", c.out_dir, "Output folder (default: current folder)");
  commands.push_back({compare, [&c] { return cli::run_thrusters_compare(c); }});
}

void add_thrusters_simulate(CLI::App* thrusters, const bool& quiet, std::vector<std::shared_ptr<void>>& store,
                            Commands& commands) {
  auto& o = keep<cli::ThrustersSimulateOptions>(store);
  auto* cmd = thrusters->add_subcommand(
      "simulate", "Closed-loop attitude simulation of a manoeuvre; writes DIR/summary.json, timeseries.csv, SVG plots");
  cmd->add_option("CONFIG", o.config_file, "Thruster configuration with mass_properties (YAML)")->required();
  cmd->add_option("MANEUVER", o.maneuver_file, "Manoeuvre (YAML)")->required();
  cmd->add_option("--out", o.out_dir, "Output folder (default: current folder)");
  cmd->add_option("--compare", o.compare_file, "Second configuration on the same manoeuvre (DIR/compare/, DIR/compare.txt)");
  cmd->add_option("--monte-carlo", o.monte_carlo, "Monte Carlo cases (DIR/monte_carlo.*)")->check(CLI::Range(1, 1000000));
  cmd->add_option_function<long long>(
         "--seed", [&o](const long long& v) { o.seed = static_cast<std::uint64_t>(v); }, "Monte Carlo seed")
      ->check(CLI::Range(0LL, kMaxSeed));
  cmd->add_option("--threads", o.threads, "Monte Carlo threads (0 = all cores)")->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet", o.quiet, "No progress and no summary line");
  commands.push_back({cmd, [&o, &quiet] {
                        o.quiet = o.quiet || quiet;
                        return cli::run_thrusters_simulate(o);
                      }});
}

void add_design(CLI::App& app, const bool& quiet, std::vector<std::shared_ptr<void>>& store, Commands& commands) {
  auto& o = keep<cli::DesignOptions>(store);
  auto* cmd = app.add_subcommand(
      "design", "The whole chain on one mission file: bus, layout, CoM path, thrusters, closed loop, one HTML report");
  cmd->add_option("MISSION", o.mission_file, "Mission file (YAML)")->required();
  optional_option<std::uint64_t, long long>(cmd, "--seed", o.seed, "Random seed (overrides the mission's)")
      ->check(CLI::Range(0LL, 2000000000LL));
  cmd->add_option("--out", o.out_dir, "Output folder; the stage cache lives here (default: out/design)");
  cmd->add_flag("--quiet", o.quiet, "No progress and no summary; only where the report is");
  commands.push_back({cmd, [&o, &quiet] {
                        o.quiet = o.quiet || quiet;
                        return cli::run_design(o);
                      }});
}

// Runs a parsed command; errors become exit codes (README, "Exit status").
int run_command(const std::function<int()>& run) {
  try {
    return run();
  } catch (const InputError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
  } catch (const UsageError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
  } catch (const OutputPathError& e) {  // an unusable --out, for every command
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
  } catch (const std::exception& e) {
    fmt::print(stderr, "satlayout: failed: {}\n", e.what());
    return cli::kExitFailure;
  } catch (...) {
    fmt::print(stderr, "satlayout: failed: unknown error\n");
    return cli::kExitFailure;
  }
  return cli::kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"satlayout: configuration design of a geostationary communication satellite\n"
               "(thruster configuration and component layout)",
               "satlayout"};
  app.set_version_flag("--version", std::string("satlayout ") + SATLAYOUT_VERSION);
  app.require_subcommand(1);
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "No progress output");

  std::vector<std::shared_ptr<void>> store;
  Commands commands;
  add_massprops(app, store, commands);
  add_schema(app, store, commands);
  add_layout(app, quiet, store, commands);
  auto* thrusters = app.add_subcommand("thrusters", "Thruster configuration: analysis and control allocation");
  thrusters->require_subcommand(1);
  add_thrusters_analysis(thrusters, store, commands);
  add_thrusters_design(thrusters, quiet, store, commands);
  add_thrusters_simulate(thrusters, quiet, store, commands);
  add_design(app, quiet, store, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? cli::kExitOk : cli::kExitBadInput;
  }
  for (const auto& c : commands)
    if (*c.app) return run_command(c.run);
  return cli::kExitBadInput;
}
