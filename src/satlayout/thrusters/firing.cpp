#include "satlayout/thrusters/firing.hpp"

#include "satlayout/core/vector_math.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace satlayout::thrusters {

Firing::Firing(const Eigen::Matrix3Xd& A, const Eigen::VectorXd& f_max, const Eigen::VectorXd& mass_flow,
               const Eigen::VectorXd& min_on_time, double period, MinOnTimePolicy policy)
    : period_(period), policy_(policy) {
  const auto n = A.cols();
  if (n < 1 || n > kMaxThrusters || f_max.size() != n || mass_flow.size() != n || min_on_time.size() != n)
    throw std::invalid_argument("firing: sizes of A, f_max, mass_flow, min_on_time differ or are out of range");
  if (!(period > 0) || (f_max.array() < 0).any() || (mass_flow.array() < 0).any() || (min_on_time.array() < 0).any() ||
      !f_max.allFinite() || !mass_flow.allFinite() || !min_on_time.allFinite() || !A.allFinite())
    throw std::invalid_argument("firing: period must be positive, bounds, mass flows and t_min finite and >= 0");
  A_ = A;
  f_max_ = f_max;
  mdot_ = mass_flow;
  t_min_ = min_on_time;
  carried_.setZero(n);
}

namespace {
Eigen::VectorXd per_thruster(const ThrusterConfig& c, double (*get)(const Thruster&)) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(c.thrusters.size()));
  for (std::size_t i = 0; i < c.thrusters.size(); ++i) v[static_cast<Eigen::Index>(i)] = get(c.thrusters[i]);
  return v;
}
}  // namespace

Firing::Firing(const ThrusterConfig& config, const Eigen::Vector3d& com_B, MinOnTimePolicy policy)
    : Firing(torque_matrix(config, com_B), max_thrusts(config),
             per_thruster(config, [](const Thruster& t) { return t.mass_flow(); }),
             per_thruster(config, [](const Thruster& t) { return t.min_on_time; }), config.control_period, policy) {}

void Firing::fire(const ThrustVector& thrust, FiringResult& out) {
  const auto n = f_max_.size();
  if (thrust.size() != n) throw std::invalid_argument("firing: thrust vector has the wrong size");
  out.commanded_on_time.resize(n);
  out.on_time.resize(n);
  out.achieved.setZero();
  out.fuel = 0;
  out.total_on_time = 0;
  out.pulses = 0;
  const double negligible = negligible_command();
  for (Eigen::Index i = 0; i < n; ++i) {
    const double cmd = f_max_[i] > 0 ? std::clamp(thrust[i] * period_ / f_max_[i], 0.0, period_) : 0.0;
    out.commanded_on_time[i] = cmd;
    double fired = 0;
    switch (policy_) {
      case MinOnTimePolicy::drop:
      case MinOnTimePolicy::reallocate:  // the re-allocation is allocate_and_fire's
        fired = (cmd > negligible && cmd >= t_min_[i]) ? cmd : 0.0;
        break;
      case MinOnTimePolicy::round_up:
        fired = cmd > negligible ? std::max(cmd, t_min_[i]) : 0.0;
        break;
      case MinOnTimePolicy::carry: {
        const double owed = carried_[i] + cmd;
        if (owed > negligible && owed >= t_min_[i]) {
          fired = std::min(owed, period_);
          carried_[i] = owed - fired;
        } else {
          carried_[i] = owed;
        }
        break;
      }
    }
    out.on_time[i] = fired;
    if (fired > 0) {
      ++out.pulses;
      out.total_on_time += fired;
      out.fuel += mdot_[i] * fired;
      out.achieved += (f_max_[i] * fired / period_) * A_.col(i);
    }
  }
}

double fired_error(const FiringResult& fired, const Eigen::Vector3d& demand) {
  return safe_norm(fired.achieved - demand);
}

bool Firing::dropped(const FiringResult& out, Eigen::Index i) const {
  return out.commanded_on_time[i] > negligible_command() && out.on_time[i] == 0;
}

namespace {

// `reallocate`: the dropped command of `round` with the shortest on-time
// (ties: the lowest index), -1 when nothing was dropped.
Eigen::Index shortest_dropped(const Firing& firing, const FiringResult& round, const Eigen::VectorXd& f_max) {
  Eigen::Index pick = -1;
  for (Eigen::Index i = 0; i < f_max.size(); ++i)
    if (f_max[i] > 0 && firing.dropped(round, i) &&
        (pick < 0 || round.commanded_on_time[i] < round.commanded_on_time[pick]))
      pick = i;
  return pick;
}

// `reallocate`: from the first round in `out`, switch off the shortest
// dropped command and allocate again on the rest, one thruster per round;
// keep the round that fires closest to the demand.
void reallocate_dropped(const Allocator& allocator, Firing& firing, const Eigen::Vector3d& demand, FiredDemand& out) {
  Eigen::VectorXd f_max = allocator.max_thrust();
  AllocatorOptions cold;
  cold.warm_start = false;
  FiredDemand round = out;
  const double tie = allocator.tolerance();
  for (int k = 0; k < allocator.size(); ++k) {
    const Eigen::Index off = shortest_dropped(firing, round.fired, f_max);
    if (off < 0) break;
    f_max[off] = 0;
    round.switched_off |= std::uint32_t{1} << off;
    if (!(f_max.maxCoeff() > 0)) break;
    const auto again = make_allocator(allocator.method(), allocator.torque_matrix(), f_max, cold);
    again->allocate(demand, round.commanded);
    firing.fire(round.commanded.thrust, round.fired);
    round.fired_error = fired_error(round.fired, demand);
    round.reallocations = k + 1;
    const bool closer = round.fired_error < out.fired_error - tie;
    const bool as_close = round.fired_error <= out.fired_error + tie;
    if (closer || (as_close && round.fired.total_on_time < out.fired.total_on_time))
      out = round;
    else
      out.reallocations = round.reallocations;  // rounds run, whichever was kept
  }
}

}  // namespace

void allocate_and_fire(Allocator& allocator, Firing& firing, const Eigen::Vector3d& demand, FiredDemand& out) {
  allocator.allocate(demand, out.commanded);
  firing.fire(out.commanded.thrust, out.fired);
  out.fired_error = fired_error(out.fired, demand);
  out.reallocations = 0;
  out.switched_off = 0;
  if (firing.policy() == MinOnTimePolicy::reallocate) reallocate_dropped(allocator, firing, demand, out);
}

}  // namespace satlayout::thrusters
