#pragma once
// Output files are written whole or not at all: the text goes to a temporary
// file in the same folder, is flushed, then renamed over the target.

#include <stdexcept>
#include <string>

namespace satlayout {

// An output path the tool cannot use: a folder that cannot be made or
// opened, a file where a folder is needed, a symbolic link inside an output
// folder, a folder busy with another run. A usage problem: the CLI's error
// mapping (apps/satlayout/main.cpp) turns it into exit status 2 for every
// command. Failures while writing (a full disk) stay std::runtime_error (1).
class OutputPathError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// True when errno `err` from creating or opening an output path means the
// path is unusable (missing parent, not a folder, no permission, read-only,
// a link) rather than a failure of the system while writing.
bool is_unusable_path_error(int err);

// Throws OutputPathError when the folder of `path` cannot take the file,
// std::runtime_error (naming the path and the system's reason) on a write
// failure.
void write_file_atomically(const std::string& path, const std::string& contents);

// Writes to stdout when path is empty or "-", atomically to the file otherwise.
void write_output(const std::string& path, const std::string& contents);

}  // namespace satlayout
