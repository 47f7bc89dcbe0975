#pragma once
// Harness mass from a connection list (docs/harness.md, "Harness"): each
// connection joins two units' connectors with a power or data harness of a
// linear mass (given, or a number of lines times a mass per line and
// metre); its routed length is the shortest run between the connectors
// (harness_routing.hpp) times the routing factor, which stands for slack,
// bends, service loops and the bundle's departures from the ideal run
// (1.2 to 1.5 in practice; 1.3 by default); its mass is the linear mass
// times the routed length.

#include "satlayout/core/enum_names.hpp"
#include "satlayout/harness/harness_routing.hpp"

#include <Eigen/Dense>

#include <map>
#include <string>
#include <vector>

namespace satlayout::harness {

enum class ConnectionType { power, data };
inline constexpr EnumNames<ConnectionType, 2> kConnectionTypeNames{
    "connection type", {{{ConnectionType::power, "power"}, {ConnectionType::data, "data"}}}};
constexpr const auto& enum_names(ConnectionType) { return kConnectionTypeNames; }

struct Connection {
  std::string from, to;  //!< unit names
  ConnectionType type = ConnectionType::power;
  double linear_mass = 0;  //!< [kg/m] of the whole connection
  int lines = 0;           //!< when given with line_mass: linear_mass = lines × line_mass
  double line_mass = 0;    //!< [kg/m] per line
};

struct HarnessSpec {
  double routing_factor = 1.3;
  std::vector<Connection> connections;
};

// Every broken rule at "<prefix>.<field>" (prefix "harness"; "" for the fields alone).
void validate(const HarnessSpec& s, const std::string& prefix);

struct ConnectionHarness {
  Route route;
  double routed_length = 0;  //!< [m] routing factor × route length
  double mass = 0;           //!< [kg]
};

struct HarnessBudget {
  std::vector<ConnectionHarness> connections;  //!< in the order of the spec
  double routed_length = 0;                    //!< [m] Σ
  double mass = 0;                             //!< [kg] Σ
  double power_mass = 0, data_mass = 0;        //!< [kg]
};

// Every connection routed between the connectors of its units. Throws
// HarnessRoutingError naming a unit without a connector.
HarnessBudget harness_budget(const HarnessSpec& s, const HarnessGeometry& g,
                             const std::map<std::string, ConnectorPoint>& connectors);

// The harness mass as a term of an optimiser's objective: each connection
// keeps the sequence of portals planned from a configuration (plan) and
// its crossings are re-chosen at every evaluation; the value is the
// harness mass [kg] and the gradient its derivative in every connector
// point (smooth with smoothing > 0, else the a.e. gradient).
class HarnessMassTerm {
 public:
  // `ends[i]`: the indices of connection i's two connectors.
  HarnessMassTerm(HarnessSpec spec, HarnessGeometry geometry, std::vector<std::pair<int, int>> ends);
  void plan(const std::vector<ConnectorPoint>& connectors);
  double evaluate(const std::vector<ConnectorPoint>& connectors, std::vector<Eigen::Vector3d>* gradient,
                  double smoothing = 0) const;
  const std::vector<std::vector<int>>& planned() const { return portals_; }

 private:
  HarnessSpec spec_;
  HarnessGeometry geometry_;
  std::vector<std::pair<int, int>> ends_;
  std::vector<std::vector<int>> portals_;
};

}  // namespace satlayout::harness
