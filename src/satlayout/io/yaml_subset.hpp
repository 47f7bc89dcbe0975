#pragma once
// The YAML subset satlayout reads (docs/hardening.md): UTF-8 text without
// control bytes (tab, LF and CR aside), one document of maps,
// lists and scalars. Refused, with file:line:column: complex (non-scalar) or
// null map keys, tags (!!str, !custom), anchors and aliases (&a, *a), more
// than one document, nesting deeper than kMaxYamlDepth, more than
// kMaxYamlNodes nodes, scalars that are not valid UTF-8, hold a NUL or are
// longer than kMaxScalarBytes.

#include <cstddef>
#include <string>
#include <string_view>

namespace satlayout {

inline constexpr int kMaxYamlDepth = 64;
inline constexpr std::size_t kMaxScalarBytes = 4096;
// Nodes (scalars, lists, maps) of one file, counted on the parser's events
// before any tree is built: the tree takes about 0.5 kB a node, so this
// bounds the memory a file can make the reader use (about 0.5 GB) whatever
// its size within the 64 MiB limit.
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;

// Throws InputError at the first construct outside the subset; syntax errors
// are left to the parser that follows (this pass stops quietly at them).
void check_yaml_subset(const std::string& text, const std::string& file);

// True when s is well-formed UTF-8 (no overlong forms, no surrogates, at
// most U+10FFFF).
bool is_valid_utf8(std::string_view s);

}  // namespace satlayout
