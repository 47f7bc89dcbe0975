// The configuration picture: well-formed, every thruster in every view with
// its name, arrows and plumes pointing the right way in projection, the
// appendages drawn with their true proportions.
#include "satlayout/report/thruster_svg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>
#include <vector>

using namespace satlayout;
using namespace satlayout::thrusters;

namespace {

// SPEC §2.6 reference geometry on the 2 m cube, solar arrays (3 m x 2 m) on +-Y.
ThrusterConfig reference6() {
  ThrusterConfig c;
  c.name = "reference-6 (Sanchez Pena et al. 2000)";
  const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> t{
      {{-1, -1, 1}, {0, 1, 0}}, {{1, -1, -1}, {0, 1, 0}}, {{1, -1, 1}, {0, 1, 0}},
      {{-1, -1, -1}, {0, 1, 0}}, {{0, 0, 1}, {1, 0, 0}}, {{0, 0, -1}, {1, 0, 0}}};
  for (std::size_t i = 0; i < t.size(); ++i)
    c.thrusters.push_back({"T" + std::to_string(i + 1), t[i].first, t[i].second, 10, 2845, 0.003});
  c.appendages.push_back({"north array (+Y)", {0, 3.0, 0}, {0, 1.5, 0}, {0, 0, 1.0}});
  c.appendages.push_back({"south array (\u2212Y)", {0, -3.0, 0}, {0, 1.5, 0}, {0, 0, 1.0}});
  c.plume_half_angle = 20 * std::numbers::pi / 180;
  return c;
}

// The text of the element group <g id="id"> ... </g> (groups here do not nest
// inside the ones the tests look at).
std::string group(const std::string& svg, const std::string& id) {
  const std::string open = "<g id=\"" + id + "\">";
  const auto b = svg.find(open);
  if (b == std::string::npos) return {};
  const auto e = svg.find("</g>", b);
  return svg.substr(b, e - b);
}

std::vector<double> numbers_of(const std::string& element, const std::string& attr) {
  const std::regex re(attr + "=\"([^\"]*)\"");
  std::smatch m;
  if (!std::regex_search(element, m, re)) return {};
  std::vector<double> out;
  std::string s = m[1];
  for (char& ch : s)
    if (ch == ',') ch = ' ';
  std::istringstream in(s);
  for (double v; in >> v;) out.push_back(v);
  return out;
}

double attr(const std::string& element, const std::string& name) {
  const auto v = numbers_of(element, name);
  return v.empty() ? NAN : v.front();
}

}  // namespace

TEST(ThrusterSvg, TagsAreBalanced) {
  const std::string svg = thruster_config_svg(reference6(), thrusters::analyze_about(reference6(), Eigen::Vector3d::Zero()));
  std::vector<std::string> stack;
  const std::regex tag(R"(<(/?)([a-zA-Z][a-zA-Z0-9]*)[^>]*?(/?)>)");
  int elements = 0;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator(); ++it) {
    const auto& m = *it;
    ++elements;
    if (m[1] == "/") {
      ASSERT_FALSE(stack.empty()) << "closing </" << m[2] << "> without an opening tag";
      EXPECT_EQ(stack.back(), m[2]);
      stack.pop_back();
    } else if (m[3] != "/") {
      stack.push_back(m[2]);
    }
  }
  EXPECT_TRUE(stack.empty());
  EXPECT_GT(elements, 100);
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
  // Raw '<' or '&' in text would break XML: names are escaped.
  ThrusterConfig c = reference6();
  c.thrusters[0].name = "T<1>&";
  const std::string escaped = thruster_config_svg(c, thrusters::analyze_about(c, Eigen::Vector3d::Zero()));
  EXPECT_NE(escaped.find("T&lt;1&gt;&amp;"), std::string::npos);
  EXPECT_EQ(escaped.find("T<1>"), std::string::npos);
}

