#pragma once
// Pictures of a closed-loop simulation: pointing error, body rates, the
// firing timeline, two runs' errors overlaid, and Monte Carlo histograms.
// They draw the results, never recompute them.

#include "satlayout/attitude/monte_carlo.hpp"
#include "satlayout/attitude/simulation.hpp"

#include <string>
#include <vector>

namespace satlayout::attitude {

std::string error_svg(const thrusters::ThrusterConfig& config, const SimulationResult& r, const std::string& title);
std::string rates_svg(const SimulationResult& r, const std::string& title);
std::string firing_svg(const thrusters::ThrusterConfig& config, const SimulationResult& r, const std::string& title);
// Both runs' pointing error on one plot (same manoeuvre, two configurations).
std::string error_comparison_svg(const std::string& name_a, const SimulationResult& a, const std::string& name_b,
                                 const SimulationResult& b, const std::string& title);
// Histogram of values (x label names the unit) with the 99th percentile marked.
std::string histogram_svg(const std::vector<double>& values, double p99, const std::string& title,
                          const std::string& x_label);

}  // namespace satlayout::attitude
