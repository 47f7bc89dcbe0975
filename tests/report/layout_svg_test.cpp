#include "satlayout/report/layout_svg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace satlayout;
using namespace satlayout::layout;
using Eigen::Vector2d;

namespace {

PlanItem item(const std::string& label, Footprint f, bool fixed = false, bool violated = false) {
  PlanItem it;
  it.label = label;
  it.footprint = f;
  it.fixed = fixed;
  it.violated = violated;
  return it;
}

FacePlan sample_plan() {
  FacePlan p;
  p.title = "Floor 2 <top> & test";
  p.domain.face = "floor2-top";
  p.domain.outline = Rect{{0, 0}, {0.85, 0.7}, 0};
  p.domain.keep_outs = {Circle{{0, 0}, 0.3}};
  p.items.push_back(item("UP", Rect{{0.5, 0.4}, {0.1, 0.05}, 0}));
  p.items.push_back(item("DOWN", Rect{{0.5, -0.4}, {0.1, 0.05}, 0.4}, true));
  p.items.push_back(item("BAD", Circle{{-0.5, 0.1}, 0.08}, false, true));
  p.items.back().circles = {Circle{{-0.5, 0.1}, 0.08}};
  p.items[0].circles = {Circle{{0.45, 0.4}, 0.07}, Circle{{0.55, 0.4}, 0.07}};
  p.com_xy = Vector2d(0.01, -0.02);
  return p;
}

// Checks that every element opened is closed, in order. Returns "" when
// balanced, else what went wrong.
std::string tag_balance_error(const std::string& svg) {
  std::vector<std::string> stack;
  std::size_t pos = 0;
  while ((pos = svg.find('<', pos)) != std::string::npos) {
    const std::size_t end = svg.find('>', pos);
    if (end == std::string::npos) return "unterminated tag";
    const std::string tag = svg.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty()) return "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;  // declaration, comment
    if (tag.back() == '/') continue;               // self-closing
    const std::string name = tag.substr(tag[0] == '/' ? 1 : 0, tag.find_first_of(" \t\n") - (tag[0] == '/' ? 1 : 0));
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != name) return "unexpected </" + name + ">";
      stack.pop_back();
    } else {
      stack.push_back(name);
    }
  }
  return stack.empty() ? "" : "unclosed <" + stack.back() + ">";
}

// The SVG text of group `id` (from <g id="..."> to its </g>; the part
// groups hold no nested groups).
std::string group(const std::string& svg, const std::string& id) {
  const std::size_t a = svg.find("<g id=\"" + id + "\">");
  if (a == std::string::npos) return "";
  return svg.substr(a, svg.find("</g>", a) - a);
}

// The value of the first attribute `name` in s (NaN when absent). Plain
// string search: std::regex trips GCC 12's -Wmaybe-uninitialized under ASan.
std::string attr_text(const std::string& s, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t a = s.find(key);
  if (a == std::string::npos) return "";
  const std::size_t b = a + key.size();
  return s.substr(b, s.find('"', b) - b);
}
double first_attr(const std::string& s, const std::string& name) {
  const std::string v = attr_text(s, name);
  return v.empty() ? std::nan("") : std::stod(v);
}

// Mean page y of a polygon's points ("x,y x,y ...").
double polygon_mean_y(const std::string& s) {
  std::istringstream in(attr_text(s, "points"));
  double sum = 0, x = 0, y = 0;
  char comma = 0;
  int n = 0;
  while (in >> x >> comma >> y) {
    sum += y;
    ++n;
  }
  EXPECT_GT(n, 2);
  return n ? sum / n : std::nan("");
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

TEST(LayoutPlanSvg, WellFormedWithEscapedTitle) {
  const std::string svg = layout_plan_svg(sample_plan(), true);
  EXPECT_EQ(tag_balance_error(svg), "");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("Floor 2 &lt;top&gt; &amp; test"), std::string::npos);
  EXPECT_EQ(tag_balance_error(layout_plan_svg(sample_plan(), false)), "");
}

TEST(LayoutPlanSvg, OneGroupPerPartWithItsShapeAndLabel) {
  const FacePlan plan = sample_plan();
  const std::string svg = layout_plan_svg(plan, false);
  EXPECT_EQ(count(svg, "<g id=\"part-"), plan.items.size());
  for (std::size_t i = 0; i < plan.items.size(); ++i) {
    const std::string g = group(svg, "part-" + std::to_string(i));
    ASSERT_FALSE(g.empty()) << i;
    EXPECT_NE(g.find(">" + plan.items[i].label + "</text>"), std::string::npos) << g;
    const bool is_circle = std::holds_alternative<Circle>(plan.items[i].footprint);
    EXPECT_EQ(count(g, "<circle"), is_circle ? 1u : 0u) << g;
    EXPECT_EQ(count(g, "<polygon"), is_circle ? 0u : 1u) << g;
  }
}

