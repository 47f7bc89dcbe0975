#include "design_command.hpp"

#include "satlayout/core/interrupt.hpp"
#include "satlayout/design/mission.hpp"
#include "satlayout/design/pipeline.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

namespace satlayout::cli {
namespace {

void print_summary(const design::DesignOutcome& outcome) {
  const auto reused = std::count_if(outcome.stages.begin(), outcome.stages.end(),
                                    [](const design::StageRun& s) { return s.reused; });
  fmt::print("{} requirements, {} not met; {} of {} stages reused\n", outcome.requirements.size(), outcome.failed,
             reused, outcome.stages.size());
  for (const auto& r : outcome.requirements)
    if (!r.satisfied)
      fmt::print("  not met: [{}] {}: {:.6g} {} {} {:.6g}{}\n", r.stage, r.name, r.value, r.unit, r.relation, r.limit,
                 r.commanded ? fmt::format(" (commanded {:.6g})", *r.commanded) : "");
}

}  // namespace

int run_design(const DesignOptions& options) {
  const design::Mission mission = design::read_mission_file(options.mission_file);
  design::DesignOptions o;
  o.out_dir = options.out_dir;
  o.seed = options.seed;
  o.tool_version = SATLAYOUT_VERSION;
  ProgressDisplay display(options.quiet);
  // SIGINT/SIGTERM: keep the finished stages, mark design.json (core/interrupt.hpp).
  const InterruptGuard interrupt_guard;
  design::DesignOutcome outcome;
  try {
    outcome = design::run_design(mission, o, interruptible_hooks(display));
  } catch (const design::StageError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
    return kExitBadInput;
  }
  for (const auto& s : outcome.stages)
    if (!s.cache_note.empty())
      fmt::print(stderr, "satlayout: stage {}: its stage.json was not reused ({}); recomputed\n", s.name, s.cache_note);
  if (outcome.interrupted) {
    std::string done;
    for (const auto& s : outcome.stages) done += (done.empty() ? "" : ", ") + s.name;
    fmt::print(stderr, "satlayout: interrupted: {} of 4 stages finished ({}); wrote {} marked interrupted\n",
               outcome.stages.size(), done.empty() ? "none" : done, outcome.design_file);
    return kExitInterrupted;
  }
  if (!options.quiet) print_summary(outcome);
  fmt::print("report: {}\n", outcome.report_file);
  return outcome.failed == 0 ? kExitOk : kExitInfeasible;
}

}  // namespace satlayout::cli
