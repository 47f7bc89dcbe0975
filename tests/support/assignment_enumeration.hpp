#pragma once
// The floor assignment's exact optimum by enumeration (bus/floor_assignment):
// the brute-force reference of the MILP and PSO tests.

#include "satlayout/bus/floor_assignment.hpp"

namespace satlayout::test {

// Every admissible combination (at most `limit` of them, else
// std::invalid_argument): the exact optimum by enumeration. Ties go to the
// first in lexicographic order. Throws InfeasibleDesign when none is feasible.
bus::Assignment enumerate_assignments(const bus::AssignmentProblem& problem, long long limit = 5'000'000);

}  // namespace satlayout::test
