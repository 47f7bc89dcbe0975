#pragma once
// Plain line/scatter and grouped bar charts (SVG) for the optimisation
// reports: linear axes with rounded ticks, a legend, a title. Draws the
// numbers it is given; computes nothing else.

#include <limits>
#include <string>
#include <vector>

namespace satlayout {

struct ChartSeries {
  std::string name;
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  bool line = true;     //!< join the points
  bool markers = false; //!< draw a dot at each point
  double marker_radius = 3;
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<ChartSeries> series;
  // Values above this are drawn at the top edge (NaN: no clipping), so that
  // a few huge early values do not flatten the rest.
  double y_clip_max = std::numeric_limits<double>::quiet_NaN();
};

struct BarGroup {
  std::string name;              //!< legend entry
  std::vector<double> values;    //!< one per category
  std::string color = "#1f77b4";
};

struct BarChart {
  std::string title, y_label;
  std::vector<std::string> categories;
  std::vector<BarGroup> groups;
};

std::string line_chart_svg(const LineChart& chart);
std::string bar_chart_svg(const BarChart& chart);

}  // namespace satlayout
