#pragma once
// Field definitions of the input files: each map of each input kind declares
// its keys once, with the kind of value, whether it is required, its bounds
// and a one-line description with the unit. The readers read through them
// (SpecNode::allow_keys takes the map's definition; a node read from a
// defined map knows its field, and each accessor checks that the field was
// declared with that kind and enforces the declared bounds with the declared
// rule), and the JSON Schema of every kind is generated from them
// (io/spec_schema). So the schema and the reader cannot drift apart: a
// reader that reads an undeclared key, or a key as another kind, stops with
// a std::logic_error (a bug, exit 1) in the first test that reads it.
//
//   const MapDef& thruster_fields() {
//     static const MapDef def{"thruster", "one thruster", {
//         req("name", fields::name(), "unique name of the thruster"),
//         opt("max_thrust", fields::quantity(dim::force).positive(), "F_max [N]; default: thruster_defaults"),
//     }};
//     return def;
//   }

#include "satlayout/core/enum_names.hpp"
#include "satlayout/core/units.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace satlayout {

enum class FieldKind {
  quantity,   //!< a number (SI) or "<number> <unit>" of one dimension
  angle_deg,  //!< an angle whose bare number is in degrees (keys named *_deg)
  number,     //!< a plain number, no unit
  integer,    //!< a whole number
  boolean,    //!< true / false (also yes, no, on, off)
  name,       //!< a name: at most kMaxNameBytes, no control characters
  text,       //!< a non-empty string (paths, descriptions)
  choice,     //!< one of a list of words
  vec2,       //!< [x, y] quantities
  vec3,       //!< [x, y, z] quantities
  mat3,       //!< 3 rows of 3 quantities
  list,       //!< a list of items of one type
  map,        //!< a map defined by a MapDef
  dictionary, //!< a map from names (free keys) to values of one type (`dissipation: {nominal: 120 W}`)
  one_of,     //!< one of several types (the reader tells them apart)
  any,        //!< accepted and not read (keys a result file carries)
};

// Bounds of a number (of every element of a vector): the reader's rule,
// enforced where the value is read and given to the schema.
struct Bounds {
  std::optional<double> min, max;
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::string rule;  //!< the message when broken
  bool empty() const { return !min && !max; }
  bool holds(double v) const;
  friend bool operator==(const Bounds&, const Bounds&) = default;
};

struct MapDef;

class FieldType {
 public:
  FieldKind kind = FieldKind::any;
  Dimension dimension;                      //!< quantity, angle_deg (angle), vectors' elements
  Bounds bounds;                            //!< number, integer, quantity, vectors' elements
  std::vector<std::string_view> choices;    //!< choice
  std::vector<FieldType> parts;             //!< list, dictionary: its item (value); one_of: the alternatives
  const MapDef* map = nullptr;              //!< map
  std::optional<std::size_t> min_items, max_items;  //!< list (items), dictionary (entries)
  std::string items_rule;                   //!< list, dictionary: the message when min/max_items is broken
  //! quantity: replaces the physical magnitude bound of its dimension
  //! (core/physical_limits) for a quantity of another scale than the body's
  //! (an orbit raise of hundreds of km against the 1 km of body lengths).
  std::optional<double> magnitude_limit;

  // Modifiers, chainable: fields::quantity(dim::mass).positive().
  FieldType positive() const;      //!< > 0, "must be positive (unit)"
  FieldType non_negative() const;  //!< >= 0, "must not be negative (unit)"
  FieldType above(double lo, std::string rule) const;     //!< > lo
  FieldType at_least(double lo, std::string rule) const;  //!< >= lo
  FieldType in(double lo, double hi, std::string rule) const;  //!< [lo, hi]
  FieldType in_open_right(double lo, double hi, std::string rule) const;  //!< [lo, hi)
  FieldType with_bounds(Bounds b) const;
  FieldType with_magnitude_limit(double limit) const;  //!< quantity: |v| <= limit instead of the physical bound
  FieldType items(std::optional<std::size_t> lo, std::optional<std::size_t> hi, std::string rule) const;

  const FieldType& item() const { return parts.front(); }
  std::string describe() const;  //!< "quantity (N)", "list of map thruster", ... for messages
};

namespace fields {
FieldType quantity(const Dimension& d);
FieldType angle_deg();
FieldType number();
FieldType integer();
FieldType boolean();
FieldType name();
FieldType text();
FieldType choice(std::vector<std::string_view> words);
template <NamedEnum E>
FieldType choice_of() {
  return choice(enum_choices<E>());
}
FieldType vec2(const Dimension& d);
FieldType vec3(const Dimension& d);
FieldType mat3(const Dimension& d);
FieldType list(FieldType item);
FieldType map(const MapDef& def);
// A map whose keys are names of the user's choosing, each value of type `value`.
FieldType dictionary(FieldType value);
FieldType one_of(std::vector<FieldType> alternatives);
FieldType any();
// An integer in [lo, hi] or the word `auto`; `rule` for both ("must lie in [1, 64] or be auto").
FieldType integer_or_auto(double lo, double hi, std::string rule);
}  // namespace fields

struct Field {
  std::string_view key;
  FieldType type;
  bool required = false;
  std::string description;  //!< one line, with the unit
};

inline Field req(std::string_view key, FieldType type, std::string description) {
  return {key, std::move(type), true, std::move(description)};
}
inline Field opt(std::string_view key, FieldType type, std::string description) {
  return {key, std::move(type), false, std::move(description)};
}
// The free-text `note` most maps take.
Field note_field();

// A map whose allowed keys depend on the word of its discriminator key (a
// part's `shape`): each variant lists its keys and the ones it requires.
struct MapVariant {
  std::string_view word;
  std::vector<std::string_view> keys;
  std::vector<std::string_view> required;
};

struct MapDef {
  MapDef(std::string_view id, std::string title, std::vector<Field> fields, std::string_view discriminator = {},
         std::vector<MapVariant> variants = {});
  MapDef(const MapDef&) = delete;
  MapDef& operator=(const MapDef&) = delete;

  std::string_view id;  //!< names it in the schema's $defs ("thruster")
  std::string title;    //!< one line
  std::vector<Field> fields;
  std::string_view discriminator;
  std::vector<MapVariant> variants;
  FieldType as_type;  //!< fields::map(*this): the type of a node holding this map

  const Field* find(std::string_view key) const;
  const MapVariant* variant(std::string_view word) const;
  std::vector<std::string_view> keys() const;
  // The fields with `keys` left out (for a map defined as another less some
  // keys: a thruster design block inside a mission, which the pipeline
  // completes with body and com).
  std::vector<Field> fields_without(const std::vector<std::string_view>& keys) const;
};

}  // namespace satlayout
