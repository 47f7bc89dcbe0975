#include "layout_design_command.hpp"

#include "satlayout/bus/bus_spec_reader.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/progress.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/optimize/bus_design.hpp"
#include "satlayout/report/bus_result_json.hpp"
#include "satlayout/report/bus_summary_md.hpp"
#include "satlayout/report/bus_svg.hpp"
#include "satlayout/report/layout_run_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace satlayout::cli {
namespace {

constexpr int kExitInfeasible = 3;

}  // namespace

int run_layout_design(const LayoutDesignOptions& options) {
  const bus::BusSpec spec = bus::read_bus_spec_file(options.spec_file);
  bus::BusDesignOptions opt;
  opt.seed = options.seed.value_or(spec.settings.seed);
  opt.runs = options.runs.value_or(spec.settings.runs.value_or(0));
  if (opt.runs < 1 || opt.runs > 10000) throw UsageError("--runs must lie in [1, 10000]");
  const std::filesystem::path dir = options.out_dir.empty() ? "." : options.out_dir;
  const OutputFolder held(dir);  // made and locked for the run: a second one fails at once

  const std::size_t per_run = static_cast<std::size_t>(std::max(1, spec.settings.iterations));
  Progress progress(fmt::format("design {}", std::filesystem::path(options.spec_file).filename().string()),
                    static_cast<std::size_t>(opt.runs) * per_run, progress_wanted(options.quiet));
  opt.progress = [&](int attempt, int run, int step, double merit) {
    progress.update(static_cast<std::size_t>(run) * per_run + static_cast<std::size_t>(step),
                    fmt::format("attempt {}, run {}/{}, merit {:.6g}", attempt + 1, run + 1, opt.runs, merit));
    return true;
  };
  bus::BusDesign design;
  try {
    design = bus::design_bus(spec, opt);
  } catch (const bus::InfeasibleDesign& e) {
    progress.finish("infeasible");
    fmt::print(stderr, "satlayout: design infeasible: {}\n", e.what());
    return kExitInfeasible;
  }
  progress.finish(fmt::format("{}/{} feasible", design.statistics.feasible, design.statistics.runs));

  // One output set: plans, picture, summary, timing, then result.json last.
  const std::string result = dump_checked_json(bus::bus_result_json(spec, design), "the bus design result");
  const std::string timing = dump_checked_json(bus::bus_timing_json(design), "the bus design timing");
  OutputSet out(dir, "result.json");
  for (const auto& [name, svg] : layout::layout_plans(layout::LayoutProblem(design.layout), design.best().pose,
                                                      design.best().report))
    out.add(name, svg);
  out.add("bus.svg", bus::bus_three_view_svg(spec, design));
  out.add("summary.md", bus::bus_summary_markdown(spec, design));
  out.add("timing.json", timing);
  out.add("result.json", result);
  out.commit();

  if (!options.quiet) {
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
  return design.feasible ? 0 : kExitInfeasible;
}

}  // namespace satlayout::cli
