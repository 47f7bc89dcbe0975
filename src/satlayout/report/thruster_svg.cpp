#include "satlayout/report/thruster_svg.hpp"

#include "satlayout/io/svg_document.hpp"
#include "satlayout/thrusters/thruster_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <tuple>
#include <vector>

// Layout (third-angle orthographic, as on a drawing): the top view above the
// front view shares the X axis, the side view right of the front view shares
// the Z axis; the legend and a thruster table fill the fourth quadrant (or a
// column on the right when that quadrant is too small). All views use one
// scale [px/m], chosen so that the whole sheet fits about 1300 x 1050 px.
// Everything is drawn "x-ray": thrusters behind the body get hollow markers.

namespace satlayout {
namespace {

using thrusters::ThrusterConfig;
using P2 = std::pair<double, double>;

constexpr double kSheetWidth = 1300, kSheetHeight = 1050;  // [px] budget
constexpr double kMargin = 40, kTitleBand = 78, kGap = 72, kLegendWidth = 390;
constexpr double kMaxScale = 220;                          // [px/m] for a tiny body

const std::string kBodyFill = "#e9ecef", kBodyStroke = "#343a40";
const std::string kPlumeFill = "#f4a261", kPlumeStroke = "#e76f51";
const std::string kArrowColor = "#b00020";
const std::string kArrayFill = "#9ec5fe", kArrayStroke = "#1c64c8";
const std::string kThrusterColor = "#111111";

// One orthographic view: horizontal and vertical body axes, and the body
// axis that points toward the viewer (sign * e_depth).
struct View {
  std::string id, title;
  int h, v, depth;
  double depth_sign;
  double x0 = 0, y0 = 0;  // [px] top-left of the view's drawing area
  double h_min = 0, v_max = 0;
  double scale = 1;  // [px/m]
  P2 map(const Eigen::Vector3d& p) const { return {x0 + (p[h] - h_min) * scale, y0 + (v_max - p[v]) * scale}; }
};

SvgStyle style(const std::string& stroke, double width, const std::string& fill = "none", double opacity = 1.0,
               const std::string& dash = "") {
  SvgStyle s;
  s.stroke = stroke;
  s.stroke_width = width;
  s.fill = fill;
  s.opacity = opacity;
  s.dash = dash;
  return s;
}

const char* axis_name(int axis) { return axis == 0 ? "X" : axis == 1 ? "Y" : "Z"; }

void bold_text(SvgDocument& svg, double x, double y, const std::string& t, double size,
               const std::string& anchor = "start") {
  svg.raw(fmt::format(
      R"(<text x="{:.2f}" y="{:.2f}" font-family="sans-serif" font-size="{:.3g}" font-weight="bold" text-anchor="{}">{}</text>)", x,
      y, size, anchor, svg_escape(t)));
}

// Andrew's monotone chain; collinear input gives its two end points.
std::vector<P2> convex_hull(std::vector<P2> pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  auto cross = [](const P2& o, const P2& a, const P2& b) {
    return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
  };
  std::vector<P2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

// Points of the exhaust cone: apex, then its base circle (axis w, axial length L).
std::vector<Eigen::Vector3d> cone_points(const Eigen::Vector3d& apex, const Eigen::Vector3d& w, double length,
                                         double half_angle) {
  if (w.squaredNorm() == 0) return {apex};  // no direction: nothing to draw
  const Eigen::Vector3d e1 = w.unitOrthogonal(), e2 = w.cross(e1);
  const double radius = length * std::tan(std::clamp(half_angle, 0.0, 80.0 * std::numbers::pi / 180));
  std::vector<Eigen::Vector3d> pts{apex};
  for (int k = 0; k < 72; ++k) {
    const double phi = 2 * std::numbers::pi * k / 72;
    pts.push_back(apex + length * w + radius * (std::cos(phi) * e1 + std::sin(phi) * e2));
  }
  return pts;
}

// A label with a white halo, legible over plumes and panels.
void halo_text(SvgDocument& svg, double x, double y, const std::string& t, double size, const std::string& anchor,
               const std::string& color) {
  svg.raw(fmt::format(
      R"(<text x="{:.2f}" y="{:.2f}" font-family="sans-serif" font-size="{:.3g}" text-anchor="{}" fill="{}" stroke="white" stroke-width="3" stroke-linejoin="round" paint-order="stroke">{}</text>)",
      x, y, size, anchor, color, svg_escape(t)));
}

// Round length for a scale bar: 1, 2 or 5 times a power of ten, <= max_m.
double nice_length(double max_m) {
  const double p = std::pow(10.0, std::floor(std::log10(max_m)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= max_m) return m * p;
  return p;
}

// The centre-of-mass symbol: a circle with two opposite quadrants filled.
void com_symbol(SvgDocument& svg, double x, double y, double r) {
  svg.circle(x, y, r, style("black", 1.2, "white"));
  for (double start : {0.0, std::numbers::pi}) {
    std::vector<P2> q{{x, y}};
    for (int k = 0; k <= 8; ++k) {
      const double a = start + 0.5 * std::numbers::pi * k / 8;
      q.emplace_back(x + r * std::cos(a), y - r * std::sin(a));
    }
    svg.polygon(q, style("none", 0, "black"));
  }
}

// Direction along the view axis: a dot (toward the viewer) or a cross (away).
void view_axis_symbol(SvgDocument& svg, double x, double y, double r, bool toward, const std::string& color,
                      bool dashed = false) {
  svg.circle(x, y, r, style(color, 1.4, "white", 1.0, dashed ? "2 1.5" : ""));
  if (toward) {
    svg.circle(x, y, 0.3 * r, style(color, 1, color));
  } else {
    const double c = 0.7 * r;
    svg.line(x - c, y - c, x + c, y + c, style(color, 1.4));
    svg.line(x - c, y + c, x + c, y - c, style(color, 1.4));
  }
}

std::string vec_text(const Eigen::Vector3d& v, int digits) {
  return fmt::format("({:.{}f}, {:.{}f}, {:.{}f})", v.x(), digits, v.y(), digits, v.z(), digits);
}

// What every step of the drawing needs: the configuration, its analysis
// and the lengths derived from the body's size.
struct Drawing {
  const ThrusterConfig& config;
  const thrusters::ComAnalysis& analysis;
  double size_max = 0;
  double arrow_len = 0;  // [m] drawn length of d_i
  double plume_len = 0;  // [m] drawn axial length of the exhaust cone
  // [m] extent of everything drawn, padded
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero(), range = Eigen::Vector3d::Zero();
};

constexpr double kDotRadius = 4.2, kArrowHead = 9;

Drawing make_drawing(const ThrusterConfig& config, const thrusters::ComAnalysis& analysis) {
  Drawing d{config, analysis};
  d.size_max = config.body_size.maxCoeff();
  d.arrow_len = 0.3 * d.size_max;
  d.plume_len = 0.4 * d.size_max;
  // Everything to be drawn, in 3-D, for the extents.
  std::vector<Eigen::Vector3d> extent_pts;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d s((c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5, (c & 4) ? 0.5 : -0.5);
    extent_pts.push_back(config.body_center_B + config.body_size.cwiseProduct(s));
  }
  for (const auto& a : config.appendages)
    for (double su : {-1.0, 1.0})
      for (double sv : {-1.0, 1.0}) extent_pts.push_back(a.center_B + su * a.half_edge_u_B + sv * a.half_edge_v_B);
  for (const auto& t : config.thrusters) {
    const Eigen::Vector3d dir = t.direction_B.normalized();
    extent_pts.push_back(t.position_B + d.arrow_len * dir);
    for (const auto& p : cone_points(t.position_B, -dir, d.plume_len, config.plume_half_angle)) extent_pts.push_back(p);
  }
  extent_pts.push_back(analysis.com_B);
  d.lo = extent_pts.front();
  d.hi = extent_pts.front();
  for (const auto& p : extent_pts) {
    d.lo = d.lo.cwiseMin(p);
    d.hi = d.hi.cwiseMax(p);
  }
  const double pad = 0.18 * d.size_max;  // room for labels inside each view
  d.lo.array() -= pad;
  d.hi.array() += pad;
  d.range = d.hi - d.lo;
  return d;
}

// Where the views and the legend go, at which scale, on how large a sheet.
struct Sheet {
  double scale = 1, width = 0, height = 0;
  double legend_x = 0, legend_y = 0;
  std::size_t table_rows = 0;
  std::array<View, 3> views{View{"top", "Top view (from +Z)", 0, 1, 2, +1.0},
                            View{"front", "Front view (from \u2212Y)", 0, 2, 1, -1.0},
                            View{"side", "Side view (from +X)", 1, 2, 0, +1.0}};
};

Sheet plan_sheet(const Drawing& d) {
  const Eigen::Vector3d& range = d.range;
  Sheet sh;
  // Legend: heading + 8 rows, table heading + one row per thruster.
  sh.table_rows = std::min<std::size_t>(d.config.thrusters.size(), 24);
  const double legend_height = 34 + 8 * 22 + 44 + 16.0 * static_cast<double>(sh.table_rows + 1) + 40 + 5 * 17 + 20;
  // Two arrangements: the legend in the top-right quadrant (the top row made
  // as tall as the legend needs), or in a column right of the side view. Each
  // gets the largest scale that fits the sheet; the quadrant wins unless the
  // column allows a clearly (> 10 %) larger drawing.
  const double row1 = kTitleBand + 20;
  auto sheet = [&](double s, bool quadrant) {
    const double col2 = kMargin + range.x() * s + kGap;
    const double top_row = quadrant ? std::max(range.y() * s, legend_height) : range.y() * s;
    const double right = quadrant ? col2 + std::max(range.y() * s, kLegendWidth)
                                  : col2 + range.y() * s + kGap + kLegendWidth;
    const double bottom = row1 + top_row + kGap + range.z() * s + 58;
    return std::pair{std::max(right + kMargin, 760.0), quadrant ? bottom : std::max(bottom, row1 + legend_height + kMargin)};
  };
  auto best_scale = [&](bool quadrant) {
    auto fits = [&](double s) {
      const auto [w, h] = sheet(s, quadrant);
      return w <= kSheetWidth && h <= kSheetHeight;
    };
    double lo_s = 1, hi_s = kMaxScale;
    if (fits(hi_s)) return hi_s;
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo_s + hi_s);
      (fits(mid) ? lo_s : hi_s) = mid;
    }
    return lo_s;
  };
  const double scale_quadrant = best_scale(true), scale_column = best_scale(false);
  const bool legend_in_quadrant = scale_quadrant >= scale_column / 1.1;
  sh.scale = legend_in_quadrant ? scale_quadrant : scale_column;
  std::tie(sh.width, sh.height) = sheet(sh.scale, legend_in_quadrant);

  const double col1 = kMargin, col2 = col1 + range.x() * sh.scale + kGap;
  const double top_row = legend_in_quadrant ? std::max(range.y() * sh.scale, legend_height) : range.y() * sh.scale;
  const double row2 = row1 + top_row + kGap;
  sh.views[0].x0 = col1, sh.views[0].y0 = row1;
  sh.views[1].x0 = col1, sh.views[1].y0 = row2;
  sh.views[2].x0 = col2, sh.views[2].y0 = row2;
  for (auto& v : sh.views) {
    v.h_min = d.lo[v.h];
    v.v_max = d.hi[v.v];
    v.scale = sh.scale;
  }
  sh.legend_x = legend_in_quadrant ? col2 : col2 + range.y() * sh.scale + kGap;
  sh.legend_y = row1;
  return sh;
}

void draw_title(SvgDocument& svg, const Drawing& d) {
  const auto& config = d.config;
  const std::string title = config.name.empty() ? "Thruster configuration" : "Thruster configuration: " + config.name;
  bold_text(svg, kMargin, 34, title, 20);
  svg.text(kMargin, 58,
           fmt::format("{} thrusters on a {:.3g} \u00d7 {:.3g} \u00d7 {:.3g} m body; plume half-angle \u03c8 = {:.3g}\u00b0; "
                       "CoM {} m; body frame B, orthographic views, one scale",
                       config.thrusters.size(), config.body_size.x(), config.body_size.y(), config.body_size.z(),
                       config.plume_half_angle * 180 / std::numbers::pi, vec_text(d.analysis.com_B, 3)),
           12.5, "start", "#333333");
}

// The view's frame, title and centre lines through the body centre
// (dash-dot, as on a drawing).
void draw_view_frame(SvgDocument& svg, const Drawing& d, const View& view) {
  const double w_px = d.range[view.h] * view.scale, h_px = d.range[view.v] * view.scale;
  svg.rect(view.x0, view.y0, w_px, h_px, style("#adb5bd", 0.8, "#fcfcfd"));
  bold_text(svg, view.x0, view.y0 - 8, view.title, 13.5);
  const P2 bc = view.map(d.config.body_center_B);
  const SvgStyle centre_line = style("#868e96", 0.7, "none", 1.0, "10 3 2 3");
  svg.line(view.x0 + 4, bc.second, view.x0 + w_px - 4, bc.second, centre_line);
  svg.line(bc.first, view.y0 + 4, bc.first, view.y0 + h_px - 4, centre_line);
}

// Appendages, then the body: all outlines projected.
void draw_appendages_and_body(SvgDocument& svg, const Drawing& d, const View& view) {
  const auto& config = d.config;
  for (std::size_t i = 0; i < config.appendages.size(); ++i) {
    const auto& a = config.appendages[i];
    svg.begin_group(fmt::format("{}-appendage-{}", view.id, i));
    std::vector<P2> corners;
    for (auto [su, sv] : std::array<P2, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}})
      corners.push_back(view.map(a.center_B + su * a.half_edge_u_B + sv * a.half_edge_v_B));
    svg.polygon(corners, style(kArrayStroke, 1.6, kArrayFill, 0.85));
    // The name at the centre, or beside an edge-on one; none where it would
    // sit on the body (an appendage seen edge-on through it).
    const P2 c = view.map(a.center_B);
    const bool edge_on = std::abs((corners[1].first - corners[0].first) * (corners[3].second - corners[0].second) -
                                  (corners[1].second - corners[0].second) * (corners[3].first - corners[0].first)) < 1;
    const Eigen::Vector3d rel = a.center_B - config.body_center_B;
    const bool over_body = std::abs(rel[view.h]) <= 0.5 * config.body_size[view.h] &&
                           std::abs(rel[view.v]) <= 0.5 * config.body_size[view.v];
    if (!over_body && edge_on)
      halo_text(svg, c.first + 8, c.second + 4, a.name, 10.5, "start", kArrayStroke);
    else if (!over_body)
      svg.text(c.first, c.second + 4, a.name, 10.5, "middle", "#0b3d91");
    svg.end_group();
  }
  const P2 bc = view.map(config.body_center_B);
  const double bw = config.body_size[view.h] * view.scale, bh = config.body_size[view.v] * view.scale;
  svg.rect(bc.first - bw / 2, bc.second - bh / 2, bw, bh, style(kBodyStroke, 1.8, kBodyFill, 0.9));
}

