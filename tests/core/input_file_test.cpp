#include "satlayout/core/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "satlayout/core/error.hpp"

using namespace satlayout;
namespace fs = std::filesystem;

namespace {

std::string rule_of(const std::string& path, std::size_t max = kMaxInputFileBytes) {
  try {
    read_input_file(path, max);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, path);
    return e.rule();
  }
  return "";
}

fs::path scratch() {
  auto d = fs::temp_directory_path() / ("satlayout-input-file-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(InputFile, ReadsARegularFileWhole) {
  const auto p = scratch() / "a.yaml";
  std::ofstream(p, std::ios::binary) << std::string("a: 1\n\0b", 7);
  EXPECT_EQ(read_input_file(p.string()), std::string("a: 1\n\0b", 7));
}

TEST(InputFile, RefusesDevicesFifosAndFoldersAtOnce) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(rule_of("/dev/zero").find("regular file"), std::string::npos);
  EXPECT_NE(rule_of("/dev/urandom").find("regular file"), std::string::npos);
  const auto fifo = scratch() / "fifo";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // No writer: opening must not block, and the FIFO is refused.
  EXPECT_NE(rule_of(fifo.string()).find("regular file"), std::string::npos);
  EXPECT_NE(rule_of(scratch().string()).find("folder"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(InputFile, RefusesAFileAboveTheLimit) {
  const auto p = scratch() / "big.yaml";
  std::ofstream(p, std::ios::binary) << std::string(101, 'x');
  EXPECT_EQ(read_input_file(p.string(), 101).size(), 101u);
  EXPECT_NE(rule_of(p.string(), 100).find("larger than the limit of 100 bytes"), std::string::npos);
}

TEST(InputFile, MissingFileNamesTheReason) {
  EXPECT_NE(rule_of("/nonexistent/x.yaml").find("No such file"), std::string::npos);
}
