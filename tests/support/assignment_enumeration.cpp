#include "support/assignment_enumeration.hpp"

#include "satlayout/bus/bus_spec.hpp"

#include <limits>
#include <stdexcept>
#include <vector>

namespace satlayout::test {

bus::Assignment enumerate_assignments(const bus::AssignmentProblem& p, long long limit) {
  bus::validate(p);
  const std::size_t n = p.units.size(), nf = p.floors.size();
  long long count = 1;
  std::vector<std::vector<int>> choices(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < nf; ++j)
      if (p.admissible(i, j)) choices[i].push_back(static_cast<int>(j));
    if (choices[i].empty()) throw bus::InfeasibleDesign("unit '" + p.units[i].name + "' fits no floor");
    count *= static_cast<long long>(choices[i].size());
    if (count > limit) throw std::invalid_argument("enumeration: too many combinations");
  }
  bus::Assignment best;
  best.method = "enumeration";
  best.objective = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> k(n, 0);
  std::vector<int> f(n);
  for (long long c = 0; c < count; ++c) {
    for (std::size_t i = 0; i < n; ++i) f[i] = choices[i][k[i]];
    if (p.feasible(f)) {
      const double v = p.objective(f);
      if (v < best.objective) {
        best.objective = v;
        best.floor_of = f;
      }
    }
    for (std::size_t i = n; i-- > 0;) {  // odometer, last unit fastest
      if (++k[i] < choices[i].size()) break;
      k[i] = 0;
    }
  }
  if (best.floor_of.empty()) throw bus::InfeasibleDesign("no floor assignment meets the admission rule");
  best.bound = best.objective;
  best.proven_optimal = true;
  best.nodes = count;
  return best;
}

}  // namespace satlayout::test
