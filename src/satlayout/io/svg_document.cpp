#include "satlayout/io/svg_document.hpp"

#include <fmt/format.h>

#include <cmath>

namespace satlayout {
namespace {
std::string style_attr(const SvgStyle& s) {
  std::string a = fmt::format(R"( stroke="{}" stroke-width="{:.3g}" fill="{}")", s.stroke, s.stroke_width, s.fill);
  if (s.opacity < 1.0) a += fmt::format(R"( opacity="{:.3g}")", s.opacity);
  if (!s.dash.empty()) a += fmt::format(R"( stroke-dasharray="{}")", s.dash);
  return a;
}
std::string points_attr(const std::vector<std::pair<double, double>>& pts) {
  std::string p;
  for (const auto& [x, y] : pts) p += fmt::format("{:.2f},{:.2f} ", x, y);
  if (!p.empty()) p.pop_back();
  return p;
}
}  // namespace

std::string svg_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgDocument::SvgDocument(double width, double height) : width_(width), height_(height) {}

void SvgDocument::rect(double x, double y, double w, double h, const SvgStyle& s) {
  body_ += fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}"{}/>)", x, y, w, h, style_attr(s));
  body_ += '\n';
}
void SvgDocument::circle(double cx, double cy, double r, const SvgStyle& s) {
  body_ += fmt::format(R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}"{}/>)", cx, cy, r, style_attr(s));
  body_ += '\n';
}
void SvgDocument::line(double x1, double y1, double x2, double y2, const SvgStyle& s) {
  body_ += fmt::format(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}"{}/>)", x1, y1, x2, y2, style_attr(s));
  body_ += '\n';
}
void SvgDocument::polygon(const std::vector<std::pair<double, double>>& pts, const SvgStyle& s) {
  body_ += fmt::format(R"(<polygon points="{}"{}/>)", points_attr(pts), style_attr(s));
  body_ += '\n';
}
void SvgDocument::polyline(const std::vector<std::pair<double, double>>& pts, const SvgStyle& s) {
  body_ += fmt::format(R"(<polyline points="{}"{}/>)", points_attr(pts), style_attr(s));
  body_ += '\n';
}
void SvgDocument::text(double x, double y, const std::string& t, double size, const std::string& anchor,
                       const std::string& color) {
  body_ += fmt::format(R"(<text x="{:.2f}" y="{:.2f}" font-family="sans-serif" font-size="{:.3g}" text-anchor="{}" fill="{}">{}</text>)",
                       x, y, size, anchor, color, svg_escape(t));
  body_ += '\n';
}
void SvgDocument::arrow(double x1, double y1, double x2, double y2, double head, const SvgStyle& s) {
  line(x1, y1, x2, y2, s);
  const double len = std::hypot(x2 - x1, y2 - y1);
  if (len <= 0) return;
  const double ux = (x2 - x1) / len, uy = (y2 - y1) / len;
  const double bx = x2 - head * ux, by = y2 - head * uy;
  SvgStyle fill = s;
  fill.fill = s.stroke;
  polygon({{x2, y2}, {bx - 0.4 * head * uy, by + 0.4 * head * ux}, {bx + 0.4 * head * uy, by - 0.4 * head * ux}}, fill);
}
void SvgDocument::begin_group(const std::string& id) { body_ += fmt::format("<g id=\"{}\">\n", svg_escape(id)); }
void SvgDocument::end_group() { body_ += "</g>\n"; }
void SvgDocument::raw(const std::string& element) { body_ += element + "\n"; }

std::string SvgDocument::str() const {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.2f} {1:.2f}\">\n"
      "<rect x=\"0\" y=\"0\" width=\"{0:.2f}\" height=\"{1:.2f}\" fill=\"white\"/>\n{2}</svg>\n",
      width_, height_, body_);
}

}  // namespace satlayout
