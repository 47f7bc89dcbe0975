#include "satlayout/propulsion/mission_profile.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/propulsion/geo_orbit.hpp"
#include "satlayout/propulsion/longitude_drift.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <set>

namespace satlayout::propulsion {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kMaxLifetime = 30 * kJulianYear;
constexpr double kMaxDeltaV = 5000;           // [m/s] more than GTO to GEO with a good margin
constexpr double kMaxExhaustVelocity = 5e4;   // [m/s] beyond electric propulsion
constexpr double kMaxMomentum = 1e4;          // [N*m*s]

// v in [lo, hi] (closed) with the rule stated in the user's units.
void require_in(const std::string& field, double v, double lo, double hi, const std::string& rule) {
  if (!(v >= lo && v <= hi)) invalid_field(field, value_text(v), rule);
}
void require_fraction(const std::string& field, double v) { require_in(field, v, 0, 1, "must be in [0, 1]"); }
void require_efficiency(const std::string& field, double v) {
  if (!(v > 0 && v <= 1)) invalid_field(field, value_text(v), "must be in (0, 1]");
}
void require_exhaust_velocity(const std::string& field, double v, bool zero_allowed) {
  if (zero_allowed && v == 0) return;
  if (!(v > 0 && v <= kMaxExhaustVelocity))
    invalid_field(field, value_text(v) + " m/s", fmt::format("must be in (0, {:g}] m/s (an Isp of up to {:g} s)",
                                                             kMaxExhaustVelocity, kMaxExhaustVelocity / kStandardGravity));
}

void validate_cycles(const StationKeepingSpec& s, double lifetime) {
  const std::string at = "station_keeping.";
  require_in(at + "north_south.cycle", s.north_south_cycle, 0, kJulianYear, "must be in (0, 1] yr (0: from the box)");
  require_in(at + "east_west.cycle", s.east_west_cycle, 0, kJulianYear, "must be in (0, 1] yr (0: from the box)");
  if (s.north_south_cycle > 0) {
    const double drift = max_inclination_drift_rate(s.inclination_drift, lifetime) * s.north_south_cycle;
    if (drift > 2 * s.inclination_box * (1 + 1e-9))
      invalid_field(at + "north_south.cycle", value_text(s.north_south_cycle) + " s",
                    fmt::format("the inclination drifts up to {:.4g} deg in one cycle, more than the box allows "
                                "(2 x {:.4g} deg)", drift / kDeg, s.inclination_box / kDeg));
  }
  const double drift_box = s.longitude_box - 2 * eccentricity_max(s);
  if (!(drift_box > 0))
    invalid_field(at + "eccentricity_max", value_text(eccentricity_max(s)),
                  fmt::format("the eccentricity's daily swing (2 e = {:.4g} deg) leaves no room in the longitude box "
                              "(+-{:.4g} deg) for the drift", 2 * eccentricity_max(s) / kDeg, s.longitude_box / kDeg));
  if (s.east_west_cycle > 0) {
    // The drift parabola of one cycle spans |λ''| T² / 16 on each side of its middle.
    const double half_span = std::abs(longitude_acceleration(s.longitude)) * s.east_west_cycle * s.east_west_cycle / 16;
    if (half_span > drift_box * (1 + 1e-9))
      invalid_field(at + "east_west.cycle", value_text(s.east_west_cycle) + " s",
                    fmt::format("the longitude drifts {:.4g} deg either way in one cycle, more than the box leaves "
                                "for it ({:.4g} deg)", half_span / kDeg, drift_box / kDeg));
  }
}

void validate_station_keeping(const StationKeepingSpec& s, double lifetime) {
  const std::string at = "station_keeping.";
  require_in(at + "longitude", s.longitude, -2 * std::numbers::pi, 2 * std::numbers::pi, "must be in [-360, 360] deg");
  require_in(at + "box.longitude", s.longitude_box, 1e-12, 5 * kDeg, "must be in (0, 5] deg");
  require_in(at + "box.inclination", s.inclination_box, 1e-12, 5 * kDeg, "must be in (0, 5] deg");
  const auto& d = s.inclination_drift;
  if (d.model == InclinationDriftModel::constant)
    require_in(at + "inclination_drift", d.rate, 0, 5 * kDeg / kJulianYear, "must be in [0, 5] deg/yr");
  else
    require_in(at + "epoch", d.epoch_year, 1900, 2200, "must be a decimal year in [1900, 2200]");
  require_fraction(at + "north_south.margin", s.north_south_margin);
  require_fraction(at + "east_west.margin", s.east_west_margin);
  require_in(at + "solar_pressure.area", s.srp_area, 0, 1e4, "must be in [0, 1e4] m^2");
  require_in(at + "solar_pressure.coefficient", s.srp_coefficient, 1, 2, "must be in [1, 2] (1 absorbed, 2 specular)");
  require_in(at + "eccentricity_max", s.eccentricity_max, 0, 0.01, "must be in [0, 0.01] (0: a quarter of the longitude box)");
  validate_cycles(s, lifetime);
}

void validate_torque_line(const std::string& at, const TorqueLine& t) {
  require_in(at + ".momentum_per_day", t.momentum_per_day, 0, kMaxMomentum,
             fmt::format("must be in [0, {:g}] N*m*s", kMaxMomentum));
  require_in(at + ".lever_arm", t.lever_arm, 0, 100, "must be in (0, 100] m, or auto");
  if (t.lever_arm == 0 && !(std::abs(t.axis_B.norm() - 1) <= 1e-9))
    invalid_field(at + ".axis", value_text(t.axis_B), "must be a unit vector (with lever_arm: auto)");
  require_exhaust_velocity(at + ".isp", t.exhaust_velocity, true);
  require_efficiency(at + ".efficiency", t.efficiency);
  require_in(at + ".threshold", t.threshold, 0, kMaxMomentum, fmt::format("must be in [0, {:g}] N*m*s", kMaxMomentum));
  require_fraction(at + ".margin", t.margin);
}

void validate_propellant(const PropellantSpec& p) {
  require_in("propellant.mixture_ratio", p.mixture_ratio, 1e-3, 10, "must be in (0, 10] (oxidiser / fuel mass)");
  require_in("propellant.density.oxidiser", p.oxidiser_density, 100, 3000, "must be in [100, 3000] kg/m^3");
  require_in("propellant.density.fuel", p.fuel_density, 100, 3000, "must be in [100, 3000] kg/m^3");
  require_in("propellant.ullage", p.ullage, 0, 0.5 - 1e-12, "must be in [0, 0.5)");
  require_in("propellant.residual", p.residual, 0, 0.5 - 1e-12, "must be in [0, 0.5)");
  require_in("propellant.tanks.oxidiser", p.oxidiser_tanks, 1, 16, "must be 1 to 16 tanks");
  require_in("propellant.tanks.fuel", p.fuel_tanks, 1, 16, "must be 1 to 16 tanks");
}

void validate_maneuvers(const MissionProfile& m) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < m.maneuvers.size(); ++i) {
    const auto& v = m.maneuvers[i];
    const std::string at = fmt::format("maneuvers[{}]", i);
    if (v.name.empty()) invalid_field(at + ".name", "''", "must not be empty");
    if (!names.insert(v.name).second) invalid_field(at + ".name", v.name, "duplicate manoeuvre name");
    require_in(at + ".delta_v", v.delta_v, 0, kMaxDeltaV, fmt::format("must be in [0, {:g}] m/s", kMaxDeltaV));
    require_in(at + ".at", v.time, 0, m.lifetime, "must lie within the lifetime");
    require_fraction(at + ".margin", v.margin);
  }
}

