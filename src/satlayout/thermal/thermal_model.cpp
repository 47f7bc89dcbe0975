#include "satlayout/thermal/thermal_model.hpp"

#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace satlayout::thermal {
namespace {

const Radiator* find_radiator(const ThermalSpec& s, const std::string& name, int* index = nullptr) {
  for (std::size_t i = 0; i < s.radiators.size(); ++i)
    if (s.radiators[i].name == name) {
      if (index) *index = static_cast<int>(i);
      return &s.radiators[i];
    }
  return nullptr;
}

const Plate* find_plate(const ThermalSpec& s, const std::string& name, int* index = nullptr) {
  for (std::size_t i = 0; i < s.plates.size(); ++i)
    if (s.plates[i].name == name) {
      if (index) *index = static_cast<int>(i);
      return &s.plates[i];
    }
  return nullptr;
}

void validate_unit(const ThermalSpec& s, const ThermalUnit& u, const std::string& at, Violations& v) {
  const Radiator* r = find_radiator(s, u.mount);
  if (!r && !find_plate(s, u.mount))
    v.add(at + ".mount", u.mount, "must name a radiator or a plate");
  const UnitThermal& t = u.thermal;
  if (t.dissipation.empty()) v.add(at + ".dissipation", "{}", "must give the dissipation of at least one mode");
  std::set<std::string> modes;
  for (const auto& [mode, power] : t.dissipation) {
    if (!modes.insert(mode).second) v.add(at + ".dissipation." + mode, "", "duplicate mode");
    v.require_non_negative(at + ".dissipation." + mode, power, "W");
  }
  if (v.require_positive(at + ".operating_temperature.min", t.operating.min, "K") &&
      !(t.operating.max > t.operating.min))
    v.add(at + ".operating_temperature.max", value_text(t.operating.max),
          fmt::format("must exceed the minimum ({:g} K)", t.operating.min));
  v.require_positive(at + ".interface_conductance", t.interface_conductance, "W/K");
  if (!(t.emissivity >= 0 && t.emissivity <= 1)) v.add(at + ".emissivity", value_text(t.emissivity), "must lie in [0, 1]");
  v.require_non_negative(at + ".radiating_area", t.radiating_area, "m^2");
  if (u.footprint) {
    v.require_positive(at + ".footprint[0]", u.footprint->size.x(), "m");
    v.require_positive(at + ".footprint[1]", u.footprint->size.y(), "m");
    if (r && (u.footprint->center.cwiseAbs().array() > r->size.array() / 2 + 1e-12).any())
      v.add(at + ".position", value_text(u.footprint->center),
            fmt::format("must lie on the panel {} (|u| <= {:g} m, |v| <= {:g} m)", r->name, r->size.x() / 2,
                        r->size.y() / 2));
  } else if (r && r->cells.prod() > 1) {
    v.add(at + ".position", "", fmt::format("a unit on {} (more than one cell) needs its position and footprint", r->name));
  }
}

void validate_names(const ThermalSpec& s, Violations& v) {
  std::set<std::string> names;
  if (s.cavity) names.insert("cavity");
  const auto unique = [&](const std::string& field, const std::string& name) {
    if (!names.insert(name).second)
      v.add(field, name, "is already the name of another radiator, plate, unit or the cavity");
  };
  for (std::size_t i = 0; i < s.radiators.size(); ++i) unique(fmt::format("radiators[{}].name", i), s.radiators[i].name);
  for (std::size_t i = 0; i < s.plates.size(); ++i) unique(fmt::format("plates[{}].name", i), s.plates[i].name);
  for (std::size_t i = 0; i < s.units.size(); ++i) unique(fmt::format("units[{}].name", i), s.units[i].name);
}

void validate_cases(const ThermalSpec& s, Violations& v) {
  if (s.cases.empty()) v.add("cases", "[]", "must hold at least one load case");
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.cases.size(); ++i) {
    const LoadCase& c = s.cases[i];
    if (!names.insert(c.name).second) v.add(fmt::format("cases[{}].name", i), c.name, "duplicate case name");
    if (c.dissipation.rule != DissipationChoice::Rule::mode) continue;
    const bool known = std::any_of(s.units.begin(), s.units.end(), [&](const ThermalUnit& u) {
      return std::any_of(u.thermal.dissipation.begin(), u.thermal.dissipation.end(),
                         [&](const auto& d) { return d.first == c.dissipation.mode; });
    });
    if (!known)
      v.add(fmt::format("cases[{}].dissipation", i), c.dissipation.mode, "must be a mode some unit's dissipation lists");
  }
}

