#include "satlayout/propulsion/propellant_budget.hpp"

#include "satlayout/propulsion/geo_orbit.hpp"
#include "satlayout/propulsion/rocket_equation.hpp"
#include "satlayout/thrusters/lp_allocator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace satlayout::propulsion {

TankSizing size_tanks(const PropellantSpec& spec, double loaded) {
  TankSizing t;
  t.oxidiser_mass = loaded * spec.mixture_ratio / (1 + spec.mixture_ratio);
  t.fuel_mass = loaded / (1 + spec.mixture_ratio);
  t.oxidiser_volume = t.oxidiser_mass / spec.oxidiser_density / (1 - spec.ullage);
  t.fuel_volume = t.fuel_mass / spec.fuel_density / (1 - spec.ullage);
  t.oxidiser_tank_volume = t.oxidiser_volume / spec.oxidiser_tanks;
  t.fuel_tank_volume = t.fuel_volume / spec.fuel_tanks;
  return t;
}

namespace {

using thrusters::ThrusterConfig;

std::size_t line_index(BudgetCategory c) { return static_cast<std::size_t>(c); }

double mean_isp(const ThrusterConfig& config) {
  double s = 0;
  for (const auto& t : config.thrusters) s += t.isp;
  return s / static_cast<double>(config.thrusters.size());
}

// Propellant per unit momentum [kg per N*m*s] of a torque line at each fill
// sample: the given arm and exhaust velocity, or the least-propellant torque
// allocation about the axis (NaN where it cannot give that torque).
void torque_line_cost(const TorqueLine& line, const ThrusterConfig& config, const BurnTable& burns,
                      std::array<double, BurnTable::kMaxSamples>& cost) {
  const double c = line.exhaust_velocity > 0 ? line.exhaust_velocity : mean_isp(config);
  for (int s = 0; s < burns.samples(); ++s) {
    if (line.lever_arm > 0) {
      cost[s] = 1 / (line.lever_arm * c * line.efficiency);
      continue;
    }
    const Eigen::Vector3d com = burns.com(s);
    const Eigen::Matrix3Xd A = thrusters::torque_matrix(config, com);
    const Eigen::VectorXd f_max = thrusters::max_thrusts(config);
    thrusters::LpAllocator lp(A, f_max);
    // A small torque keeps the bounds inactive: the LP is then homogeneous.
    const double tau = 1e-6 * (A.colwise().norm().transpose().cwiseProduct(f_max)).sum();
    const auto r = lp.allocate(line.axis_B * tau);
    double flow = 0;  // [kg/s] per the torque tau
    for (std::size_t i = 0; i < config.thrusters.size(); ++i)
      flow += r.thrust[static_cast<Eigen::Index>(i)] / config.thrusters[i].isp;
    cost[s] = r.status == thrusters::AllocationStatus::exact && tau > 0
                  ? flow / tau / line.efficiency
                  : std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

PropellantBudget::PropellantBudget(MissionProfile profile) : profile_(std::move(profile)) {
  validate(profile_);
  plan_ = plan_station_keeping(profile_.station_keeping, profile_.lifetime);
  maneuver_order_.resize(profile_.maneuvers.size());
  std::iota(maneuver_order_.begin(), maneuver_order_.end(), 0);
  std::stable_sort(maneuver_order_.begin(), maneuver_order_.end(),
                   [&](int a, int b) { return profile_.maneuvers[a].time < profile_.maneuvers[b].time; });
  auto need = [&](BurnDirection d) { directions_[static_cast<int>(d)] = true; };
  for (const auto& e : plan_.events) {
    need(e.direction);
    if (e.kind == StationKeepingKind::east_west) need(opposite(e.direction));
  }
  for (const auto& m : profile_.maneuvers) need(m.direction);
  if (profile_.disposal) need(BurnDirection::east);
}

ComAtFill PropellantBudget::com_path(const ThrusterConfig& config) const {
  if (const auto& tanks = profile_.center_of_mass) {
    const double dry = profile_.dry_mass;
    return [model = *tanks, dry](double fill) -> Eigen::Vector3d {
      Eigen::Vector3d moment = dry * model.dry_com_B;
      double mass = dry;
      for (const auto& t : model.tanks) {
        moment += fill * t.full_load * t.position_B;
        mass += fill * t.full_load;
      }
      return moment / mass;
    };
  }
  return [coms = config.com_B](double fill) -> Eigen::Vector3d {
    if (coms.size() == 1) return coms.front();
    // First = full, last = empty, evenly spaced in fill.
    const double x = (1 - std::clamp(fill, 0.0, 1.0)) * static_cast<double>(coms.size() - 1);
    const std::size_t j = std::min(static_cast<std::size_t>(x), coms.size() - 2);
    const double w = x - static_cast<double>(j);
    return coms[j] + w * (coms[j + 1] - coms[j]);
  };
}

void PropellantBudget::prepare(const ThrusterConfig& config, const ComAtFill& com, LifetimeBudget& out,
                               const BudgetOptions& options) const {
  BurnTableOptions bt;
  bt.min_on_time = profile_.min_on_time;
  bt.max_parasitic_ratio = profile_.max_parasitic_ratio;
  bt.samples = profile_.allocation_samples;
  bt.lp_solver = options.lp_solver;
  out.burns.build(config, com, bt, directions_);
  if (profile_.unloading) torque_line_cost(*profile_.unloading, config, out.burns, out.unloading_cost);
  if (profile_.attitude) torque_line_cost(*profile_.attitude, config, out.burns, out.attitude_cost);
}

// One forward pass over the mission with a given load.
struct PropellantBudget::Flight {
  const PropellantBudget& b;
  LifetimeBudget& out;
  bool record;
  double loaded;
  double mass;
  double propellant;
  double t_prev = 0;
  bool failed = false;

  double fill() const { return loaded > 0 ? std::clamp(propellant / loaded, 0.0, 1.0) : 0.0; }
  BudgetLine& line(BudgetCategory c) { return out.lines[line_index(c)]; }
  void spend(double kg) {
    mass -= kg;
    propellant -= kg;
  }

  void point(double t) {
    if (!record) return;
    out.mass_history.push_back({t, mass, propellant, fill(), out.burns.com_at(fill())});
  }

  void torque_line(double t, const std::optional<TorqueLine>& spec, BudgetCategory c,
                   const std::array<double, BurnTable::kMaxSamples>& cost) {
    if (!spec) return;
    const double H = spec->momentum_per_day * (t - t_prev) / kDay * (1 + spec->margin);
    const double kg = H * out.burns.at_fill(cost, fill());
    if (!std::isfinite(kg)) return fail(c, BurnDirection::east, t);
    line(c).momentum += H;
    line(c).propellant += kg;
    spend(kg);
  }

  void torque_lines(double t) {
    torque_line(t, b.profile_.unloading, BudgetCategory::unloading, out.unloading_cost);
    torque_line(t, b.profile_.attitude, BudgetCategory::attitude, out.attitude_cost);
    t_prev = t;
  }

  void fail(BudgetCategory c, BurnDirection d, double t) {
    failed = true;
    out.status = BudgetStatus::unattainable_burn;
    out.failing_line = c;
    out.failing_direction = d;
    out.failing_time = t;
  }

  // One thruster burn of delta_v along d at the current mass and CoM.
  void burn(double t, BudgetCategory c, int maneuver, BurnDirection d, double delta_v, BudgetLine& l) {
    if (failed || !(delta_v > 0)) return;
    const double f = fill();
    const BurnPoint pt = out.burns.at(d, f);
    if (!pt.attainable) return fail(c, d, t);
    const double kg = rocket_propellant(mass, delta_v, pt.exhaust_velocity);
    const double duration = kg / pt.mass_flow;
    ++l.burns;
    l.burn_time += duration;
    l.propellant += kg;
    l.impulse += pt.along / pt.efficiency * duration;
    l.impulse_along += pt.along * duration;
    if (record)
      out.burn_log.push_back({t, c, maneuver, d, delta_v, duration, pt.efficiency, pt.exhaust_velocity, kg, mass, f,
                              pt.torque * duration, pt.parasitic_force * duration / (mass - 0.5 * kg),
                              static_cast<int>(std::lround(f * (out.burns.samples() - 1)))});
    spend(kg);
    // The torque the fired pulses leave goes into the wheels, to be unloaded.
    if (const auto& u = b.profile_.unloading; u && pt.torque > 0) {
      const double H = pt.torque * duration;
      const double more = H * out.burns.at_fill(out.unloading_cost, fill());
      if (!std::isfinite(more)) return fail(BudgetCategory::unloading, d, t);
      line(BudgetCategory::unloading).momentum += H;
      line(BudgetCategory::unloading).propellant += more;
      spend(more);
    }
  }

  void station_keeping(const StationKeepingEvent& e) {
    const auto& sk = b.profile_.station_keeping;
    if (e.kind == StationKeepingKind::north_south) {
      BudgetLine& l = line(BudgetCategory::north_south);
      l.delta_v += e.delta_v;
      l.delta_v_flown += e.delta_v * (1 + sk.north_south_margin);
      return burn(e.time, BudgetCategory::north_south, -1, e.direction, e.delta_v * (1 + sk.north_south_margin), l);
    }
    // Drift part D and eccentricity part E in one pair of burns: (D + E)/2 and (D - E)/2.
    const double D = e.delta_v;
    const double E = eccentricity_delta_v(sk, mass, e.cycle);
    const double k = 1 + sk.east_west_margin;
    BudgetLine& l = line(BudgetCategory::east_west);
    l.delta_v += std::max(D, E);
    l.delta_v_flown += std::max(D, E) * k;
    const double second = 0.5 * (D - E);
    burn(e.time, BudgetCategory::east_west, -1, e.direction, 0.5 * (D + E) * k, l);
    burn(e.time, BudgetCategory::east_west, -1, second >= 0 ? e.direction : opposite(e.direction),
         std::abs(second) * k, l);
  }

  void maneuver(int index) {
    const auto& m = b.profile_.maneuvers[static_cast<std::size_t>(index)];
    BudgetLine& l = out.maneuver_lines[static_cast<std::size_t>(index)];
    l.delta_v += m.delta_v;
    l.delta_v_flown += m.delta_v * (1 + m.margin);
    burn(m.time, BudgetCategory::maneuvers, index, m.direction, m.delta_v * (1 + m.margin), l);
  }
};

double PropellantBudget::fly(double loaded, LifetimeBudget& out, bool record) const {
  for (auto& l : out.lines) l = BudgetLine{};
  out.maneuver_lines.assign(profile_.maneuvers.size(), BudgetLine{});
  out.status = BudgetStatus::ok;
  if (record) {
    out.mass_history.clear();
    out.burn_log.clear();
  }
  Flight f{*this, out, record, loaded, profile_.dry_mass + loaded, loaded};
  const auto& sk = profile_.station_keeping;
  f.line(BudgetCategory::north_south).margin = sk.north_south_margin;
  f.line(BudgetCategory::east_west).margin = sk.east_west_margin;
  f.line(BudgetCategory::residual).margin = profile_.propellant.residual;
  for (std::size_t i = 0; i < profile_.maneuvers.size(); ++i) out.maneuver_lines[i].margin = profile_.maneuvers[i].margin;
  f.point(0);
  if (const auto& a = profile_.apogee_raise) {
    BudgetLine& l = f.line(BudgetCategory::apogee_raise);
    l.margin = a->margin;
    l.delta_v = a->delta_v;
    l.delta_v_flown = a->delta_v * (1 + a->margin);
    l.burns = 1;
    l.propellant = rocket_propellant(f.mass, l.delta_v_flown, a->exhaust_velocity * a->efficiency);
    l.impulse = l.propellant * a->exhaust_velocity;  // the engine's, so efficiency() is its η
    l.impulse_along = l.impulse * a->efficiency;
    f.spend(l.propellant);
    f.point(0);
  }
  std::size_t i = 0, j = 0;
  const auto& events = plan_.events;
  while (!f.failed && (i < events.size() || j < maneuver_order_.size())) {
    const bool sk_next = j == maneuver_order_.size() ||
                         (i < events.size() && events[i].time <= profile_.maneuvers[maneuver_order_[j]].time);
    const double t = sk_next ? events[i].time : profile_.maneuvers[maneuver_order_[j]].time;
    f.torque_lines(t);
    if (sk_next)
      f.station_keeping(events[i++]);
    else
      f.maneuver(maneuver_order_[j++]);
    f.point(t);
  }
  if (!f.failed) f.torque_lines(profile_.lifetime);
  if (const auto& d = profile_.disposal; d && !f.failed) {
    BudgetLine& l = f.line(BudgetCategory::disposal);
    l.margin = d->margin;
    l.delta_v = orbit_raise_delta_v(d->raise);
    l.delta_v_flown = l.delta_v * (1 + d->margin);
    // Two tangential burns of half the ΔV each (raise the apogee, then circularise).
    for (int k = 0; k < 2; ++k)
      f.burn(profile_.lifetime, BudgetCategory::disposal, -1, BurnDirection::east, 0.5 * l.delta_v_flown, l);
  }
  if (f.failed) return std::numeric_limits<double>::quiet_NaN();
  BudgetLine& listed = f.line(BudgetCategory::maneuvers);  // the list's total
  for (const auto& l : out.maneuver_lines) {
    listed.delta_v += l.delta_v;
    listed.delta_v_flown += l.delta_v_flown;
    listed.burns += l.burns;
    listed.burn_time += l.burn_time;
    listed.propellant += l.propellant;
    listed.impulse += l.impulse;
    listed.impulse_along += l.impulse_along;
  }
  for (const auto c : {BudgetCategory::unloading, BudgetCategory::attitude}) {
    const auto& spec = c == BudgetCategory::unloading ? profile_.unloading : profile_.attitude;
    if (!spec) continue;
    f.line(c).margin = spec->margin;
    if (spec->threshold > 0) f.line(c).burns = static_cast<int>(f.line(c).momentum / spec->threshold);
  }
  f.point(profile_.lifetime);
  return f.propellant;
}

void PropellantBudget::evaluate(const ThrusterConfig& config, const ComAtFill& com, LifetimeBudget& out,
                                const BudgetOptions& options) const {
  prepare(config, com, out, options);
  const double r = profile_.propellant.residual;
  const double dry = profile_.dry_mass;
  // g(P) = left(P) - r P is nearly linear in the load P (the burns scale with
  // the mass). A first flight gives the burnt fraction α of the launch mass,
  // whose linear model P = α dry / (1 - r - α) starts the secant method.
  out.iterations = 0;
  double left = 0;  // propellant left by the last flight
  auto g = [&](double P) {
    ++out.iterations;
    left = fly(P, out, false);
    return left - r * P;
  };
  double p0 = dry;
  double g0 = g(p0);
  if (std::isnan(g0)) return;
  const double alpha = (p0 - left) / (dry + p0);
  if (!(alpha < 1 - r)) {
    out.status = BudgetStatus::no_solution;
    return;
  }
  double p1 = std::max(alpha * dry / (1 - r - alpha), 0.0);
  double g1 = g(p1);
  if (std::isnan(g1)) return;
  for (int k = 0; k < 40 && std::abs(g1) > 1e-9 * (dry + std::abs(p1)); ++k) {
    const double slope = (g1 - g0) / (p1 - p0);
    if (!(slope > 0)) {
      out.status = BudgetStatus::no_solution;
      return;
    }
    const double p2 = std::max(p1 - g1 / slope, 0.0);
    p0 = p1;
    g0 = g1;
    p1 = p2;
    g1 = g(p1);
    if (std::isnan(g1)) return;
  }
  // The last flight was at p1: its lines stand; a report flies it once more, recorded.
  if (options.record) {
    left = fly(p1, out, true);
    ++out.iterations;
  }
  out.loaded_propellant = p1;
  out.usable_propellant = p1 - left;
  out.launch_mass = dry + p1;
  out.end_of_life_mass = dry + left;
  BudgetLine& residual = out.lines[line_index(BudgetCategory::residual)];
  residual.propellant = left;
  out.tanks = size_tanks(profile_.propellant, p1);
}

}  // namespace satlayout::propulsion
