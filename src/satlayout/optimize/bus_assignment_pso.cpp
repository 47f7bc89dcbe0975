#include "satlayout/optimize/bus_assignment.hpp"

#include "satlayout/bus/bus_spec.hpp"

#include <pagmo/algorithms/pso.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

namespace satlayout::bus {
namespace {

struct Decoder {
  const AssignmentProblem* problem = nullptr;
  std::vector<std::vector<int>> choices;  // admissible floors of each unit

  std::vector<int> floors(const pagmo::vector_double& x) const {
    std::vector<int> f(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& c = choices[i];
      const auto k = std::min(static_cast<std::size_t>(std::max(0.0, std::floor(x[i]))), c.size() - 1);
      f[i] = c[k];
    }
    return f;
  }
  // Admission excess, normalised by each floor's area.
  double excess(const std::vector<int>& f) const {
    const auto s = problem->used_area(f);
    double e = 0;
    for (std::size_t j = 0; j < s.size(); ++j) {
      const auto& fl = problem->floors[j];
      e += std::max(0.0, s[j] - fl.gamma * fl.area) / fl.area;
    }
    return e;
  }
};

// pagmo's user-defined problem: |z_m - z_e| + a penalty far above any
// objective (the bus height) times the admission excess.
struct AssignmentUdp {
  std::shared_ptr<const Decoder> decoder;
  double penalty = 0;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    const auto f = decoder->floors(x);
    return {decoder->problem->objective(f) + penalty * decoder->excess(f)};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    pagmo::vector_double lo(decoder->choices.size(), 0.0), hi;
    for (const auto& c : decoder->choices) hi.push_back(static_cast<double>(c.size()) - 1e-9);
    return {lo, hi};
  }
};

}  // namespace

Assignment solve_assignment_pso(const AssignmentProblem& p, const PsoSettings& settings) {
  validate(p);
  auto decoder = std::make_shared<Decoder>();
  decoder->problem = &p;
  double height = 0;
  for (std::size_t i = 0; i < p.units.size(); ++i) {
    std::vector<int> c;
    for (std::size_t j = 0; j < p.floors.size(); ++j)
      if (p.admissible(i, j)) c.push_back(static_cast<int>(j));
    if (c.empty()) throw InfeasibleDesign("unit '" + p.units[i].name + "' fits no floor (pin or clear height)");
    decoder->choices.push_back(c);
  }
  for (const auto& f : p.floors) height = std::max(height, f.face_z + f.clear_height);
  Assignment a;
  a.method = "pso (pagmo)";
  if (p.units.empty()) return a;
  pagmo::problem prob{AssignmentUdp{decoder, 100 * std::max(1.0, height)}};
  const auto seed = static_cast<unsigned>(settings.seed);
  pagmo::population pop{prob, static_cast<pagmo::population::size_type>(settings.population), seed};
  pagmo::algorithm algo{pagmo::pso(static_cast<unsigned>(settings.generations), 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u,
                                   false, seed)};
  pop = algo.evolve(pop);
  a.floor_of = decoder->floors(pop.champion_x());
  if (!p.feasible(a.floor_of)) throw InfeasibleDesign("PSO found no floor assignment that meets the admission rule");
  a.objective = p.objective(a.floor_of);
  a.bound = 0;  // a swarm proves nothing
  a.proven_optimal = false;
  a.nodes = static_cast<long long>(pop.get_problem().get_fevals());
  return a;
}

}  // namespace satlayout::bus
