#include "satlayout/io/spec_node.hpp"

#include "satlayout/core/input_file.hpp"
#include "satlayout/core/physical_limits.hpp"
#include "satlayout/io/yaml_subset.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

namespace satlayout {
namespace {

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

bool parse_plain_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stod(s, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == s.size();
}

// Non-finite values and values beyond the physical bound of their dimension
// are refused here, where every quantity is read, so none reaches the numerics.
void check_magnitude(const SpecNode& n, double v, const Dimension& d) {
  if (!std::isfinite(v)) n.fail("must be finite");
  if (const auto limit = magnitude_limit(d); limit && !(std::abs(v) <= *limit))
    n.fail(fmt::format("must not exceed {:g} {} in magnitude (the physical bound for this quantity)", *limit,
                       si_unit_name(d)));
}

}  // namespace

SpecNode::SpecNode(const YAML::Node& node, std::shared_ptr<const std::string> file, std::string key_path)
    : node_(std::make_unique<YAML::Node>(node)), file_(std::move(file)), key_path_(std::move(key_path)) {}
SpecNode::~SpecNode() = default;
SpecNode::SpecNode(const SpecNode& o)
    : node_(std::make_unique<YAML::Node>(*o.node_)), file_(o.file_), key_path_(o.key_path_) {}
SpecNode& SpecNode::operator=(const SpecNode& o) {
  if (this != &o) {
    node_ = std::make_unique<YAML::Node>(*o.node_);
    file_ = o.file_;
    key_path_ = o.key_path_;
  }
  return *this;
}

SourceLocation SpecNode::location() const {
  const auto mark = node_->Mark();
  SourceLocation loc{*file_, 0, 0, key_path_};
  if (!mark.is_null()) {
    loc.line = mark.line + 1;
    loc.column = mark.column + 1;
  }
  return loc;
}

bool SpecNode::is_map() const { return node_->IsMap(); }
bool SpecNode::is_sequence() const { return node_->IsSequence(); }
bool SpecNode::is_scalar() const { return node_->IsScalar(); }
bool SpecNode::is_null() const { return !node_->IsDefined() || node_->IsNull(); }

std::string SpecNode::value_for_message() const {
  if (node_->IsScalar()) return node_->Scalar();
  if (node_->IsMap()) return "{...}";
  if (node_->IsSequence()) {
    if (node_->size() <= 6) {
      std::vector<std::string> parts;
      for (const auto& item : *node_) parts.push_back(item.IsScalar() ? item.Scalar() : "...");
      return fmt::format("[{}]", fmt::join(parts, ", "));
    }
    return fmt::format("[{} items]", node_->size());
  }
  return "";
}

void SpecNode::fail(const std::string& rule) const { throw InputError(location(), value_for_message(), rule); }

bool SpecNode::has(std::string_view key) const {
  if (!node_->IsMap()) return false;
  const auto child = (*node_)[std::string(key)];
  return child.IsDefined() && !child.IsNull();
}

SpecNode SpecNode::at(std::string_view key) const {
  if (!node_->IsMap()) fail(fmt::format("must be a map with the key '{}'", key));
  const auto child = (*node_)[std::string(key)];
  if (!child.IsDefined() || child.IsNull()) {
    SourceLocation loc = location();
    loc.key = child_path(key_path_, key);
    throw InputError(loc, "", "required key is missing");
  }
  return SpecNode(child, file_, child_path(key_path_, key));
}

std::optional<SpecNode> SpecNode::find(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

std::vector<std::string> SpecNode::keys() const {
  std::vector<std::string> out;
  if (!node_->IsMap()) return out;
  for (const auto& kv : *node_) out.push_back(kv.first.as<std::string>());
  return out;
}

void SpecNode::allow_keys(std::initializer_list<std::string_view> allowed) const {
  if (!node_->IsMap()) fail("must be a map");
  std::set<std::string> seen;
  for (const auto& kv : *node_) {
    const std::string key = kv.first.as<std::string>();
    const SpecNode key_node(kv.first, file_, child_path(key_path_, key));
    if (!seen.insert(key).second) throw InputError(key_node.location(), "", "duplicate key");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::vector<std::string> names(allowed.begin(), allowed.end());
      throw InputError(key_node.location(), "",
                       fmt::format("unknown key (allowed here: {})", fmt::join(names, ", ")));
    }
  }
}

std::vector<SpecNode> SpecNode::items() const {
  if (!node_->IsSequence()) fail("must be a list");
  std::vector<SpecNode> out;
  std::size_t i = 0;
  for (const auto& item : *node_) out.emplace_back(item, file_, fmt::format("{}[{}]", key_path_, i++));
  return out;
}

std::size_t SpecNode::size() const { return node_->size(); }

std::string SpecNode::text() const {
  if (!node_->IsScalar()) fail("must be a single value");
  return node_->Scalar();
}

std::string SpecNode::string() const {
  const std::string s = text();
  if (s.empty()) fail("must not be empty");
  return s;
}

double SpecNode::number() const {
  double v = 0;
  if (!parse_plain_number(text(), v)) fail("must be a number");
  if (!std::isfinite(v)) fail("must be finite");
  return v;
}

long long SpecNode::integer() const {
  const double v = number();
  if (v != std::floor(v) || std::abs(v) > 9e15) fail("must be a whole number");
  return static_cast<long long>(v);
}

bool SpecNode::boolean() const {
  const std::string s = text();
  if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  fail("must be true or false");
}

double SpecNode::quantity(const Dimension& expected) const {
  const std::string s = text();
  double v = 0;
  if (!parse_plain_number(s, v)) {
    try {
      v = parse_quantity(s, expected);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
  check_magnitude(*this, v, expected);
  return v;
}

double SpecNode::angle_deg() const {
  const std::string s = text();
  double v = 0;
  if (!parse_plain_number(s, v)) return quantity(dim::angle);
  if (!std::isfinite(v)) fail("must be finite");
  // Bounded in degrees first, so 1e308 deg does not overflow on conversion.
  if (!(std::abs(v) <= kMaxAngle * 180.0 / std::numbers::pi))
    fail(fmt::format("must not exceed {:g} deg in magnitude (the physical bound for this quantity)",
                     kMaxAngle * 180.0 / std::numbers::pi));
  return v * std::numbers::pi / 180.0;
}

std::string SpecNode::name() const {
  const std::string s = string();
  if (s.size() > kMaxNameBytes) fail(fmt::format("a name must not be longer than {} bytes", kMaxNameBytes));
  for (const unsigned char c : s)
    if (c < 0x20 || c == 0x7f) fail("a name must not contain control characters");
  return s;
}

std::string SpecNode::choice(std::initializer_list<std::string_view> choices) const {
  const std::string s = text();
  if (std::find(choices.begin(), choices.end(), s) == choices.end()) {
    std::vector<std::string> names(choices.begin(), choices.end());
    fail(fmt::format("must be one of: {}", fmt::join(names, ", ")));
  }
  return s;
}

std::vector<double> SpecNode::quantities(const Dimension& expected) const {
  std::vector<double> out;
  for (const auto& item : items()) out.push_back(item.quantity(expected));
  return out;
}

Eigen::Vector3d SpecNode::vec3(const Dimension& expected) const {
  if (!node_->IsSequence() || node_->size() != 3) fail("must be a list of 3 values [x, y, z]");
  const auto v = quantities(expected);
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d SpecNode::mat3(const Dimension& expected) const {
  if (!node_->IsSequence() || node_->size() != 3) fail("must be a 3x3 list of rows");
  Eigen::Matrix3d m;
  const auto rows = items();
  for (int r = 0; r < 3; ++r) {
    if (!rows[r].is_sequence() || rows[r].size() != 3) rows[r].fail("each row must be a list of 3 values");
    const auto v = rows[r].quantities(expected);
    for (int c = 0; c < 3; ++c) m(r, c) = v[c];
  }
  return m;
}

double SpecNode::quantity_or(std::string_view key, const Dimension& expected, double fallback) const {
  const auto n = find(key);
  return n ? n->quantity(expected) : fallback;
}

double SpecNode::positive(std::string_view key, const Dimension& expected) const {
  const auto n = at(key);
  const double v = n.quantity(expected);
  if (!(v > 0)) n.fail(fmt::format("must be positive ({})", si_unit_name(expected)));
  return v;
}

double SpecNode::non_negative(std::string_view key, const Dimension& expected) const {
  const auto n = at(key);
  const double v = n.quantity(expected);
  if (!(v >= 0)) n.fail(fmt::format("must not be negative ({})", si_unit_name(expected)));
  return v;
}

std::string SpecNode::string_or(std::string_view key, std::string fallback) const {
  const auto n = find(key);
  return n ? n->string() : fallback;
}

bool SpecNode::boolean_or(std::string_view key, bool fallback) const {
  const auto n = find(key);
  return n ? n->boolean() : fallback;
}

SpecNode load_spec_text(const std::string& text, const std::string& file) {
  auto name = std::make_shared<const std::string>(file);
  check_yaml_subset(text, file);
  try {
    YAML::Node root = YAML::Load(text);
    return SpecNode(root, name, "");
  } catch (const YAML::Exception& e) {
    SourceLocation loc{file, 0, 0, ""};
    if (!e.mark.is_null()) {
      loc.line = e.mark.line + 1;
      loc.column = e.mark.column + 1;
    }
    throw InputError(loc, "", fmt::format("YAML syntax error: {}", e.msg));
  }
}

SpecNode load_spec_file(const std::string& path) {
  SpecNode root = load_spec_text(read_input_file(path), path);
  if (!root.is_map()) root.fail("the file must hold a YAML map at its top level");
  return root;
}

}  // namespace satlayout
