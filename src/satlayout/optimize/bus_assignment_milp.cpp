#include "satlayout/optimize/bus_assignment.hpp"

#include "satlayout/bus/bus_spec.hpp"

#include <coin/Cbc_C_Interface.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

namespace satlayout::bus {

Assignment solve_assignment_milp(const AssignmentProblem& p) {
  validate(p);
  const std::size_t n = p.units.size(), nf = p.floors.size();
  const double M = p.total_mass();
  // Columns: x_ij for admissible (i, j), then t. Rows: n assignment rows,
  // nf admission rows, the two CoM rows.
  struct Column {
    std::size_t unit, floor;
  };
  std::vector<Column> cols;
  for (std::size_t i = 0; i < n; ++i) {
    bool any = false;
    for (std::size_t j = 0; j < nf; ++j)
      if (p.admissible(i, j)) {
        cols.push_back({i, j});
        any = true;
      }
    if (!any) throw InfeasibleDesign("unit '" + p.units[i].name + "' fits no floor (pin or clear height)");
  }
  const int nrows = static_cast<int>(n + nf + 2);
  const int row_com_plus = static_cast<int>(n + nf), row_com_minus = row_com_plus + 1;
  std::vector<CoinBigIndex> start;
  std::vector<int> index;
  std::vector<double> value, collb, colub, obj;
  for (const auto& c : cols) {
    start.push_back(static_cast<CoinBigIndex>(index.size()));
    const double zc = p.units[c.unit].mass * p.unit_z(c.unit, c.floor) / M;
    index.insert(index.end(), {static_cast<int>(c.unit), static_cast<int>(n + c.floor), row_com_plus, row_com_minus});
    value.insert(value.end(), {1.0, p.units[c.unit].area, zc, -zc});
    collb.push_back(0);
    colub.push_back(1);
    obj.push_back(0);
  }
  start.push_back(static_cast<CoinBigIndex>(index.size()));  // t
  index.insert(index.end(), {row_com_plus, row_com_minus});
  value.insert(value.end(), {-1.0, -1.0});
  collb.push_back(0);
  colub.push_back(1e30);
  obj.push_back(1);
  start.push_back(static_cast<CoinBigIndex>(index.size()));

  const double rhs = p.expected_com_z - p.other_moment_z / M;
  std::vector<double> rowlb(static_cast<std::size_t>(nrows), -1e30), rowub(static_cast<std::size_t>(nrows));
  for (std::size_t i = 0; i < n; ++i) rowlb[i] = rowub[i] = 1;
  for (std::size_t j = 0; j < nf; ++j) rowub[n + j] = p.floors[j].gamma * p.floors[j].area;
  rowub[static_cast<std::size_t>(row_com_plus)] = rhs;
  rowub[static_cast<std::size_t>(row_com_minus)] = -rhs;

  std::unique_ptr<Cbc_Model, void (*)(Cbc_Model*)> model(Cbc_newModel(), Cbc_deleteModel);
  const int ncols = static_cast<int>(cols.size() + 1);
  Cbc_loadProblem(model.get(), ncols, nrows, start.data(), index.data(), value.data(), collb.data(), colub.data(),
                  obj.data(), rowlb.data(), rowub.data());
  for (int k = 0; k + 1 < ncols; ++k) Cbc_setInteger(model.get(), k);
  Cbc_setLogLevel(model.get(), 0);
  Cbc_setAllowableGap(model.get(), 0);
  Cbc_setAllowableFractionGap(model.get(), 0);
  Cbc_solve(model.get());
  if (Cbc_isProvenInfeasible(model.get()))
    throw InfeasibleDesign("no floor assignment meets the admission rule S_j <= gamma S_floor (CBC: infeasible)");
  if (!Cbc_isProvenOptimal(model.get())) throw std::runtime_error("CBC stopped without a proven optimum");
  const double* x = Cbc_getColSolution(model.get());
  Assignment a;
  a.method = "milp (CBC)";
  a.floor_of.assign(n, -1);
  for (std::size_t k = 0; k < cols.size(); ++k)
    if (x[k] > 0.5) a.floor_of[cols[k].unit] = static_cast<int>(cols[k].floor);
  if (!p.feasible(a.floor_of)) throw std::runtime_error("CBC's solution breaks the assignment constraints");
  a.objective = p.objective(a.floor_of);  // recomputed exactly, not CBC's t
  a.bound = Cbc_getBestPossibleObjValue(model.get());
  a.proven_optimal = true;
  a.nodes = Cbc_getNodeCount(model.get());
  return a;
}

}  // namespace satlayout::bus
