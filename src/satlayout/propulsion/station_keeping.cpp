#include "satlayout/propulsion/station_keeping.hpp"

#include "satlayout/propulsion/eccentricity_control.hpp"
#include "satlayout/propulsion/geo_orbit.hpp"
#include "satlayout/propulsion/longitude_drift.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace satlayout::propulsion {

Eigen::Vector3d burn_direction_B(BurnDirection d) {
  switch (d) {
    case BurnDirection::east: return Eigen::Vector3d::UnitX();
    case BurnDirection::west: return -Eigen::Vector3d::UnitX();
    case BurnDirection::north: return -Eigen::Vector3d::UnitY();
    case BurnDirection::south: return Eigen::Vector3d::UnitY();
  }
  return Eigen::Vector3d::Zero();
}


double eccentricity_max(const StationKeepingSpec& spec) {
  return spec.eccentricity_max > 0 ? spec.eccentricity_max : 0.25 * spec.longitude_box;
}

double eccentricity_delta_v(const StationKeepingSpec& spec, double mass, double cycle) {
  if (!(spec.srp_area > 0)) return 0;
  const double f = solar_pressure_acceleration(spec.srp_area, spec.srp_coefficient, mass);
  return eccentricity_control_delta_v_rate(f, eccentricity_max(spec)) * cycle;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void add_north_south(const StationKeepingSpec& spec, double lifetime, StationKeepingPlan& plan) {
  const double T = plan.north_south_cycle;
  if (!(T < kInf)) return;
  for (int k = 0; T * (k + 1) <= lifetime * (1 + 1e-12); ++k) {
    const double t = T * (k + 1);
    StationKeepingEvent e;
    e.time = t;
    e.kind = StationKeepingKind::north_south;
    e.cycle = T;
    e.delta_v = plane_change_delta_v(inclination_drift(spec.inclination_drift, t - T, t));
    switch (spec.north_south_thrust) {
      case NorthSouthThrust::alternate: e.direction = k % 2 == 0 ? BurnDirection::north : BurnDirection::south; break;
      case NorthSouthThrust::north: e.direction = BurnDirection::north; break;
      case NorthSouthThrust::south: e.direction = BurnDirection::south; break;
    }
    plan.events.push_back(e);
  }
}

void add_east_west(double lifetime, StationKeepingPlan& plan) {
  const double T = plan.east_west_cycle;
  const double lambda_dd = plan.longitude_acceleration;
  // λ'' > 0 speeds the drift eastward; a prograde (east) burn raises the orbit and slows it.
  const BurnDirection correction = lambda_dd >= 0 ? BurnDirection::east : BurnDirection::west;
  for (int k = 1; T * k <= lifetime * (1 + 1e-12); ++k) {
    StationKeepingEvent e;
    e.time = T * k;
    e.kind = StationKeepingKind::east_west;
    e.cycle = T;
    e.direction = correction;
    e.delta_v = kGeoRadius / 3 * std::abs(lambda_dd) * T;
    plan.events.push_back(e);
  }
}

}  // namespace

StationKeepingPlan plan_station_keeping(const StationKeepingSpec& spec, double lifetime) {
  StationKeepingPlan plan;
  plan.max_inclination_rate = max_inclination_drift_rate(spec.inclination_drift, lifetime);
  plan.north_south_cycle = spec.north_south_cycle > 0 ? spec.north_south_cycle
                           : plan.max_inclination_rate > 0 ? 2 * spec.inclination_box / plan.max_inclination_rate
                                                           : kInf;
  plan.longitude_acceleration = longitude_acceleration(spec.longitude);
  plan.eccentricity_max = eccentricity_max(spec);
  plan.drift_box = spec.longitude_box - 2 * plan.eccentricity_max;
  const double a = std::abs(plan.longitude_acceleration);
  plan.east_west_cycle = spec.east_west_cycle > 0 ? spec.east_west_cycle
                         : a > 0 ? std::min(4 * std::sqrt(plan.drift_box / a), kMaxEastWestCycle)
                                 : kMaxEastWestCycle;
  add_north_south(spec, lifetime, plan);
  add_east_west(lifetime, plan);
  std::stable_sort(plan.events.begin(), plan.events.end(),
                   [](const StationKeepingEvent& x, const StationKeepingEvent& y) { return x.time < y.time; });
  return plan;
}

}  // namespace satlayout::propulsion
