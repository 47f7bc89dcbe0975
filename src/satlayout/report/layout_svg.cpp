#include "satlayout/report/layout_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "satlayout/io/svg_document.hpp"
#include "satlayout/layout/exact_geometry.hpp"

namespace satlayout {
namespace {

using Eigen::Vector2d;
using layout::Circle;
using layout::Footprint;
using layout::Rect;

// Page layout [px].
constexpr double kPlotMaxWidth = 720, kPlotMaxHeight = 620;
constexpr double kLeft = 70, kTop = 64, kRight = 200, kBottom = 78;

// Colours: free parts blue, fixed parts sand with a dashed edge, violated red.
struct PartStyle {
  SvgStyle shape;
  std::string text_color;
};
PartStyle part_style(const PlanItem& item) {
  if (item.violated) return {{"#c00000", 2.0, "#f4cccc", 1.0, ""}, "#8b0000"};
  if (item.fixed) return {{"#5b4a1e", 1.4, "#eadfc0", 1.0, "5 2"}, "#3d3214"};
  return {{"#1f4e79", 1.2, "#cfe2f3", 1.0, ""}, "#10304d"};
}
const SvgStyle kCircleStyle{"#404040", 0.6, "none", 0.9, "2 1.5"};
const SvgStyle kOutlineStyle{"black", 1.6, "#fafafa", 1.0, ""};
const SvgStyle kKeepOutStyle{"#606060", 1.2, "url(#keepout-hatch)", 1.0, ""};
const std::string kComColor = "#b000b0";

// Physical metres to page pixels: +X right, +Y up (SVG's y grows downwards).
class PlanMap {
 public:
  PlanMap(const Vector2d& lo, const Vector2d& hi, double scale, double left, double top)
      : lo_(lo), hi_(hi), s_(scale), left_(left), top_(top) {}
  double x(double x_m) const { return left_ + s_ * (x_m - lo_.x()); }
  double y(double y_m) const { return top_ + s_ * (hi_.y() - y_m); }
  std::pair<double, double> operator()(const Vector2d& p) const { return {x(p.x()), y(p.y())}; }
  double len(double l_m) const { return s_ * l_m; }
  double width() const { return s_ * (hi_.x() - lo_.x()); }
  double height() const { return s_ * (hi_.y() - lo_.y()); }
  const Vector2d& lo() const { return lo_; }
  const Vector2d& hi() const { return hi_; }