// The share of a unit's footprint on each cell of a radiator (sums to 1 on the panel).
std::vector<double> cell_shares(const Radiator& r, const FluxSource& footprint) {
  const Eigen::Vector2d cell = r.size.cwiseQuotient(r.cells.cast<double>());
  std::vector<double> share;
  for (int j = 0; j < r.cells.y(); ++j)
    for (int i = 0; i < r.cells.x(); ++i) {
      const Eigen::Vector2d centre = -r.size / 2 + cell.cwiseProduct(Eigen::Vector2d(i + 0.5, j + 0.5));
      FluxSource local = footprint;
      local.center -= centre;
      share.push_back(polygon_area(spread_polygon(FluxPanel{cell, 0}, local)));
    }
  double total = 0;
  for (const double a : share) total += a;
  for (double& a : share) a = total > 0 ? a / total : 1.0 / share.size();
  return share;
}

void add_radiator(const ThermalSpec& s, const Radiator& r, BuiltNetwork& b) {
  const int n_cells = r.cells.prod();
  const Eigen::Vector2d cell = r.size.cwiseQuotient(r.cells.cast<double>());
  std::vector<int> nodes;
  for (int j = 0; j < r.cells.y(); ++j)
    for (int i = 0; i < r.cells.x(); ++i) {
      const std::string name = n_cells == 1 ? r.name : fmt::format("{}[{},{}]", r.name, i, j);
      const int node = b.network.add_node(name, NodeKind::panel);
      nodes.push_back(node);
      b.network.space.push_back({node, r.surface.emissivity * r.area / n_cells});
      if (s.cavity && r.inner_emissivity > 0)
        b.network.radiative.push_back({node, b.cavity_node, r.inner_emissivity * cell.prod()});
      if (i > 0) b.network.conductors.push_back({node - 1, node, r.in_plane_conductance * cell.y() / cell.x()});
      if (j > 0)
        b.network.conductors.push_back({node - r.cells.x(), node, r.in_plane_conductance * cell.x() / cell.y()});
    }
  b.radiator_cells.push_back(std::move(nodes));
}

// The nodes a joint or a mount reaches and the share of its conductance each takes.
std::vector<std::pair<int, double>> mount_nodes(const ThermalSpec& s, const BuiltNetwork& b, const std::string& name,
                                                const std::optional<FluxSource>& footprint) {
  int index = 0;
  if (find_plate(s, name, &index)) return {{b.plate_node[index], 1.0}};
  const Radiator& r = *find_radiator(s, name, &index);
  const auto& cells = b.radiator_cells[index];
  std::vector<double> share(cells.size(), 1.0 / cells.size());
  if (footprint && cells.size() > 1) share = cell_shares(r, *footprint);
  std::vector<std::pair<int, double>> out;
  for (std::size_t k = 0; k < cells.size(); ++k)
    if (share[k] > 0) out.emplace_back(cells[k], share[k]);
  return out;
}

void add_conductance(BuiltNetwork& b, int node, const std::vector<std::pair<int, double>>& to, double g) {
  for (const auto& [other, share] : to) b.network.conductors.push_back({node, other, g * share});
}

}  // namespace

double UnitThermal::dissipation_in(const std::string& mode) const {
  for (const auto& [m, p] : dissipation)
    if (m == mode) return p;
  return 0;
}

double UnitThermal::max_dissipation() const {
  double q = 0;
  for (const auto& d : dissipation) q = std::max(q, d.second);
  return q;
}

double UnitThermal::min_dissipation() const {
  double q = dissipation.empty() ? 0 : dissipation.front().second;
  for (const auto& d : dissipation) q = std::min(q, d.second);
  return q;
}

std::vector<LoadCase> default_load_cases() {
  return {{"hot", {DissipationChoice::Rule::max, {}}, Life::eol, SunCase::worst},
          {"cold", {DissipationChoice::Rule::min, {}}, Life::bol, SunCase::none}};
}

