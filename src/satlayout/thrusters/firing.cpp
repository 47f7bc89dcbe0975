#include "satlayout/thrusters/firing.hpp"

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
  // Commands below this are round-off, not pulses.
  const double negligible = 1e-12 * period_;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double cmd = f_max_[i] > 0 ? std::clamp(thrust[i] * period_ / f_max_[i], 0.0, period_) : 0.0;
    out.commanded_on_time[i] = cmd;
    double fired = 0;
    switch (policy_) {
      case MinOnTimePolicy::drop:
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

}  // namespace satlayout::thrusters
