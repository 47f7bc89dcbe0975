#pragma once
// Maps a model's field path ("components[2].mass", from a validate()
// function) back to the node of the file it was read from, so that a rule
// checked on the model is reported at file:line:column.

#include "satlayout/io/spec_node.hpp"

#include <functional>
#include <string>
#include <string_view>

namespace satlayout {

// The deepest node along `key_path` ("a.b[3].c") that the file has; `root`
// itself when not even the first key is there.
SpecNode locate(const SpecNode& root, std::string_view key_path);

// Runs `check` (a validate call); an InputError it throws is re-thrown with
// every issue at its located node, with the same rule. An issue that names a
// file other than root's, or a line, is kept as it is. `rename` may map the model's first
// key to the file's (e.g. "constraints" -> "requirements" in a result file).
void check_at_source(const SpecNode& root, const std::function<void()>& check,
                     const std::function<std::string(const std::string&)>& rename = {});

}  // namespace satlayout
