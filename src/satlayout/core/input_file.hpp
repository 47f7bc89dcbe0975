#pragma once
// Reading an input file with limits: it must be a regular file (not a FIFO,
// a device such as /dev/zero or a folder) of at most kMaxInputFileBytes, and
// it is read with that limit, so no input can make the tool read without end.

#include <cstddef>
#include <string>

namespace satlayout {

// 64 MiB: the largest input the tool reads (docs/hardening.md). The bundled
// examples are a few kB.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

// The whole file. Throws InputError naming the file and the rule when it
// cannot be opened, is not a regular file or exceeds max_bytes.
std::string read_input_file(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace satlayout
