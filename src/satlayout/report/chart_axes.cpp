#include "satlayout/report/chart_axes.hpp"

#include <fmt/format.h>

#include <cmath>

namespace satlayout {
namespace {

std::string label(double v) { return fmt::format("{:.4g}", v); }

const SvgStyle& grid_style() {
  static const SvgStyle s = chart_style("#dddddd", 0.5);
  return s;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo)) {
    hi = lo + (lo == 0 ? 1 : std::abs(lo) * 0.1);
    lo -= (hi - lo);
  }
  const double raw = (hi - lo) / count;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> ticks;
  // The cap ends the loop when step is below the resolution of t (a range far from 0).
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step && ticks.size() < 100; t += step) ticks.push_back(std::abs(t) < 1e-12 * step ? 0 : t);
  return ticks;
}

void draw_x_ticks(SvgDocument& svg, const PlotArea& a, double lo, double hi, int count, bool grid) {
  const double bottom = a.top + a.height;
  for (double t : nice_ticks(lo, hi, count)) {
    if (t < lo || t > hi) continue;
    const double x = a.left + (t - lo) / (hi - lo) * a.width;
    if (grid) svg.line(x, a.top, x, bottom, grid_style());
    svg.line(x, bottom, x, bottom + 5);
    svg.text(x, bottom + 18, label(t), 11, "middle");
  }
}

void draw_y_ticks(SvgDocument& svg, const PlotArea& a, double lo, double hi, int count) {
  for (double t : nice_ticks(lo, hi, count)) {
    if (t < lo || t > hi) continue;
    const double y = a.top + a.height - (t - lo) / (hi - lo) * a.height;
    svg.line(a.left - 5, y, a.left, y);
    svg.line(a.left, y, a.left + a.width, y, grid_style());
    svg.text(a.left - 8, y + 4, label(t), 11, "end");
  }
}

SvgStyle chart_style(const std::string& stroke, double width, const std::string& fill, const std::string& dash) {
  SvgStyle s;
  s.stroke = stroke;
  s.stroke_width = width;
  s.fill = fill;
  s.dash = dash;
  return s;
}

}  // namespace satlayout
