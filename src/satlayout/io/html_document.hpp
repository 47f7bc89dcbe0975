#pragma once
// A self-contained HTML report: one file, no scripts, no external resources,
// so it opens anywhere (a design-review laptop, a browser in CI) the same way.
// SVG figures are embedded inline; tables are plain <table>s; every section
// has an id so a test (or a reader) can find it.

#include "satlayout/core/enum_names.hpp"

#include <string>
#include <vector>

namespace satlayout {

enum class Verdict { pass, fail, info };
// The words are the CSS classes of a row or line (verdict_word gives its label).
inline constexpr EnumNames<Verdict, 3> kVerdictNames{
    "verdict", {{{Verdict::pass, "pass"}, {Verdict::fail, "fail"}, {Verdict::info, "info"}}}};
constexpr const auto& enum_names(Verdict) { return kVerdictNames; }

struct HtmlTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Optional per-row verdict (same length as rows, or empty): colours the row.
  std::vector<Verdict> verdicts;
};

class HtmlDocument {
 public:
  explicit HtmlDocument(std::string title);

  // A new top-level section; its id must be unique and [a-z0-9-]+.
  void begin_section(const std::string& id, const std::string& heading);
  void end_section();
  void paragraph(const std::string& text);       // escaped
  void note(const std::string& text);            // escaped, shown as a side note
  void table(const HtmlTable& table, const std::string& caption = {});
  // An SVG document (as written by SvgDocument::str()); its XML prolog is
  // dropped so it can sit inline.
  void figure(const std::string& svg, const std::string& caption);
  void verdict_line(Verdict verdict, const std::string& text);

  const std::vector<std::string>& section_ids() const { return section_ids_; }
  std::string str() const;  // the whole document

 private:
  std::string title_;
  std::string body_;
  std::string toc_;
  std::vector<std::string> section_ids_;
  bool in_section_ = false;
};

// Escapes &, <, >, " for HTML text and attributes.
std::string html_escape(const std::string& s);

std::string verdict_word(Verdict v);

}  // namespace satlayout
