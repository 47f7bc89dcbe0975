#include "satlayout/report/attitude_svg.hpp"

#include "satlayout/io/svg_document.hpp"
#include "satlayout/report/chart_axes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace satlayout::attitude {
namespace {

constexpr double kW = 900, kH = 420, kLeft = 80, kRight = 150, kTop = 50, kBottom = 60;
constexpr double kDeg = 180 / std::numbers::pi;
const std::vector<std::string> kColors{"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

struct Series {
  std::string name, color;
  std::vector<double> x, y;
};

// Time axis in s, min or h as the span suggests.
std::pair<double, std::string> time_unit(double span) {
  if (span > 4 * 3600) return {3600, "h"};
  if (span > 600) return {60, "min"};
  return {1, "s"};
}

SvgStyle stroke(const std::string& color, double w, const std::string& dash = "") {
  return chart_style(color, w, "none", dash);
}

// Long series are drawn as the min/max envelope of about 1500 buckets, so peaks survive.
std::vector<std::pair<double, double>> envelope(const Series& s, double x0, double sx, double y0, double sy,
                                                double ymin) {
  std::vector<std::pair<double, double>> pts;
  const std::size_t n = s.x.size();
  const std::size_t buckets = 1500;
  const auto map = [&](std::size_t i) { return std::pair{x0 + (s.x[i]) * sx, y0 - (s.y[i] - ymin) * sy}; };
  if (n <= 2 * buckets) {
    for (std::size_t i = 0; i < n; ++i) pts.push_back(map(i));
    return pts;
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;
    std::size_t imin = lo, imax = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      if (s.y[i] < s.y[imin]) imin = i;
      if (s.y[i] > s.y[imax]) imax = i;
    }
    pts.push_back(map(std::min(imin, imax)));
    pts.push_back(map(std::max(imin, imax)));
  }
  return pts;
}

std::string plot(const std::string& title, const std::string& y_label, double t_span, const std::vector<Series>& series,
                 double band = -1) {
  SvgDocument svg(kW, kH);
  svg.text(kW / 2, 24, title, 16, "middle");
  const auto [tu, tname] = time_unit(t_span);
  double ymin = 0, ymax = 0;
  for (const auto& s : series)
    for (double v : s.y) {
      ymin = std::min(ymin, v);
      ymax = std::max(ymax, v);
    }
  if (band > 0) ymax = std::max(ymax, band);
  if (ymax - ymin <= 0) ymax = ymin + 1;
  ymax += 0.05 * (ymax - ymin);
  const double pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
  const double sx = pw / (t_span > 0 ? t_span : 1), sy = ph / (ymax - ymin);
  const double x0 = kLeft, y0 = kTop + ph;
  svg.rect(kLeft, kTop, pw, ph, stroke("#444", 1));
  const PlotArea area{kLeft, kTop, pw, ph};
  draw_y_ticks(svg, area, ymin, ymax, 6);
  draw_x_ticks(svg, area, 0, (t_span > 0 ? t_span : 1) / tu, 8, true);
  svg.text(kLeft + pw / 2, kH - 18, fmt::format("time [{}]", tname), 12, "middle");
  svg.text(kLeft, kTop - 8, y_label, 12, "start");  // above the axis: SvgDocument has no rotated text
  if (band > 0) {
    const double y = y0 - (band - ymin) * sy;
    svg.line(kLeft, y, kLeft + pw, y, stroke("#888", 1, "5 3"));
    svg.text(kLeft + pw + 6, y + 4, "settling band", 11);
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    svg.polyline(envelope(series[k], x0, sx, y0, sy, ymin), stroke(series[k].color, 1.2));
    svg.line(kLeft + pw + 10, kTop + 12 + 18 * static_cast<double>(k), kLeft + pw + 30,
             kTop + 12 + 18 * static_cast<double>(k), stroke(series[k].color, 2));
    svg.text(kLeft + pw + 36, kTop + 16 + 18 * static_cast<double>(k), series[k].name, 11);
  }
  return svg.str();
}

Series error_series(const std::string& name, const std::string& color, const SimulationResult& r) {
  Series s{name, color, r.time, {}};
  for (double e : r.error) s.y.push_back(e * kDeg);
  return s;
}

}  // namespace

std::string error_svg(const thrusters::ThrusterConfig& config, const SimulationResult& r, const std::string& title) {
  (void)config;
  return plot(title, "error [deg]", r.simulated_time, {error_series("pointing error", kColors[0], r)});
}

std::string rates_svg(const SimulationResult& r, const std::string& title) {
  std::vector<Series> s;
  const char* names[] = {"wx", "wy", "wz"};
  for (int k = 0; k < 3; ++k) {
    Series one{names[k], kColors[static_cast<std::size_t>(k)], r.time, {}};
    for (const auto& x : r.state) one.y.push_back(x[static_cast<std::size_t>(4 + k)] * kDeg);
    s.push_back(std::move(one));
  }
  return plot(title, "body rate [deg/s]", r.simulated_time, s);
}