 private:
  Vector2d lo_, hi_;
  double s_, left_, top_;
};

void draw_footprint(SvgDocument& doc, const PlanMap& map, const Footprint& f, const SvgStyle& style) {
  if (const auto* c = std::get_if<Circle>(&f)) {
    doc.circle(map.x(c->center.x()), map.y(c->center.y()), map.len(c->radius), style);
    return;
  }
  std::vector<std::pair<double, double>> pts;
  for (const Vector2d& k : layout::corners(std::get<Rect>(f))) pts.push_back(map(k));
  doc.polygon(pts, style);
}

Vector2d center_of(const Footprint& f) {
  return std::visit([](const auto& s) { return s.center; }, f);
}

// Room for a label inside the shape [m]: (length along the text, height
// across it), and the text direction [rad, counter-clockwise from +X] —
// along the longer side of a rectangle, kept readable (within ±90°);
// horizontal in a circle (the square inscribed in it).
struct LabelRoom {
  double along = 0, across = 0, angle = 0;
};
LabelRoom label_room(const Footprint& f) {
  if (const auto* c = std::get_if<Circle>(&f)) return {c->radius * std::numbers::sqrt2, c->radius * std::numbers::sqrt2, 0};
  const auto& r = std::get<Rect>(f);
  const bool x_longer = r.half_size.x() >= r.half_size.y();
  double angle = r.angle + (x_longer ? 0 : std::numbers::pi / 2);
  angle = std::remainder(angle, std::numbers::pi);  // in [-90°, 90°]
  if (angle <= -std::numbers::pi / 2 + 1e-9) angle += std::numbers::pi;
  return {2 * std::max(r.half_size.x(), r.half_size.y()), 2 * std::min(r.half_size.x(), r.half_size.y()), angle};
}

// Text with a white halo so that it stays readable over outlines and grid.
void label_text(SvgDocument& doc, double x, double y, const std::string& text, double size, const std::string& color,
                double angle_rad = 0, const std::string& anchor = "middle") {
  std::string transform;
  if (std::abs(angle_rad) > 1e-9) {
    transform = fmt::format(R"svg( transform="rotate({:.3f} {:.2f} {:.2f})")svg", -angle_rad * 180 / std::numbers::pi, x, y);
  }
  doc.raw(fmt::format(
      R"(<text x="{:.2f}" y="{:.2f}" font-family="sans-serif" font-size="{:.3g}" text-anchor="{}" fill="{}" )"
      R"(stroke="white" stroke-width="{:.2g}" stroke-opacity="0.8" paint-order="stroke"{}>{}</text>)",
      x, y, size, anchor, color, 0.25 * size, transform, svg_escape(text)));
}

// A "nice" step (1, 2, 2.5 or 5 times a power of ten) near `raw`.
double nice_step(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

std::string mm(double metres) { return fmt::format("{:.0f}", metres * 1000); }

void hatch_defs(SvgDocument& doc) {
  doc.raw(
      "<defs><pattern id=\"keepout-hatch\" patternUnits=\"userSpaceOnUse\" width=\"8\" height=\"8\" "
      "patternTransform=\"rotate(45)\"><rect width=\"8\" height=\"8\" fill=\"#e4e4e4\"/>"
      "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"8\" stroke=\"#8c8c8c\" stroke-width=\"1.6\"/></pattern></defs>");
}

void draw_ticks(SvgDocument& doc, const PlanMap& map) {
  // Tick labels along the bottom and left edges of the plot, in mm, and a
  // faint grid; the body axes through the origin drawn darker.
  const double span = std::max(map.hi().x() - map.lo().x(), map.hi().y() - map.lo().y());
  const double step = nice_step(span / 8);
  const SvgStyle grid{"#ececec", 0.6, "none", 1.0, ""};
  const SvgStyle tick{"#606060", 0.8, "none", 1.0, ""};
  const double x0 = map.x(map.lo().x()), x1 = map.x(map.hi().x());
  const double y0 = map.y(map.hi().y()), y1 = map.y(map.lo().y());
  doc.begin_group("grid");
  for (double v = std::ceil(map.lo().x() / step) * step; v <= map.hi().x() + 1e-12; v += step) {
    doc.line(map.x(v), y0, map.x(v), y1, grid);
    doc.line(map.x(v), y1, map.x(v), y1 + 5, tick);
    doc.text(map.x(v), y1 + 16, mm(std::abs(v) < 1e-12 ? 0.0 : v), 10, "middle", "#404040");
  }
  for (double v = std::ceil(map.lo().y() / step) * step; v <= map.hi().y() + 1e-12; v += step) {
    doc.line(x0, map.y(v), x1, map.y(v), grid);
    doc.line(x0 - 5, map.y(v), x0, map.y(v), tick);
    doc.text(x0 - 8, map.y(v) + 3.5, mm(std::abs(v) < 1e-12 ? 0.0 : v), 10, "end", "#404040");
  }
  doc.rect(x0, y0, x1 - x0, y1 - y0, {"#a0a0a0", 0.8, "none", 1.0, ""});
  const SvgStyle axis{"#909090", 0.8, "none", 1.0, "6 3"};
  if (map.lo().x() < 0 && map.hi().x() > 0) doc.line(map.x(0), y0, map.x(0), y1, axis);
  if (map.lo().y() < 0 && map.hi().y() > 0) doc.line(x0, map.y(0), x1, map.y(0), axis);
  doc.end_group();
}

void draw_label(SvgDocument& doc, const PlanMap& map, const PlanItem& item, const PartStyle& style,
                const std::optional<Vector2d>& com_xy) {
  // Fit the label inside the shape (sans-serif: a character is about 0.62 em
  // wide on average); if it would be unreadably small, put it just outside,
  // top right, with a leader line.
  const LabelRoom room = label_room(item.footprint);
  const double n = static_cast<double>(std::max<std::size_t>(item.label.size(), 1));
  const double fit = std::min({13.0, 0.88 * map.len(room.along) / (0.62 * n), 0.75 * map.len(room.across)});
  const Vector2d c = center_of(item.footprint);
  double px = map.x(c.x()), py = map.y(c.y());
  if (fit >= 7) {
    // Keep the label clear of the CoM marker when they coincide (a balanced
    // layout often has a part at the centre).
    if (com_xy && std::hypot(map.x(com_xy->x()) - px, map.y(com_xy->y()) - py) < 14 &&
        std::abs(room.angle) < 1e-9 && map.len(room.across) > 2 * fit + 16) {
      py -= 14;
    }
    const Vector2d down(std::sin(room.angle), std::cos(room.angle));  // page "down" of the text's baseline
    label_text(doc, px + 0.35 * fit * down.x(), py + 0.35 * fit * down.y(), item.label, fit, style.text_color,
               room.angle);
    return;
  }
  const auto [lo, hi] = layout::bounding_box(item.footprint);
  const double ax = map.x(hi.x()) + 6, ay = map.y(hi.y()) - 6;
  doc.line(px, py, ax, ay, {style.text_color, 0.6, "none", 1.0, ""});
  label_text(doc, ax + 1, ay - 1, item.label, 9, style.text_color, 0, "start");
}

void draw_scale_and_axes(SvgDocument& doc, const PlanMap& map) {
  const double base_y = map.y(map.lo().y()) + 44;
  // Axis glyph: +X right, +Y up.
  const double gx = kLeft - 40, gy = base_y + 14;
  const SvgStyle ax{"black", 1.3, "none", 1.0, ""};
  doc.arrow(gx, gy, gx + 30, gy, 7, ax);
  doc.arrow(gx, gy, gx, gy - 30, 7, ax);
  doc.text(gx + 33, gy + 4, "+X", 11);
  doc.text(gx - 4, gy - 34, "+Y", 11);
  // Scale bar about a fifth of the plot width.
  const double len_m = nice_step(0.2 * (map.hi().x() - map.lo().x()));
  const double x0 = map.x(map.lo().x()) + 0.5 * map.width() - 0.5 * map.len(len_m), x1 = x0 + map.len(len_m);
  const double y = base_y + 8;
  doc.rect(x0, y - 3, map.len(len_m) / 2, 6, {"black", 1, "black", 1.0, ""});
  doc.rect(x0 + map.len(len_m) / 2, y - 3, map.len(len_m) / 2, 6, {"black", 1, "white", 1.0, ""});
  doc.text(x0, y + 17, "0", 10, "middle");
  doc.text(x1, y + 17, fmt::format("{} mm", mm(len_m)), 10, "middle");
}

void draw_legend(SvgDocument& doc, double x, double y, bool circles_shown, bool com_shown) {
  doc.begin_group("legend");
  const auto swatch = [&](const SvgStyle& s, const std::string& text) {
    doc.rect(x, y, 22, 14, s);
    doc.text(x + 30, y + 11, text, 11);
    y += 22;
  };
  swatch(part_style(PlanItem{}).shape, "part (free)");
  PlanItem fixed;
  fixed.fixed = true;
  swatch(part_style(fixed).shape, "part (fixed)");
  PlanItem bad;
  bad.violated = true;
  swatch(part_style(bad).shape, "violated (exact check)");
  swatch(kKeepOutStyle, "keep-out");
  swatch(kOutlineStyle, "design domain");
  if (circles_shown) {
    doc.circle(x + 11, y + 7, 7, kCircleStyle);
    doc.text(x + 30, y + 11, "finite circles", 11);
    y += 22;
  }
  if (com_shown) {
    const SvgStyle s{kComColor, 1.4, "none", 1.0, ""};
    doc.circle(x + 11, y + 7, 5, s);
    doc.line(x + 1, y + 7, x + 21, y + 7, s);
    doc.line(x + 11, y - 3, x + 11, y + 17, s);
    doc.text(x + 30, y + 11, "system CoM", 11);
  }
  doc.end_group();
}

// The map of the plot: everything drawn, padded a little.
PlanMap plan_map(const FacePlan& plan, bool show_circles) {
  Vector2d lo = Vector2d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  const auto grow = [&](const Footprint& f) {
    const auto [a, b] = layout::bounding_box(f);
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(b);
  };
  grow(plan.domain.outline);
  for (const auto& k : plan.domain.keep_outs) grow(k);
  for (const auto& item : plan.items) {
    grow(item.footprint);
    if (show_circles) {
      for (const auto& c : item.circles) grow(c);
    }
  }
  if (plan.com_xy) grow(Circle{*plan.com_xy, 0});
  Vector2d span = (hi - lo).cwiseMax(Vector2d::Constant(1e-3));
  const Vector2d mid = 0.5 * (lo + hi);
  lo = mid - 0.54 * span;
  hi = mid + 0.54 * span;
  span = hi - lo;
  const double scale = std::min(kPlotMaxWidth / span.x(), kPlotMaxHeight / span.y());  // [px/m]
  return PlanMap(lo, hi, scale, kLeft, kTop);
}

void draw_parts(SvgDocument& doc, const PlanMap& map, const FacePlan& plan) {
  for (std::size_t i = 0; i < plan.items.size(); ++i) {
    const PlanItem& item = plan.items[i];
    const PartStyle style = part_style(item);
    doc.begin_group(fmt::format("part-{}", i));
    const Vector2d c = center_of(item.footprint);
    doc.raw(fmt::format("<title>{} at ({}, {}) mm{}{}</title>", svg_escape(item.label), mm(c.x()), mm(c.y()),
                        item.fixed ? ", fixed" : "", item.violated ? ", VIOLATED" : ""));
    draw_footprint(doc, map, item.footprint, style.shape);
    draw_label(doc, map, item, style, plan.com_xy);
    doc.end_group();
  }
}

void draw_com(SvgDocument& doc, const PlanMap& map, const Vector2d& com) {
  doc.begin_group("com");
  const SvgStyle s{kComColor, 1.6, "none", 1.0, ""};
  const double cx = map.x(com.x()), cy = map.y(com.y());
  doc.circle(cx, cy, 7, s);
  doc.line(cx - 12, cy, cx + 12, cy, s);
  doc.line(cx, cy - 12, cx, cy + 12, s);
  label_text(doc, cx + 10, cy + 18, fmt::format("CoM ({:.1f}, {:.1f}) mm", com.x() * 1000, com.y() * 1000), 10,
             kComColor, 0, "start");
  doc.end_group();
}

}  // namespace

std::string layout_plan_svg(const FacePlan& plan, bool show_circles) {
  const PlanMap map = plan_map(plan, show_circles);
  const std::size_t n_violated =
      std::count_if(plan.items.begin(), plan.items.end(), [](const PlanItem& i) { return i.violated; });
  const bool circles_shown =
      show_circles && std::any_of(plan.items.begin(), plan.items.end(), [](const PlanItem& i) { return !i.circles.empty(); });

  SvgDocument doc(kLeft + map.width() + kRight, kTop + map.height() + kBottom);
  hatch_defs(doc);
  doc.text(kLeft, 24, plan.title, 16, "start");
  doc.text(kLeft, 44,
           fmt::format("face {} · mounting plane z = {} mm ({}) · plan view from +Z · {} parts, {} violated",
                       plan.domain.face.empty() ? "-" : plan.domain.face, mm(plan.domain.z_B),
                       plan.domain.normal_sign >= 0 ? "parts above" : "parts below", plan.items.size(), n_violated),
           11, "start", "#404040");

  draw_ticks(doc, map);

  doc.begin_group("domain");
  draw_footprint(doc, map, plan.domain.outline, kOutlineStyle);
  for (const auto& k : plan.domain.keep_outs) draw_footprint(doc, map, k, kKeepOutStyle);
  doc.end_group();

  draw_parts(doc, map, plan);
  if (circles_shown) {
    doc.begin_group("finite-circles");
    for (const auto& item : plan.items) {
      for (const auto& c : item.circles) draw_footprint(doc, map, c, kCircleStyle);
    }
    doc.end_group();
  }
  if (plan.com_xy) draw_com(doc, map, *plan.com_xy);

  draw_scale_and_axes(doc, map);
  draw_legend(doc, kLeft + map.width() + 24, kTop + 10, circles_shown, plan.com_xy.has_value());
  return doc.str();
}

}  // namespace satlayout
