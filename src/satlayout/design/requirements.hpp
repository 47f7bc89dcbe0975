#pragma once
// The requirements of a design and their verdicts (docs/design-pipeline.md,
// "Requirements and verdicts"): each a row of stage, name, value, relation,
// limit, margin and unit, judged from the stages' typed data.

#include "satlayout/design/stage_data.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace satlayout::design {

struct Requirement {
  std::string stage, name;
  double value = 0, limit = 0, margin = 0;  //!< margin > 0 (or = 0 for >=/<=) holds
  std::string relation, unit;
  bool satisfied = false;
  // Beside a value of the fired pulses (a thruster demand's error), the
  // commanded one it came from; shown, never judged.
  std::optional<double> commanded;
};

// margin = value - limit for >= and >, limit - value for <= and <.
Requirement requirement(std::string stage, std::string name, double value, std::string relation, double limit,
                        std::string unit);

// Every requirement of the four stages; `pointing` [rad] bounds the pointing
// error after settling of every closed-loop run (a run that never settles fails).
std::vector<Requirement> collect_requirements(const BusStageData& bus, const ThrusterStageData& thrusters,
                                              const AnalyzeStageData& analyze, const SimulateStageData& simulate,
                                              double pointing);

// design.json's "requirements": value "never settled" and margin null where infinite.
nlohmann::json requirements_json(const std::vector<Requirement>& requirements);

}  // namespace satlayout::design
