#pragma once
// The family's results: one row of `layout_family run --csv` an instance,
// and the table per (shape, N, fill) that `layout_family run` prints and
// `layout_family gap` prints again from CSV files, so a run can be judged
// against several references (10x budgets of different optimizer seeds)
// without being run again.

#include "family/layout_family.hpp"

#include <map>
#include <string>
#include <vector>

namespace satlayout::layout_family {

struct FamilyOutcome {
  std::string name;
  FamilyShape shape = FamilyShape::circ;
  int n = 0;
  double fill = 0;
  bool feasible = false;
  double objective = 0, known_objective = 0;  // [the objective's unit]
  double wall = 0, cpu = 0;                   // [s]
  std::string stop, most_violated;
  double resolution = 0;  // [kg*m^2] the instance's inertia resolution (2 m L tol); 0: not known
};

std::string family_csv_header();  // with its newline
std::string family_csv_row(const FamilyOutcome& o);

// Reads a `layout_family run --csv` file (the `resolution` column may be
// missing: files of earlier versions). Throws std::runtime_error naming the
// file and line on a row it cannot read.
std::vector<FamilyOutcome> read_family_csv(const std::string& path);

// objective / best - 1, both raised to the resolution first: a products
// objective's zero optimum is reached at round-off, 1e-15 or 1e-12 kg*m^2
// alike. 0 when both are 0.
double relative_objective(double objective, double best, double resolution);

// Per instance name, the lowest feasible objective of any of the files.
std::map<std::string, double> best_feasible(const std::vector<std::vector<FamilyOutcome>>& references);

// The markdown table, a row per (shape, N, fill) in the order they first
// appear: solved, success, median rel. objective, within 1 % (solved
// instances with rel <= 1 %), median CPU and wall. rel is against the lowest
// of the run's objective, the known packing's and best_known's.
std::string family_table(const std::vector<FamilyOutcome>& outcomes, const std::map<std::string, double>& best_known);

// A setting against a base, instance by instance: runs[k] against
// bases[k] by name (so several optimizer seeds pool, each file a seed),
// pairs feasible in both: a row per (shape, N, fill) with the pairs, the median of
// (f - f_base) / f_base (both raised to the resolution first, as
// relative_objective does), how many are better / worse by more than
// 0.5 %, and the median CPU and wall of base and run. Instances in one file
// only, or infeasible in either, are left out (and counted).
// Throws std::invalid_argument unless there are as many runs as bases.
std::string paired_table(const std::vector<std::vector<FamilyOutcome>>& runs,
                         const std::vector<std::vector<FamilyOutcome>>& bases);

}  // namespace satlayout::layout_family
