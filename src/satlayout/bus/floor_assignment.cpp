#include "satlayout/bus/floor_assignment.hpp"

#include "satlayout/bus/bus_spec.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace satlayout::bus {

double AssignmentProblem::total_mass() const {
  double m = other_mass;
  for (const auto& u : units) m += u.mass;
  return m;
}

double AssignmentProblem::unit_z(std::size_t unit, std::size_t floor) const {
  return floors[floor].face_z + 0.5 * units[unit].height;
}

bool AssignmentProblem::admissible(std::size_t unit, std::size_t floor) const {
  const auto& u = units[unit];
  if (u.pinned >= 0 && static_cast<std::size_t>(u.pinned) != floor) return false;
  return u.height <= floors[floor].clear_height;
}

double AssignmentProblem::com_z(const std::vector<int>& floor_of) const {
  double moment = other_moment_z;
  for (std::size_t i = 0; i < units.size(); ++i)
    moment += units[i].mass * unit_z(i, static_cast<std::size_t>(floor_of[i]));
  return moment / total_mass();
}

double AssignmentProblem::objective(const std::vector<int>& floor_of) const {
  return std::abs(com_z(floor_of) - expected_com_z);
}

std::vector<double> AssignmentProblem::used_area(const std::vector<int>& floor_of) const {
  std::vector<double> s(floors.size(), 0.0);
  for (std::size_t i = 0; i < units.size(); ++i) s[static_cast<std::size_t>(floor_of[i])] += units[i].area;
  return s;
}

bool AssignmentProblem::feasible(const std::vector<int>& floor_of) const {
  if (floor_of.size() != units.size()) return false;
  for (std::size_t i = 0; i < units.size(); ++i) {
    if (floor_of[i] < 0 || static_cast<std::size_t>(floor_of[i]) >= floors.size()) return false;
    if (!admissible(i, static_cast<std::size_t>(floor_of[i]))) return false;
  }
  const auto s = used_area(floor_of);
  for (std::size_t j = 0; j < floors.size(); ++j)
    if (s[j] > floors[j].gamma * floors[j].area * (1 + 1e-12)) return false;
  return true;
}

void validate(const AssignmentProblem& p) {
  if (p.floors.empty()) throw std::invalid_argument("assignment: no floors");
  if (!(p.total_mass() > 0)) throw std::invalid_argument("assignment: no mass");
  for (const auto& f : p.floors)
    if (!(f.area > 0 && f.gamma > 0 && f.clear_height > 0))
      throw std::invalid_argument("assignment: floor area, gamma and clear height must be positive");
  for (const auto& u : p.units)
    if (!(u.mass >= 0 && u.area > 0 && u.height > 0) || u.pinned >= static_cast<int>(p.floors.size()))
      throw std::invalid_argument("assignment: unit '" + u.name + "' is malformed");
}

}  // namespace satlayout::bus
