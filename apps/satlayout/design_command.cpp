#include "design_command.hpp"

#include "satlayout/core/error.hpp"
#include "satlayout/core/interrupt.hpp"
#include "satlayout/design/mission.hpp"
#include "satlayout/design/pipeline.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>

namespace satlayout::cli {

namespace {
constexpr int kExitBadInput = 2;
constexpr int kExitRequirementFailed = 3;
}  // namespace

int run_design(const DesignOptions& options) {
  const design::Mission mission = design::read_mission_file(options.mission_file);
  design::DesignOptions o;
  o.out_dir = options.out_dir;
  o.seed = options.seed;
  o.quiet = options.quiet;
  o.tool_version = SATLAYOUT_VERSION;
  // SIGINT/SIGTERM: keep the finished stages, mark design.json (core/interrupt.hpp).
  const InterruptGuard interrupt_guard;
  o.stop = interrupt_requested;
  design::DesignOutcome outcome;
  try {
    outcome = design::run_design(mission, o);
  } catch (const design::StageError& e) {
    fmt::print(stderr, "satlayout: error: {}\n", e.what());
    return kExitBadInput;
  }
  if (outcome.interrupted) {
    std::string done;
    for (const auto& s : outcome.stages) done += (done.empty() ? "" : ", ") + s.name;
    fmt::print(stderr, "satlayout: interrupted: {} of 4 stages finished ({}); wrote {} marked interrupted\n",
               outcome.stages.size(), done.empty() ? "none" : done, outcome.design_file);
    return kExitInterrupted;
  }
  if (!options.quiet) {
    int reused = 0;
    for (const auto& s : outcome.stages) reused += s.reused ? 1 : 0;
    fmt::print("{} requirements, {} not met; {} of {} stages reused\n", outcome.requirements.size(), outcome.failed,
               reused, outcome.stages.size());
    for (const auto& r : outcome.requirements)
      if (!r.satisfied)
        fmt::print("  not met: [{}] {}: {:.6g} {} {} {:.6g}{}\n", r.stage, r.name, r.value, r.unit, r.relation, r.limit,
                   std::isfinite(r.commanded) ? fmt::format(" (commanded {:.6g})", r.commanded) : "");
  }
  fmt::print("report: {}\n", outcome.report_file);
  return outcome.failed == 0 ? 0 : kExitRequirementFailed;
}

}  // namespace satlayout::cli
