#include "satlayout/attitude/simulation.hpp"

#include "satlayout/attitude/attitude_error.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/rotation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

namespace satlayout::attitude {
namespace {

InputError config_error(const thrusters::ThrusterConfig& config, const std::string& key, const std::string& rule) {
  return InputError(SourceLocation{config.name, 0, 0, key}, "", rule);
}

}  // namespace

int timeseries_stride(const Maneuver& maneuver, double period, long total_periods) {
  if (maneuver.sample_interval) return std::max(1, static_cast<int>(std::lround(*maneuver.sample_interval / period)));
  return static_cast<int>(std::max<long>(1, (total_periods + kDefaultTimeseriesRows - 1) / kDefaultTimeseriesRows));
}

Plant nominal_plant(const thrusters::ThrusterConfig& config, const Maneuver& maneuver) {
  if (!config.mass_properties)
    throw config_error(config, "mass_properties",
                       "the closed-loop simulation needs the configuration's mass_properties (mass, com, inertia)");
  Plant p;
  p.inertia_C = config.mass_properties->inertia_C;
  p.com_B = config.mass_properties->com_B;
  for (const auto& t : config.thrusters) {
    p.thrust_dir_B.push_back(t.direction_B);
    p.thrust.push_back(t.max_thrust);
  }
  for (const auto& e : maneuver.disturbances.thruster_errors) {
    const auto it = std::find_if(config.thrusters.begin(), config.thrusters.end(),
                                 [&](const thrusters::Thruster& t) { return t.name == e.name; });
    if (it == config.thrusters.end())
      throw config_error(config, "thrusters", fmt::format("the manoeuvre names thruster '{}', which it lacks", e.name));
    const auto i = static_cast<std::size_t>(it - config.thrusters.begin());
    p.thrust_dir_B[i] = rotate_by_rotation_vector(p.thrust_dir_B[i], e.tilt);
    p.thrust[i] *= 1 + e.thrust_error;
  }
  return p;
}

PdGains pd_gains(const ControllerSpec& spec, const Eigen::Matrix3d& inertia_C) {
  const Eigen::Vector3d J = inertia_C.diagonal();
  PdGains g;
  switch (spec.gain_mode) {
    case GainMode::natural_frequency:
      g.kp = spec.natural_frequency * spec.natural_frequency * J;
      g.kd = 2 * spec.damping_ratio * spec.natural_frequency * J;
      break;
    case GainMode::proportional_gain:
      g.kp = spec.proportional_gain;
      // ω_n = sqrt(K/J): K_d = 2 ζ ω_n J = 2 ζ sqrt(K J).
      g.kd = 2 * spec.damping_ratio * (spec.proportional_gain.array() * J.array()).sqrt().matrix();
      break;
    case GainMode::direct:
      g.kp = spec.proportional_gain;
      g.kd = spec.derivative_gain;
      break;
  }
  return g;
}

namespace {

// The flight software: the PD law on the nominal model, its allocator and
// the firing policy (allocation about the nominal CoM).
class Controller {
 public:
  Controller(const thrusters::ThrusterConfig& config, const ControllerSpec& spec, double period)
      : spec_(spec),
        mdot_(config.thrusters.size()),
        allocator_(thrusters::make_allocator(spec.allocation, thrusters::torque_matrix(config, config.mass_properties->com_B),
                                             thrusters::max_thrusts(config))),
        firing_(make_firing(config, spec, period, mdot_)),
        gains_(pd_gains(spec, config.mass_properties->inertia_C)) {
    step_.fired.on_time.setZero(static_cast<Eigen::Index>(config.thrusters.size()));
  }

  // The on-times of one period from the error θ and rates ω at its start;
  // the pulses fired. Counts a period whose demand lay outside the attainable set.
  int command(SegmentType type, const Eigen::Vector3d& theta, const Eigen::Vector3d& omega, long& unattainable) {
    Eigen::Vector3d demand;
    for (int k = 0; k < 3; ++k) {
      if (type == SegmentType::damp) {
        demand[k] = -gains_.kd[k] * omega[k];
      } else {
        // Dead zone on the switching line s = θ + (K_d/K) ω: no command inside the band, and
        // outside it only the excess is commanded, so the loop nudges the attitude back
        // with minimum impulse bits instead of bouncing from edge to edge.
        const double sw = theta[k] + gains_.kd[k] / gains_.kp[k] * omega[k];
        const double excess = std::abs(sw) <= spec_.dead_band ? 0.0 : sw - std::copysign(spec_.dead_band, sw);
        demand[k] = -gains_.kp[k] * excess;
      }
    }
    thrusters::allocate_and_fire(*allocator_, firing_, demand, step_);
    if (step_.commanded.status == thrusters::AllocationStatus::unattainable) ++unattainable;
    return step_.fired.pulses;
  }
  void idle() { step_.fired.on_time.setZero(); }

