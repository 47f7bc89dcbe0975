#include "satlayout/io/spec_node.hpp"

#include "satlayout/core/input_file.hpp"
#include "satlayout/core/physical_limits.hpp"
#include "satlayout/core/units.hpp"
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

// Decimal notation only (core/units): std::stod would also read 0x10 as 16.
bool parse_plain_number(const std::string& s, double& out) {
  return !s.empty() && parse_decimal_prefix(s, out) == s.size();
}

// Non-finite values and values beyond the physical bound of their dimension
// are refused here, where every quantity is read, so none reaches the numerics.
void check_magnitude(const SpecNode& n, double v, const Dimension& d, std::optional<double> declared_limit = {}) {
  if (!std::isfinite(v)) n.fail("must be finite");
  if (const auto limit = declared_limit ? declared_limit : magnitude_limit(d); limit && !(std::abs(v) <= *limit))
    n.fail(fmt::format("must not exceed {:g} {} in magnitude (the physical bound for this quantity)", *limit,
                       si_unit_name(d)));
}

}  // namespace

SpecNode::SpecNode(const YAML::Node& node, std::shared_ptr<const std::string> file, std::string key_path,
                   const FieldType* type)
    : node_(std::make_unique<YAML::Node>(node)), file_(std::move(file)), key_path_(std::move(key_path)), type_(type) {}
SpecNode::~SpecNode() = default;
SpecNode::SpecNode(const SpecNode& o)
    : node_(std::make_unique<YAML::Node>(*o.node_)), file_(o.file_), key_path_(o.key_path_), type_(o.type_) {}
SpecNode& SpecNode::operator=(const SpecNode& o) {
  if (this != &o) {
    node_ = std::make_unique<YAML::Node>(*o.node_);
    file_ = o.file_;
    key_path_ = o.key_path_;
    type_ = o.type_;
  }
  return *this;
}

SpecNode SpecNode::typed(const FieldType& type) const {
  return SpecNode(*node_, file_, key_path_, type_ ? type_ : &type);
}

SpecNode SpecNode::typed(const MapDef& def) const { return typed(def.as_type); }

const FieldType* SpecNode::declared(FieldKind kind, const Dimension* d, std::string_view what) const {
  if (!type_) return nullptr;
  const auto matches = [&](const FieldType& t) { return t.kind == kind && (!d || t.dimension == *d); };
  if (matches(*type_)) return type_;
  if (type_->kind == FieldKind::one_of)
    for (const auto& alternative : type_->parts)
      if (matches(alternative)) return &alternative;
  throw std::logic_error(fmt::format("field definitions: {} in {} is read as {} but declared as {}",
                                     key_path_.empty() ? "(root)" : key_path_, *file_, what, type_->describe()));
}

const Field& SpecNode::declared_key(std::string_view key) const {
  const FieldType* m = declared(FieldKind::map, nullptr, fmt::format("a map with the key {}", key));
  const Field* f = m->map->find(key);
  if (!f)
    throw std::logic_error(fmt::format("field definitions: {} reads the key {} that map {} does not declare",
                                       key_path_.empty() ? "(root)" : key_path_, key, m->map->id));
  return *f;
}

const FieldType* SpecNode::member_type(std::string_view key) const {
  if (!type_) return nullptr;
  const auto is_dictionary = [](const FieldType& t) { return t.kind == FieldKind::dictionary; };
  if (is_dictionary(*type_)) return &type_->item();
  if (type_->kind == FieldKind::one_of)
    for (const auto& alternative : type_->parts)
      if (is_dictionary(alternative)) return &alternative.item();
  return &declared_key(key).type;
}

void SpecNode::check_bounds(const FieldType* t, double v) const {
  if (t && !t->bounds.empty() && !t->bounds.holds(v)) fail(t->bounds.rule);
}

InputIssue SpecNode::issue(const std::string& rule) const { return {location(), value_for_message(), rule}; }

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
  constexpr std::size_t kShown = 60;
  if (node_->IsScalar()) {
    // A file that is one scalar is not data (a text file given for a YAML
    // one): an error never echoes a file's content.
    if (key_path_.empty()) return "";
    const std::string& s = node_->Scalar();
    if (s.size() <= kShown + 20) return s;
    std::size_t cut = kShown;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xc0) == 0x80) --cut;  // a whole UTF-8 character
    return fmt::format("{}... ({} bytes)", s.substr(0, cut), s.size());
  }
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

