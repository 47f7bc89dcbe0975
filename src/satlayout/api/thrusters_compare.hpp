#pragma once
// Study T's Fig. 5: the on-time of each thruster of several configurations
// for the same demands, CoMs, allocation and firing. What `satlayout
// thrusters compare` computes and writes (compare.json, fig5-on-time.svg).
//
//   api::ThrusterCompareRequest req;
//   req.spec = thruster_design::read_design_spec_file("examples/thrusters/study-t.yaml");  // the demands
//   req.configs = {{ref, "reference-6"}, {best, "optimised"}};
//   const auto r = api::run_thruster_compare(req);
//   r.comparison.evaluations[1].total_on_time;   // [s]

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/io/output_set.hpp"
#include "satlayout/report/thruster_design_report.hpp"
#include "satlayout/thruster_design/design_spec.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <string>
#include <utility>
#include <vector>

namespace satlayout::api {

struct ComparedConfig {
  thrusters::ThrusterConfig config;  //!< put in the design's context (its CoMs, control, plumes) by the run
  std::string label;                 //!< the name in the outputs
};

struct ThrusterCompareRequest {
  thruster_design::DesignSpec spec;     //!< gives the demands, CoMs, allocation and firing
  // At least two. One of another thruster count is judged on the spec with
  // its face rule replicated for that count (optimize::spec_for_count, as a
  // study does); a spec with per-thruster faces fits its own count only.
  std::vector<ComparedConfig> configs;
  void validate() const;
};

// The label `thrusters compare` gives a configuration: its name, or the file's stem.
std::string compare_label(const thrusters::ThrusterConfig& config, const std::string& file);

struct ThrusterCompareResult {
  thruster_design::DesignSpec spec;
  OnTimeComparison comparison;  //!< labels, thruster names and the evaluation (fired pulses) of each
};

ThrusterCompareResult run_thruster_compare(const ThrusterCompareRequest& request, const RunHooks& hooks = {});

// The comparison of configurations already evaluated on `spec`'s demands.
OnTimeComparison on_time_comparison(std::vector<std::string> labels,
                                    const std::vector<const thrusters::ThrusterConfig*>& configs,
                                    std::vector<thruster_design::DesignEvaluation> evaluations);

// fig5-on-time.svg, compare.json: (name, contents).
std::vector<std::pair<std::string, std::string>> thruster_compare_files(const ThrusterCompareResult& result);
void write_thruster_compare_files(const ThrusterCompareResult& result, OutputSet& out);

}  // namespace satlayout::api