void validate_center_of_mass(const TankComModel& c) {
  require_finite("center_of_mass.dry", c.dry_com_B);
  if (!(c.dry_com_B.cwiseAbs().maxCoeff() <= 100)) invalid_field("center_of_mass.dry", value_text(c.dry_com_B), "must be within 100 m of the origin");
  if (c.tanks.empty()) invalid_field("center_of_mass.tanks", "[]", "must list at least one tank");
  for (std::size_t i = 0; i < c.tanks.size(); ++i) {
    const std::string at = fmt::format("center_of_mass.tanks[{}]", i);
    require_finite(at + ".position", c.tanks[i].position_B);
    if (!(c.tanks[i].position_B.cwiseAbs().maxCoeff() <= 100))
      invalid_field(at + ".position", value_text(c.tanks[i].position_B), "must be within 100 m of the origin");
    require_in(at + ".load", c.tanks[i].full_load, 0, 1e5, "must be in [0, 1e5] kg");
  }
}

}  // namespace

void validate(const MissionProfile& m) {
  require_in("lifetime", m.lifetime, 1, kMaxLifetime, "must be in (0, 30] yr");
  require_in("dry_mass", m.dry_mass, 1e-3, 1e5, "must be in (0, 1e5] kg");
  validate_station_keeping(m.station_keeping, m.lifetime);
  require_fraction("burns.max_parasitic_ratio", m.max_parasitic_ratio);
  require_in("burns.samples", m.allocation_samples, 2, 33, "must be 2 to 33 fill samples");
  if (const auto& a = m.apogee_raise) {
    require_in("apogee_raise.delta_v", a->delta_v, 0, kMaxDeltaV, fmt::format("must be in [0, {:g}] m/s", kMaxDeltaV));
    require_exhaust_velocity("apogee_raise.isp", a->exhaust_velocity, false);
    require_efficiency("apogee_raise.efficiency", a->efficiency);
    require_fraction("apogee_raise.margin", a->margin);
  }
  if (const auto& d = m.disposal) {
    require_in("disposal.raise", d->raise, 0, kMaxOrbitRaise, "must be in [0, 5000] km");
    require_fraction("disposal.margin", d->margin);
  }
  if (m.unloading) validate_torque_line("unloading", *m.unloading);
  if (m.attitude) validate_torque_line("attitude", *m.attitude);
  validate_maneuvers(m);
  validate_propellant(m.propellant);
  if (m.center_of_mass) validate_center_of_mass(*m.center_of_mass);
}

}  // namespace satlayout::propulsion