TEST(ThrusterSvg, EveryThrusterHasAMarkerAndItsNameInEveryView) {
  const ThrusterConfig c = reference6();
  const std::string svg = thruster_config_svg(c, thrusters::analyze_about(c, Eigen::Vector3d::Zero()));
  for (const std::string view : {"top", "front", "side"}) {
    EXPECT_NE(svg.find("<g id=\"view-" + view + "\">"), std::string::npos);
    std::string labels;
    for (std::size_t i = 0; i < c.thrusters.size(); ++i) {
      const std::string g = group(svg, view + "-thruster-" + std::to_string(i));
      ASSERT_FALSE(g.empty()) << view << " thruster " << i;
      EXPECT_EQ(std::regex_search(g, std::regex("<circle")), true);
      EXPECT_EQ(g.find("<circle", g.find("<circle") + 1), std::string::npos);  // exactly one marker
      labels += g;
    }
    // Coincident thrusters share one label ("T1/T4" in the top view), so
    // every name appears somewhere among the view's labels.
    for (const auto& t : c.thrusters) EXPECT_NE(labels.find(t.name), std::string::npos) << view << " " << t.name;
  }
  // In the front view (from -Y) the -Y face thrusters are in view (filled),
  // in the top view T6 (on -Z, under T5) is behind the body (hollow).
  EXPECT_EQ(group(svg, "front-thruster-0").find("fill=\"white\""), std::string::npos);
  EXPECT_NE(group(svg, "top-thruster-5").find("fill=\"white\""), std::string::npos);
  EXPECT_EQ(group(svg, "top-thruster-4").find("fill=\"white\""), std::string::npos);
}

TEST(ThrusterSvg, ArrowsAndPlumesPointTheRightWayInProjection) {
  const ThrusterConfig c = reference6();
  const std::string svg = thruster_config_svg(c, thrusters::analyze_about(c, Eigen::Vector3d::Zero()));
  // Front view: X right, Z up. T5 at (0, 0, 1) pushes +X: the arrow goes
  // right, horizontally, starting at the marker.
  const std::string a5 = group(svg, "front-arrow-4");
  const double x1 = attr(a5, "x1"), y1 = attr(a5, "y1"), x2 = attr(a5, "x2"), y2 = attr(a5, "y2");
  const std::string m5 = group(svg, "front-thruster-4");
  EXPECT_NEAR(x1, attr(m5, "cx"), 0.01);
  EXPECT_NEAR(y1, attr(m5, "cy"), 0.01);
  EXPECT_GT(x2 - x1, 20);
  EXPECT_NEAR(y2, y1, 0.01);
  const double px_per_m = (x2 - x1) / (0.3 * 2.0);  // arrows are drawn 0.3 body edges long
  // T6 at (0, 0, -1) sits 2 m below T5 in the front view.
  EXPECT_NEAR(attr(group(svg, "front-thruster-5"), "cy") - attr(m5, "cy"), 2 * px_per_m, 0.05);
  // Top view: X right, Y up. T1 pushes +Y: the arrow goes up (SVG y down).
  const std::string a1 = group(svg, "top-arrow-0");
  EXPECT_NEAR(attr(a1, "x2"), attr(a1, "x1"), 0.01);
  EXPECT_NEAR(attr(a1, "y1") - attr(a1, "y2"), 0.6 * px_per_m, 0.05);
  // Its exhaust leaves along -Y: the plume lies below the marker, reaching
  // 0.8 m, its base L tan(psi) wide on each side.
  const auto pts = numbers_of(group(svg, "top-plume-0"), "points");
  ASSERT_GE(pts.size(), 6u);
  const std::string m1 = group(svg, "top-thruster-0");
  const double cx = attr(m1, "cx"), cy = attr(m1, "cy");
  double y_max = -1e9, x_min = 1e9, x_max = -1e9;
  for (std::size_t k = 0; k + 1 < pts.size(); k += 2) {
    EXPECT_GE(pts[k + 1], cy - 0.01);
    y_max = std::max(y_max, pts[k + 1]);
    x_min = std::min(x_min, pts[k]);
    x_max = std::max(x_max, pts[k]);
  }
  EXPECT_NEAR(y_max - cy, 0.8 * px_per_m, 0.05);
  EXPECT_NEAR(x_max - cx, 0.8 * std::tan(c.plume_half_angle) * px_per_m, 0.05);
  EXPECT_NEAR(cx - x_min, 0.8 * std::tan(c.plume_half_angle) * px_per_m, 0.05);
  // Front view: T1's d = +Y points away from the viewer at -Y: a cross
  // symbol, not an arrow.
  const std::string f1 = group(svg, "front-arrow-0");
  EXPECT_EQ(f1.find("<polygon"), std::string::npos);
  EXPECT_EQ(std::count(f1.begin(), f1.end(), '<') - 1, 3);  // circle + two lines
}