// Plumes under the arrows and markers.
void draw_plumes(SvgDocument& svg, const Drawing& d, const View& view) {
  for (std::size_t i = 0; i < d.config.thrusters.size(); ++i) {
    const auto& t = d.config.thrusters[i];
    svg.begin_group(fmt::format("{}-plume-{}", view.id, i));
    std::vector<P2> pts;
    for (const auto& p : cone_points(t.position_B, -t.direction_B.normalized(), d.plume_len, d.config.plume_half_angle))
      pts.push_back(view.map(p));
    const auto outline = convex_hull(pts);
    if (outline.size() >= 3)
      svg.polygon(outline, style(kPlumeStroke, 0.9, kPlumeFill, 0.45));
    else
      svg.polyline(outline, style(kPlumeStroke, 1.2, "none", 1.0, "4 2"));
    svg.end_group();
  }
}

// A d_i nearly along the line of sight gets a dot/cross symbol, not an arrow.
bool along_sight(const View& view, const Eigen::Vector3d& d) { return std::hypot(d[view.h], d[view.v]) <= 0.2; }

// A thruster behind the body in this view (drawn hollow).
bool hidden(const ThrusterConfig& config, const View& view, const thrusters::Thruster& t) {
  const double depth = view.depth_sign * t.position_B[view.depth];
  const double near_face = view.depth_sign * config.body_center_B[view.depth] + 0.5 * config.body_size[view.depth];
  const Eigen::Vector3d rel = t.position_B - config.body_center_B;
  const bool inside = std::abs(rel[view.h]) < 0.5 * config.body_size[view.h] - 1e-3 &&
                      std::abs(rel[view.v]) < 0.5 * config.body_size[view.v] - 1e-3;
  return inside && depth < near_face - 1e-3;
}

