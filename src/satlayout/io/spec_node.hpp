#pragma once
// Validated reading of YAML input files. A SpecNode is a YAML node that knows
// its file, its position and its key path, so every error it raises names
// "file:line:column: key.path = value: rule". Maps accept the keys of their
// field definitions (allow_keys, io/spec_fields.hpp); anything else is an
// error, as are duplicate keys. A node read from a defined map knows its
// field: each accessor checks that the field was declared with that kind (a
// std::logic_error, a bug, otherwise) and enforces the declared bounds.

#include "satlayout/core/name_rule.hpp"
#include "satlayout/core/error.hpp"
#include "satlayout/core/units.hpp"
#include "satlayout/io/spec_fields.hpp"

#include <Eigen/Dense>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace YAML {
class Node;
}

namespace satlayout {


class SpecNode {
 public:
  SpecNode(const YAML::Node& node, std::shared_ptr<const std::string> file, std::string key_path,
           const FieldType* type = nullptr);
  ~SpecNode();
  SpecNode(const SpecNode&);
  SpecNode& operator=(const SpecNode&);

  const std::string& key_path() const { return key_path_; }
  const std::string& file() const { return *file_; }
  SourceLocation location() const;
  // The declared field of this node; nullptr when read without definitions.
  const FieldType* type() const { return type_; }
  // This node read as `type` (an entry point of a reader: the root of an
  // input kind); a node that has its declaration already keeps it.
  SpecNode typed(const FieldType& type) const;
  SpecNode typed(const MapDef& def) const;

  bool is_map() const;
  bool is_sequence() const;
  bool is_scalar() const;
  bool is_null() const;

  // Map access. at() requires the key; find() returns nullopt when absent or null.
  bool has(std::string_view key) const;
  // Whether this map's definition has `key` (always, without definitions):
  // for a reader shared by kinds of which only some have the key.
  bool declares(std::string_view key) const;
  SpecNode at(std::string_view key) const;
  std::optional<SpecNode> find(std::string_view key) const;
  // Errors on keys outside `def` (naming them and the allowed set) and on
  // duplicate keys. Requires a map. A node without definitions takes `def`.
  void allow_keys(const MapDef& def) const;
  // For a map whose keys depend on its discriminator (def.variants): reads
  // the discriminator (one of the variants' words), checks the keys of that
  // variant and returns the word.
  std::string allow_variant_keys(const MapDef& def) const;
  std::vector<std::string> keys() const;
  // A dictionary (fields::dictionary): its entries in file order, each key
  // checked as a name (duplicates are errors) and each value a node of the
  // declared value type, at key path "map.key".
  std::vector<std::pair<std::string, SpecNode>> entries() const;

  // Sequence access.
  std::vector<SpecNode> items() const;
  std::size_t size() const;

  // Scalars.
  std::string text() const;  // the scalar as written
  std::string string() const;
  // A name (of a part, thruster, face, manoeuvre...) by core/name_rule:
  // [A-Za-z0-9_.-], 1 to 64 bytes, not only dots.
  std::string name() const;
  double number() const;  // a plain finite number, no unit
  long long integer() const;
  bool boolean() const;
  double quantity(const Dimension& expected) const;  // bare number = SI
  // An angle for keys named *_deg: a bare number is in degrees, as the key
  // says; a string carries its unit ("0.5 rad"). Returns radians.
  double angle_deg() const;
  // One of `choices` (which must be the declared ones); the error lists them.
  std::string choice(const std::vector<std::string_view>& choices) const;
  // One of the words of E's name table (core/enum_names.hpp).
  template <NamedEnum E>
  E choice_of() const {
    return *find_enum<E>(choice(enum_choices<E>()));
  }
  Eigen::Vector2d vec2(const Dimension& expected) const;
  Eigen::Vector3d vec3(const Dimension& expected) const;
  Eigen::Matrix3d mat3(const Dimension& expected) const;
  std::vector<double> quantities(const Dimension& expected) const;

  // Shorthands for map members.
  double quantity(std::string_view key, const Dimension& expected) const { return at(key).quantity(expected); }
  double quantity_or(std::string_view key, const Dimension& expected, double fallback) const;
  double positive(std::string_view key, const Dimension& expected) const;
  double non_negative(std::string_view key, const Dimension& expected) const;
  std::string string_or(std::string_view key, std::string fallback) const;
  bool boolean_or(std::string_view key, bool fallback) const;

  // Throws InputError at this node with its value and the rule.
  [[noreturn]] void fail(const std::string& rule) const;
  // The same, as an issue to collect.
  InputIssue issue(const std::string& rule) const;

 private:
  std::string value_for_message() const;
  // The declared type to read this node as a `kind` (of dimension `d`):
  // this node's, or the matching alternative of its one_of; nullptr without
  // definitions; std::logic_error when the definitions say otherwise.
  const FieldType* declared(FieldKind kind, const Dimension* d, std::string_view what) const;
  const Field& declared_key(std::string_view key) const;
  // The declared type of the member `key`: a map's field or a dictionary's value.
  const FieldType* member_type(std::string_view key) const;
  void check_keys(const std::vector<std::string_view>& allowed) const;
  void check_free_text(const MapDef& def) const;
  void check_bounds(const FieldType* t, double v) const;
  std::string raw_text() const;
  double raw_number() const;
  double raw_quantity(const Dimension& expected, std::optional<double> magnitude_limit = {}) const;
  std::vector<SpecNode> raw_items(const FieldType* item) const;
  std::vector<double> raw_quantities(const Dimension& expected) const;
  std::unique_ptr<YAML::Node> node_;
  std::shared_ptr<const std::string> file_;
  std::string key_path_;
  mutable const FieldType* type_ = nullptr;  // set by allow_keys on a node read without definitions
};

// Loads and parses a YAML file; a syntax error or a missing file is an
// InputError naming the file (and line for syntax errors). The file is read
// with read_input_file's limits and must keep to the YAML subset of
// yaml_subset.hpp.
SpecNode load_spec_file(const std::string& path);
// Parses YAML text; `file` is the name used in messages.
SpecNode load_spec_text(const std::string& text, const std::string& file);

}  // namespace satlayout
