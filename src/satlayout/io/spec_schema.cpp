#include "satlayout/io/spec_schema.hpp"

#include "satlayout/core/physical_limits.hpp"
#include "satlayout/io/spec_node.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <functional>
#include <map>
#include <numbers>
#include <stdexcept>

namespace satlayout {
namespace {

using Json = nlohmann::ordered_json;

// The decimal numbers the readers accept in a number or a quantity string.
constexpr std::string_view kNumber = R"([-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?)";
constexpr std::string_view kExponent = R"((?:\s*\^\s*\+?-?[0-9]+)?)";

// "mm|cm|m|..." for a unit that takes SI prefixes, else its name.
std::string names_of(const KnownUnit& u) {
  if (!u.takes_prefix) return std::string(u.name);
  std::vector<std::string> names{std::string(u.name)};
  for (const auto p : unit_prefixes()) names.push_back(fmt::format("{}{}", p, u.name));
  return fmt::format("{}", fmt::join(names, "|"));
}

// Any known unit term with an optional power (of a product or quotient:
// a unit with an offset, degC, stands alone and is not one).
std::string any_term() {
  std::vector<std::string> names;
  for (const auto& u : known_units())
    if (u.offset == 0) names.push_back(names_of(u));
  return fmt::format("(?:{}){}", fmt::join(names, "|"), kExponent);
}

// The single terms "u" or "u^k" (|k| <= 3) of exactly dimension d.
std::vector<std::string> single_terms(const Dimension& d) {
  std::vector<std::string> out;
  for (const auto& u : known_units())
    for (int k = -3; k <= 3; ++k) {
      if (k == 0 || !(u.dimension.pow(k) == d) || (u.offset != 0 && k != 1)) continue;
      const std::string power = k == 1 ? R"((?:\s*\^\s*\+?1)?)" : fmt::format(R"(\s*\^\s*{})", k > 0 ? fmt::format(R"(\+?{})", k) : std::to_string(k));
      out.push_back(fmt::format("(?:{}){}", names_of(u), power));
    }
  return out;
}

std::string def_name(const Dimension& d) {
  std::string s = d == dim::none ? "none" : si_unit_name(d);
  std::string out;
  for (const char c : s) {
    if (c == '*') out += '.';
    else if (c == '/') out += "_per_";
    else if (c != '^') out += c;
  }
  return "quantity_" + out;
}

class SchemaBuilder {
 public:
  Json type(const FieldType& t);
  Json map_schema(const MapDef& def);
  Json defs() const { return defs_; }

