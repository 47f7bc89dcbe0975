#include "satlayout/api/thrusters_allocate.hpp"

#include "satlayout/core/physical_limits.hpp"
#include "satlayout/core/validation.hpp"
#include "satlayout/io/json_output.hpp"
#include "satlayout/report/thruster_report.hpp"

#include <fmt/format.h>

#include <cmath>

namespace satlayout::api {

void ThrusterAllocationRequest::validate() const {
  Violations v;
  v.absorb([&] { thrusters::validate(config); });
  if (v.require_finite("torque", torque) && !(torque.cwiseAbs().maxCoeff() <= kMaxTorque))
    v.add("torque", value_text(torque),
          fmt::format("must not exceed {:g} N*m in magnitude (the physical bound)", kMaxTorque));
  const int n = static_cast<int>(config.com_B.size());
  if (com_index < 0 || com_index >= n)
    v.add("com_index", std::to_string(com_index),
          fmt::format("the configuration gives {} CoM(s), indices 0..{}", n, n - 1));
  v.throw_if_any();
}

ThrusterAllocationResult run_thruster_allocation(const ThrusterAllocationRequest& request, const RunHooks&) {
  request.validate();
  ThrusterAllocationResult r;
  r.config = request.config;
  r.source = request.source;
  r.method = request.method;
  r.policy = request.policy;
  r.com_B = request.config.com_B[static_cast<std::size_t>(request.com_index)];
  r.demand = request.torque;
  thrusters::AllocatorOptions ao;
  ao.lp_solver = request.lp_solver;
  const auto allocator = thrusters::make_allocator(request.method, thrusters::torque_matrix(r.config, r.com_B),
                                                   thrusters::max_thrusts(r.config), ao);
  thrusters::Firing firing(r.config, r.com_B, r.policy);
  thrusters::allocate_and_fire(*allocator, firing, r.demand, r.period);
  return r;
}

std::string thruster_allocation_json_text(const ThrusterAllocationResult& result) {
  auto j = thrusters::allocation_to_json(result.config, result.method, result.com_B, result.demand, result.policy,
                                         result.period);
  j["config_file"] = result.source;
  return dump_checked_json(j, "the allocation");
}

}  // namespace satlayout::api
