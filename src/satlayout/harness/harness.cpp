#include "satlayout/harness/harness.hpp"

#include "satlayout/core/validation.hpp"

#include <fmt/format.h>

namespace satlayout::harness {
namespace {

double linear_mass(const Connection& c) { return c.lines > 0 ? c.lines * c.line_mass : c.linear_mass; }

}  // namespace

void validate(const HarnessSpec& s, const std::string& prefix) {
  Violations v;
  const std::string head = prefix.empty() ? "" : prefix + ".";
  if (!(s.routing_factor >= 1 && s.routing_factor <= 3))
    v.add(head + "routing_factor", value_text(s.routing_factor), "must lie in [1, 3]");
  for (std::size_t i = 0; i < s.connections.size(); ++i) {
    const Connection& c = s.connections[i];
    const std::string at = fmt::format("{}connections[{}]", head, i);
    if (c.from.empty()) v.add(at + ".from", "", "must name a unit");
    if (c.to.empty()) v.add(at + ".to", "", "must name a unit");
    if (c.from == c.to && !c.from.empty()) v.add(at + ".to", c.to, "must be another unit than `from`");
    if (c.lines > 0)
      v.require_positive(at + ".line_mass", c.line_mass, "kg/m");
    else
      v.require_positive(at + ".linear_mass", c.linear_mass, "kg/m");
  }
  v.throw_if_any();
}

HarnessBudget harness_budget(const HarnessSpec& s, const HarnessGeometry& g,
                             const std::map<std::string, ConnectorPoint>& connectors) {
  validate(s, "harness");
  validate(g);
  const auto connector = [&](const std::string& unit) {
    const auto it = connectors.find(unit);
    if (it == connectors.end()) throw HarnessRoutingError(fmt::format("harness: unit {} has no connector", unit));
    return it->second;
  };
  HarnessBudget b;
  for (const auto& c : s.connections) {
    ConnectionHarness h;
    h.route = shortest_route(g, connector(c.from), connector(c.to));
    h.routed_length = s.routing_factor * h.route.length;
    h.mass = linear_mass(c) * h.routed_length;
    b.routed_length += h.routed_length;
    b.mass += h.mass;
    (c.type == ConnectionType::power ? b.power_mass : b.data_mass) += h.mass;
    b.connections.push_back(std::move(h));
  }
  return b;
}

HarnessMassTerm::HarnessMassTerm(HarnessSpec spec, HarnessGeometry geometry, std::vector<std::pair<int, int>> ends)
    : spec_(std::move(spec)), geometry_(std::move(geometry)), ends_(std::move(ends)) {
  validate(spec_, "harness");
  validate(geometry_);
  if (ends_.size() != spec_.connections.size())
    throw std::invalid_argument(fmt::format("HarnessMassTerm: {} ends for {} connections", ends_.size(),
                                            spec_.connections.size()));
}

void HarnessMassTerm::plan(const std::vector<ConnectorPoint>& connectors) {
  portals_.clear();
  for (const auto& [a, b] : ends_) portals_.push_back(shortest_route(geometry_, connectors.at(a), connectors.at(b)).portals);
}

double HarnessMassTerm::evaluate(const std::vector<ConnectorPoint>& connectors, std::vector<Eigen::Vector3d>* gradient,
                                 double smoothing) const {
  if (portals_.size() != ends_.size()) throw std::logic_error("HarnessMassTerm::evaluate before plan");
  if (gradient) gradient->assign(connectors.size(), Eigen::Vector3d::Zero());
  double mass = 0;
  for (std::size_t i = 0; i < ends_.size(); ++i) {
    const auto& [a, b] = ends_[i];
    const RouteLength r = smoothing > 0
                              ? smooth_route_length(geometry_, connectors.at(a), connectors.at(b), portals_[i], smoothing)
                              : route_length(geometry_, connectors.at(a), connectors.at(b), portals_[i]);
    const double per_metre = spec_.routing_factor * linear_mass(spec_.connections[i]);
    mass += per_metre * r.length;
    if (gradient) {
      (*gradient)[a] += per_metre * r.d_from;
      (*gradient)[b] += per_metre * r.d_to;
    }
  }
  return mass;
}

}  // namespace satlayout::harness