void draw_arrows(SvgDocument& svg, const Drawing& d, const View& view) {
  for (std::size_t i = 0; i < d.config.thrusters.size(); ++i) {
    const auto& t = d.config.thrusters[i];
    const Eigen::Vector3d dir = t.direction_B.normalized();
    if (dir.squaredNorm() > 0 && along_sight(view, dir)) continue;
    svg.begin_group(fmt::format("{}-arrow-{}", view.id, i));
    const P2 a = view.map(t.position_B), b = view.map(t.position_B + d.arrow_len * dir);
    if (dir.squaredNorm() > 0) svg.arrow(a.first, a.second, b.first, b.second, kArrowHead, style(kArrowColor, 2));
    svg.end_group();
  }
}

// Markers and names; thrusters at the same projected point share a label.
void draw_markers(SvgDocument& svg, const Drawing& d, const View& view) {
  const auto& thrusters = d.config.thrusters;
  const P2 bc = view.map(d.config.body_center_B);
  std::vector<bool> labelled(thrusters.size(), false);
  for (std::size_t i = 0; i < thrusters.size(); ++i) {
    const auto& t = thrusters[i];
    const P2 p = view.map(t.position_B);
    svg.begin_group(fmt::format("{}-thruster-{}", view.id, i));
    if (hidden(d.config, view, t))
      svg.circle(p.first, p.second, kDotRadius, style(kThrusterColor, 1.3, "white", 1.0, "2 1.5"));
    else
      svg.circle(p.first, p.second, kDotRadius, style("white", 1, kThrusterColor));
    if (!labelled[i]) {
      std::string label = t.name;
      for (std::size_t j = i + 1; j < thrusters.size(); ++j) {
        const P2 q = view.map(thrusters[j].position_B);
        if (std::hypot(q.first - p.first, q.second - p.second) < 3) {
          label += "/" + thrusters[j].name;
          labelled[j] = true;
        }
      }
      // Away from the body centre, so the label sits outside the box.
      double ox = p.first - bc.first, oy = p.second - bc.second;
      const double len = std::hypot(ox, oy);
      if (len < 1) ox = 1, oy = -1;
      const double n = std::hypot(ox, oy);
      const double lx = p.first + 11 * ox / n, ly = p.second + 11 * oy / n + 4;
      halo_text(svg, lx, ly, label, 11.5, ox >= 0 ? "start" : "end", "#000000");
    }
    svg.end_group();
  }
  // The dot/cross of a d_i along the line of sight, over the marker so that it stays legible.
  for (std::size_t i = 0; i < thrusters.size(); ++i) {
    const auto& t = thrusters[i];
    const Eigen::Vector3d dir = t.direction_B.normalized();
    if (dir.squaredNorm() == 0 || !along_sight(view, dir)) continue;
    svg.begin_group(fmt::format("{}-arrow-{}", view.id, i));
    const P2 a = view.map(t.position_B);
    view_axis_symbol(svg, a.first, a.second, 7, view.depth_sign * dir[view.depth] > 0, kArrowColor, hidden(d.config, view, t));
    svg.end_group();
  }
}

