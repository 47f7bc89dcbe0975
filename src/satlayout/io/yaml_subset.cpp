#include "satlayout/io/yaml_subset.hpp"

#include "satlayout/core/error.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <optional>
#include <sstream>
#include <vector>

namespace satlayout {
namespace {

class SubsetChecker : public YAML::EventHandler {
 public:
  // A document of n bytes holds at most about n nodes (each needs a character
  // or an indicator); yaml-cpp 0.7 can emit null nodes without end on some
  // malformed text (fuzzing: "''<p..." with a "? " key), so the checker
  // stops it by throwing once the count passes that bound.
  SubsetChecker(const std::string& file, std::size_t text_bytes) : file_(file), max_nodes_(2 * text_bytes + 64) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) refuse(mark, "", "a file must hold one YAML document (found a second '---')");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    node(mark, "", anchor, false);
    if (in_key_position()) refuse(mark, "", "a map key must be a plain name, not null");
    advance();
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    refuse(mark, "", "YAML aliases (*name) are not supported");
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    node(mark, tag, anchor, false);
    if (value.size() > kMaxScalarBytes)
      refuse(mark, "", fmt::format("a value must not be longer than {} bytes", kMaxScalarBytes));
    if (!is_valid_utf8(value)) refuse(mark, "", "text must be valid UTF-8");
    if (value.find('\0') != std::string::npos) refuse(mark, "", "text must not contain a NUL character");
    advance();
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    node(mark, tag, anchor, true);
    stack_.push_back({false, false});
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    node(mark, tag, anchor, true);
    stack_.push_back({true, true});
  }
  void OnMapEnd() override { close(); }

 private:
  struct Level {
    bool is_map;
    bool expect_key;
  };

  // Keeps the first violation and goes on: if the text turns out to be
  // malformed YAML, its syntax error is the better message (an unclosed
  // '{' reads as a complex key until the parser gives up).
  void refuse(const YAML::Mark& mark, const std::string& value, const std::string& rule) {
    if (first_) return;
    SourceLocation loc{file_, 0, 0, ""};
    if (!mark.is_null()) {
      loc.line = mark.line + 1;
      loc.column = mark.column + 1;
    }
    first_ = InputError(loc, value, rule);
  }

 public:
  const std::optional<InputError>& violation() const { return first_; }

 private:
  bool in_key_position() const { return !stack_.empty() && stack_.back().is_map && stack_.back().expect_key; }
  // Checks common to every node, before it is counted.
  void node(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor, bool collection) {
    if (nodes_ + 1 > kMaxYamlNodes) {
      first_.reset();  // this one ends the reading, whatever came before
      refuse(mark, "", fmt::format("a file may hold at most {} YAML nodes (values, lists and maps); this one holds more",
                                   kMaxYamlNodes));
      throw *first_;
    }
    if (++nodes_ > max_nodes_) {
      refuse(mark, "", "YAML syntax error: the parser found more nodes than the text can hold (malformed structure)");
      throw *first_;
    }
    // yaml-cpp gives "?" to plain and "!" to quoted untagged nodes.
    if (!tag.empty() && tag != "?" && tag != "!") refuse(mark, tag, "YAML tags are not supported");
    if (anchor != YAML::NullAnchor) refuse(mark, "", "YAML anchors (&name) are not supported");
    if (collection) {
      if (in_key_position()) refuse(mark, "", "a map key must be a plain name, not a list or a map (complex key)");
      if (static_cast<int>(stack_.size()) >= kMaxYamlDepth)
        refuse(mark, "", fmt::format("lists and maps must not nest deeper than {} levels", kMaxYamlDepth));
    }
  }
  // A finished node: in a map, keys and values alternate.
  void advance() {
    if (!stack_.empty() && stack_.back().is_map) stack_.back().expect_key = !stack_.back().expect_key;
  }
  void close() {
    if (!stack_.empty()) stack_.pop_back();
    advance();
  }

  const std::string& file_;
  std::size_t max_nodes_;
  std::size_t nodes_ = 0;
  std::vector<Level> stack_;
  int documents_ = 0;
  std::optional<InputError> first_;
};

