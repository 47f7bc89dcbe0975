#include "satlayout/io/html_document.hpp"

#include "satlayout/io/svg_document.hpp"

#include <stdexcept>

namespace satlayout {

namespace {

bool valid_id(const std::string& id) {
  if (id.empty()) return false;
  for (char c : id)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-')) return false;
  return true;
}

// Kept short and print-friendly; no web fonts, no scripts.
constexpr const char* kStyle = R"css(
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:2em auto;max-width:1100px;color:#222;line-height:1.4}
h1{border-bottom:2px solid #345;padding-bottom:.2em}
h2{margin-top:2em;border-bottom:1px solid #bbb}
nav ol{columns:2}
table{border-collapse:collapse;margin:.8em 0;font-size:.9em}
th,td{border:1px solid #bbb;padding:.25em .6em;text-align:left;vertical-align:top}
th{background:#eef1f5}
tr.pass td:last-child{background:#e3f4e3}
tr.fail td:last-child{background:#f9dede;font-weight:bold}
caption{caption-side:top;text-align:left;font-weight:bold;padding:.3em 0}
figure{margin:1em 0}
figure svg{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.9em;color:#555}
p.note{font-size:.9em;color:#555;border-left:3px solid #ccc;padding-left:.6em}
p.verdict{padding:.3em .6em;font-weight:bold}
p.verdict.pass{background:#e3f4e3}
p.verdict.fail{background:#f9dede}
p.verdict.info{background:#eef1f5}
)css";

}  // namespace

// HTML text needs the same four escapes as SVG text.
std::string html_escape(const std::string& s) { return svg_escape(s); }

std::string verdict_word(Verdict v) {
  switch (v) {
    case Verdict::pass: return "PASS";
    case Verdict::fail: return "FAIL";
    case Verdict::info: return "info";
  }
  return "info";
}

HtmlDocument::HtmlDocument(std::string title) : title_(std::move(title)) {}

void HtmlDocument::begin_section(const std::string& id, const std::string& heading) {
  if (in_section_) throw std::logic_error("HtmlDocument: section '" + id + "' begun inside another");
  if (!valid_id(id)) throw std::logic_error("HtmlDocument: section id '" + id + "' must be [a-z0-9-]+");
  for (const auto& s : section_ids_)
    if (s == id) throw std::logic_error("HtmlDocument: section id '" + id + "' used twice");
  section_ids_.push_back(id);
  in_section_ = true;
  body_ += "<section id=\"" + id + "\">\n<h2>" + html_escape(heading) + "</h2>\n";
  toc_ += "<li><a href=\"#" + id + "\">" + html_escape(heading) + "</a></li>\n";
}

void HtmlDocument::end_section() {
  if (!in_section_) throw std::logic_error("HtmlDocument: end_section without begin_section");
  in_section_ = false;
  body_ += "</section>\n";
}

void HtmlDocument::paragraph(const std::string& text) { body_ += "<p>" + html_escape(text) + "</p>\n"; }

void HtmlDocument::note(const std::string& text) { body_ += "<p class=\"note\">" + html_escape(text) + "</p>\n"; }

void HtmlDocument::table(const HtmlTable& t, const std::string& caption) {
  if (!t.verdicts.empty() && t.verdicts.size() != t.rows.size())
    throw std::logic_error("HtmlDocument: table verdicts must match its rows");
  body_ += "<table>\n";
  if (!caption.empty()) body_ += "<caption>" + html_escape(caption) + "</caption>\n";
  body_ += "<tr>";
  for (const auto& h : t.header) body_ += "<th>" + html_escape(h) + "</th>";
  body_ += "</tr>\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    body_ += t.verdicts.empty() ? "<tr>" : "<tr class=\"" + std::string(enum_name(t.verdicts[r])) + "\">";
    for (const auto& cell : t.rows[r]) body_ += "<td>" + html_escape(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

void HtmlDocument::figure(const std::string& svg, const std::string& caption) {
  std::string inline_svg = svg;
  if (inline_svg.rfind("<?xml", 0) == 0) {
    const auto end = inline_svg.find("?>");
    inline_svg = end == std::string::npos ? inline_svg : inline_svg.substr(end + 2);
  }
  body_ += "<figure>\n" + inline_svg + "\n<figcaption>" + html_escape(caption) + "</figcaption>\n</figure>\n";
}

void HtmlDocument::verdict_line(Verdict v, const std::string& text) {
  body_ += "<p class=\"verdict " + std::string(enum_name(v)) + "\">" + verdict_word(v) + ": " + html_escape(text) + "</p>\n";
}

std::string HtmlDocument::str() const {
  if (in_section_) throw std::logic_error("HtmlDocument: a section was not ended");
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                    html_escape(title_) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" +
                    html_escape(title_) + "</h1>\n";
  if (!toc_.empty()) out += "<nav><ol>\n" + toc_ + "</ol></nav>\n";
  out += body_ + "</body>\n</html>\n";
  return out;
}

}  // namespace satlayout
