#include "satlayout/thermal/thermal_check.hpp"

#include <algorithm>
#include <cmath>

namespace satlayout::thermal {
namespace {

CaseResult solve_case(const ThermalSpec& s, const BuiltNetwork& b, const LoadCase& c, const SolveOptions& options) {
  CaseResult out;
  out.load_case = c;
  const Eigen::VectorXd load = case_loads(s, b, c);
  out.solution = solve_network(b.network, load, options);
  const Eigen::VectorXd& t = out.solution.temperature;
  for (std::size_t i = 0; i < s.units.size(); ++i) {
    const ThermalUnit& u = s.units[i];
    const double ti = t[b.unit_node[i]];
    out.units.push_back({u.name, ti, u.thermal.operating, u.thermal.operating.max - ti, ti - u.thermal.operating.min});
    out.dissipation += load[b.unit_node[i]];
  }
  for (std::size_t i = 0; i < s.radiators.size(); ++i) {
    RadiatorState r{s.radiators[i].name, 0, s.radiators[i].max_temperature};
    for (const int node : b.radiator_cells[i]) {
      r.temperature = std::max(r.temperature, t[node]);
      r.to_space += out.solution.to_space[node];
      r.absorbed_external += load[node];  // a cell's load is what it absorbs from outside
    }
    r.from_bus = r.to_space - r.absorbed_external;
    out.absorbed_external += r.absorbed_external;
    out.radiators.push_back(r);
  }
  const double total = out.solution.total_load;
  out.balance_error = total > 0 ? std::abs(total - out.solution.total_to_space) / total : 0;
  return out;
}

}  // namespace

std::vector<RadiatorCheck> radiator_checks(const ThermalSpec& s) {
  validate(s);
  double plate_dissipation = 0, radiating = 0;
  for (const auto& r : s.radiators) radiating += r.area;
  for (const auto& u : s.units)
    if (std::none_of(s.radiators.begin(), s.radiators.end(), [&](const Radiator& r) { return r.name == u.mount; }))
      plate_dissipation += u.thermal.max_dissipation();
  std::vector<RadiatorCheck> out;
  for (const auto& r : s.radiators) {
    RadiatorCheck c;
    c.name = r.name;
    c.capacity = worst_case_capacity(r, s.solar, s.space_temperature);
    std::vector<FluxSource> sources;
    for (const auto& u : s.units) {
      if (u.mount != r.name) continue;
      c.mounted += u.thermal.max_dissipation();
      if (!u.footprint) continue;
      sources.push_back(*u.footprint);
      sources.back().power = u.thermal.max_dissipation();
    }
    c.cavity_share = plate_dissipation * r.area / radiating;
    c.load = c.mounted + c.cavity_share;
    c.margin = c.capacity.capacity - c.load;
    c.flux = max_flux_density(FluxPanel{r.size, r.spreading_radius}, sources);
    c.flux_limit = flux_density_limit(r, c.capacity);
    out.push_back(std::move(c));
  }
  return out;
}

double NorthSouthBalance::imbalance() const { return north + south > 0 ? std::abs(north - south) / (north + south) : 0; }

NorthSouthBalance north_south_balance(const ThermalSpec& s, const std::vector<RadiatorCheck>& checks) {
  NorthSouthBalance b;
  for (std::size_t i = 0; i < s.radiators.size() && i < checks.size(); ++i) {
    if (s.radiators[i].face == BodyFace::north) b.north += checks[i].load;
    if (s.radiators[i].face == BodyFace::south) b.south += checks[i].load;
  }
  return b;
}

ThermalCheck check_thermal(const ThermalSpec& s, const SolveOptions& options) {
  ThermalCheck out;
  const BuiltNetwork b = build_network(s);
  for (const auto& c : s.cases) out.cases.push_back(solve_case(s, b, c, options));
  out.radiators = radiator_checks(s);
  out.north_south = north_south_balance(s, out.radiators);
  return out;
}

bool ThermalCheck::within() const {
  for (const auto& c : cases) {
    if (!std::all_of(c.units.begin(), c.units.end(), [](const UnitTemperature& u) { return u.within(); })) return false;
    if (!std::all_of(c.radiators.begin(), c.radiators.end(), [](const RadiatorState& r) { return r.within(); }))
      return false;
  }
  return std::all_of(radiators.begin(), radiators.end(), [](const RadiatorCheck& r) { return r.within(); });
}

}  // namespace satlayout::thermal
