#pragma once
// Pictures of the thruster design results: convergence (best and median
// objective per generation), the Pareto front (on-time vs e_min, reference
// marked), study T's Fig. 3 (CPU time vs thruster count; a timing output),
// Fig. 4 (best/median objective vs count) and Fig. 5 (on-time of each
// thruster, reference vs optimised).

#include "satlayout/optimize/thruster_optimizer.hpp"
#include "satlayout/optimize/thruster_study.hpp"
#include "satlayout/report/thruster_design_report.hpp"

#include <string>
#include <vector>

namespace satlayout {

std::string convergence_svg(const optimize::ThrusterOptimization& run);
std::string pareto_front_svg(const optimize::ThrusterOptimization& run, const thruster_design::DesignEvaluation* reference);
std::string study_fitness_svg(const std::vector<optimize::StudyCell>& cells);
std::string study_time_svg(const std::vector<optimize::StudyCell>& cells);
std::string on_time_comparison_svg(const OnTimeComparison& c);

}  // namespace satlayout