bool SpecNode::declares(std::string_view key) const {
  if (!type_ || type_->kind == FieldKind::dictionary) return true;
  const FieldType* m = declared(FieldKind::map, nullptr, "a map");
  return m->map->find(key) != nullptr;
}

bool SpecNode::has(std::string_view key) const {
  member_type(key);
  if (!node_->IsMap()) return false;
  const auto child = (*node_)[std::string(key)];
  return child.IsDefined() && !child.IsNull();
}

SpecNode SpecNode::at(std::string_view key) const {
  const FieldType* child_type = member_type(key);
  if (!node_->IsMap()) fail(fmt::format("must be a map with the key '{}'", key));
  const auto child = (*node_)[std::string(key)];
  if (!child.IsDefined() || child.IsNull()) {
    SourceLocation loc = location();
    loc.key = child_path(key_path_, key);
    throw InputError(loc, "", "required key is missing");
  }
  return SpecNode(child, file_, child_path(key_path_, key), child_type);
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

std::vector<std::pair<std::string, SpecNode>> SpecNode::entries() const {
  const FieldType* t = declared(FieldKind::dictionary, nullptr, "a map of names to values");
  if (!node_->IsMap()) fail("must be a map of names to values");
  std::vector<std::pair<std::string, SpecNode>> out;
  std::set<std::string> seen;
  for (const auto& kv : *node_) {
    const SpecNode key_node(kv.first, file_, key_path_, nullptr);
    const std::string key = key_node.raw_text();
    const SpecNode key_at(kv.first, file_, child_path(key_path_, key));
    if (!seen.insert(key).second) throw InputError(key_at.location(), "", "duplicate key");
    if (const auto rule = broken_name_rule(key)) key_at.fail(*rule);  // a key is a name (core/name_rule)
    out.emplace_back(key, SpecNode(kv.second, file_, child_path(key_path_, key), t ? &t->item() : nullptr));
  }
  if (t && ((t->min_items && out.size() < *t->min_items) || (t->max_items && out.size() > *t->max_items)))
    fail(t->items_rule);
  return out;
}

void SpecNode::allow_keys(const MapDef& def) const {
  if (!type_) type_ = &def.as_type;
  if (declared(FieldKind::map, nullptr, fmt::format("map {}", def.id))->map != &def)
    throw std::logic_error(fmt::format("field definitions: {} is read as map {} but declared as {}", key_path_, def.id,
                                       type_->describe()));
  check_keys(def.keys());
  check_free_text(def);
}

// Free text no reader may ever read (a note, a description) is text all the same.
void SpecNode::check_free_text(const MapDef& def) const {
  for (const auto& kv : *node_) {
    const Field* f = def.find(kv.first.Scalar());
    if (f && f->type.kind == FieldKind::text && !kv.second.IsScalar()) at(kv.first.Scalar()).fail("must be a single value (text)");
  }
}

std::string SpecNode::allow_variant_keys(const MapDef& def) const {
  if (!type_) type_ = &def.as_type;
  if (declared(FieldKind::map, nullptr, fmt::format("map {}", def.id))->map != &def)
    throw std::logic_error(fmt::format("field definitions: {} is read as map {} but declared as {}", key_path_, def.id,
                                       type_->describe()));
  const std::string word = at(def.discriminator).raw_text();
  const MapVariant* v = def.variant(word);
  if (!v) {
    std::vector<std::string_view> words;
    for (const auto& x : def.variants) words.push_back(x.word);
    at(def.discriminator).fail(fmt::format("must be one of: {}", fmt::join(words, ", ")));
  }
  check_keys(v->keys);
  check_free_text(def);
  return word;
}

void SpecNode::check_keys(const std::vector<std::string_view>& allowed) const {
  if (!node_->IsMap()) fail("must be a map");
  std::set<std::string> seen;
  for (const auto& kv : *node_) {
    const std::string key = kv.first.as<std::string>();
    const SpecNode key_node(kv.first, file_, child_path(key_path_, key));
    if (!seen.insert(key).second) throw InputError(key_node.location(), "", "duplicate key");
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      throw InputError(key_node.location(), "",
                       fmt::format("unknown key (allowed here: {})", fmt::join(allowed, ", ")));
    }
  }
}