  const thrusters::FiringResult& fired() const { return step_.fired; }
  double mass_flow(Eigen::Index i) const { return mdot_[i]; }

 private:
  static thrusters::Firing make_firing(const thrusters::ThrusterConfig& config, const ControllerSpec& spec,
                                       double period, Eigen::VectorXd& mdot) {
    const auto n = static_cast<Eigen::Index>(config.thrusters.size());
    Eigen::VectorXd t_min(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      mdot[i] = config.thrusters[static_cast<std::size_t>(i)].mass_flow();
      t_min[i] = config.thrusters[static_cast<std::size_t>(i)].min_on_time;
    }
    return thrusters::Firing(thrusters::torque_matrix(config, config.mass_properties->com_B),
                             thrusters::max_thrusts(config), mdot, t_min, period, spec.min_on_time_policy);
  }

  const ControllerSpec& spec_;
  Eigen::VectorXd mdot_;
  std::unique_ptr<thrusters::Allocator> allocator_;
  thrusters::Firing firing_;
  PdGains gains_;
  thrusters::FiredDemand step_;  // allocation and firing of one period (thrusters::allocate_and_fire)
};

// The true spacecraft: its rigid body, each thruster's true torque at full
// (true) thrust about the true CoM, and the disturbances.
class PlantDynamics {
 public:
  PlantDynamics(const thrusters::ThrusterConfig& config, const DisturbanceSpec& dist, const Plant& plant)
      : plant_(plant),
        dist_(dist),
        body_(plant.inertia_C),
        thruster_torque_(3, static_cast<Eigen::Index>(config.thrusters.size())),
        plates_(dist.solar_pressure ? solar_plates(config) : std::vector<SolarPlate>{}) {
    const auto nu = config.thrusters.size();
    if (plant.thrust_dir_B.size() != nu || plant.thrust.size() != nu)
      throw std::invalid_argument("simulate: the plant's thruster count differs from the configuration's");
    for (std::size_t i = 0; i < nu; ++i)
      thruster_torque_.col(static_cast<Eigen::Index>(i)) =
          plant.thrust[i] * (config.thrusters[i].position_B - plant.com_B).cross(plant.thrust_dir_B[i]);
  }

  // Disturbance torque at time t in attitude x (gravity gradient, SRP, constant).
  Eigen::Vector3d disturbance(double t, const State& x) const {
    Eigen::Vector3d torque = dist_.constant_torque_B;
    if (dist_.gravity_gradient || dist_.solar_pressure) {
      const Eigen::Matrix3d Rt = rotation_matrix(quaternion_of(x)).transpose();  // inertial -> body
      if (dist_.gravity_gradient) torque += gravity_gradient_torque(plant_.inertia_C, Rt * nadir_N(t));
      if (dist_.solar_pressure)
        torque += solar_pressure_torque(plates_, plant_.com_B, Rt * sun_N(dist_.sun, t), dist_.reflectivity);
    }
    return torque;
  }

  void propagate(State& x, double t, double period, double h_max, const thrusters::ThrustVector& on_time) const {
    propagate_period(body_, x, t, period, h_max, on_time, thruster_torque_,
                     [this](double ts, const State& xs) { return disturbance(ts, xs); });
  }

 private:
  const Plant& plant_;
  const DisturbanceSpec& dist_;
  RigidBody body_;
  thrusters::TorqueMatrix thruster_torque_;
  std::vector<SolarPlate> plates_;
};

// The settling figures of one segment, streamed over its periods: the
// measurements are not kept, so memory does not grow with the duration, and
// every sum runs over the same values in the same order as over a stored
// series (settled from the first period after which every measurement stays
// in the band).
class SegmentStatistics {
 public:
  explicit SegmentStatistics(double band) : band_(band) {}

