#pragma once
// Reading back the SVG the writers produce (io/svg_document: one element a
// line, numbers as attributes), so tests can check what a picture draws
// against the numbers it was drawn from.

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace satlayout::testing {

// The text of the element group <g id="id"> ... </g>; groups nested inside it
// are included. Empty when there is no such group.
inline std::string svg_group(const std::string& svg, const std::string& id) {
  const std::string open = "<g id=\"" + id + "\">";
  const auto b = svg.find(open);
  if (b == std::string::npos) return {};
  int depth = 0;
  for (std::size_t at = b; at < svg.size();) {
    const auto next_open = svg.find("<g ", at + 1), next_close = svg.find("</g>", at + 1);
    if (next_close == std::string::npos) return {};
    if (next_open < next_close) {
      ++depth;
      at = next_open;
    } else if (depth == 0) {
      return svg.substr(b, next_close - b);
    } else {
      --depth;
      at = next_close;
    }
  }
  return {};
}

// Every <tag .../> or <tag ...> start tag in `text`, in order.
inline std::vector<std::string> svg_elements(const std::string& text, const std::string& tag) {
  std::vector<std::string> out;
  const std::regex re("<" + tag + R"((\s[^>]*)?>)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back(it->str());
  return out;
}

// The numbers of an attribute ("1 2", "1,2 3,4"); empty when it is absent.
inline std::vector<double> svg_numbers(const std::string& element, const std::string& attr) {
  const std::regex re("\\s" + attr + "=\"([^\"]*)\"");
  std::smatch m;
  if (!std::regex_search(element, m, re)) return {};
  std::string s = m[1];
  for (char& ch : s)
    if (ch == ',') ch = ' ';
  std::istringstream in(s);
  std::vector<double> out;
  for (double v; in >> v;) out.push_back(v);
  return out;
}

inline double svg_attr(const std::string& element, const std::string& attr) {
  const auto v = svg_numbers(element, attr);
  return v.empty() ? NAN : v.front();
}

// The texts of the <text> elements, in order.
inline std::vector<std::string> svg_texts(const std::string& svg) {
  std::vector<std::string> out;
  const std::regex re(R"re(<text[^>]*>([^<]*)</text>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

}  // namespace satlayout::testing
