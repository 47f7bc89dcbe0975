#pragma once
// JSON, CSV and Markdown forms of the thruster design results written by
// `satlayout thrusters optimize|study|compare` (contract in
// docs/thruster-design.md). No timings here: those go to timing.json only,
// so these outputs are byte-identical for the same input and seed.

#include "satlayout/optimize/thruster_optimizer.hpp"
#include "satlayout/optimize/thruster_study.hpp"
#include "satlayout/thruster_design/design_evaluation.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace satlayout {

// Objective terms, per-CoM terms and every constraint (value, limit, margin)
// of one configuration.
nlohmann::json design_evaluation_json(const thruster_design::DesignSpec& spec, const thrusters::ThrusterConfig& config,
                                      const thruster_design::DesignEvaluation& evaluation);

// result.json of `thrusters optimize`. reference: the spec's reference
// configuration evaluated the same way (nullptr when the spec has none).
nlohmann::json optimization_result_json(const thruster_design::DesignSpec& spec,
                                        const thruster_design::ThrusterDesignProblem& problem,
                                        const optimize::ThrusterOptimization& run,
                                        const thrusters::ThrusterConfig& best_config,
                                        const thrusters::ThrusterConfig* reference_config,
                                        const thruster_design::DesignEvaluation* reference);

nlohmann::json pareto_front_json(const optimize::ThrusterOptimization& run,
                                 const thruster_design::DesignEvaluation* reference);
std::string pareto_front_csv(const optimize::ThrusterOptimization& run);

nlohmann::json study_json(const thruster_design::DesignSpec& spec, const optimize::StudyOptions& options,
                          const std::vector<optimize::StudyCell>& cells);
std::string study_markdown(const thruster_design::DesignSpec& spec, const optimize::StudyOptions& options,
                           const std::vector<optimize::StudyCell>& cells);

// Per-thruster on-time of several configurations over the same demands.
struct OnTimeComparison {
  std::vector<std::string> labels;                 //!< one per configuration
  std::vector<std::vector<std::string>> thrusters; //!< names per configuration
  std::vector<thruster_design::DesignEvaluation> evaluations;
};
nlohmann::json on_time_comparison_json(const thruster_design::DesignSpec& spec, const OnTimeComparison& c);

}  // namespace satlayout