// yaml-cpp 0.7 loops without end on a ',' at document level (",a",
// "{a: 1} ,", "[a]\n,", "&x a\n,", " !1,", found by fuzzing). A ',' outside
// a flow list or map is never valid YAML, and tags and anchors are outside
// the subset: refused here, before the parser sees them, by a light scan
// that knows quotes, comments, plain scalars and bracket depth. A line may
// not start with ','; at every token start (where yaml-cpp's scanner
// looks), ',' is refused at depth 0 and '&', '*', '!' anywhere, and a quote
// opens a quoted scalar (fuzzing: "[a]',', a", "\"x\" \"y\"!!t,u").
void refuse_what_hangs_the_parser(const std::string& text, const std::string& file) {
  int line = 1, column = 0, depth = 0;
  char quote = 0;          // the open quote, 0 outside quoted text
  bool plain = false;      // inside a plain scalar
  char previous = 0;       // previous non-space character on this line, 0 at line start
  bool comment = false;
  auto refuse = [&](const std::string& rule) { throw InputError(SourceLocation{file, line, column, ""}, "", rule); };
  auto blank_at = [&](std::size_t k) { return k >= text.size() || std::string_view(" \t\r\n").find(text[k]) != std::string_view::npos; };
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      previous = 0;
      comment = false;
      plain = false;
      continue;
    }
    if (comment || c == ' ' || c == '\t' || c == '\r') continue;
    // Whatever the state: yaml-cpp may read quotes and scalars differently.
    if (c == ',' && previous == 0)
      refuse("YAML syntax error: ',' outside a flow list or map (a line must not start with ',')");
    if (quote) {
      if (quote == '"' && c == '\\') {
        ++k, ++column;  // an escape: skip the next character
      } else if (c == quote) {
        if (quote == '\'' && k + 1 < text.size() && text[k + 1] == '\'') {
          ++k, ++column;  // '' inside single quotes
        } else {
          quote = 0;
        }
      }
      previous = c;
      continue;
    }
    if (c == '#' && (k == 0 || text[k - 1] == ' ' || text[k - 1] == '\t')) {
      comment = true;
      continue;
    }
    if (plain) {
      // A plain scalar ends at ": ", and in a flow collection at , [ ] { }.
      const bool ends = (c == ':' && blank_at(k + 1)) || (depth > 0 && std::string_view(",[]{}").find(c) != std::string_view::npos);
      if (!ends) {
        previous = c;
        continue;
      }
      plain = false;
    }
    // Here a token starts, and yaml-cpp's scanner decides by its first
    // character whatever came before: ',' is a flow entry even at depth 0
    // (it hangs the parser there), '&', '*', '!' an anchor, alias or tag, a
    // quote a quoted scalar (also right after ']' or another quoted scalar).
    if (c == '&' || c == '*') refuse("YAML anchors and aliases (&name, *name) are not supported");
    if (c == '!') refuse("YAML tags are not supported");
    if (c == ',' && depth == 0) refuse("YAML syntax error: ',' outside a flow list or map");
    previous = c;
    const bool indicator = c == ',' || ((c == ':' || c == '-' || c == '?') && blank_at(k + 1));
    if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      if (depth > 0) --depth;
    } else if (!indicator) {
      plain = true;  // any other character starts a plain scalar
    }
  }
}

}  // namespace

bool is_valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    int extra = 0;
    unsigned code = 0;
    unsigned min = 0;
    if ((c & 0xe0) == 0xc0) {
      extra = 1, code = c & 0x1f, min = 0x80;
    } else if ((c & 0xf0) == 0xe0) {
      extra = 2, code = c & 0x0f, min = 0x800;
    } else if ((c & 0xf8) == 0xf0) {
      extra = 3, code = c & 0x07, min = 0x10000;
    } else {
      return false;
    }
    if (i + static_cast<std::size_t>(extra) >= s.size()) return false;
    for (int k = 1; k <= extra; ++k) {
      const auto d = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((d & 0xc0) != 0x80) return false;
      code = (code << 6) | (d & 0x3f);
    }
    if (code < min || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return false;
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

void check_yaml_subset(const std::string& text, const std::string& file) {
  // Control bytes first, before yaml-cpp sees them: YAML forbids them in a
  // stream, and yaml-cpp 0.7 loops without end on some (a NUL after '#',
  // found by fuzzing). This also refuses UTF-16/32 files (their NUL bytes).
  int line = 1, column = 1;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
      throw InputError(SourceLocation{file, line, column, ""}, "",
                       fmt::format("the file must be UTF-8 text without control characters (found byte 0x{:02x})", c));
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  refuse_what_hangs_the_parser(text, file);
  std::istringstream in(text);
  SubsetChecker checker(file, text.size());
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(checker)) {
    }
  } catch (const YAML::Exception&) {
    return;  // a syntax error: the loader reports it, with its own message
  }
  if (checker.violation()) throw *checker.violation();
}

}  // namespace satlayout