// Axis triad under the view's right end, the scale bar under its left end.
void draw_axes_and_scale_bar(SvgDocument& svg, const Drawing& d, const View& view) {
  const double w_px = d.range[view.h] * view.scale, h_px = d.range[view.v] * view.scale;
  const double ax = view.x0 + w_px - 62, ay = view.y0 + h_px + 40;
  svg.begin_group(view.id + "-axes");
  svg.arrow(ax, ay, ax + 28, ay, 6, style("#222222", 1.2));
  svg.arrow(ax, ay, ax, ay - 28, 6, style("#222222", 1.2));
  svg.text(ax + 32, ay + 4, std::string("+") + axis_name(view.h), 11);
  svg.text(ax + 7, ay - 22, std::string("+") + axis_name(view.v), 11);
  view_axis_symbol(svg, ax, ay, 4.5, view.depth_sign > 0, "#222222");
  svg.text(ax - 9, ay + 4, std::string("+") + axis_name(view.depth), 11, "end");
  svg.end_group();
  const double bar_m = nice_length(0.35 * d.range[view.h]);
  const double bar_px = bar_m * view.scale, bx = view.x0, by = view.y0 + h_px + 16;
  svg.begin_group(view.id + "-scalebar");
  svg.rect(bx, by, bar_px / 2, 5, style("black", 0.8, "black"));
  svg.rect(bx + bar_px / 2, by, bar_px / 2, 5, style("black", 0.8, "white"));
  svg.text(bx, by + 18, "0", 10.5, "middle");
  svg.text(bx + bar_px / 2, by + 18, fmt::format("{:g}", bar_m / 2), 10.5, "middle");
  svg.text(bx + bar_px, by + 18, fmt::format("{:g} m", bar_m), 10.5, "middle");
  svg.end_group();
}

