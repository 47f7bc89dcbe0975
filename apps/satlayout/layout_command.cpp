#include "layout_command.hpp"

#include "satlayout/api/layout_check.hpp"
#include "satlayout/api/layout_optimize.hpp"
#include "satlayout/core/interrupt.hpp"
#include "satlayout/io/output_folder.hpp"
#include "satlayout/report/layout_run_files.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace satlayout::cli {
namespace {

api::LayoutOptimizeRequest layout_request(const LayoutOptimizeOptions& options) {
  api::LayoutOptimizeRequest req = api::read_layout_optimize_request(options.spec_file);
  req.seed = options.seed;
  req.runs = options.runs;
  req.time_limit = options.time_limit;
  req.max_evaluations = options.max_evaluations;
  req.stall_window = options.stall_window;
  req.stall_tolerance = options.stall_tolerance;
  req.threads = options.threads;
  try {
    req.validate();
  } catch (const InputError& e) {
    // The settings may come from the command line or the file.
    const auto& issues = e.issues();
    if (std::any_of(issues.begin(), issues.end(), [](const InputIssue& i) {
          return i.where.key == "threads" || i.where.key.rfind("optimizer.", 0) == 0;
        }))
      throw UsageError(fmt::format("{} (from the command line or {})", e.what(), options.spec_file));
    throw;
  }
  return req;
}

}  // namespace

int run_layout_optimize(const LayoutOptimizeOptions& options) {
  const api::LayoutOptimizeRequest req = layout_request(options);
  const std::filesystem::path dir = options.out_dir.empty() ? "." : options.out_dir;
  const OutputFolder held(dir);  // made and locked for the run: a second one fails at once
  ProgressDisplay display(options.quiet);
  const InterruptGuard interrupt_guard;  // SIGINT/SIGTERM: keep the finished runs (core/interrupt.hpp)
  const auto r = api::run_layout_optimize(req, interruptible_hooks(display));
  if (r.empty()) {
    fmt::print(stderr, "satlayout: interrupted before the first run finished; nothing written\n");
    return kExitInterrupted;
  }
  OutputSet out(dir, "result.json");
  api::write_layout_optimize_files(r, out, options.circles);
  out.commit();
  if (r.interrupted()) {
    fmt::print(stderr, "satlayout: interrupted: wrote the best of the {} of {} runs that finished to {}\n",
               r.set.runs.size(), r.set.requested_runs, (dir / "result.json").string());
    if (!options.quiet) std::fputs(layout::layout_run_summary(r.set).c_str(), stdout);
    return kExitInterrupted;
  }
  if (!options.quiet) {
    std::fputs(layout::layout_run_summary(r.set).c_str(), stdout);
    fmt::print("wrote {}, timing.json and one SVG plan per face (best run, seed {})\n",
               (dir / "result.json").string(), r.set.best().seed);
  }
  return r.feasible() ? kExitOk : kExitInfeasible;
}

int run_layout_check(const LayoutCheckOptions& options) {
  const auto r = api::run_layout_check({options.result_file});
  if (!options.quiet) std::fputs(api::layout_check_table(r).c_str(), stdout);
  for (const auto& d : r.disagreements) fmt::print("{}\n", d);
  std::fputs(api::layout_check_verdict(r).c_str(), stdout);
  return r.ok() ? kExitOk : kExitInfeasible;
}

}  // namespace satlayout::cli
