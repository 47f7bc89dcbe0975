#include "satlayout/io/html_document.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "satlayout/io/svg_document.hpp"
#include "../support/headless_browser.hpp"

using namespace satlayout;

namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(HtmlDocument, SectionsGetIdsAndAContentsList) {
  HtmlDocument doc("Design <review>");
  doc.begin_section("layout", "Layout & balance");
  doc.paragraph("a < b");
  doc.end_section();
  doc.begin_section("thrusters", "Thrusters");
  doc.end_section();
  const auto html = doc.str();
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<title>Design &lt;review&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<section id=\"layout\">"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"#thrusters\">Thrusters</a>"), std::string::npos);
  EXPECT_NE(html.find("Layout &amp; balance"), std::string::npos);
  EXPECT_NE(html.find("<p>a &lt; b</p>"), std::string::npos);
  EXPECT_EQ(doc.section_ids(), (std::vector<std::string>{"layout", "thrusters"}));
}

TEST(HtmlDocument, SelfContained) {
  HtmlDocument doc("t");
  doc.begin_section("s", "S");
  doc.paragraph("x");
  doc.end_section();
  const auto html = doc.str();
  EXPECT_EQ(count(html, "<script"), 0u);
  EXPECT_EQ(count(html, "http://"), 0u);
  EXPECT_EQ(count(html, "https://"), 0u);
  EXPECT_EQ(count(html, "<link"), 0u);
}

TEST(HtmlDocument, FigureEmbedsSvgWithoutItsProlog) {
  SvgDocument svg(100, 50);
  svg.rect(1, 1, 10, 10);
  HtmlDocument doc("t");
  doc.begin_section("fig", "Figure");
  doc.figure(svg.str(), "a box");
  doc.end_section();
  const auto html = doc.str();
  EXPECT_EQ(count(html, "<?xml"), 0u);
  EXPECT_EQ(count(html, "<svg"), 1u);
  EXPECT_NE(html.find("<figcaption>a box</figcaption>"), std::string::npos);
}

TEST(HtmlDocument, TableRowsCarryTheirVerdicts) {
  HtmlDocument doc("t");
  doc.begin_section("req", "Requirements");
  doc.table({{"requirement", "value", "verdict"},
             {{"mass", "1 kg", "PASS"}, {"freq", "5 Hz", "FAIL"}},
             {Verdict::pass, Verdict::fail}},
            "Verdicts");
  doc.verdict_line(Verdict::fail, "1 requirement failed");
  doc.end_section();
  const auto html = doc.str();
  EXPECT_EQ(count(html, "<tr class=\"pass\">"), 1u);
  EXPECT_EQ(count(html, "<tr class=\"fail\">"), 1u);
  EXPECT_NE(html.find("<caption>Verdicts</caption>"), std::string::npos);
  EXPECT_NE(html.find("FAIL: 1 requirement failed"), std::string::npos);
}

TEST(HtmlDocument, MisuseIsAProgrammingError) {
  HtmlDocument doc("t");
  EXPECT_THROW(doc.begin_section("Bad Id", "x"), std::logic_error);
  doc.begin_section("a", "A");
  EXPECT_THROW(doc.begin_section("b", "B"), std::logic_error);
  EXPECT_THROW(doc.str(), std::logic_error);
  EXPECT_THROW(doc.table({{"h"}, {{"1"}, {"2"}}, {Verdict::pass}}), std::logic_error);
  doc.end_section();
  EXPECT_THROW(doc.begin_section("a", "again"), std::logic_error);
  EXPECT_THROW(doc.end_section(), std::logic_error);
}

TEST(HtmlEscape, EscapesMarkup) { EXPECT_EQ(html_escape("<a href=\"x\">&</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;"); }

// The same document in a real browser: it loads, shows every section and logs
// nothing to the console. The negative case proves the console is read.
TEST(HtmlDocumentInBrowser, RendersWithoutConsoleMessages) {
  HtmlDocument doc("browser check");
  doc.begin_section("plans", "Plans");
  SvgDocument svg(200, 100);
  svg.circle(50, 50, 20);
  svg.text(10, 90, "C < D & E");
  doc.figure(svg.str(), "one circle");
  doc.end_section();
  doc.begin_section("verdicts", "Verdicts");
  doc.table({{"a", "b"}, {{"1", "2"}}, {Verdict::pass}});
  doc.end_section();
  const auto dir = satlayout::testing::temp_dir("html");
  const auto path = dir / "report.html";
  std::ofstream(path) << doc.str();
  const auto page = satlayout::testing::open_in_browser(path);
  ASSERT_EQ(page.exit_code, 0) << page.log;
  EXPECT_TRUE(page.console.empty()) << page.log;
  EXPECT_NE(page.dom.find("<section id=\"plans\">"), std::string::npos);
  EXPECT_NE(page.dom.find("<section id=\"verdicts\">"), std::string::npos);
  EXPECT_NE(page.dom.find("<circle"), std::string::npos);

  const auto bad = dir / "bad.html";
  std::ofstream(bad) << "<!DOCTYPE html><html><body><script>console.error('boom');</script></body></html>";
  const auto bad_page = satlayout::testing::open_in_browser(bad);
  ASSERT_EQ(bad_page.exit_code, 0) << bad_page.log;
  EXPECT_EQ(bad_page.console.size(), 1u) << bad_page.log;
  std::filesystem::remove_all(dir);
}