std::vector<SpecNode> SpecNode::items() const {
  const FieldType* t = declared(FieldKind::list, nullptr, "a list");
  const auto out = raw_items(t ? &t->item() : nullptr);
  if (t && ((t->min_items && out.size() < *t->min_items) || (t->max_items && out.size() > *t->max_items)))
    fail(t->items_rule);
  return out;
}

std::vector<SpecNode> SpecNode::raw_items(const FieldType* item_type) const {
  if (!node_->IsSequence()) fail("must be a list");
  std::vector<SpecNode> out;
  std::size_t i = 0;
  for (const auto& item : *node_) out.emplace_back(item, file_, fmt::format("{}[{}]", key_path_, i++), item_type);
  return out;
}

std::size_t SpecNode::size() const { return node_->size(); }

std::string SpecNode::raw_text() const {
  if (!node_->IsScalar()) fail("must be a single value");
  return node_->Scalar();
}

// The scalar as written, whatever its declared kind (a reader looks for a
// word such as `auto` or `any` before reading the value).
std::string SpecNode::text() const { return raw_text(); }

std::string SpecNode::string() const {
  if (type_ && type_->kind != FieldKind::name) declared(FieldKind::text, nullptr, "text");
  const std::string s = raw_text();
  if (s.empty()) fail("must not be empty");
  return s;
}

double SpecNode::raw_number() const {
  double v = 0;
  if (!parse_plain_number(raw_text(), v)) fail("must be a number");
  if (!std::isfinite(v)) fail("must be finite");
  return v;
}

double SpecNode::number() const {
  const FieldType* t = declared(FieldKind::number, nullptr, "a number");
  const double v = raw_number();
  check_bounds(t, v);
  return v;
}

long long SpecNode::integer() const {
  const FieldType* t = declared(FieldKind::integer, nullptr, "an integer");
  const double v = raw_number();
  if (v != std::floor(v) || std::abs(v) > 9e15) fail("must be a whole number");
  check_bounds(t, v);
  return static_cast<long long>(v);
}

bool SpecNode::boolean() const {
  declared(FieldKind::boolean, nullptr, "a boolean");
  const std::string s = raw_text();
  if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  fail("must be true or false");
}

double SpecNode::quantity(const Dimension& expected) const {
  const FieldType* t = declared(FieldKind::quantity, &expected, fmt::format("a quantity ({})", si_unit_name(expected)));
  const double v = raw_quantity(expected, t ? t->magnitude_limit : std::nullopt);
  check_bounds(t, v);
  return v;
}

double SpecNode::raw_quantity(const Dimension& expected, std::optional<double> limit) const {
  const std::string s = raw_text();
  double v = 0;
  if (!parse_plain_number(s, v)) {
    try {
      v = parse_quantity(s, expected);
    } catch (const std::invalid_argument& e) {
      fail(e.what());
    }
  }
  check_magnitude(*this, v, expected, limit);
  return v;
}

double SpecNode::angle_deg() const {
  declared(FieldKind::angle_deg, nullptr, "an angle in degrees");
  const std::string s = raw_text();
  double v = 0;
  if (!parse_plain_number(s, v)) return raw_quantity(dim::angle);
  if (!std::isfinite(v)) fail("must be finite");
  // Bounded in degrees first, so 1e308 deg does not overflow on conversion.
  if (!(std::abs(v) <= kMaxAngle * 180.0 / std::numbers::pi))
    fail(fmt::format("must not exceed {:g} deg in magnitude (the physical bound for this quantity)",
                     kMaxAngle * 180.0 / std::numbers::pi));
  return v * std::numbers::pi / 180.0;
}

std::string SpecNode::name() const {
  declared(FieldKind::name, nullptr, "a name");
  const std::string s = raw_text();
  if (const auto rule = broken_name_rule(s)) fail(*rule);
  return s;
}

std::string SpecNode::choice(const std::vector<std::string_view>& choices) const {
  // A one_of may hold several choices (`any` or a face): the one with these words.
  const bool among = type_ && type_->kind == FieldKind::one_of &&
                     std::any_of(type_->parts.begin(), type_->parts.end(), [&](const FieldType& p) {
                       return p.kind == FieldKind::choice && p.choices == choices;
                     });
  if (const FieldType* t = declared(FieldKind::choice, nullptr, fmt::format("a choice ({})", fmt::join(choices, ", ")));
      t && !among && t->choices != choices)
    throw std::logic_error(fmt::format("field definitions: {} is read as a choice of ({}) but declared as {}",
                                       key_path_, fmt::join(choices, ", "), t->describe()));
  const std::string s = raw_text();
  if (std::find(choices.begin(), choices.end(), s) == choices.end())
    fail(fmt::format("must be one of: {}", fmt::join(choices, ", ")));
  return s;
}

