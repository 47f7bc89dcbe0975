#pragma once
// The one mechanism that maps an enum to the words of the input and output
// files. Each enum that is read or written declares, next to its definition,
// one constexpr table and a function that ADL finds:
//
//   enum class Symmetry { none, x, y, z };
//   inline constexpr EnumNames<Symmetry, 4> kSymmetryNames{
//       "symmetry", {{{Symmetry::none, "none"}, {Symmetry::x, "x"}, {Symmetry::y, "y"}, {Symmetry::z, "z"}}}};
//   constexpr const auto& enum_names(Symmetry) { return kSymmetryNames; }
//
// Readers (SpecNode::choice_of), writers (enum_name) and the JSON Schema
// (the choices of a field) all take the words from that table.

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

namespace satlayout {

template <class E, std::size_t N>
struct EnumNames {
  std::string_view what;  //!< what the enum is, for messages ("allocation method")
  std::array<std::pair<E, std::string_view>, N> names;
};

template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) { enum_names(e).names; };

// The word of e (the first one the table gives it).
template <NamedEnum E>
constexpr std::string_view enum_name(E e) {
  for (const auto& [value, name] : enum_names(E{}).names)
    if (value == e) return name;
  return "?";
}

// The value whose word is `text`, or nullopt.
template <NamedEnum E>
constexpr std::optional<E> find_enum(std::string_view text) {
  for (const auto& [value, name] : enum_names(E{}).names)
    if (name == text) return value;
  return std::nullopt;
}

// Every word, in the table's order.
template <NamedEnum E>
const std::vector<std::string_view>& enum_choices() {
  static const std::vector<std::string_view> words = [] {
    std::vector<std::string_view> out;
    for (const auto& entry : enum_names(E{}).names) out.push_back(entry.second);
    return out;
  }();
  return words;
}

// The value whose word is `text`; std::invalid_argument naming the choices
// otherwise ("unknown allocation method 'qp' (pinv, redistributed, lp)").
template <NamedEnum E>
E parse_enum(std::string_view text) {
  if (const auto e = find_enum<E>(text)) return *e;
  throw std::invalid_argument(
      fmt::format("unknown {} '{}' ({})", enum_names(E{}).what, text, fmt::join(enum_choices<E>(), ", ")));
}

}  // namespace satlayout
