#pragma once
// Primary layout (SPEC §3.2, study L eq. 2-7): the floor of each floor unit.
// Objective |z_m - z_e| (system CoM height against its expected value) with
// z_i = face_z_j + h_i / 2 (eq. 5), subject to the admission rule
// S_j = Σ s_i <= γ_j S_floor,j (eq. 3, 6, 7), pins, and a unit fitting the
// clear height of its floor. The total mass does not depend on the
// assignment, so z_m is linear in the binary x_ij and the problem is a small
// MILP (optimize/bus_assignment_milp); the tests' brute-force reference is
// tests/support/assignment_enumeration.

#include <cstddef>
#include <string>
#include <vector>

namespace satlayout::bus {

struct AssignmentUnit {
  std::string name;
  double mass = 0;    //!< [kg]
  double area = 0;    //!< [m^2] footprint s_i
  double height = 0;  //!< [m] h_i
  int pinned = -1;    // 0-based floor, -1: free
};

struct AssignmentFloor {
  double face_z = 0;        //!< [m] H_j + D_t
  double clear_height = 0;  //!< [m]
  double area = 0;          //!< [m^2] S_floor
  double gamma = 0;         // admission factor of this floor
};

struct AssignmentProblem {
  std::vector<AssignmentUnit> units;
  std::vector<AssignmentFloor> floors;
  double other_mass = 0;      //!< [kg] everything not assigned (launch condition)
  double other_moment_z = 0;  //!< [kg*m] Σ m z of it
  double expected_com_z = 0;  //!< [m] z_e

  double total_mass() const;
  double unit_z(std::size_t unit, std::size_t floor) const;  //!< [m] eq. 5
  // Height fits and pin respected (admission is a joint condition).
  bool admissible(std::size_t unit, std::size_t floor) const;
  double com_z(const std::vector<int>& floor_of) const;                 //!< [m]
  double objective(const std::vector<int>& floor_of) const;             //!< [m] |z_m - z_e|
  std::vector<double> used_area(const std::vector<int>& floor_of) const;  //!< [m^2] S_j
  bool feasible(const std::vector<int>& floor_of) const;
};

struct Assignment {
  std::vector<int> floor_of;  // 0-based floor of each unit
  double objective = 0;       //!< [m]
  double bound = 0;           //!< [m] best bound the solver proved (= objective when proven)
  bool proven_optimal = false;
  std::string method;         // "milp (CBC)", "pso (pagmo)", "enumeration"
  long long nodes = 0;        // branch-and-bound nodes / fitness evaluations
};

// Throws std::invalid_argument on a malformed problem (bug, not user input).
void validate(const AssignmentProblem& problem);

}  // namespace satlayout::bus
