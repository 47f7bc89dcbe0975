#include "satlayout/thermal/radiator.hpp"

#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <cmath>

namespace satlayout::thermal {

void validate(const Radiator& r, const std::string& prefix) {
  Violations v;
  const auto at = [&](const char* field) { return fmt::format("{}.{}", prefix, field); };
  if (r.name.empty()) v.add(at("name"), "", "must not be empty");
  const bool sized = v.require_positive(at("size") + "[0]", r.size.x(), "m") &
                     v.require_positive(at("size") + "[1]", r.size.y(), "m");
  if (v.require_positive(at("area"), r.area, "m^2") && sized && r.area > r.size.prod() * (1 + 1e-12))
    v.add(at("area"), value_text(r.area),
          fmt::format("must not exceed the panel's rectangle ({:g} m^2)", r.size.prod()));
  const auto fraction = [&](const char* field, double x) {
    if (!(x >= 0 && x <= 1)) v.add(at(field), value_text(x), "must lie in [0, 1]");
  };
  fraction("surface.emissivity", r.surface.emissivity);
  fraction("surface.absorptivity_bol", r.surface.absorptivity_bol);
  fraction("surface.absorptivity_eol", r.surface.absorptivity_eol);
  fraction("inner_emissivity", r.inner_emissivity);
  if (!(r.surface.emissivity > 0)) v.add(at("surface.emissivity"), value_text(r.surface.emissivity), "must be positive");
  v.require_positive(at("max_temperature"), r.max_temperature, "K");
  v.require_non_negative(at("spreading_radius"), r.spreading_radius, "m");
  if (r.max_flux_density) v.require_positive(at("max_flux_density"), *r.max_flux_density, "W/m^2");
  if (r.cells.x() < 1 || r.cells.y() < 1)
    v.add(at("cells"), fmt::format("[{}, {}]", r.cells.x(), r.cells.y()), "must be at least 1 along each side");
  const bool split = r.cells.x() * r.cells.y() > 1;
  if (split && r.spreading == Spreading::heat_pipes)
    v.add(at("cells"), fmt::format("[{}, {}]", r.cells.x(), r.cells.y()),
          "a panel with heat pipes is one isothermal node: cells must be [1, 1]");
  if (split && !(r.in_plane_conductance > 0))
    v.add(at("in_plane_conductance"), value_text(r.in_plane_conductance),
          "must be positive for a panel of more than one cell (W/K)");
  v.throw_if_any();
}

ExternalLoads earth_loads(BodyFace face, const SolarEnvironment& env, double solar_flux, double sink_temperature) {
  const double f = earth_view_factor(face, env);
  return {f * env.earth_infrared, f * env.albedo * solar_flux, sink_temperature};
}

RadiatorCapacity radiator_capacity(const Radiator& r, double solar_flux, Life life, const ExternalLoads& external) {
  RadiatorCapacity c;
  c.solar_flux = solar_flux;
  c.external = external;
  const double eps = r.surface.emissivity, alpha = r.surface.absorptivity(life);
  c.emitted = eps * kStefanBoltzmann * r.area * (std::pow(r.max_temperature, 4) - std::pow(external.sink_temperature, 4));
  c.absorbed = alpha * r.area * solar_flux;
  c.absorbed_earth = eps * r.area * external.earth_infrared + alpha * r.area * external.albedo;
  c.capacity = c.emitted - c.absorbed - c.absorbed_earth;
  c.areal = c.capacity / r.area;
  return c;
}

RadiatorCapacity worst_case_capacity(const Radiator& r, const SolarEnvironment& env, double sink_temperature) {
  const WorstSolarInput sun = worst_solar_input(r.face, env);
  return radiator_capacity(r, sun.flux, Life::eol, earth_loads(r.face, env, sun.solar_flux, sink_temperature));
}

std::optional<double> flux_density_limit(const Radiator& r, const RadiatorCapacity& c) {
  if (r.max_flux_density) return r.max_flux_density;
  if (r.spreading == Spreading::none) return c.areal;
  return std::nullopt;
}

double fin_length(double in_plane_conductance, double emissivity, double temperature) {
  return std::sqrt(in_plane_conductance / (4 * emissivity * kStefanBoltzmann * std::pow(temperature, 3)));
}

}  // namespace satlayout::thermal
