#include "layout_design_command.hpp"

#include "satlayout/api/layout_design.hpp"
#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/core/interrupt.hpp"
#include "satlayout/io/output_folder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace satlayout::cli {
namespace {

void print_summary(const bus::BusDesign& design, const std::filesystem::path& dir) {
  const auto& c = design.config;
  const auto& k = design.conditions;
  fmt::print("bus {:.0f} x {:.0f} x {:.0f} mm, {} floors, wet mass {:.1f} kg (margin {:.1f} %), first modes "
             "{:.1f} Hz lateral, {:.1f} Hz axial\n",
             1e3 * c.size.x(), 1e3 * c.size.y(), 1e3 * c.size.z(), c.floors.size(), c.budget.wet,
             100 * c.budget.margin, k.lateral.frequency_hz, k.axial.frequency_hz);
  fmt::print("primary layout: {} |z_m - z_e| = {:.6g} m ({}); {} attempt(s)\n", design.assignment.method,
             design.assignment.objective, design.assignment.proven_optimal ? "proven optimum" : "no proof",
             design.attempts.size());
  const auto& mp = k.nominal;
  fmt::print("detail layout: {}/{} runs exactly feasible; nominal sum |products| = {:.3e} kg*m^2, CoM ({:.3f}, "
             "{:.3f}, {:.3f}) mm\n",
             design.statistics.feasible, design.statistics.runs,
             std::abs(mp.products.xy) + std::abs(mp.products.yz) + std::abs(mp.products.xz), 1e3 * mp.com_B.x(),
             1e3 * mp.com_B.y(), 1e3 * mp.com_B.z());
  fmt::print("wrote {}/{{result.json, timing.json, bus.svg, summary.md, floor*.svg}}\n", dir.string());
}

}  // namespace

int run_layout_design(const LayoutDesignOptions& options) {
  api::BusDesignRequest req;
  req.spec = bus::read_bus_spec_file(options.spec_file);
  req.spec_file = options.spec_file;
  req.seed = options.seed;
  req.runs = options.runs;
  validate_request([&] { req.validate(); }, options.runs ? FlagNames{{"detail_layout.optimizer.runs", "--runs"}} : FlagNames{});
  const std::filesystem::path dir = options.out_dir.empty() ? "." : options.out_dir;
  const OutputFolder held(dir);  // made and locked for the run: a second one fails at once

  ProgressDisplay display(options.quiet);
  // SIGINT/SIGTERM: the detail-layout run under way is dropped, the finished
  // ones are written marked "interrupted" (core/interrupt.hpp).
  const InterruptGuard interrupt_guard;
  const auto r = api::run_bus_design(req, interruptible_hooks(display));
  if (!r.configured()) {
    fmt::print(stderr, "satlayout: design infeasible: {}\n", r.infeasible);
    return kExitInfeasible;
  }
  if (r.design.empty()) {
    fmt::print(stderr, "satlayout: interrupted before the first detail-layout run finished; nothing written\n");
    return kExitInterrupted;
  }
  // One output set: plans, picture, summary, timing, then result.json last.
  OutputSet out(dir, "result.json");
  api::write_bus_design_files(r, out);
  out.commit();
  if (r.interrupted()) {
    fmt::print(stderr, "satlayout: interrupted: wrote the {} of {} detail-layout runs that finished to {}\n",
               r.design.runs.size(), r.design.runs_requested, (dir / "result.json").string());
    return kExitInterrupted;
  }
  if (!options.quiet) print_summary(r.design, dir);
  return r.feasible() ? kExitOk : kExitInfeasible;
}

}  // namespace satlayout::cli
