#include "satlayout/thermal/thermal_network.hpp"

#include "satlayout/core/validation.hpp"
#include "satlayout/thermal/solar_input.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace satlayout::thermal {
namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

// The heat balance of every node and its Jacobian in T (triplets).
void balance_and_jacobian(const ThermalNetwork& n, const Eigen::VectorXd& t, const Eigen::VectorXd& load,
                          Eigen::VectorXd& balance, Triplets* jacobian) {
  balance = load;
  const auto add = [&](int i, int j, double v) {
    if (jacobian) jacobian->emplace_back(i, j, v);
  };
  for (const auto& c : n.conductors) {
    const double f = c.conductance * (t[c.b] - t[c.a]);
    balance[c.a] += f;
    balance[c.b] -= f;
    add(c.a, c.a, -c.conductance), add(c.a, c.b, c.conductance);
    add(c.b, c.b, -c.conductance), add(c.b, c.a, c.conductance);
  }
  for (const auto& r : n.radiative) {
    const double k = kStefanBoltzmann * r.exchange_area;
    const double f = k * (std::pow(t[r.b], 4) - std::pow(t[r.a], 4));
    balance[r.a] += f;
    balance[r.b] -= f;
    const double da = 4 * k * std::pow(t[r.a], 3), db = 4 * k * std::pow(t[r.b], 3);
    add(r.a, r.a, -da), add(r.a, r.b, db);
    add(r.b, r.b, -db), add(r.b, r.a, da);
  }
  const double sink = std::pow(n.space_temperature, 4);
  for (const auto& s : n.space) {
    const double k = kStefanBoltzmann * s.exchange_area;
    balance[s.node] -= k * (std::pow(t[s.node], 4) - sink);
    add(s.node, s.node, -4 * k * std::pow(t[s.node], 3));
  }
}

// Solves J x = rhs with the chosen factorisation.
class LinearStep {
 public:
  LinearStep(int size, bool sparse) : size_(size), sparse_(sparse) {}
  bool sparse() const { return sparse_; }
  Eigen::VectorXd solve(const Triplets& triplets, const Eigen::VectorXd& rhs) {
    Eigen::SparseMatrix<double> j(size_, size_);
    j.setFromTriplets(triplets.begin(), triplets.end());
    if (!sparse_) return Eigen::PartialPivLU<Eigen::MatrixXd>(Eigen::MatrixXd(j)).solve(rhs);
    j.makeCompressed();
    if (!analysed_) {
      lu_.analyzePattern(j);
      analysed_ = true;
    }
    lu_.factorize(j);
    if (lu_.info() != Eigen::Success) throw ThermalSolveError("thermal network: the Jacobian is singular");
    return lu_.solve(rhs);
  }

 private:
  int size_;
  bool sparse_;
  bool analysed_ = false;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
};

// The network with radiation linearised about t_ref, solved: the start of Newton.
Eigen::VectorXd linearised_start(const ThermalNetwork& n, const Eigen::VectorXd& load, double t_ref, LinearStep& step) {
  const Eigen::VectorXd uniform = Eigen::VectorXd::Constant(load.size(), t_ref);
  Eigen::VectorXd balance;
  Triplets jacobian;
  balance_and_jacobian(n, uniform, load, balance, &jacobian);
  // At the uniform temperature the balance is exact for the linear model: one Newton step solves it.
  Eigen::VectorXd t = uniform + step.solve(jacobian, -balance);
  return t.cwiseMax(std::max(n.space_temperature, 1e-3 * t_ref));
}

[[noreturn]] void not_converged(const ThermalNetwork& n, const Eigen::VectorXd& balance, int iterations,
                                double tolerance) {
  Eigen::Index worst = 0;
  balance.cwiseAbs().maxCoeff(&worst);
  throw ThermalSolveError(fmt::format(
      "thermal network: Newton did not converge in {} iterations: a heat balance of {:.3e} W is left at node {} "
      "(tolerance {:.3e} W)",
      iterations, balance[worst], n.nodes[worst].name, tolerance));
}

}  // namespace

int ThermalNetwork::add_node(std::string name, NodeKind kind) {
  nodes.push_back({std::move(name), kind});
  return static_cast<int>(nodes.size()) - 1;
}

void validate(const ThermalNetwork& n) {
  Violations v;
  const int size = static_cast<int>(n.nodes.size());
  std::set<std::string> names;
  for (std::size_t i = 0; i < n.nodes.size(); ++i)
    if (!names.insert(n.nodes[i].name).second)
      v.add(fmt::format("nodes[{}].name", i), n.nodes[i].name, "is the name of an earlier node");
  const auto pair = [&](const std::string& field, int a, int b) {
    if (a < 0 || a >= size || b < 0 || b >= size)
      v.add(field, fmt::format("[{}, {}]", a, b), fmt::format("must name nodes in [0, {})", size));
    else if (a == b)
      v.add(field, fmt::format("[{}, {}]", a, b), "must join two different nodes");
  };
  for (std::size_t i = 0; i < n.conductors.size(); ++i) {
    pair(fmt::format("conductors[{}]", i), n.conductors[i].a, n.conductors[i].b);
    v.require_positive(fmt::format("conductors[{}].conductance", i), n.conductors[i].conductance, "W/K");
  }
  for (std::size_t i = 0; i < n.radiative.size(); ++i) {
    pair(fmt::format("radiative[{}]", i), n.radiative[i].a, n.radiative[i].b);
    v.require_positive(fmt::format("radiative[{}].exchange_area", i), n.radiative[i].exchange_area, "m^2");
  }
  for (std::size_t i = 0; i < n.space.size(); ++i) {
    if (n.space[i].node < 0 || n.space[i].node >= size)
      v.add(fmt::format("space[{}].node", i), std::to_string(n.space[i].node), fmt::format("must lie in [0, {})", size));
    v.require_positive(fmt::format("space[{}].exchange_area", i), n.space[i].exchange_area, "m^2");
  }
  v.require_non_negative("space_temperature", n.space_temperature, "K");
  v.throw_if_any();
}

