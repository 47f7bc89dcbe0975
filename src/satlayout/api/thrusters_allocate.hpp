#pragma once
// One torque demand allocated over a thruster configuration and fired for
// one control period: what `satlayout thrusters allocate` computes.
//
//   api::ThrusterAllocationRequest req;
//   req.config = thrusters::read_thruster_config_file("examples/thrusters/reference-6.yaml");
//   req.torque = {5, 0, -3};                                   // [N*m], body axes
//   req.method = thrusters::AllocationMethod::lp;
//   const auto r = api::run_thruster_allocation(req);
//   r.period.fired.achieved;                                   // [N*m] what the fired pulses give

#include "satlayout/api/run_hooks.hpp"
#include "satlayout/thrusters/allocation.hpp"
#include "satlayout/thrusters/firing.hpp"
#include "satlayout/thrusters/thruster_config.hpp"

#include <Eigen/Dense>

#include <string>

namespace satlayout::api {

struct ThrusterAllocationRequest {
  thrusters::ThrusterConfig config;
  std::string source;  //!< the configuration's file, written as "config_file"; may be empty
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  //!< [N*m] demand, body axes about the CoM
  thrusters::AllocationMethod method = thrusters::AllocationMethod::redistributed;
  thrusters::LpSolver lp_solver = thrusters::LpSolver::fast;  //!< for the lp method
  thrusters::MinOnTimePolicy policy = thrusters::MinOnTimePolicy::drop;
  int com_index = 0;  //!< which CoM of config.com_B (0 = nominal)
  // The configuration (thrusters::validate), torque finite and within the
  // physical bound, com_index in range; InputError naming the field.
  void validate() const;
};

struct ThrusterAllocationResult {
  thrusters::ThrusterConfig config;
  std::string source;
  thrusters::AllocationMethod method = thrusters::AllocationMethod::redistributed;
  thrusters::MinOnTimePolicy policy = thrusters::MinOnTimePolicy::drop;
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();   //!< [m] the CoM used
  Eigen::Vector3d demand = Eigen::Vector3d::Zero();  //!< [N*m]
  // One control period: `commanded` (the allocation whose pulses were fired:
  // thrusts, the torque they give) and `fired` (the pulses after the minimum
  // on-time, what they give) side by side; fired_error = |demand - fired|.
  thrusters::FiredDemand period;
};

ThrusterAllocationResult run_thruster_allocation(const ThrusterAllocationRequest& request, const RunHooks& hooks = {});

// The command's output (JSON, commanded and achieved side by side).
std::string thruster_allocation_json_text(const ThrusterAllocationResult& result);

}  // namespace satlayout::api