void draw_view(SvgDocument& svg, const Drawing& d, const View& view) {
  svg.begin_group("view-" + view.id);
  draw_view_frame(svg, d, view);
  draw_appendages_and_body(svg, d, view);
  draw_plumes(svg, d, view);
  draw_arrows(svg, d, view);
  draw_markers(svg, d, view);
  const P2 c = view.map(d.analysis.com_B);
  com_symbol(svg, c.first, c.second, 6);
  draw_axes_and_scale_bar(svg, d, view);
  svg.end_group();
}

// The symbols' key; returns the y below it.
double draw_key(SvgDocument& svg, const Drawing& d, double legend_x, double y) {
  const auto& config = d.config;
  const double lx = legend_x + 10, tx = legend_x + 62;
  bold_text(svg, legend_x, y, "Legend", 13.5);
  y += 24;
  svg.rect(lx, y - 10, 36, 14, style(kBodyStroke, 1.5, kBodyFill));
  svg.text(tx, y + 1, fmt::format("body, {:.3g} \u00d7 {:.3g} \u00d7 {:.3g} m", config.body_size.x(), config.body_size.y(),
                                  config.body_size.z()), 11.5);
  y += 22;
  svg.rect(lx, y - 10, 36, 14, style(kArrayStroke, 1.5, kArrayFill));
  std::string names;
  for (const auto& a : config.appendages) names += (names.empty() ? "" : ", ") + a.name;
  svg.text(tx, y + 1, "appendage" + (names.empty() ? std::string(" (none)") : ": " + names), 11.5);
  y += 22;
  svg.circle(lx + 10, y - 3, kDotRadius, style("white", 1, kThrusterColor));
  svg.circle(lx + 26, y - 3, kDotRadius, style(kThrusterColor, 1.3, "white", 1.0, "2 1.5"));
  svg.text(tx, y + 1, "thruster: in view / behind the body", 11.5);
  y += 22;
  svg.arrow(lx, y - 3, lx + 36, y - 3, kArrowHead, style(kArrowColor, 2));
  svg.text(tx, y + 1, fmt::format("thrust direction d (force on body), {:.2g} m", d.arrow_len), 11.5);
  y += 22;
  view_axis_symbol(svg, lx + 8, y - 3, 7, true, kArrowColor);
  view_axis_symbol(svg, lx + 28, y - 3, 7, false, kArrowColor);
  svg.text(tx, y + 1, "d toward / away from the viewer", 11.5);
  y += 22;
  svg.polygon({{lx, y - 3}, {lx + 36, y - 11}, {lx + 36, y + 5}},
              style(kPlumeStroke, 0.9, kPlumeFill, 0.45));
  svg.text(tx, y + 1,
           fmt::format("exhaust plume along \u2212d, \u03c8 = {:.3g}\u00b0, drawn to {:.2g} m",
                       config.plume_half_angle * 180 / std::numbers::pi, d.plume_len),
           11.5);
  y += 22;
  com_symbol(svg, lx + 18, y - 3, 6);
  svg.text(tx, y + 1, "centre of mass " + vec_text(d.analysis.com_B, 3) + " m", 11.5);
  y += 22;
  svg.line(lx, y - 3, lx + 36, y - 3, style("#868e96", 0.8, "none", 1.0, "10 3 2 3"));
  svg.text(tx, y + 1, "body centre lines", 11.5);
  return y + 36;
}

