#pragma once
// A steady-state lumped thermal network (docs/thermal.md, "Lumped network"):
// isothermal nodes joined by linear conductors G [W/K] and radiative links
// of exchange area εAF [m²] (heat σ εAF (T_a⁴ − T_b⁴)), nodes radiating to
// space at T_space through εA [m²], and a heat load per node [W]. The
// temperatures solve the nodes' heat balances
//   Q_i + Σ G (T_j − T_i) + σ Σ εAF (T_j⁴ − T_i⁴) − σ εA_i (T_i⁴ − T_space⁴) = 0
// by Newton's method with a backtracking line search, from the solution of
// the network linearised about its mean radiating temperature; the linear
// steps are a dense LU up to `dense_limit` nodes, a sparse LU beyond.

#include "satlayout/core/enum_names.hpp"

#include <Eigen/Dense>

#include <stdexcept>
#include <string>
#include <vector>

namespace satlayout::thermal {

// A network that has no unique solution (a node with no path to space) or
// a solve that did not converge: a bug of the model or of its input, with
// the nodes named.
class ThermalSolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class NodeKind { unit, panel, plate, cavity, other };
inline constexpr EnumNames<NodeKind, 5> kNodeKindNames{"node kind",
                                                      {{{NodeKind::unit, "unit"},
                                                        {NodeKind::panel, "panel"},
                                                        {NodeKind::plate, "plate"},
                                                        {NodeKind::cavity, "cavity"},
                                                        {NodeKind::other, "other"}}}};
constexpr const auto& enum_names(NodeKind) { return kNodeKindNames; }

struct ThermalNode {
  std::string name;
  NodeKind kind = NodeKind::other;
};
struct Conductor {
  int a = 0, b = 0;
  double conductance = 0;  //!< [W/K]
};
struct RadiativeLink {
  int a = 0, b = 0;
  double exchange_area = 0;  //!< [m^2] εAF
};
struct SpaceLink {
  int node = 0;
  double exchange_area = 0;  //!< [m^2] εA
};

struct ThermalNetwork {
  std::vector<ThermalNode> nodes;
  std::vector<Conductor> conductors;
  std::vector<RadiativeLink> radiative;
  std::vector<SpaceLink> space;
  double space_temperature = 3;  //!< [K] the sink (the cosmic background, 2.7 K, rounded up)

  int add_node(std::string name, NodeKind kind);
};

// Indices in range, no link of a node to itself, positive conductances and
// areas, unique node names; InputError with every broken rule.
void validate(const ThermalNetwork& n);

// The nodes of each part of the network that no conductor or radiative
// link joins to a node radiating to space (each part has no steady state).
std::vector<std::vector<int>> floating_parts(const ThermalNetwork& n);

enum class LinearSolver { automatic, dense, sparse };

struct SolveOptions {
  double tolerance = 1e-12;  //!< the largest |balance| relative to the total load
  int max_iterations = 100;
  LinearSolver solver = LinearSolver::automatic;
  int dense_limit = 200;  //!< automatic: dense LU up to this many nodes
};

struct NetworkSolution {
  Eigen::VectorXd temperature;  //!< [K] per node
  Eigen::VectorXd to_space;     //!< [W] per node, σ εA (T⁴ − T_space⁴)
  Eigen::VectorXd balance;      //!< [W] per node, the residual heat balance
  double total_load = 0;        //!< [W] Σ Q
  double total_to_space = 0;    //!< [W] Σ to_space
  int iterations = 0;
  bool sparse = false;          //!< the linear solver used
};

// The steady temperatures under `load` [W per node, >= 0]. Throws
// ThermalSolveError naming the floating nodes, or the largest balance left
// when Newton does not converge in max_iterations.
NetworkSolution solve_network(const ThermalNetwork& n, const Eigen::VectorXd& load, const SolveOptions& options = {});

// The net heat into node i from its neighbours [W] (conductors and
// radiative links; not space, not its load).
double heat_from_neighbours(const ThermalNetwork& n, const Eigen::VectorXd& temperature, int node);

}  // namespace satlayout::thermal
