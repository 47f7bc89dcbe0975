#pragma once
// The axes of the report charts (chart_svg, attitude_svg): round ticks at
// 1, 2 or 5 times a power of ten, each with a tick mark and a label, and grid
// lines across the plot. One look for every chart the tool draws.

#include "satlayout/io/svg_document.hpp"

#include <string>
#include <vector>

namespace satlayout {

// The plot rectangle in SVG coordinates (y down).
struct PlotArea {
  double left = 0, top = 0, width = 1, height = 1;
};

// About `count` round ticks covering [lo, hi] (an empty or reversed range is
// widened first); a tick within round-off of zero is zero.
std::vector<double> nice_ticks(double lo, double hi, int count = 5);

// Ticks of [lo, hi] mapped linearly onto the bottom edge (x) or the left
// edge (y, growing upwards) of the area. The y axis always draws grid
// lines; the x axis when `grid` is set.
void draw_x_ticks(SvgDocument& svg, const PlotArea& area, double lo, double hi, int count = 5, bool grid = false);
void draw_y_ticks(SvgDocument& svg, const PlotArea& area, double lo, double hi, int count = 5);

// A stroke (and fill) of the charts.
SvgStyle chart_style(const std::string& stroke, double width, const std::string& fill = "none",
                     const std::string& dash = "");

}  // namespace satlayout