std::vector<std::vector<int>> floating_parts(const ThermalNetwork& n) {
  std::vector<int> parent(n.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& c : n.conductors) parent[root(c.a)] = root(c.b);
  for (const auto& r : n.radiative) parent[root(r.a)] = root(r.b);
  std::vector<bool> sinks(n.nodes.size(), false);
  for (const auto& s : n.space) sinks[root(s.node)] = true;
  std::vector<std::vector<int>> parts(n.nodes.size());
  for (int i = 0; i < static_cast<int>(n.nodes.size()); ++i)
    if (!sinks[root(i)]) parts[root(i)].push_back(i);
  std::erase_if(parts, [](const auto& p) { return p.empty(); });
  return parts;
}

double heat_from_neighbours(const ThermalNetwork& n, const Eigen::VectorXd& t, int node) {
  double q = 0;
  for (const auto& c : n.conductors)
    if (c.a == node || c.b == node) q += c.conductance * (t[c.a == node ? c.b : c.a] - t[node]);
  for (const auto& r : n.radiative)
    if (r.a == node || r.b == node)
      q += kStefanBoltzmann * r.exchange_area * (std::pow(t[r.a == node ? r.b : r.a], 4) - std::pow(t[node], 4));
  return q;
}

NetworkSolution solve_network(const ThermalNetwork& n, const Eigen::VectorXd& load, const SolveOptions& options) {
  validate(n);
  const int size = static_cast<int>(n.nodes.size());
  Violations v;
  if (load.size() != size) v.add("load", std::to_string(load.size()), fmt::format("must hold {} values", size));
  for (Eigen::Index i = 0; i < load.size(); ++i)
    if (!(load[i] >= 0 && std::isfinite(load[i])))
      v.add(fmt::format("load[{}]", i), value_text(load[i]), "must be finite and not negative (W)");
  v.throw_if_any();
  if (const auto parts = floating_parts(n); !parts.empty()) {
    std::vector<std::string> names;
    for (const int i : parts.front()) names.push_back(n.nodes[i].name);
    throw ThermalSolveError(fmt::format(
        "thermal network: node(s) {} have no path to space (no conductor or radiative link joins them to a node "
        "that radiates to space): no steady state",
        fmt::join(names, ", ")));
  }
  NetworkSolution out;
  out.total_load = load.sum();
  LinearStep step(size, options.solver == LinearSolver::sparse ||
                            (options.solver == LinearSolver::automatic && size > options.dense_limit));
  out.sparse = step.sparse();
  Eigen::VectorXd t = Eigen::VectorXd::Constant(size, n.space_temperature);
  double radiating = 0;
  for (const auto& s : n.space) radiating += s.exchange_area;
  const double sink = kStefanBoltzmann * std::pow(n.space_temperature, 4) * radiating;
  const double scale = std::max(out.total_load + sink, 1e-300);
  if (out.total_load > 0) {
    const double t_ref = std::pow(out.total_load / (kStefanBoltzmann * radiating) + std::pow(n.space_temperature, 4), 0.25);
    t = linearised_start(n, load, t_ref, step);
  }
  Eigen::VectorXd balance;
  Triplets jacobian;
  balance_and_jacobian(n, t, load, balance, nullptr);
  const double tolerance = options.tolerance * scale;
  while (balance.cwiseAbs().maxCoeff() > tolerance) {
    if (out.iterations == options.max_iterations) not_converged(n, balance, out.iterations, tolerance);
    ++out.iterations;
    jacobian.clear();
    balance_and_jacobian(n, t, load, balance, &jacobian);
    const Eigen::VectorXd dt = step.solve(jacobian, -balance);
    // Backtracking: keep every temperature positive and make the balance smaller.
    double lambda = 1;
    const double before = balance.norm();
    Eigen::VectorXd trial, trial_balance;
    for (int halving = 0;; ++halving) {
      trial = t + lambda * dt;
      if ((trial.array() > 0).all()) {
        balance_and_jacobian(n, trial, load, trial_balance, nullptr);
        if (trial_balance.norm() <= (1 - 1e-4 * lambda) * before || halving == 40) break;
      }
      if (halving == 40) not_converged(n, balance, out.iterations, tolerance);
      lambda /= 2;
    }
    t = trial;
    balance = trial_balance;
  }
  out.temperature = t;
  out.balance = balance;
  out.to_space = Eigen::VectorXd::Zero(size);
  for (const auto& s : n.space)
    out.to_space[s.node] +=
        kStefanBoltzmann * s.exchange_area * (std::pow(t[s.node], 4) - std::pow(n.space_temperature, 4));
  out.total_to_space = out.to_space.sum();
  return out;
}

}  // namespace satlayout::thermal
