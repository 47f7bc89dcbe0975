#pragma once
// Output files are written whole or not at all: the text goes to a temporary
// file in the same folder, is flushed, then renamed over the target.

#include <string>

namespace satlayout {

// Throws std::runtime_error naming the path and the system's reason.
void write_file_atomically(const std::string& path, const std::string& contents);

// Writes to stdout when path is empty or "-", atomically to the file otherwise.
void write_output(const std::string& path, const std::string& contents);

}  // namespace satlayout