  void add(double v) {
    max_ = std::max(max_, v);
    whole_ += v * v;
    ++count_;
    if (v <= band_) {
      tail_max_ = std::max(tail_max_, v);
      tail_ss_ += v * v;
      ++tail_count_;
    } else {  // out of the band: settling starts again after this period
      tail_max_ = tail_ss_ = 0;
      tail_count_ = 0;
    }
  }

  // `settleable`: false when the run ended inside the segment on a runaway.
  void finish(SegmentSummary& sum, double period, bool settleable) const {
    sum.max_value = max_;
    if (count_ > 0) sum.rms_value = std::sqrt(whole_ / static_cast<double>(count_));
    if (settleable && count_ > 0 && tail_count_ > 0 && sum.final_value <= band_) {
      sum.settled = true;
      sum.settling_time = static_cast<double>(count_ - tail_count_) * period;
      sum.max_after_settling = tail_max_;
      sum.rms_after_settling = std::sqrt(tail_ss_ / static_cast<double>(tail_count_));
    }
  }

 private:
  double band_;
  double max_ = 0, whole_ = 0;
  long count_ = 0;
  double tail_max_ = 0, tail_ss_ = 0;  // over the measurements since the last one out of the band
  long tail_count_ = 0;
};

// The run of a manoeuvre: state, target and clock, period by period.
class ClosedLoop {
 public:
  ClosedLoop(const thrusters::ThrusterConfig& config, const Maneuver& maneuver, const Plant& plant,
             const SimulationOptions& options, SimulationResult& r)
      : m_(maneuver),
        options_(options),
        r_(r),
        n_(static_cast<Eigen::Index>(config.thrusters.size())),
        period_(r.period),
        controller_(config, maneuver.controller, r.period),
        plant_(config, maneuver.disturbances, plant),
        row_on_time_(config.thrusters.size(), 0.0),
        x_(make_state(maneuver.initial_attitude, maneuver.initial_rates_B)),
        target_(maneuver.initial_attitude) {
    // The t = 0 row already measures against the first slew's target.
    if (m_.segments.front().type == SegmentType::slew) target_ = *m_.segments.front().target;
    if (options_.record_timeseries) record();
  }

  void run() {
    for (const auto& seg : m_.segments) {
      if (r_.stopped || r_.diverged) break;
      r_.segments.push_back(run_segment(seg));
    }
    if (options_.record_timeseries && (r_.time.empty() || r_.time.back() < t_)) record();
    r_.simulated_time = t_;
    r_.final_error = error_angle(target_, quaternion_of(x_));
    r_.final_state = x_;
  }

 private:
  SegmentSummary run_segment(const Segment& seg) {
    SegmentSummary sum;
    sum.type = seg.type;
    sum.label = seg.label;
    sum.start = t_;
    if (seg.type == SegmentType::slew) target_ = *seg.target;
    const bool on_rate = seg.type == SegmentType::damp;
    SegmentStatistics stats(on_rate ? m_.rate_band : m_.settling_band);
    const long count = periods_in(seg.duration, period_);
    const bool commanding = m_.controller.enabled && seg.type != SegmentType::coast;
    for (long p = 0; p < count && !r_.diverged; ++p, ++p_global_) {
      if (options_.should_stop && options_.should_stop()) {
        r_.stopped = true;
        break;
      }
      if (options_.on_progress && p_global_ % 4096 == 0) options_.on_progress(t_);
      const Eigen::Vector3d theta = attitude_error(target_, quaternion_of(x_));
      const Eigen::Vector3d omega = rates_of(x_);
      stats.add(on_rate ? omega.norm() : theta.norm());
      if (!step(seg.type, commanding, theta, omega, sum.start + static_cast<double>(p + 1) * period_, sum)) break;
      if (options_.record_timeseries && (p_global_ + 1) % r_.sample_stride == 0) record();
    }
    if (seg.type == SegmentType::damp) target_ = quaternion_of(x_);
    sum.final_value = on_rate ? rates_of(x_).norm() : error_angle(target_, quaternion_of(x_));
    sum.duration = t_ - sum.start;
    stats.finish(sum, period_, !r_.diverged);
    return sum;
  }

