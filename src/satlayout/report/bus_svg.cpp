#include "satlayout/report/bus_svg.hpp"

#include "satlayout/io/svg_document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace satlayout::bus {
namespace {

constexpr double kScale = 140;   // px per m
constexpr double kMargin = 40;   // px
const std::array<const char*, 6> kFloorColours{"#4c78a8", "#f58518", "#54a24b", "#b279a2", "#e45756", "#72b7b2"};

// One view: maps (horizontal, vertical) in m to px; vertical up.
struct View {
  double x0, y0;  // px of the view's origin
  std::pair<double, double> p(double h, double v) const { return {x0 + kScale * h, y0 - kScale * v}; }
};

void box(SvgDocument& svg, const View& v, double h0, double h1, double v0, double v1, const SvgStyle& s) {
  const auto a = v.p(std::min(h0, h1), std::max(v0, v1));
  svg.rect(a.first, a.second, kScale * std::abs(h1 - h0), kScale * std::abs(v1 - v0), s);
}

// Half extents of a unit's footprint along body X and Y.
Eigen::Vector2d half_extent(const layout::Component& c, double angle) {
  if (c.shape == layout::ComponentShape::cylinder) return {c.radius, c.radius};
  const double ca = std::abs(std::cos(angle)), sa = std::abs(std::sin(angle));
  const double hx = 0.5 * c.size.x(), hy = 0.5 * c.size.y();
  return {ca * hx + sa * hy, sa * hx + ca * hy};
}

const SvgStyle kFairing{"#888", 1.5, "none", 1, "6 4"};
const SvgStyle kStructure{"black", 1.5, "none", 1, ""};
const SvgStyle kCylinder{"#555", 1, "#eeeeee", 0.6, ""};
const SvgStyle kArray{"#333", 1, "#1f3b73", 0.5, ""};
const SvgStyle kWallUnit{"#333", 0.8, "#999", 0.8, ""};

// The drawing: three views side by side at one scale, the fairing's
// envelope as the frame.
struct Sheet {
  SvgDocument svg;
  View front, side, top;
  double width, height;
};

Sheet make_sheet(const BusSpec& spec, const BusDesign& d) {
  const auto& c = d.config;
  const auto& f = spec.launcher.fairing;
  const double R = 0.5 * f.usable_diameter;
  const double view_w = 2 * R + 0.4;
  const double W = 3 * kScale * view_w + 4 * kMargin, Hpx = kScale * (f.total_height + 0.3) + 3 * kMargin;
  const double base = kMargin + kScale * f.total_height + 0.5 * kMargin;
  Sheet sh{SvgDocument(W, Hpx),
           View{kMargin + kScale * (R + 0.2), base},
           View{2 * kMargin + kScale * (view_w + R + 0.2), base},
           View{3 * kMargin + kScale * (2 * view_w + R + 0.2), kMargin + kScale * (R + 0.2) + 20},
           W,
           Hpx};
  sh.svg.text(W / 2, 22, fmt::format("{}: bus {:.0f} x {:.0f} x {:.0f} mm, launch condition (tanks full, arrays stowed)",
                                     spec.description.empty() ? "bus" : spec.description, 1e3 * c.size.x(),
                                     1e3 * c.size.y(), 1e3 * c.size.z()),
              15, "middle");
  sh.svg.text(sh.front.x0, base + 28, "front (X right, Z up; seen from -Y)", 12, "middle");
  sh.svg.text(sh.side.x0, base + 28, "side (Y right, Z up; seen from +X)", 12, "middle");
  sh.svg.text(sh.top.x0, sh.top.y0 + kScale * (R + 0.2) + 18, "top (X right, Y up; seen from +Z)", 12, "middle");
  return sh;
}

// Fairing envelope: cylinder to cylinder_height, straight cone to the tip.
void draw_fairing(Sheet& sh, const Fairing& f) {
  const double R = 0.5 * f.usable_diameter;
  for (const View* v : {&sh.front, &sh.side}) {
    sh.svg.begin_group(v == &sh.front ? "fairing-front" : "fairing-side");
    const double nose = 0.15 * R;
    sh.svg.polyline({v->p(-R, 0), v->p(-R, f.cylinder_height), v->p(-nose, f.total_height), v->p(nose, f.total_height),
                     v->p(R, f.cylinder_height), v->p(R, 0)},
                    kFairing);
    sh.svg.raw("<title>fairing static envelope</title>");
    sh.svg.end_group();
  }
  sh.svg.begin_group("fairing-top");
  sh.svg.circle(sh.top.x0, sh.top.y0, kScale * R, kFairing);
  sh.svg.end_group();
}

// Bus box, central cylinder, tanks and floors.
void draw_structure(Sheet& sh, const BusSpec& spec, const BusConfiguration& c) {
  auto& svg = sh.svg;
  const double a = c.size.x(), b = c.size.y(), H = c.size.z();
  svg.begin_group("bus");
  box(svg, sh.front, -0.5 * a, 0.5 * a, 0, H, kStructure);
  box(svg, sh.side, -0.5 * b, 0.5 * b, 0, H, kStructure);
  box(svg, sh.top, -0.5 * a, 0.5 * a, -0.5 * b, 0.5 * b, kStructure);
  svg.end_group();
  svg.begin_group("central-cylinder");
  box(svg, sh.front, -c.cylinder_radius, c.cylinder_radius, 0, H, kCylinder);
  box(svg, sh.side, -c.cylinder_radius, c.cylinder_radius, 0, H, kCylinder);
  svg.circle(sh.top.x0, sh.top.y0, kScale * c.cylinder_radius, kCylinder);
  svg.end_group();
  for (const auto& t : c.tanks) {
    svg.begin_group("tank-" + t.tank.name);
    for (const View* v : {&sh.front, &sh.side}) {
      const auto p = v->p(-t.tank.radius, t.center_z + 0.5 * t.length);
      svg.raw(fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" rx="{:.2f}" stroke="#2c7fb8" fill="#c6dbef" fill-opacity="0.8"/>)",
                          p.first, p.second, kScale * 2 * t.tank.radius, kScale * t.length, kScale * t.tank.radius));
      const auto m = v->p(0, t.center_z);
      svg.text(m.first, m.second, t.tank.name, 11, "middle");
    }
    svg.raw(fmt::format("<title>tank {}: r {:.0f} mm, length {:.0f} mm</title>", t.tank.name, 1e3 * t.tank.radius,
                        1e3 * t.length));
    svg.end_group();
  }
  for (const auto& fl : c.floors) {
    svg.begin_group(fmt::format("floor{}", fl.number));
    const SvgStyle plate{"black", 1, "#444", 1, ""};
    const double t = std::max(spec.structure.plate_thickness, 0.004);
    box(svg, sh.front, -0.5 * a, 0.5 * a, fl.plate_z, fl.plate_z + t, plate);
    box(svg, sh.side, -0.5 * b, 0.5 * b, fl.plate_z, fl.plate_z + t, plate);
    const auto lab = sh.front.p(-0.5 * a - 0.05, fl.face_z);
    svg.text(lab.first, lab.second, fmt::format("floor {} ({:.0f} mm)", fl.number, 1e3 * fl.plate_z), 10, "end");
    svg.end_group();
  }
}

