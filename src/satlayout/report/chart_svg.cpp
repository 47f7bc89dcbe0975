#include "satlayout/report/chart_svg.hpp"

#include "satlayout/io/svg_document.hpp"
#include "satlayout/report/chart_axes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace satlayout {
namespace {

constexpr double kWidth = 720, kHeight = 440;
constexpr double kLeft = 80, kRight = 170, kTop = 40, kBottom = 60;

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void pad() {
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (hi == lo) {
      const double d = lo == 0 ? 1 : 0.05 * std::abs(lo);
      lo -= d;
      hi += d;
    } else {
      const double d = 0.05 * (hi - lo);
      lo -= d;
      hi += d;
    }
  }
};

void frame(SvgDocument& svg, const std::string& title, const std::string& xl, const std::string& yl) {
  svg.rect(0, 0, kWidth, kHeight, chart_style("none", 0, "white"));
  svg.text(kWidth / 2, 22, title, 15, "middle");
  svg.text(kLeft + (kWidth - kLeft - kRight) / 2, kHeight - 15, xl, 12, "middle");
  svg.raw(fmt::format(R"svg(<text x="18" y="{}" font-size="12" text-anchor="middle" transform="rotate(-90 18 {})">{}</text>)svg",
                      kTop + (kHeight - kTop - kBottom) / 2, kTop + (kHeight - kTop - kBottom) / 2, svg_escape(yl)));
  svg.rect(kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom, chart_style("black", 1, "none"));
}

}  // namespace

std::string line_chart_svg(const LineChart& c) {
  Range xr, yr;
  const bool clip = std::isfinite(c.y_clip_max);
  auto clipped = [&](double v) { return clip ? std::min(v, c.y_clip_max) : v; };
  for (const auto& s : c.series) {
    for (double v : s.x) xr.add(v);
    for (double v : s.y) yr.add(clipped(v));
  }
  xr.pad();
  yr.pad();
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  auto X = [&](double v) { return kLeft + (v - xr.lo) / (xr.hi - xr.lo) * pw; };
  auto Y = [&](double v) { return kTop + ph - (v - yr.lo) / (yr.hi - yr.lo) * ph; };
  SvgDocument svg(kWidth, kHeight);
  frame(svg, c.title, c.x_label, c.y_label);
  const PlotArea area{kLeft, kTop, pw, ph};
  draw_x_ticks(svg, area, xr.lo, xr.hi);
  draw_y_ticks(svg, area, yr.lo, yr.hi);
  double legend_y = kTop + 10;
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const auto& s = c.series[k];
    svg.begin_group(fmt::format("series-{}", k));
    std::vector<std::pair<double, double>> pts;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) pts.emplace_back(X(s.x[i]), Y(clipped(s.y[i])));
    if (s.line && pts.size() > 1) svg.polyline(pts, chart_style(s.color, 1.5, "none"));
    if (s.markers)
      for (const auto& p : pts) svg.circle(p.first, p.second, s.marker_radius, chart_style(s.color, 1, s.color));
    svg.end_group();
    svg.line(kWidth - kRight + 12, legend_y, kWidth - kRight + 32, legend_y, chart_style(s.color, 2));
    if (s.markers) svg.circle(kWidth - kRight + 22, legend_y, s.marker_radius, chart_style(s.color, 1, s.color));
    svg.text(kWidth - kRight + 38, legend_y + 4, s.name, 11);
    legend_y += 18;
  }
  return svg.str();
}

std::string bar_chart_svg(const BarChart& c) {
  Range yr;
  yr.add(0);
  for (const auto& g : c.groups)
    for (double v : g.values) yr.add(v);
  yr.hi += 0.05 * (yr.hi - yr.lo);
  if (!(yr.hi > yr.lo)) yr.hi = yr.lo + 1;
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  auto Y = [&](double v) { return kTop + ph - (v - yr.lo) / (yr.hi - yr.lo) * ph; };
  SvgDocument svg(kWidth, kHeight);
  frame(svg, c.title, "", c.y_label);
  draw_y_ticks(svg, PlotArea{kLeft, kTop, pw, ph}, yr.lo, yr.hi);
  const std::size_t n = c.categories.size();
  const double slot = n ? pw / static_cast<double>(n) : pw;
  const double gw = c.groups.empty() ? slot : 0.8 * slot / static_cast<double>(c.groups.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double x0 = kLeft + slot * static_cast<double>(i) + 0.1 * slot;
    for (std::size_t g = 0; g < c.groups.size(); ++g) {
      if (i >= c.groups[g].values.size()) continue;
      const double v = c.groups[g].values[i];
      svg.begin_group(fmt::format("bar-{}-{}", g, i));
      svg.rect(x0 + gw * static_cast<double>(g), Y(std::max(v, 0.0)), gw, std::abs(Y(v) - Y(0)),
               chart_style("black", 0.5, c.groups[g].color));
      svg.end_group();
    }
    svg.text(kLeft + slot * (static_cast<double>(i) + 0.5), kTop + ph + 18, c.categories[i], 11, "middle");
  }
  double legend_y = kTop + 10;
  for (const auto& g : c.groups) {
    svg.rect(kWidth - kRight + 12, legend_y - 6, 14, 12, chart_style("black", 0.5, g.color));
    svg.text(kWidth - kRight + 32, legend_y + 4, g.name, 11);
    legend_y += 18;
  }
  return svg.str();
}

}  // namespace satlayout