// The first `rows` thrusters with position, direction and F_max; returns the y of its last row.
double draw_thruster_table(SvgDocument& svg, const ThrusterConfig& config, std::size_t rows, double legend_x, double y) {
  bold_text(svg, legend_x, y, "Thrusters (body frame B, SI)", 13.5);
  y += 20;
  const double c1 = legend_x, c2 = legend_x + 52, c3 = legend_x + 188, c4 = legend_x + 330;
  for (auto [x, h] : std::array<std::pair<double, const char*>, 4>{{{c1, "name"}, {c2, "r [m]"}, {c3, "d"}, {c4, "F_max [N]"}}})
    bold_text(svg, x, y, h, 11);
  svg.line(legend_x, y + 4, legend_x + kLegendWidth - 20, y + 4, style("#495057", 0.8));
  for (std::size_t i = 0; i < rows; ++i) {
    const auto& t = config.thrusters[i];
    y += 16;
    svg.text(c1, y, t.name, 11);
    svg.text(c2, y, vec_text(t.position_B, 3), 11);
    svg.text(c3, y, vec_text(t.direction_B.normalized(), 3), 11);
    svg.text(c4, y, fmt::format("{:g}", t.max_thrust), 11);
  }
  if (rows < config.thrusters.size())
    svg.text(c1, y + 16, fmt::format("\u2026 and {} more", config.thrusters.size() - rows), 11);
  return y;
}

