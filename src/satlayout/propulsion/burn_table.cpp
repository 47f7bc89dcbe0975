#include "satlayout/propulsion/burn_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace satlayout::propulsion {

using thrusters::AllocationStatus;
using thrusters::MinOnTimePolicy;

void BurnTable::build(const thrusters::ThrusterConfig& config, const ComAtFill& com_at_fill,
                      const BurnTableOptions& options, const std::array<bool, kBurnDirections>& directions) {
  if (options.samples < 2 || options.samples > kMaxSamples)
    throw std::invalid_argument(fmt::format("burn table: 2 to {} fill samples, got {}", kMaxSamples, options.samples));
  if (options.carry_periods < 1) throw std::invalid_argument("burn table: carry_periods must be at least 1");
  options_ = options;
  samples_ = options.samples;
  built_ = directions;
  const auto n = static_cast<Eigen::Index>(config.thrusters.size());
  directions_B_.resize(3, n);
  positions_B_.resize(3, n);
  f_max_.resize(n);
  mass_flow_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& t = config.thrusters[static_cast<std::size_t>(i)];
    directions_B_.col(i) = t.direction_B;
    positions_B_.col(i) = t.position_B;
    f_max_[i] = t.max_thrust;
    mass_flow_[i] = t.mass_flow();
  }
  period_ = config.control_period;
  thrusters::AllocatorOptions alloc_options;
  alloc_options.lp_solver = options.lp_solver;
  thrusters::ForceTorqueAllocator allocator(config, com_at_fill(1.0), alloc_options);
  // The firing's own torque is taken about the origin and not used: the
  // fired torque about each CoM is computed below from the fired on-times.
  thrusters::Firing firing(config, Eigen::Vector3d::Zero(), options.min_on_time);
  thrusters::ForceTorqueResult r;
  for (int s = 0; s < samples_; ++s) {
    const double f = fill(s);
    const Eigen::Vector3d com = com_at_fill(f);
    com_B_[s] = com;
    thrusters::TorqueMatrix A(3, n);
    for (Eigen::Index i = 0; i < n; ++i) A.col(i) = (positions_B_.col(i) - com).cross(directions_B_.col(i));
    allocator.set_torque_matrix(A);
    for (const auto d : kAllBurnDirections) {
      if (!built_[static_cast<int>(d)]) continue;
      const Eigen::Vector3d u = burn_direction_B(d);
      allocator.allocate_burn(u, options.max_parasitic_ratio, r);
      BurnPattern& p = patterns_[static_cast<int>(d)][s];
      p.status = r.status;
      p.fill = f;
      p.com_B = com;
      p.commanded_thrust = r.thrust;
      p.commanded_efficiency = r.efficiency;
      fire(firing, p, u);
      Scalars& v = scalars_[static_cast<int>(d)];
      v.along[s] = p.along;
      v.mass_flow[s] = p.mass_flow;
      v.efficiency[s] = p.fired_efficiency;
      v.torque[s] = p.fired_torque_B.norm();
      v.parasitic[s] = p.parasitic_force_B.norm();
      v.usable[s] = p.status == AllocationStatus::exact && p.along > 0;
    }
  }
}

void BurnTable::fire(thrusters::Firing& firing, BurnPattern& p, const Eigen::Vector3d& u) const {
  // Stateless policies fire every period alike; carry is averaged over a window.
  const int periods = options_.min_on_time == MinOnTimePolicy::carry ? options_.carry_periods : 1;
  firing.reset();
  thrusters::FiringResult fr;
  const auto n = f_max_.size();
  p.fired_on_time.setZero(n);
  for (int k = 0; k < periods; ++k) {
    firing.fire(p.commanded_thrust, fr);
    p.fired_on_time += fr.on_time;
  }
  p.fired_on_time /= periods;
  p.commanded_on_time = fr.commanded_on_time;
  // Period means of the fired pulses.
  p.fired_force_B.setZero();
  p.fired_torque_B.setZero();
  p.mass_flow = 0;
  p.thrusters_fired = 0;
  double thrust_sum = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double F = f_max_[i] * p.fired_on_time[i] / period_;
    if (!(F > 0)) continue;
    ++p.thrusters_fired;
    thrust_sum += F;
    p.fired_force_B += F * directions_B_.col(i);
    p.fired_torque_B += F * (positions_B_.col(i) - p.com_B).cross(directions_B_.col(i));
    p.mass_flow += mass_flow_[i] * p.fired_on_time[i] / period_;
  }
  p.along = u.dot(p.fired_force_B);
  p.parasitic_force_B = p.fired_force_B - p.along * u;
  p.fired_efficiency = thrust_sum > 0 ? p.along / thrust_sum : 0.0;
  p.exhaust_velocity = p.mass_flow > 0 ? p.along / p.mass_flow : 0.0;
}

namespace {
// Sample below the fill and the weight of the one above.
std::pair<int, double> bracket(double fill, int samples) {
  const double x = std::clamp(fill, 0.0, 1.0) * (samples - 1);
  const int j = std::min(static_cast<int>(x), samples - 2);
  return {j, x - j};
}
}  // namespace

Eigen::Vector3d BurnTable::com_at(double fill) const {
  const auto [j, w] = bracket(fill, samples_);
  return com_B_[j] + w * (com_B_[j + 1] - com_B_[j]);
}

double BurnTable::at_fill(const std::array<double, kMaxSamples>& values, double fill) const {
  const auto [j, w] = bracket(fill, samples_);
  return values[j] + w * (values[j + 1] - values[j]);
}

BurnPoint BurnTable::at(BurnDirection d, double fill) const {
  BurnPoint out;
  if (!has(d)) return out;
  const auto [j, w] = bracket(fill, samples_);
  const Scalars& v = scalars_[static_cast<int>(d)];
  const auto lerp = [j = j, w = w](const std::array<double, kMaxSamples>& a) { return a[j] + w * (a[j + 1] - a[j]); };
  out.along = lerp(v.along);
  out.mass_flow = lerp(v.mass_flow);
  out.efficiency = lerp(v.efficiency);
  out.torque = lerp(v.torque);
  out.parasitic_force = lerp(v.parasitic);
  out.attainable = v.usable[j] && v.usable[j + 1] && out.mass_flow > 0;
  out.exhaust_velocity = out.attainable ? out.along / out.mass_flow : 0.0;
  return out;
}

}  // namespace satlayout::propulsion
