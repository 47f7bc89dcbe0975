#include "satlayout/io/spec_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace satlayout {

bool Bounds::holds(double v) const {
  if (min && !(min_exclusive ? v > *min : v >= *min)) return false;
  if (max && !(max_exclusive ? v < *max : v <= *max)) return false;
  return true;
}

FieldType FieldType::with_bounds(Bounds b) const {
  FieldType t = *this;
  t.bounds = std::move(b);
  return t;
}

FieldType FieldType::with_magnitude_limit(double limit) const {
  FieldType t = *this;
  t.magnitude_limit = limit;
  return t;
}

FieldType FieldType::positive() const {
  return with_bounds({0.0, std::nullopt, true, false, fmt::format("must be positive ({})", si_unit_name(dimension))});
}

FieldType FieldType::non_negative() const {
  return with_bounds(
      {0.0, std::nullopt, false, false, fmt::format("must not be negative ({})", si_unit_name(dimension))});
}

FieldType FieldType::above(double lo, std::string rule) const {
  return with_bounds({lo, std::nullopt, true, false, std::move(rule)});
}

FieldType FieldType::at_least(double lo, std::string rule) const {
  return with_bounds({lo, std::nullopt, false, false, std::move(rule)});
}

FieldType FieldType::in(double lo, double hi, std::string rule) const {
  return with_bounds({lo, hi, false, false, std::move(rule)});
}

FieldType FieldType::in_open_right(double lo, double hi, std::string rule) const {
  return with_bounds({lo, hi, false, true, std::move(rule)});
}

FieldType FieldType::items(std::optional<std::size_t> lo, std::optional<std::size_t> hi, std::string rule) const {
  FieldType t = *this;
  t.min_items = lo;
  t.max_items = hi;
  t.items_rule = std::move(rule);
  return t;
}

std::string FieldType::describe() const {
  switch (kind) {
    case FieldKind::quantity: return fmt::format("quantity ({})", si_unit_name(dimension));
    case FieldKind::angle_deg: return "angle (deg)";
    case FieldKind::number: return "number";
    case FieldKind::integer: return "integer";
    case FieldKind::boolean: return "boolean";
    case FieldKind::name: return "name";
    case FieldKind::text: return "text";
    case FieldKind::choice: return fmt::format("choice ({})", fmt::join(choices, ", "));
    case FieldKind::vec2: return fmt::format("vec2 ({})", si_unit_name(dimension));
    case FieldKind::vec3: return fmt::format("vec3 ({})", si_unit_name(dimension));
    case FieldKind::mat3: return fmt::format("mat3 ({})", si_unit_name(dimension));
    case FieldKind::list: return "list of " + item().describe();
    case FieldKind::map: return fmt::format("map {}", map->id);
    case FieldKind::dictionary: return "map of name to " + item().describe();
    case FieldKind::one_of: {
      std::vector<std::string> names;
      for (const auto& p : parts) names.push_back(p.describe());
      return fmt::format("one of [{}]", fmt::join(names, " | "));
    }
    case FieldKind::any: return "any";
  }
  return "?";
}

namespace fields {
namespace {
FieldType of(FieldKind k, const Dimension& d = dim::none) {
  FieldType t;
  t.kind = k;
  t.dimension = d;
  return t;
}
}  // namespace

FieldType quantity(const Dimension& d) { return of(FieldKind::quantity, d); }
FieldType angle_deg() { return of(FieldKind::angle_deg, dim::angle); }
FieldType number() { return of(FieldKind::number); }
FieldType integer() { return of(FieldKind::integer); }
FieldType boolean() { return of(FieldKind::boolean); }
FieldType name() { return of(FieldKind::name); }
FieldType text() { return of(FieldKind::text); }
FieldType choice(std::vector<std::string_view> words) {
  FieldType t = of(FieldKind::choice);
  t.choices = std::move(words);
  return t;
}
FieldType vec2(const Dimension& d) { return of(FieldKind::vec2, d); }
FieldType vec3(const Dimension& d) { return of(FieldKind::vec3, d); }
FieldType mat3(const Dimension& d) { return of(FieldKind::mat3, d); }
FieldType list(FieldType item) {
  FieldType t = of(FieldKind::list);
  t.parts.push_back(std::move(item));
  return t;
}
FieldType map(const MapDef& def) {
  FieldType t = of(FieldKind::map);
  t.map = &def;
  return t;
}
FieldType dictionary(FieldType value) {
  FieldType t = of(FieldKind::dictionary);
  t.parts.push_back(std::move(value));
  return t;
}
FieldType one_of(std::vector<FieldType> alternatives) {
  FieldType t = of(FieldKind::one_of);
  t.parts = std::move(alternatives);
  return t;
}
FieldType any() { return of(FieldKind::any); }
FieldType integer_or_auto(double lo, double hi, std::string rule) {
  return one_of({integer().in(lo, hi, rule), choice({"auto"})});
}
}  // namespace fields

Field note_field() { return opt("note", fields::text(), "free text for the reader of the file; ignored"); }

MapDef::MapDef(std::string_view id_, std::string title_, std::vector<Field> fields_, std::string_view discriminator_,
               std::vector<MapVariant> variants_)
    : id(id_),
      title(std::move(title_)),
      fields(std::move(fields_)),
      discriminator(discriminator_),
      variants(std::move(variants_)),
      as_type(fields::map(*this)) {
  for (std::size_t i = 0; i < fields.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (fields[i].key == fields[k].key)
        throw std::logic_error(fmt::format("field definitions of {}: key {} declared twice", id, fields[i].key));
  for (const auto& v : variants)
    for (const auto key : v.keys)
      if (!find(key))
        throw std::logic_error(fmt::format("field definitions of {}: variant {} names the undeclared key {}", id,
                                           v.word, key));
}

const Field* MapDef::find(std::string_view key) const {
  for (const auto& f : fields)
    if (f.key == key) return &f;
  return nullptr;
}

const MapVariant* MapDef::variant(std::string_view word) const {
  for (const auto& v : variants)
    if (v.word == word) return &v;
  return nullptr;
}

std::vector<std::string_view> MapDef::keys() const {
  std::vector<std::string_view> out;
  for (const auto& f : fields) out.push_back(f.key);
  return out;
}

std::vector<Field> MapDef::fields_without(const std::vector<std::string_view>& left_out) const {
  std::vector<Field> out;
  for (const auto& f : fields)
    if (std::find(left_out.begin(), left_out.end(), f.key) == left_out.end()) out.push_back(f);
  return out;
}

}  // namespace satlayout
