#pragma once
// JSON and text-table forms of the thruster analysis and of one allocation,
// as written by `satlayout thrusters analyze|allocate` (contract in
// docs/thrusters.md).

#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/firing.hpp"
#include "satlayout/thrusters/thruster_analysis.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace satlayout::thrusters {

// Top level: the configuration and the analysis about the nominal (first)
// CoM; `per_com` repeats the analysis for every CoM, nominal first.
nlohmann::json analysis_to_json(const ThrusterConfig& config, const std::vector<ComAnalysis>& analyses);
std::string analysis_table(const ThrusterConfig& config, const std::vector<ComAnalysis>& analyses);

// One demand allocated and fired (thrusters::allocate_and_fire): the
// commanded and the fired thrusts, on-times, torques and errors side by side.
nlohmann::json allocation_to_json(const ThrusterConfig& config, AllocationMethod method, const Eigen::Vector3d& com_B,
                                  const Eigen::Vector3d& demand, MinOnTimePolicy policy, const FiredDemand& result);

}  // namespace satlayout::thrusters
