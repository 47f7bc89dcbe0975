#include "satlayout/api/output_folder.hpp"

#include "satlayout/core/error.hpp"

namespace satlayout::api {

std::filesystem::path prepare_output_folder(const std::filesystem::path& dir) {
  const std::filesystem::path d = dir.empty() ? "." : dir;
  std::error_code ec;
  std::filesystem::create_directories(d, ec);
  if (ec || !std::filesystem::is_directory(d))
    throw OutputFolderError(d.string(), ec ? ec.message() : "not a folder");
  return d;
}

}  // namespace satlayout::api