// Stowed arrays and wall units.
void draw_arrays_and_wall_units(Sheet& sh, const BusSpec& spec, const BusConfiguration& c) {
  auto& svg = sh.svg;
  const double b = c.size.y();
  svg.begin_group("arrays-stowed");
  const auto& w = spec.arrays.stowed;
  for (int s : {+1, -1}) {
    const double yc = s * (0.5 * b + w.offset);
    box(svg, sh.front, -0.5 * w.size.x(), 0.5 * w.size.x(), w.center_z - 0.5 * w.size.z(), w.center_z + 0.5 * w.size.z(), kArray);
    box(svg, sh.side, yc - 0.5 * w.size.y(), yc + 0.5 * w.size.y(), w.center_z - 0.5 * w.size.z(),
        w.center_z + 0.5 * w.size.z(), kArray);
    box(svg, sh.top, -0.5 * w.size.x(), 0.5 * w.size.x(), yc - 0.5 * w.size.y(), yc + 0.5 * w.size.y(), kArray);
  }
  svg.raw("<title>solar arrays, stowed</title>");
  svg.end_group();
  svg.begin_group("wall-units");
  for (const auto& e : spec.equipment) {
    if (e.mount != Mount::wall) continue;
    const Eigen::Vector3d h = e.point ? Eigen::Vector3d::Constant(0.02)
                            : e.shape == layout::ComponentShape::box ? Eigen::Vector3d(0.5 * e.size)
                                                                     : Eigen::Vector3d(e.radius, e.radius, 0.5 * e.height);
    const auto& p = e.position_B;
    box(svg, sh.front, p.x() - h.x(), p.x() + h.x(), p.z() - h.z(), p.z() + h.z(), kWallUnit);
    box(svg, sh.side, p.y() - h.y(), p.y() + h.y(), p.z() - h.z(), p.z() + h.z(), kWallUnit);
    box(svg, sh.top, p.x() - h.x(), p.x() + h.x(), p.y() - h.y(), p.y() + h.y(), kWallUnit);
  }
  svg.end_group();
}

