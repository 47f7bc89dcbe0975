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
  explicit SubsetChecker(const std::string& file) : file_(file) {}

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
  std::vector<Level> stack_;
  int documents_ = 0;
  std::optional<InputError> first_;
};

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
  std::istringstream in(text);
  SubsetChecker checker(file);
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
