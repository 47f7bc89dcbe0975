#pragma once
// A minimal SVG writer shared by every picture satlayout draws. Coordinates
// are SVG user units (y down); callers map their physical frame onto them.

#include <string>
#include <vector>

namespace satlayout {

struct SvgStyle {
  std::string stroke = "black";
  double stroke_width = 1.0;
  std::string fill = "none";
  double opacity = 1.0;
  std::string dash;  // e.g. "4 2"
};

class SvgDocument {
 public:
  SvgDocument(double width, double height);

  void rect(double x, double y, double w, double h, const SvgStyle& style = {});
  void circle(double cx, double cy, double r, const SvgStyle& style = {});
  void line(double x1, double y1, double x2, double y2, const SvgStyle& style = {});
  void polygon(const std::vector<std::pair<double, double>>& points, const SvgStyle& style = {});
  void polyline(const std::vector<std::pair<double, double>>& points, const SvgStyle& style = {});
  // anchor: start | middle | end
  void text(double x, double y, const std::string& text, double size = 12, const std::string& anchor = "start",
            const std::string& color = "black");
  // Arrow from (x1, y1) to (x2, y2) with a filled head of length head.
  void arrow(double x1, double y1, double x2, double y2, double head, const SvgStyle& style = {});
  void begin_group(const std::string& id);
  void end_group();
  void raw(const std::string& element);  // already-formed SVG

  std::string str() const;  // the whole document

 private:
  double width_, height_;
  std::string body_;
};

// Escapes &, <, >, " for SVG text and attributes.
std::string svg_escape(const std::string& s);

}  // namespace satlayout
