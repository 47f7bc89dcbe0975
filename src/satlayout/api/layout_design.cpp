#include "satlayout/api/layout_design.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/report/bus_result_json.hpp"
#include "satlayout/report/bus_summary_md.hpp"
#include "satlayout/report/bus_svg.hpp"
#include "satlayout/report/layout_run_files.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace satlayout::api {

int BusDesignRequest::resolved_runs() const { return runs.value_or(spec.settings.runs.value_or(1)); }

void BusDesignRequest::validate() const {
  Violations v;
  v.absorb([&] { bus::validate(spec); });
  const int n = resolved_runs();
  if (n < 1 || n > 10000) v.add("detail_layout.optimizer.runs", std::to_string(n), "must lie in [1, 10000]");
  v.throw_if_any();
}

BusDesignResult run_bus_design(const BusDesignRequest& request, const RunHooks& hooks) {
  request.validate();
  BusDesignResult r;
  r.spec = request.spec;
  bus::BusDesignOptions opt;
  opt.seed = request.seed.value_or(r.spec.settings.seed);
  opt.runs = request.resolved_runs();
  const std::size_t per_run = static_cast<std::size_t>(std::max(1, r.spec.settings.iterations));
  const std::string stage = file_stage("design", request.spec_file);
  opt.progress = [&](int attempt, int run, int step, double merit) {
    hooks.report(stage, static_cast<std::size_t>(run) * per_run + static_cast<std::size_t>(step),
                 static_cast<std::size_t>(opt.runs) * per_run,
                 fmt::format("attempt {}, run {}/{}, merit {:.6g}", attempt + 1, run + 1, opt.runs, merit));
  };
  opt.stop = [&] { return hooks.stop_requested(); };
  try {
    r.design = bus::design_bus(r.spec, opt);
  } catch (const bus::InfeasibleDesign& e) {
    r.infeasible = e.what();
    hooks.finish(stage, "infeasible");
    return r;
  }
  hooks.finish(stage, fmt::format("{}/{} feasible", r.design.statistics.feasible, r.design.statistics.runs));
  return r;
}

std::vector<std::pair<std::string, std::string>> bus_design_files(const BusDesignResult& r) {
  const auto& d = r.design;
  auto result = bus::bus_result_json(r.spec, d);
  std::string summary = bus::bus_summary_markdown(r.spec, d);
  if (d.interrupted) {  // the mark only when set: an uninterrupted design keeps its bytes
    result["interrupted"] = true;
    result["runs_requested"] = d.runs_requested;
    summary += fmt::format("\n**Interrupted**: {} of {} detail-layout runs of the last attempt finished; the "
                           "design holds the finished runs only.\n",
                           d.runs.size(), d.runs_requested);
  }
  // Serialised first, so that a failure there adds nothing.
  std::vector<std::pair<std::string, std::string>> files;
  const std::string result_text = dump_checked_json(result, "the bus design result");
  const std::string timing_text = dump_checked_json(bus::bus_timing_json(d), "the bus design timing");
  for (auto& plan : layout::layout_plans(layout::LayoutProblem(d.layout), d.best().pose, d.best().report))
    files.push_back(std::move(plan));
  files.emplace_back("bus.svg", bus::bus_three_view_svg(r.spec, d));
  files.emplace_back("summary.md", summary);
  files.emplace_back("timing.json", timing_text);
  files.emplace_back("result.json", result_text);
  return files;
}

void write_bus_design_files(const BusDesignResult& result, OutputSet& out) {
  for (const auto& [name, text] : bus_design_files(result)) out.add(name, text);
}

}  // namespace satlayout::api