  // One control period: command, fire, propagate to `t_end` (computed from
  // the segment start, so no drift from summing periods), account. A loop
  // that diverges is a result, not an error: when the body rate leaves the
  // physical range (kRunawayRate) or the state stops being finite, the
  // period is not kept, the run ends at its start (diverged) and the
  // segment never settles. False then.
  bool step(SegmentType type, bool commanding, const Eigen::Vector3d& theta, const Eigen::Vector3d& omega,
            double t_end, SegmentSummary& sum) {
    const int pulses = commanding ? controller_.command(type, theta, omega, r_.unattainable_periods) : 0;
    if (!commanding) controller_.idle();
    const State before = x_;
    plant_.propagate(x_, t_, period_, r_.integration_step, controller_.fired().on_time);
    const bool finite = std::all_of(x_.begin(), x_.end(), [](double v) { return std::isfinite(v); });
    if (!finite || rates_of(x_).norm() > kRunawayRate) {
      x_ = before;
      r_.diverged = true;
      r_.diverged_at = t_;
      return false;
    }
    t_ = t_end;
    if (pulses > 0) account(pulses, sum);
    return true;
  }

  void account(int pulses, SegmentSummary& sum) {
    const auto& fired = controller_.fired();
    for (Eigen::Index i = 0; i < n_; ++i) {
      const double on = fired.on_time[i];
      if (on > 0) {
        auto& tot = r_.per_thruster[static_cast<std::size_t>(i)];
        tot.on_time += on;
        tot.pulses += 1;
        tot.fuel += controller_.mass_flow(i) * on;
        row_on_time_[static_cast<std::size_t>(i)] += on;
      }
    }
    sum.fuel += fired.fuel;
    sum.on_time += fired.total_on_time;
    sum.pulses += pulses;
  }

  void record() {
    r_.time.push_back(t_);
    r_.state.push_back(x_);
    r_.error.push_back(error_angle(target_, quaternion_of(x_)));
    r_.on_time.insert(r_.on_time.end(), row_on_time_.begin(), row_on_time_.end());
    std::fill(row_on_time_.begin(), row_on_time_.end(), 0.0);
  }

  const Maneuver& m_;
  const SimulationOptions& options_;
  SimulationResult& r_;
  Eigen::Index n_;
  double period_;
  Controller controller_;
  PlantDynamics plant_;
  std::vector<double> row_on_time_;
  State x_;
  Quaternion target_;
  double t_ = 0;
  long p_global_ = 0;
};

// The run's totals and its pointing figures over the slews and holds.
void add_totals(SimulationResult& r) {
  double mx = 0, ss = 0;
  long cnt = 0;
  bool all_settled = true;
  double settle = 0;
  for (const auto& s : r.segments) {
    r.fuel += s.fuel;
    r.total_on_time += s.on_time;
    r.pulses += s.pulses;
    if (s.type != SegmentType::slew && s.type != SegmentType::hold) continue;
    r.max_error = std::max(r.max_error, s.max_value);
    if (!s.settled) {
      all_settled = false;
      continue;
    }
    settle = std::max(settle, *s.settling_time);
    mx = std::max(mx, *s.max_after_settling);
    const long c = static_cast<long>(std::lround((s.duration - *s.settling_time) / r.period));
    ss += *s.rms_after_settling * *s.rms_after_settling * static_cast<double>(c);
    cnt += c;
  }
  if (all_settled && cnt > 0) {
    r.settling_time = settle;
    r.max_error_after_settling = mx;
    r.rms_error_after_settling = std::sqrt(ss / static_cast<double>(cnt));
  }
}

}  // namespace

SimulationResult simulate(const thrusters::ThrusterConfig& config, const Maneuver& maneuver, const Plant& plant,
                          const SimulationOptions& options) {
  maneuver.validate(config);
  if (!config.mass_properties)
    throw config_error(config, "mass_properties",
                       "the closed-loop simulation needs the configuration's mass_properties (mass, com, inertia)");
  SimulationResult r;
  r.period = maneuver.control_period(config);
  r.integration_step = std::min(r.period, maneuver.integration_step.value_or(r.period));
  r.per_thruster.assign(config.thrusters.size(), {});
  const long total_periods = maneuver.control_periods(r.period);
  r.sample_stride = timeseries_stride(maneuver, r.period, total_periods);
  if (options.record_timeseries) {
    const auto rows = static_cast<std::size_t>(total_periods / r.sample_stride + 2);
    r.time.reserve(rows);
    r.state.reserve(rows);
    r.error.reserve(rows);
    r.on_time.reserve(rows * config.thrusters.size());
  }
  ClosedLoop(config, maneuver, plant, options, r).run();
  add_totals(r);
  return r;
}

}  // namespace satlayout::attitude