TEST(ThrusterSvg, AppendagesAreDrawnWithTheirProportions) {
  const ThrusterConfig c = reference6();
  const std::string svg = thruster_config_svg(c, thrusters::analyze_about(c, Eigen::Vector3d::Zero()));
  auto extent = [&](const std::string& id) {
    const auto p = numbers_of(group(svg, id), "points");
    EXPECT_EQ(p.size(), 8u) << id;
    double w = 0, h = 0;
    for (std::size_t k = 0; k + 1 < p.size(); k += 2) {
      w = std::max(w, std::abs(p[k] - p[0]));
      h = std::max(h, std::abs(p[k + 1] - p[1]));
    }
    return std::pair{w, h};
  };
  // Side view (Y right, Z up): the 3 m x 2 m wings face the viewer.
  const auto [w, h] = extent("side-appendage-0");
  EXPECT_GT(h, 50);
  EXPECT_NEAR(w / h, 1.5, 1e-3);
  // Top view: seen edge-on, 3 m long along Y, no width.
  const auto [tw, th] = extent("top-appendage-1");
  EXPECT_NEAR(tw, 0, 0.01);
  EXPECT_NEAR(th, w, 0.02);
  EXPECT_NE(svg.find("north array (+Y)"), std::string::npos);
  // The CoM symbol and the legend are there.
  EXPECT_NE(svg.find("centre of mass (0.000, 0.000, 0.000) m"), std::string::npos);
  EXPECT_NE(group(svg, "legend").find("Thrusters (body frame B, SI)"), std::string::npos);
}

TEST(ThrusterSvg, DegenerateInputsStillDrawAPicture) {
  // No thrusters, no appendages, zero plume angle, tiny body: no crash, a
  // well-formed document.
  ThrusterConfig c;
  c.body_size = {0.1, 0.2, 0.3};
  std::string svg = thruster_config_svg(c, thrusters::ComAnalysis{});  // nothing to analyse
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  c.thrusters.push_back({"A", {0.05, 0, 0}, {-1, 0, 0}, 1, 2000, 0.01});
  svg = thruster_config_svg(c, thrusters::analyze_about(c, {0.01, 0, 0}));
  EXPECT_FALSE(group(svg, "side-thruster-0").empty());
  EXPECT_NE(group(svg, "top-plume-0").find("<polyline"), std::string::npos);  // psi = 0: a line
  c.thrusters.push_back({"B", {0, 0.1, 0}, {0, 0, 0}, 1, 2000, 0.01});  // no direction: marker only
  svg = thruster_config_svg(c, thrusters::analyze_about(c, {0.01, 0, 0}));
  EXPECT_FALSE(group(svg, "front-thruster-1").empty());
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(ThrusterSvg, DrawsTheAnalysisItIsGivenNotARecomputedOne) {
  const ThrusterConfig c = reference6();
  ComAnalysis a = analyze_about(c, Eigen::Vector3d::Zero());
  a.capability.capability_radius = 123.4;  // a writer must show what it is handed
  a.capability.max_torque[2] = 77.7;
  for (std::size_t i = 0; i < a.single_failure.size(); ++i) a.single_failure[i].capability.positive_spanning = i == 3 ? false : true;
  a.capability.positive_spanning = true;
  const std::string svg = thruster_config_svg(c, a);
  EXPECT_NE(svg.find("capability radius 123.4 N"), std::string::npos);
  EXPECT_NE(svg.find("77.7"), std::string::npos);
  EXPECT_NE(svg.find("losing " + c.thrusters[3].name + " breaks spanning"), std::string::npos);
}
