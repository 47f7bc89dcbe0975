#pragma once
// The files of a layout run set, in one folder:
//   <face>.svg    one plan per floor face, best run
//   timing.json   wall and processor times of every run (the only file
//                 that differs between two runs with the same seed)
//   result.json   the best layout, verification, runs, statistics;
//                 written last, so its presence means the set is complete
// The files are written as one output set (io/output_set: staged, result.json
// renamed last, a manifest so that a later run removes this run's stale plans).
// For the same spec and seed every file but timing.json is byte-identical.

#include "satlayout/io/output_set.hpp"
#include "satlayout/optimize/layout_runs.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace satlayout::layout {

inline constexpr const char* kLayoutTimingFormat = "satlayout-layout-timing-1";

struct LayoutFileOptions {
  bool circles = false;  // draw the finite circles in the plans
};

// result.json of a (non-empty) set: layout_result_json of the best run, plus
// the runs, statistics and the interruption mark.
nlohmann::json layout_run_set_json(const LayoutRunSet& set);
// timing.json: per run seconds and cpu_seconds, and their statistics.
nlohmann::json layout_timing_json(const LayoutRunSet& set);
// One SVG plan per face for `pose` with its verification: (file name, SVG).
std::vector<std::pair<std::string, std::string>> layout_plans(const LayoutProblem& problem, const Pose& pose,
                                                              const VerificationReport& report,
                                                              const LayoutFileOptions& options = {});
// All of the above, rendered (a failure there adds nothing), added to `out`
// (result.json is the main file of the command's set); the set must not be empty.
void add_layout_run_files(const LayoutRunSet& set, OutputSet& out, const LayoutFileOptions& options = {});
// The per-run table and the summary lines the CLI prints.
std::string layout_run_summary(const LayoutRunSet& set);

}  // namespace satlayout::layout
