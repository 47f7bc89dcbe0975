#include "satlayout/report/chart_svg.hpp"

#include "satlayout/io/svg_document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace satlayout {
namespace {

constexpr double kWidth = 720, kHeight = 440;
constexpr double kLeft = 80, kRight = 170, kTop = 40, kBottom = 60;

// Ticks at 1, 2 or 5 times a power of ten covering [lo, hi].
std::vector<double> nice_ticks(double lo, double hi) {
  if (!(hi > lo)) {
    hi = lo + (lo == 0 ? 1 : std::abs(lo) * 0.1);
    lo -= (hi - lo);
  }
  const double raw = (hi - lo) / 5;
  const double mag = std::pow(10, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) ticks.push_back(std::abs(t) < 1e-12 * step ? 0 : t);
  return ticks;
}

SvgStyle st(const std::string& stroke, double width, const std::string& fill = "none") {
  SvgStyle s;
  s.stroke = stroke;
  s.stroke_width = width;
  s.fill = fill;
  return s;
}

std::string label(double v) { return fmt::format("{:.4g}", v); }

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
  svg.rect(0, 0, kWidth, kHeight, st("none", 0, "white"));
  svg.text(kWidth / 2, 22, title, 15, "middle");
  svg.text(kLeft + (kWidth - kLeft - kRight) / 2, kHeight - 15, xl, 12, "middle");
  svg.raw(fmt::format(R"svg(<text x="18" y="{}" font-size="12" text-anchor="middle" transform="rotate(-90 18 {})">{}</text>)svg",
                      kTop + (kHeight - kTop - kBottom) / 2, kTop + (kHeight - kTop - kBottom) / 2, svg_escape(yl)));
  svg.rect(kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom, st("black", 1, "none"));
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
  for (double t : nice_ticks(xr.lo, xr.hi)) {
    if (t < xr.lo || t > xr.hi) continue;
    svg.line(X(t), kTop + ph, X(t), kTop + ph + 5);
    svg.text(X(t), kTop + ph + 18, label(t), 11, "middle");
  }
  for (double t : nice_ticks(yr.lo, yr.hi)) {
    if (t < yr.lo || t > yr.hi) continue;
    svg.line(kLeft - 5, Y(t), kLeft, Y(t));
    svg.line(kLeft, Y(t), kLeft + pw, Y(t), st("#dddddd", 0.5));
    svg.text(kLeft - 8, Y(t) + 4, label(t), 11, "end");
  }
  double legend_y = kTop + 10;
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const auto& s = c.series[k];
    svg.begin_group(fmt::format("series-{}", k));
    std::vector<std::pair<double, double>> pts;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) pts.emplace_back(X(s.x[i]), Y(clipped(s.y[i])));
    if (s.line && pts.size() > 1) svg.polyline(pts, st(s.color, 1.5, "none"));
    if (s.markers)
      for (const auto& p : pts) svg.circle(p.first, p.second, s.marker_radius, st(s.color, 1, s.color));
    svg.end_group();
    svg.line(kWidth - kRight + 12, legend_y, kWidth - kRight + 32, legend_y, st(s.color, 2));
    if (s.markers) svg.circle(kWidth - kRight + 22, legend_y, s.marker_radius, st(s.color, 1, s.color));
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
  for (double t : nice_ticks(yr.lo, yr.hi)) {
    if (t < yr.lo || t > yr.hi) continue;
    svg.line(kLeft - 5, Y(t), kLeft, Y(t));
    svg.line(kLeft, Y(t), kLeft + pw, Y(t), st("#dddddd", 0.5));
    svg.text(kLeft - 8, Y(t) + 4, label(t), 11, "end");
  }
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
               st("black", 0.5, c.groups[g].color));
      svg.end_group();
    }
    svg.text(kLeft + slot * (static_cast<double>(i) + 0.5), kTop + ph + 18, c.categories[i], 11, "middle");
  }
  double legend_y = kTop + 10;
  for (const auto& g : c.groups) {
    svg.rect(kWidth - kRight + 12, legend_y - 6, 14, 12, st("black", 0.5, g.color));
    svg.text(kWidth - kRight + 32, legend_y + 4, g.name, 11);
    legend_y += 18;
  }
  return svg.str();
}

}  // namespace satlayout