// Floor units at the best run's pose.
void draw_floor_units(Sheet& sh, const BusDesign& d) {
  auto& svg = sh.svg;
  const auto& ls = d.layout;
  const auto& q = d.best().pose;
  for (std::size_t i = 0; i < ls.components.size(); ++i) {
    const auto& comp = ls.components[i];
    const auto& dom = ls.domains[comp.domain];
    const SvgStyle st{"black", 0.8, kFloorColours[comp.domain % kFloorColours.size()], 0.75, ""};
    const double x = q[3 * i], y = q[3 * i + 1], ang = q[3 * i + 2];
    const Eigen::Vector2d he = half_extent(comp, ang);
    const double z0 = dom.z_B, z1 = dom.z_B + comp.part_height();
    svg.begin_group("unit-" + comp.name);
    box(svg, sh.front, x - he.x(), x + he.x(), z0, z1, st);
    box(svg, sh.side, y - he.y(), y + he.y(), z0, z1, st);
    if (comp.shape == layout::ComponentShape::cylinder) {
      const auto m = sh.top.p(x, y);
      svg.circle(m.first, m.second, kScale * comp.radius, st);
    } else {
      const double ca = std::cos(ang), sa = std::sin(ang), hx = 0.5 * comp.size.x(), hy = 0.5 * comp.size.y();
      std::vector<std::pair<double, double>> corners;
      for (auto [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
        corners.push_back(sh.top.p(x + ca * u * hx - sa * v * hy, y + sa * u * hx + ca * v * hy));
      svg.polygon(corners, st);
    }
    const auto m = sh.top.p(x, y);
    svg.text(m.first, m.second + 3, comp.name, 8, "middle");
    svg.raw(fmt::format("<title>{} on {}: ({:.1f}, {:.1f}) mm, {:.0f} deg</title>", comp.name, dom.face, 1e3 * x,
                        1e3 * y, ang * 180 / 3.141592653589793));
    svg.end_group();
  }
}

}  // namespace

std::string bus_three_view_svg(const BusSpec& spec, const BusDesign& d) {
  Sheet sh = make_sheet(spec, d);
  draw_fairing(sh, spec.launcher.fairing);
  draw_structure(sh, spec, d.config);
  draw_arrays_and_wall_units(sh, spec, d.config);
  draw_floor_units(sh, d);
  // Scale bar: 1 m.
  sh.svg.begin_group("scale");
  sh.svg.line(kMargin, sh.height - 15, kMargin + kScale, sh.height - 15, kStructure);
  sh.svg.text(kMargin + 0.5 * kScale, sh.height - 20, "1 m", 11, "middle");
  sh.svg.end_group();
  return sh.svg.str();
}

}  // namespace satlayout::bus