 private:
  Json ref(const std::string& name) { return Json{{"$ref", "#/$defs/" + name}}; }
  Json shared(const std::string& name, const std::function<Json()>& make);
  Json quantity(const Dimension& d, std::optional<double> limit = {});
  Json element(const FieldType& t);  // a vector's element: a quantity with t's bounds
  Json array_of(Json item, std::optional<std::size_t> lo, std::optional<std::size_t> hi);
  Json defs_ = Json::object();
  std::map<std::string, const MapDef*> maps_;  // each id names one definition
};

void add_bounds(Json& j, const Bounds& b) {
  if (b.min) j[b.min_exclusive ? "exclusiveMinimum" : "minimum"] = *b.min;
  if (b.max) j[b.max_exclusive ? "exclusiveMaximum" : "maximum"] = *b.max;
}

Json SchemaBuilder::shared(const std::string& name, const std::function<Json()>& make) {
  if (!defs_.contains(name)) {
    defs_[name] = nullptr;  // reserve the slot (and the order) before recursing
    defs_[name] = make();
  }
  return ref(name);
}

Json SchemaBuilder::quantity(const Dimension& d, std::optional<double> declared_limit) {
  const std::string name = declared_limit ? fmt::format("{}_within_{:g}", def_name(d), *declared_limit) : def_name(d);
  return shared(name, [&] {
    Json number{{"type", "number"}};
    if (const auto limit = declared_limit ? declared_limit : magnitude_limit(d)) {
      number["minimum"] = -*limit;
      number["maximum"] = *limit;
    }
    return Json{{"description", fmt::format("a number in {} (SI) or a string \"<number> <unit>\" of that dimension",
                                            si_unit_name(d))},
                {"anyOf", Json::array({number, Json{{"type", "string"}, {"pattern", quantity_pattern(d)}}})}};
  });
}

Json SchemaBuilder::element(const FieldType& t) {
  Json e = quantity(t.dimension);
  add_bounds(e, t.bounds);
  return e;
}

Json SchemaBuilder::array_of(Json item, std::optional<std::size_t> lo, std::optional<std::size_t> hi) {
  Json j{{"type", "array"}, {"items", std::move(item)}};
  if (lo) j["minItems"] = *lo;
  if (hi) j["maxItems"] = *hi;
  return j;
}

Json SchemaBuilder::type(const FieldType& t) {
  Json j;
  switch (t.kind) {
    case FieldKind::quantity: j = quantity(t.dimension, t.magnitude_limit); break;
    case FieldKind::angle_deg:
      j = shared("angle_deg", [] {
        return Json{{"description", "an angle: a bare number in degrees, or a string \"<number> <unit>\" (\"0.5 rad\")"},
                    {"anyOf", Json::array({Json{{"type", "number"},
                                                {"minimum", -kMaxAngle * 180 / std::numbers::pi},
                                                {"maximum", kMaxAngle * 180 / std::numbers::pi}},
                                           Json{{"type", "string"}, {"pattern", quantity_pattern(dim::angle)}}})}};
      });
      break;
    case FieldKind::number:
    case FieldKind::integer: {
      const bool whole = t.kind == FieldKind::integer;
      j = shared(whole ? "integer" : "number", [whole] {
        return Json{{"anyOf", Json::array({Json{{"type", whole ? "integer" : "number"}},
                                           Json{{"type", "string"}, {"pattern", number_pattern()}}})}};
      });
      break;
    }
    case FieldKind::boolean:
      j = shared("boolean", [] {
        return Json{{"anyOf", Json::array({Json{{"type", "boolean"}},
                                           Json{{"enum", Json::array({"true", "True", "yes", "on", "false", "False",
                                                                      "no", "off"})}}})}};
      });
      break;
    case FieldKind::name:
      j = shared("name", [] {
        return Json{{"description", fmt::format("a name: 1 to {} of A-Z a-z 0-9 _ . - (it names output files), not only dots",
                                                kMaxNameBytes)},
                    {"type", Json::array({"string", "number", "boolean"})},
                    {"pattern", std::string(kNamePattern)}};
      });
      break;
    case FieldKind::text:
      j = shared("text", [] { return Json{{"type", Json::array({"string", "number", "boolean"})}, {"minLength", 1}}; });
      break;
    case FieldKind::choice: j = Json{{"enum", t.choices}}; break;
    case FieldKind::vec2:
    case FieldKind::vec3: {
      const std::size_t n = t.kind == FieldKind::vec2 ? 2 : 3;
      return array_of(element(t), n, n);
    }
    case FieldKind::mat3: return array_of(array_of(element(t), 3, 3), 3, 3);
    case FieldKind::list: return array_of(type(t.item()), t.min_items, t.max_items);
    case FieldKind::map: {
      const std::string id(t.map->id);
      if (const auto [it, added] = maps_.emplace(id, t.map); !added && it->second != t.map)
        throw std::logic_error(fmt::format("field definitions: two maps named {}", id));
      return shared(id, [&] { return map_schema(*t.map); });
    }
    case FieldKind::dictionary: {
      Json d{{"type", "object"},
             {"additionalProperties", type(t.item())},
             {"propertyNames", Json{{"pattern", std::string(kNamePattern)}}}};
      if (t.min_items) d["minProperties"] = *t.min_items;
      if (t.max_items) d["maxProperties"] = *t.max_items;
      return d;
    }
    case FieldKind::one_of: {
      Json any = Json::array();
      for (const auto& p : t.parts) any.push_back(type(p));
      return Json{{"anyOf", any}};
    }
    case FieldKind::any: return Json::object();
  }
  add_bounds(j, t.bounds);
  return j;
}

Json SchemaBuilder::map_schema(const MapDef& def) {
  Json properties = Json::object();
  Json required = Json::array();
  for (const auto& f : def.fields) {
    Json p = type(f.type);
    if (!f.description.empty()) p["description"] = f.description;
    properties[std::string(f.key)] = std::move(p);
    if (f.required) required.push_back(f.key);
  }
  Json j{{"type", "object"}, {"title", def.title}, {"properties", properties}};
  if (!required.empty()) j["required"] = required;
  j["additionalProperties"] = false;
  if (!def.variants.empty()) {
    Json cases = Json::array();
    for (const auto& v : def.variants) {
      Json then = Json::object();
      then["propertyNames"] = Json{{"enum", v.keys}};
      if (!v.required.empty()) then["required"] = v.required;
      Json condition = Json::object();
      condition["properties"][std::string(def.discriminator)]["const"] = v.word;
      condition["required"] = Json::array({def.discriminator});
      cases.push_back(Json{{"if", condition}, {"then", then}});
    }
    j["allOf"] = cases;
  }
  return j;
}

}  // namespace

std::string number_pattern() { return fmt::format(R"(^\s*{}\s*$)", kNumber); }

std::string quantity_pattern(const Dimension& d) {
  const std::string term = any_term();
  const std::string compound = fmt::format(R"({0}(?:\s*[*/]\s*{0})+)", term);
  std::vector<std::string> units = single_terms(d);
  units.push_back(compound);
  return fmt::format(R"(^\s*{}\s*(?:{})?\s*$)", kNumber, fmt::join(units, "|"));
}

Json json_schema(const MapDef& root, std::string_view title) {
  SchemaBuilder b;
  Json body = b.map_schema(root);
  Json j{{"$schema", "https://json-schema.org/draft/2020-12/schema"}, {"title", title}};
  j["description"] = root.title;
  for (auto it = body.begin(); it != body.end(); ++it)
    if (it.key() != "title") j[it.key()] = it.value();
  j["$defs"] = b.defs();
  return j;
}

std::string json_schema_text(const MapDef& root, std::string_view title) {
  return json_schema(root, title).dump(2) + "\n";
}

}  // namespace satlayout
