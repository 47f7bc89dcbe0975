#include "satlayout/report/thruster_design_svg.hpp"

#include "satlayout/report/chart_svg.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <map>

namespace satlayout {
namespace {

const std::array<const char*, 6> kColors{"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};

// One series per algorithm over the counts of the study.
LineChart per_algorithm(const std::vector<optimize::StudyCell>& cells, const std::string& title,
                        const std::string& y_label, double (*value)(const optimize::StudyCell&), const std::string& suffix) {
  LineChart chart{title, "number of thrusters", y_label, {}};
  std::map<std::string, std::size_t> index;
  for (const auto& c : cells) {
    if (!index.count(c.algorithm)) {
      index[c.algorithm] = chart.series.size();
      ChartSeries s;
      s.name = c.algorithm + suffix;
      s.color = kColors[chart.series.size() % kColors.size()];
      s.markers = true;
      chart.series.push_back(s);
    }
    auto& s = chart.series[index[c.algorithm]];
    s.x.push_back(c.count);
    s.y.push_back(value(c));
  }
  return chart;
}

}  // namespace

std::string convergence_svg(const optimize::ThrusterOptimization& run) {
  ChartSeries best{"best so far", {}, {}, kColors[0], true, false, 3};
  ChartSeries median{"median of population", {}, {}, kColors[1], true, false, 3};
  for (const auto& r : run.history) {
    best.x.push_back(r.generation);
    best.y.push_back(r.best);
    median.x.push_back(r.generation);
    median.y.push_back(r.median);
  }
  LineChart chart{fmt::format("Convergence: {} (seed {}, population {})", run.algorithm, run.seed, run.population),
                  "generation", "objective (median clipped at the top)", {median, best}};
  if (run.polished && !run.history.empty() && !run.best.objectives.empty())
    chart.series.push_back({"after the polish", {static_cast<double>(run.history.back().generation)},
                            {run.best.objectives.front()}, kColors[2], false, true, 5});
  if (!best.y.empty()) {
    // Show the best curve's range with room above; early medians are often far higher.
    const double top = best.y.front();
    const double bottom = std::min(best.y.back(), run.best.objectives.empty() ? best.y.back() : run.best.objectives.front());
    chart.y_clip_max = top + (top - bottom) + 0.1 * std::abs(top) + 1e-12;
  }
  return line_chart_svg(chart);
}

std::string pareto_front_svg(const optimize::ThrusterOptimization& run, const thruster_design::DesignEvaluation* reference) {
  ChartSeries front{"non-dominated designs", {}, {}, kColors[0], true, true, 3};
  for (const auto& p : run.front) {
    front.x.push_back(p.total_on_time);
    front.y.push_back(p.e_min);
  }
  LineChart chart{"Pareto front: total on-time vs e_min", "total on-time over the demands [s]", "worst e_min [rad]", {front}};
  if (reference) chart.series.push_back({"reference configuration", {reference->total_on_time}, {reference->e_min}, kColors[1], false, true, 6});
  return line_chart_svg(chart);
}

std::string study_fitness_svg(const std::vector<optimize::StudyCell>& cells) {
  auto chart = per_algorithm(cells, "Study T Fig. 4: objective against thruster count", "best objective of the runs",
                             [](const optimize::StudyCell& c) { return c.best; }, " best");
  auto med = per_algorithm(cells, "", "", [](const optimize::StudyCell& c) { return c.median; }, " median");
  for (auto& s : med.series) {
    s.markers = false;
    s.color = s.color == kColors[0] ? "#7fb2d9" : "#eb9394";
    chart.series.push_back(s);
  }
  return line_chart_svg(chart);
}

std::string study_time_svg(const std::vector<optimize::StudyCell>& cells) {
  return line_chart_svg(per_algorithm(cells, "Study T Fig. 3: CPU time against thruster count (timing output)",
                                      "median CPU time of one run [s]",
                                      [](const optimize::StudyCell& c) { return c.cpu_seconds_median; }, ""));
}

std::string on_time_comparison_svg(const OnTimeComparison& c) {
  BarChart chart{"Study T Fig. 5: fired on-time of each thruster over the demands", "fired on-time [s]", {}, {}};
  std::size_t n = 0;
  for (const auto& names : c.thrusters) n = std::max(n, names.size());
  for (std::size_t i = 0; i < n; ++i) chart.categories.push_back(fmt::format("#{}", i + 1));
  for (std::size_t k = 0; k < c.labels.size(); ++k) {
    const auto& nominal = c.evaluations[k].per_com.front();
    chart.groups.push_back({fmt::format("{} ({:.3f} s)", c.labels[k], nominal.total_on_time), nominal.on_time,
                            kColors[k % kColors.size()]});
  }
  return bar_chart_svg(chart);
}

}  // namespace satlayout