TEST(LayoutPlanSvg, StylesFixedAndViolatedPartsApart) {
  const std::string svg = layout_plan_svg(sample_plan(), false);
  const std::string free_part = group(svg, "part-0"), fixed = group(svg, "part-1"), bad = group(svg, "part-2");
  EXPECT_EQ(free_part.find("#c00000"), std::string::npos);
  EXPECT_EQ(free_part.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(fixed.find("stroke-dasharray"), std::string::npos);
  EXPECT_NE(bad.find("stroke=\"#c00000\""), std::string::npos);
}

TEST(LayoutPlanSvg, PlusYIsDrawnAbovePlusXToTheRight) {
  const std::string svg = layout_plan_svg(sample_plan(), false);
  // "UP" is at y = +0.4, "DOWN" at y = −0.4 (same x): SVG y grows downwards.
  const double y_up = polygon_mean_y(group(svg, "part-0")), y_down = polygon_mean_y(group(svg, "part-1"));
  EXPECT_LT(y_up, y_down);
  // 0.8 m apart on the page at the plot scale: the rectangle UP is 0.2 m
  // wide, so the ratio of distances fixes the scale independently.
  const double x_bad = first_attr(group(svg, "part-2"), "cx");   // circle at x = −0.5
  const double r_bad = first_attr(group(svg, "part-2"), "r");    // r = 0.08
  const double px_per_m = r_bad / 0.08;
  EXPECT_NEAR(y_down - y_up, 0.8 * px_per_m, 0.05);
  const double x_com = first_attr(group(svg, "com"), "cx");  // CoM at x = +0.01
  EXPECT_NEAR(x_com - x_bad, 0.51 * px_per_m, 0.05);
  const double y_com = first_attr(group(svg, "com"), "cy");  // CoM at y = −0.02, below the circle at +0.1
  EXPECT_NEAR(y_com - first_attr(group(svg, "part-2"), "cy"), 0.12 * px_per_m, 0.05);
}

TEST(LayoutPlanSvg, FiniteCirclesOnlyWhenAsked) {
  const FacePlan plan = sample_plan();
  const std::string with = layout_plan_svg(plan, true), without = layout_plan_svg(plan, false);
  const std::string g = group(with, "finite-circles");
  EXPECT_EQ(count(g, "<circle"), 3u);
  EXPECT_EQ(without.find("finite-circles"), std::string::npos);
  EXPECT_EQ(count(with, "<circle") - count(without, "<circle"), 3u + 1u);  // + the legend's sample
}

TEST(LayoutPlanSvg, DomainKeepOutsAndComAreDrawn) {
  FacePlan plan = sample_plan();
  std::string svg = layout_plan_svg(plan, false);
  const std::string d = group(svg, "domain");
  EXPECT_EQ(count(d, "<polygon"), 1u);  // the rectangular floor
  EXPECT_EQ(count(d, "url(#keepout-hatch)"), 1u);
  EXPECT_NE(svg.find("<pattern id=\"keepout-hatch\""), std::string::npos);
  EXPECT_NE(svg.find("CoM (10.0, -20.0) mm"), std::string::npos);
  EXPECT_NE(svg.find(" mm</text>"), std::string::npos);  // scale bar
  plan.com_xy.reset();
  svg = layout_plan_svg(plan, false);
  EXPECT_TRUE(group(svg, "com").empty());
}

TEST(LayoutPlanSvg, LabelFollowsTheLongSideOfATurnedPart) {
  FacePlan plan = sample_plan();
  plan.items = {item("TALL", Rect{{0, 0.5}, {0.02, 0.15}, 0}), item("WIDE", Rect{{0, -0.5}, {0.15, 0.02}, 0})};
  const std::string svg = layout_plan_svg(plan, false);
  EXPECT_NE(group(svg, "part-0").find("rotate(-90.000"), std::string::npos);
  EXPECT_EQ(group(svg, "part-1").find("rotate("), std::string::npos);
}

}  // namespace

namespace {
TEST(LayoutPlanSvg, EmptyPlanAndEmptyLabelStillDraw) {
  FacePlan plan;
  plan.domain.outline = Circle{{0, 0}, 0.5};
  std::string svg = layout_plan_svg(plan, true);
  EXPECT_EQ(tag_balance_error(svg), "");
  EXPECT_EQ(count(svg, "<g id=\"part-"), 0u);
  plan.items.push_back(item("", Rect{{0, 0}, {0.0, 0.0}, 0}));  // a point part with no name
  svg = layout_plan_svg(plan, true);
  EXPECT_EQ(tag_balance_error(svg), "");
  EXPECT_EQ(count(svg, "<g id=\"part-"), 1u);
}
}  // namespace

