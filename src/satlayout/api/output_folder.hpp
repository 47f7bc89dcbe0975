#pragma once
// The output folder of a capability's files: made before a long run starts,
// so that a bad folder fails at once, as OutputFolderError (core/error.hpp),
// never as a CLI error.

#include <filesystem>

namespace satlayout::api {

// Creates `dir` (and its parents) when missing; "" means the current folder.
// Throws OutputFolderError naming the folder and the reason.
std::filesystem::path prepare_output_folder(const std::filesystem::path& dir);

}  // namespace satlayout::api