// Capability about the CoM drawn (SPEC §2.4), so the figure stands alone;
// drawn from the analysis, never recomputed here.
void draw_capability(SvgDocument& svg, const thrusters::ComAnalysis& analysis, double legend_x, double y) {
  bold_text(svg, legend_x, y, "Capability about the CoM (at F_max)", 13.5);
  const thrusters::Capability& cap = analysis.capability;
  const bool spans = cap.positive_spanning;
  std::string lost;
  for (const auto& f : analysis.single_failure)
    if (!f.capability.positive_spanning) lost += (lost.empty() ? "" : ", ") + f.failed;
  std::string axes;
  for (int k = 0; k < 3; ++k)
    axes += fmt::format("{}{} {:.3g} / {:.3g}", k ? ",  " : "", axis_name(k), cap.max_torque[std::size_t(2 * k)],
                        cap.max_torque[std::size_t(2 * k + 1)]);
  const std::vector<std::string> lines{
      fmt::format("every torque direction reachable (A spans R\u00b3 positively): {}", spans ? "yes" : "NO"),
      fmt::format("capability radius {:.4g} N\u00b7m,  AMS volume {:.5g} (N\u00b7m)\u00b3", cap.capability_radius,
                  cap.ams_volume),
      "max pure torque +/\u2212 [N\u00b7m]:  " + axes,
      !spans ? std::string("single-failure tolerant: no (does not span even with all)")
             : lost.empty() ? std::string("single-failure tolerant: yes (spans with any one failed)")
                            : "single-failure tolerant: no; losing " + lost + " breaks spanning"};
  for (const auto& line : lines) {
    y += 17;
    svg.text(legend_x, y, line, 11);
  }
}

}  // namespace

std::string thruster_config_svg(const ThrusterConfig& config, const thrusters::ComAnalysis& analysis) {
  const Drawing d = make_drawing(config, analysis);
  const Sheet sh = plan_sheet(d);
  SvgDocument svg(sh.width, sh.height);
  draw_title(svg, d);
  for (const auto& view : sh.views) draw_view(svg, d, view);
  svg.begin_group("legend");
  const double y_table = draw_key(svg, d, sh.legend_x, sh.legend_y + 6);
  const double y_last = draw_thruster_table(svg, config, sh.table_rows, sh.legend_x, y_table);
  draw_capability(svg, analysis, sh.legend_x, y_last + (sh.table_rows < config.thrusters.size() ? 48 : 32));
  svg.end_group();
  return svg.str();
}

}  // namespace satlayout
