#include "satlayout/attitude/simulation.hpp"

#include "satlayout/attitude/attitude_error.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/rotation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace satlayout::attitude {
namespace {

InputError config_error(const thrusters::ThrusterConfig& config, const std::string& key, const std::string& rule) {
  return InputError(SourceLocation{config.name, 0, 0, key}, "", rule);
}

long periods_in(double duration, double period) {
  // A duration within 1e-9 of a whole number of periods is that number.
  return static_cast<long>(std::ceil(duration / period - 1e-9));
}

}  // namespace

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

SimulationResult simulate(const thrusters::ThrusterConfig& config, const Maneuver& maneuver, const Plant& plant,
                          const SimulationOptions& options) {
  maneuver.validate(config);
  if (!config.mass_properties)
    throw config_error(config, "mass_properties",
                       "the closed-loop simulation needs the configuration's mass_properties (mass, com, inertia)");
  const auto n = static_cast<Eigen::Index>(config.thrusters.size());
  const auto nu = static_cast<std::size_t>(n);
  const ControllerSpec& ctl = maneuver.controller;
  const double period = ctl.period.value_or(config.control_period);
  const double h_max = std::min(period, maneuver.integration_step.value_or(period));

  // The controller's (nominal) model: allocation about the nominal CoM.
  const Eigen::Vector3d com_nominal = config.mass_properties->com_B;
  const Eigen::Matrix3Xd A = thrusters::torque_matrix(config, com_nominal);
  const Eigen::VectorXd f_max = thrusters::max_thrusts(config);
  Eigen::VectorXd mdot(n), t_min(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    mdot[i] = config.thrusters[static_cast<std::size_t>(i)].mass_flow();
    t_min[i] = config.thrusters[static_cast<std::size_t>(i)].min_on_time;
  }
  const auto allocator = thrusters::make_allocator(ctl.allocation, A, f_max);
  thrusters::Firing firing(A, f_max, mdot, t_min, period, ctl.min_on_time_policy);
  const PdGains gains = pd_gains(ctl, config.mass_properties->inertia_C);

  // The plant: true torque of each thruster at full (true) thrust about the true CoM.
  const RigidBody body(plant.inertia_C);
  if (plant.thrust_dir_B.size() != nu || plant.thrust.size() != nu)
    throw std::invalid_argument("simulate: the plant's thruster count differs from the configuration's");
  thrusters::TorqueMatrix thruster_torque(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& t = config.thrusters[static_cast<std::size_t>(i)];
    thruster_torque.col(i) =
        plant.thrust[static_cast<std::size_t>(i)] * (t.position_B - plant.com_B).cross(plant.thrust_dir_B[static_cast<std::size_t>(i)]);
  }
  const DisturbanceSpec& dist = maneuver.disturbances;
  const std::vector<SolarPlate> plates = dist.solar_pressure ? solar_plates(config) : std::vector<SolarPlate>{};

  // Disturbance torque at time t in attitude x (gravity gradient, SRP, constant).
  const auto disturbance = [&](double t, const State& x) -> Eigen::Vector3d {
    Eigen::Vector3d torque = dist.constant_torque_B;
    if (dist.gravity_gradient || dist.solar_pressure) {
      const Eigen::Matrix3d Rt = rotation_matrix(quaternion_of(x)).transpose();  // inertial -> body
      if (dist.gravity_gradient) torque += gravity_gradient_torque(plant.inertia_C, Rt * nadir_N(t));
      if (dist.solar_pressure)
        torque += solar_pressure_torque(plates, plant.com_B, Rt * sun_N(dist.sun, t), dist.reflectivity);
    }
    return torque;
  };

  long total_periods = 0;
  for (const auto& s : maneuver.segments) total_periods += periods_in(s.duration, period);

  SimulationResult r;
  r.period = period;
  r.integration_step = h_max;
  r.per_thruster.assign(nu, {});
  if (maneuver.sample_interval)
    r.sample_stride = std::max(1, static_cast<int>(std::lround(*maneuver.sample_interval / period)));
  else
    r.sample_stride = static_cast<int>(std::max<long>(1, (total_periods + 19'999) / 20'000));
  // Per-period measurements, kept for the settling statistics (allocated once, before the loop).
  std::vector<double> err(static_cast<std::size_t>(total_periods)), rate(static_cast<std::size_t>(total_periods));
  if (options.record_timeseries) {
    const auto rows = static_cast<std::size_t>(total_periods / r.sample_stride + 2);
    r.time.reserve(rows);
    r.state.reserve(rows);
    r.error.reserve(rows);
    r.on_time.reserve(rows * nu);
  }
  std::vector<double> row_on_time(nu, 0.0);

  State x = make_state(maneuver.initial_attitude, maneuver.initial_rates_B);
  Quaternion target = maneuver.initial_attitude;
  // The t = 0 row already measures against the first slew's target.
  if (maneuver.segments.front().type == SegmentType::slew) target = *maneuver.segments.front().target;
  double t = 0;
  const auto record = [&](double err_now) {
    r.time.push_back(t);
    r.state.push_back(x);
    r.error.push_back(err_now);
    r.on_time.insert(r.on_time.end(), row_on_time.begin(), row_on_time.end());
    std::fill(row_on_time.begin(), row_on_time.end(), 0.0);
  };
  if (options.record_timeseries) record(error_angle(target, quaternion_of(x)));

  thrusters::FiredDemand step;  // allocation and firing of one period (thrusters::allocate_and_fire)
  const thrusters::AllocationResult& alloc = step.commanded;
  thrusters::FiringResult& fired = step.fired;
  fired.on_time.setZero(n);
  long p_global = 0;

  for (const auto& seg : maneuver.segments) {
    if (r.stopped) break;
    SegmentSummary sum;
    sum.type = seg.type;
    sum.label = seg.label;
    sum.start = t;
    if (seg.type == SegmentType::slew) target = *seg.target;
    const long first = p_global;
    const long count = periods_in(seg.duration, period);
    const bool commanding = ctl.enabled && seg.type != SegmentType::coast;
    for (long p = 0; p < count; ++p, ++p_global) {
      if (options.should_stop && options.should_stop()) {
        r.stopped = true;
        break;
      }
      if (options.on_progress && p_global % 4096 == 0) options.on_progress(t);
      const Eigen::Vector3d theta = attitude_error(target, quaternion_of(x));
      const Eigen::Vector3d omega = rates_of(x);
      err[static_cast<std::size_t>(p_global)] = theta.norm();
      rate[static_cast<std::size_t>(p_global)] = omega.norm();

      int pulses = 0;
      if (commanding) {
        Eigen::Vector3d demand;
        for (int k = 0; k < 3; ++k) {
          if (seg.type == SegmentType::damp) {
            demand[k] = -gains.kd[k] * omega[k];
          } else {
            // Dead zone on the switching line s = θ + (K_d/K) ω: no command inside the band, and
            // outside it only the excess is commanded, so the loop nudges the attitude back
            // with minimum impulse bits instead of bouncing from edge to edge.
            const double sw = theta[k] + gains.kd[k] / gains.kp[k] * omega[k];
            const double excess = std::abs(sw) <= ctl.dead_band ? 0.0 : sw - std::copysign(ctl.dead_band, sw);
            demand[k] = -gains.kp[k] * excess;
          }
        }
        thrusters::allocate_and_fire(*allocator, firing, demand, step);
        if (alloc.status == thrusters::AllocationStatus::unattainable) ++r.unattainable_periods;
        pulses = fired.pulses;
      } else {
        fired.on_time.setZero();
      }

      propagate_period(body, x, t, period, h_max, fired.on_time, thruster_torque, disturbance);
      t = sum.start + static_cast<double>(p + 1) * period;  // no drift from summing periods

      if (pulses > 0) {
        for (Eigen::Index i = 0; i < n; ++i) {
          const double on = fired.on_time[i];
          if (on > 0) {
            auto& tot = r.per_thruster[static_cast<std::size_t>(i)];
            tot.on_time += on;
            tot.pulses += 1;
            tot.fuel += mdot[i] * on;
            row_on_time[static_cast<std::size_t>(i)] += on;
          }
        }
        sum.fuel += fired.fuel;
        sum.on_time += fired.total_on_time;
        sum.pulses += pulses;
      }
      if (options.record_timeseries && (p_global + 1) % r.sample_stride == 0) record(error_angle(target, quaternion_of(x)));
    }
    const long last = p_global;  // one past the segment's last measured period
    if (seg.type == SegmentType::damp) target = quaternion_of(x);

    // Settled from the first period after which every measurement stays in the band.
    const bool on_rate = seg.type == SegmentType::damp;
    const std::vector<double>& v = on_rate ? rate : err;
    const double band = on_rate ? maneuver.rate_band : maneuver.settling_band;
    sum.final_value = on_rate ? rates_of(x).norm() : error_angle(target, quaternion_of(x));
    sum.duration = t - sum.start;
    double whole = 0;
    for (long i = first; i < last; ++i) {
      sum.max_value = std::max(sum.max_value, v[static_cast<std::size_t>(i)]);
      whole += v[static_cast<std::size_t>(i)] * v[static_cast<std::size_t>(i)];
    }
    if (last > first) sum.rms_value = std::sqrt(whole / static_cast<double>(last - first));
    long k = last;
    while (k > first && v[static_cast<std::size_t>(k - 1)] <= band) --k;
    if (last > first && k < last && sum.final_value <= band) {
      sum.settled = true;
      sum.settling_time = static_cast<double>(k - first) * period;
      double mx = 0, ss = 0;
      for (long i = k; i < last; ++i) {
        mx = std::max(mx, v[static_cast<std::size_t>(i)]);
        ss += v[static_cast<std::size_t>(i)] * v[static_cast<std::size_t>(i)];
      }
      sum.max_after_settling = mx;
      sum.rms_after_settling = std::sqrt(ss / static_cast<double>(last - k));
    }
    r.segments.push_back(std::move(sum));
  }
  if (options.record_timeseries && (r.time.empty() || r.time.back() < t)) record(error_angle(target, quaternion_of(x)));

  // Totals and the pointing figures over slews and holds.
  double mx = 0, ss = 0;
  long cnt = 0;
  bool all_settled = true;
  double settle = 0;
  p_global = 0;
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
    const long c = static_cast<long>(std::lround((s.duration - *s.settling_time) / period));
    ss += *s.rms_after_settling * *s.rms_after_settling * static_cast<double>(c);
    cnt += c;
  }
  if (all_settled && cnt > 0) {
    r.settling_time = settle;
    r.max_error_after_settling = mx;
    r.rms_error_after_settling = std::sqrt(ss / static_cast<double>(cnt));
  }
  r.simulated_time = t;
  r.final_error = error_angle(target, quaternion_of(x));
  r.final_state = x;
  return r;
}

}  // namespace satlayout::attitude