void validate(const ThermalSpec& s) {
  Violations v;
  for (std::size_t i = 0; i < s.radiators.size(); ++i)
    v.absorb([&] { validate(s.radiators[i], fmt::format("radiators[{}]", i)); });
  for (std::size_t i = 0; i < s.plates.size(); ++i) {
    v.require_positive(fmt::format("plates[{}].area", i), s.plates[i].area, "m^2");
    const double e = s.plates[i].inner_emissivity;
    if (!(e >= 0 && e <= 1)) v.add(fmt::format("plates[{}].inner_emissivity", i), value_text(e), "must lie in [0, 1]");
  }
  validate_names(s, v);
  for (std::size_t i = 0; i < s.units.size(); ++i) validate_unit(s, s.units[i], fmt::format("units[{}]", i), v);
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    const Joint& j = s.joints[i];
    const std::string at = fmt::format("joints[{}]", i);
    for (const auto* end : {&j.a, &j.b})
      if (!find_radiator(s, *end) && !find_plate(s, *end))
        v.add(at + ".between", *end, "must name a radiator or a plate");
    if (j.a == j.b) v.add(at + ".between", j.a, "must join two different panels or plates");
    v.require_positive(at + ".conductance", j.conductance, "W/K");
  }
  validate_cases(s, v);
  if (s.radiators.empty()) v.add("radiators", "[]", "must hold at least one radiator (the way heat leaves)");
  v.require_non_negative("space_temperature", s.space_temperature, "K");
  v.require_positive("sun.solar_constant", s.solar.solar_constant, "W/m^2");
  v.throw_if_any();
}

BuiltNetwork build_network(const ThermalSpec& s) {
  validate(s);
  BuiltNetwork b;
  b.network.space_temperature = s.space_temperature;
  if (s.cavity) b.cavity_node = b.network.add_node("cavity", NodeKind::cavity);
  for (const auto& r : s.radiators) add_radiator(s, r, b);
  for (const auto& p : s.plates) {
    b.plate_node.push_back(b.network.add_node(p.name, NodeKind::plate));
    if (s.cavity && p.inner_emissivity > 0)
      b.network.radiative.push_back({b.plate_node.back(), b.cavity_node, 2 * p.inner_emissivity * p.area});
  }
  for (const auto& j : s.joints) {
    const auto a = mount_nodes(s, b, j.a, std::nullopt), c = mount_nodes(s, b, j.b, std::nullopt);
    for (const auto& [na, sa] : a) add_conductance(b, na, c, j.conductance * sa);
  }
  for (const auto& u : s.units) {
    const int node = b.network.add_node(u.name, NodeKind::unit);
    b.unit_node.push_back(node);
    add_conductance(b, node, mount_nodes(s, b, u.mount, u.footprint), u.thermal.interface_conductance);
    if (s.cavity && u.thermal.emissivity > 0 && u.thermal.radiating_area > 0)
      b.network.radiative.push_back({node, b.cavity_node, u.thermal.emissivity * u.thermal.radiating_area});
  }
  // A cavity nothing radiates to is no node of the network.
  if (b.cavity_node >= 0 && std::none_of(b.network.radiative.begin(), b.network.radiative.end(),
                                          [&](const RadiativeLink& l) { return l.b == b.cavity_node; }))
    throw ThermalSolveError("thermal model: the cavity has no surface radiating to it (give inner emissivities, or "
                            "cavity: false)");
  return b;
}

double unit_dissipation(const ThermalUnit& u, const DissipationChoice& choice) {
  switch (choice.rule) {
    case DissipationChoice::Rule::max: return u.thermal.max_dissipation();
    case DissipationChoice::Rule::min: return u.thermal.min_dissipation();
    case DissipationChoice::Rule::mode: return u.thermal.dissipation_in(choice.mode);
  }
  return 0;
}

Eigen::VectorXd case_loads(const ThermalSpec& s, const BuiltNetwork& b, const LoadCase& c) {
  Eigen::VectorXd load = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(b.network.nodes.size()));
  for (std::size_t i = 0; i < s.units.size(); ++i) load[b.unit_node[i]] = unit_dissipation(s.units[i], c.dissipation);
  for (std::size_t i = 0; i < s.radiators.size(); ++i) {
    const Radiator& r = s.radiators[i];
    // The Earth shines in infrared in eclipse too; its albedo and the Sun only in sunlight.
    const WorstSolarInput sun = worst_solar_input(r.face, s.solar);
    const ExternalLoads earth = earth_loads(r.face, s.solar, sun.solar_flux, s.space_temperature);
    double absorbed = r.surface.emissivity * r.area * earth.earth_infrared;
    if (c.sun == SunCase::worst) absorbed += r.surface.absorptivity(c.life) * r.area * (sun.flux + earth.albedo);
    for (const int node : b.radiator_cells[i]) load[node] += absorbed / b.radiator_cells[i].size();
  }
  return load;
}

}  // namespace satlayout::thermal