std::string firing_svg(const thrusters::ThrusterConfig& config, const SimulationResult& r, const std::string& title) {
  const std::size_t n = config.thrusters.size();
  const double row = 22, h = kTop + kBottom + row * static_cast<double>(n);
  SvgDocument svg(kW, h);
  svg.text(kW / 2, 24, title, 16, "middle");
  const double pw = kW - kLeft - kRight;
  const double span = r.simulated_time > 0 ? r.simulated_time : 1;
  const double sx = pw / span;
  const auto [tu, tname] = time_unit(span);
  const double y_end = kTop + row * static_cast<double>(n);
  draw_x_ticks(svg, PlotArea{kLeft, kTop, pw, y_end - kTop}, 0, span / tu, 8, true);
  svg.text(kLeft + pw / 2, h - 18, fmt::format("time [{}]; bar height = on-time share of the interval", tname), 12,
           "middle");
  for (std::size_t i = 0; i < n; ++i) {
    const double y = kTop + row * static_cast<double>(i);
    svg.text(kLeft - 8, y + row * 0.65, config.thrusters[i].name, 11, "end");
    svg.line(kLeft, y + row, kLeft + pw, y + row, stroke("#ccc", 0.5));
    SvgStyle bar;
    bar.stroke = "none";
    bar.fill = kColors[i % kColors.size()];
    for (std::size_t k = 1; k < r.time.size(); ++k) {
      const double on = r.on_time[k * n + i];
      if (on <= 0) continue;
      const double dt = r.time[k] - r.time[k - 1];
      const double frac = std::clamp(on / dt, 0.0, 1.0);
      const double x = kLeft + r.time[k - 1] * sx;
      const double w = std::max(0.6, dt * sx);
      const double bh = std::max(2.0, frac * (row - 4));
      svg.rect(x, y + row - 2 - bh, w, bh, bar);
    }
    svg.text(kLeft + pw + 6, y + row * 0.65,
             fmt::format("{:.4g} s, {} pulses", r.per_thruster[i].on_time, r.per_thruster[i].pulses), 10);
  }
  svg.rect(kLeft, kTop, pw, y_end - kTop, stroke("#444", 1));
  return svg.str();
}

std::string error_comparison_svg(const std::string& name_a, const SimulationResult& a, const std::string& name_b,
                                 const SimulationResult& b, const std::string& title) {
  return plot(title, "error [deg]", std::max(a.simulated_time, b.simulated_time),
              {error_series(name_a, kColors[0], a), error_series(name_b, kColors[1], b)});
}

std::string histogram_svg(const std::vector<double>& values, double p99, const std::string& title,
                          const std::string& x_label) {
  SvgDocument svg(kW, kH);
  svg.text(kW / 2, 24, title, 16, "middle");
  const double pw = kW - kLeft - kRight, ph = kH - kTop - kBottom;
  svg.rect(kLeft, kTop, pw, ph, stroke("#444", 1));
  if (values.empty()) {
    svg.text(kLeft + pw / 2, kTop + ph / 2, "no values", 14, "middle");
    return svg.str();
  }
  double lo = *std::min_element(values.begin(), values.end());
  double hi = *std::max_element(values.begin(), values.end());
  if (hi - lo <= 0) {
    lo -= 0.5 * std::max(std::abs(lo), 1e-12);
    hi += 0.5 * std::max(std::abs(hi), 1e-12);
  }
  const int bins = std::clamp(static_cast<int>(std::sqrt(static_cast<double>(values.size()))), 5, 40);
  std::vector<int> count(static_cast<std::size_t>(bins), 0);
  for (double v : values)
    ++count[static_cast<std::size_t>(std::clamp(static_cast<int>((v - lo) / (hi - lo) * bins), 0, bins - 1))];
  const int cmax = *std::max_element(count.begin(), count.end());
  const double bw = pw / bins;
  SvgStyle bar;
  bar.stroke = "#1f4e79";
  bar.fill = "#9ec5fe";
  for (int b = 0; b < bins; ++b) {
    const double bh = ph * count[static_cast<std::size_t>(b)] / cmax * 0.95;
    svg.rect(kLeft + b * bw, kTop + ph - bh, bw, bh, bar);
  }
  for (int k = 0; k <= 5; ++k) {
    const double v = lo + (hi - lo) * k / 5;
    svg.text(kLeft + pw * k / 5, kTop + ph + 16, fmt::format("{:.4g}", v), 11, "middle");
  }
  svg.text(kLeft - 6, kTop + ph * 0.05 + 4, std::to_string(cmax), 11, "end");
  svg.text(kLeft - 6, kTop + ph + 4, "0", 11, "end");
  svg.text(kLeft + pw / 2, kH - 18, x_label, 12, "middle");
  svg.text(kLeft, kTop - 8, "cases", 12, "start");
  const double xp = kLeft + (p99 - lo) / (hi - lo) * pw;
  svg.line(xp, kTop, xp, kTop + ph, stroke("#d62728", 1.5, "5 3"));
  svg.text(xp + 4, kTop + 14, fmt::format("p99 = {:.4g}", p99), 11, "start", "#d62728");
  svg.text(kLeft + pw + 6, kTop + 16, fmt::format("{} cases", values.size()), 11);
  return svg.str();
}

}  // namespace satlayout::attitude
