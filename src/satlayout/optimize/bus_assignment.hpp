#pragma once
// Solvers of the primary-layout assignment (bus/floor_assignment.hpp):
// the exact MILP with COIN-OR CBC, and study L's particle swarm (pagmo) as
// the alternative. Both return an assignment checked against the problem
// (pins, heights, admission) and its exactly recomputed objective.

#include "satlayout/bus/floor_assignment.hpp"

#include <cstdint>

namespace satlayout::bus {

// min t  s.t.  Σ_j x_ij = 1,  Σ_i s_i x_ij <= γ_j S_j,
//              ±(Σ m_i z_ij x_ij + M_o z_o) / M - z_e <= t,  x_ij ∈ {0, 1}
// (x_ij only where unit i is admissible on floor j). Zero optimality gap:
// the result is the proven optimum. Throws InfeasibleDesign when no
// assignment meets the admission rule.
Assignment solve_assignment_milp(const AssignmentProblem& problem);

struct PsoSettings {
  int generations = 200;
  int population = 40;
  std::uint64_t seed = 1;
};

// Each unit's floor as a continuous variable in [0, k_i) over its k_i
// admissible floors (rounded down), admission violations penalised.
// Throws InfeasibleDesign when the best particle still violates admission.
Assignment solve_assignment_pso(const AssignmentProblem& problem, const PsoSettings& settings);

}  // namespace satlayout::bus