std::vector<double> SpecNode::raw_quantities(const Dimension& expected) const {
  std::vector<double> out;
  for (const auto& item : raw_items(nullptr)) out.push_back(item.raw_quantity(expected));
  return out;
}

std::vector<double> SpecNode::quantities(const Dimension& expected) const {
  if (const FieldType* t = declared(FieldKind::list, nullptr, "a list of quantities");
      t && !(t->item().kind == FieldKind::quantity && t->item().dimension == expected))
    throw std::logic_error(fmt::format("field definitions: {} is read as a list of quantities ({}) but declared as {}",
                                       key_path_, si_unit_name(expected), t->describe()));
  std::vector<double> out;
  for (const auto& item : items()) out.push_back(item.quantity(expected));
  return out;
}

Eigen::Vector2d SpecNode::vec2(const Dimension& expected) const {
  const FieldType* t = declared(FieldKind::vec2, &expected, fmt::format("[x, y] ({})", si_unit_name(expected)));
  if (!node_->IsSequence() || node_->size() != 2) fail("must be a list of 2 values [x, y]");
  const auto v = raw_quantities(expected);
  for (const double x : v) check_bounds(t, x);
  return {v[0], v[1]};
}

Eigen::Vector3d SpecNode::vec3(const Dimension& expected) const {
  const FieldType* t = declared(FieldKind::vec3, &expected, fmt::format("[x, y, z] ({})", si_unit_name(expected)));
  if (!node_->IsSequence() || node_->size() != 3) fail("must be a list of 3 values [x, y, z]");
  const auto v = raw_quantities(expected);
  for (const double x : v) check_bounds(t, x);
  return {v[0], v[1], v[2]};
}

Eigen::Matrix3d SpecNode::mat3(const Dimension& expected) const {
  declared(FieldKind::mat3, &expected, fmt::format("a 3x3 matrix ({})", si_unit_name(expected)));
  if (!node_->IsSequence() || node_->size() != 3) fail("must be a 3x3 list of rows");
  Eigen::Matrix3d m;
  const auto rows = raw_items(nullptr);
  for (int r = 0; r < 3; ++r) {
    if (!rows[r].is_sequence() || rows[r].size() != 3) rows[r].fail("each row must be a list of 3 values");
    const auto v = rows[r].raw_quantities(expected);
    for (int c = 0; c < 3; ++c) m(r, c) = v[c];
  }
  return m;
}

double SpecNode::quantity_or(std::string_view key, const Dimension& expected, double fallback) const {
  const auto n = find(key);
  return n ? n->quantity(expected) : fallback;
}

// Declared fields hold the bound themselves (the accessor enforces it):
// these shorthands then check that the declaration says what they say.
double SpecNode::positive(std::string_view key, const Dimension& expected) const {
  const auto n = at(key);
  const FieldType bound = fields::quantity(expected).positive();
  // Within a one_of the quantity alternative carries the bound.
  const FieldType* t = n.declared(FieldKind::quantity, &expected, "a positive quantity");
  if (t && !(t->bounds == bound.bounds))
    throw std::logic_error(fmt::format("field definitions: {} is read as positive but declared with other bounds",
                                       n.key_path_));
  const double v = n.quantity(expected);
  if (!(v > 0)) n.fail(bound.bounds.rule);
  return v;
}

double SpecNode::non_negative(std::string_view key, const Dimension& expected) const {
  const auto n = at(key);
  const FieldType bound = fields::quantity(expected).non_negative();
  // Within a one_of the quantity alternative carries the bound.
  const FieldType* t = n.declared(FieldKind::quantity, &expected, "a non-negative quantity");
  if (t && !(t->bounds == bound.bounds))
    throw std::logic_error(fmt::format("field definitions: {} is read as non-negative but declared with other bounds",
                                       n.key_path_));
  const double v = n.quantity(expected);
  if (!(v >= 0)) n.fail(bound.bounds.rule);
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
