// satlayout command-line program: parse -> validate -> run -> write.
// The only translation unit that includes CLI11 (its headers are slow).

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <exception>

#include "layout_command.hpp"
#include "layout_design_command.hpp"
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
      layout_opt.quiet = layout_opt.quiet || quiet;
      return cli::run_layout_optimize(layout_opt);
    }
    if (*layout_check_cmd) return cli::run_layout_check(layout_check);
    if (*design_cmd) return run_design();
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
