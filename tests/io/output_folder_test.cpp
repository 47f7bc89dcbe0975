#include "satlayout/io/output_folder.hpp"

#include "satlayout/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace satlayout;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& tag) {
  auto d = fs::temp_directory_path() / ("satlayout-output-folder-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A user's folder outside the output folder, with files the tool must never touch.
fs::path users_folder(const std::string& tag) {
  const auto d = fresh_dir(tag + "-user");
  fs::create_directories(d);
  std::ofstream(d / "m5.txt") << "the user's";
  std::ofstream(d / "summary.json") << "the user's";
  return d;
}

// Runs `f` in a child process; its exit code (0 = f returned true).
template <class F>
int in_child(F&& f) {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(f() ? 0 : 1);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100;
}

}  // namespace

TEST(OutputFolder, ASecondProcessFailsAtOnceNamingTheFolder) {
  const auto dir = fresh_dir("busy");
  const OutputFolder held(dir);
  const int code = in_child([&] {
    try {
      OutputFolder second(dir);
      return false;
    } catch (const OutputPathError& e) {
      const std::string what = e.what();
      return what.find(dir.string()) != std::string::npos && what.find("in use by another satlayout run") != std::string::npos &&
             what.find(std::to_string(::getppid())) != std::string::npos;
    }
  });
  EXPECT_EQ(code, 0) << "the second process must get OutputPathError naming the folder and the holder";
}

TEST(OutputFolder, TheLockGoesWithTheLastHolder) {
  const auto dir = fresh_dir("release");
  { const OutputFolder held(dir); }
  EXPECT_EQ(in_child([&] {
              try {
                OutputFolder again(dir);
                return true;
              } catch (const OutputPathError&) {
                return false;
              }
            }),
            0);
}

TEST(OutputFolder, FoldersInsideAHeldOneShareItsLockAndHaveNoLockFile) {
  const auto dir = fresh_dir("nested");
  const OutputFolder top(dir);
  const OutputFolder stage(dir / "stages" / "bus");
  const OutputFolder same(dir);
  EXPECT_TRUE(fs::is_directory(dir / "stages" / "bus"));
  EXPECT_TRUE(fs::exists(dir / kLockName));
  EXPECT_FALSE(fs::exists(dir / "stages" / "bus" / kLockName));
}

TEST(OutputFolder, ALinkInsideAHeldFolderIsNeverFollowed) {
  const auto dir = fresh_dir("link");
  const auto user = users_folder("link");
  const OutputFolder top(dir);
  fs::create_directory_symlink(user, dir / "stages");
  try {
    OutputFolder stage(dir / "stages" / "bus");
    FAIL() << "a stage folder reached through a link";
  } catch (const OutputPathError& e) {
    EXPECT_NE(std::string(e.what()).find("symbolic link"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(user / "bus"));
  EXPECT_THROW(top.open_folder("stages/bus", true), OutputPathError);
  EXPECT_THROW(top.check_target("stages/summary.json"), OutputPathError);
  EXPECT_FALSE(top.remove_file("stages/m5.txt"));
  EXPECT_FALSE(top.remove_file("stages/summary.json"));
  EXPECT_EQ(read(user / "m5.txt"), "the user's");
  EXPECT_EQ(read(user / "summary.json"), "the user's");
}

TEST(OutputFolder, RemovingALinkRemovesTheLinkNotItsTarget) {
  const auto dir = fresh_dir("unlink");
  const auto user = users_folder("unlink");
  const OutputFolder top(dir);
  fs::create_symlink(user / "m5.txt", dir / "m5.txt");
  EXPECT_TRUE(top.remove_file("m5.txt"));
  EXPECT_FALSE(fs::exists(fs::symlink_status(dir / "m5.txt")));
  EXPECT_EQ(read(user / "m5.txt"), "the user's");
}

TEST(OutputFolder, RemovesEmptyParentsOnlyUpToItself) {
  const auto dir = fresh_dir("parents");
  const OutputFolder top(dir);
  fs::create_directories(dir / "a" / "b");
  std::ofstream(dir / "a" / "b" / "x.svg") << "x";
  std::ofstream(dir / "a" / "keep.txt") << "the user's";
  EXPECT_TRUE(top.remove_file("a/b/x.svg"));
  EXPECT_FALSE(fs::exists(dir / "a" / "b"));
  EXPECT_TRUE(fs::exists(dir / "a" / "keep.txt"));
  EXPECT_TRUE(fs::is_directory(dir));
}

TEST(OutputFolder, LeftoverStagingFoldersGoWithoutFollowingLinksInThem) {
  const auto dir = fresh_dir("leftovers");
  const auto user = users_folder("leftovers");
  fs::create_directories(dir / "stages" / "bus" / ".satlayout-staging-abc123" / "plans");
  std::ofstream(dir / "stages" / "bus" / ".satlayout-staging-abc123" / "plans" / "floor1.svg") << "x";
  fs::create_directory_symlink(user, dir / "stages" / "bus" / ".satlayout-staging-abc123" / "vd");
  fs::create_directories(dir / ".satlayout-staging-zzz999");
  std::ofstream(dir / "notes.txt") << "the user's";
  const OutputFolder top(dir);
  top.remove_leftovers();
  top.remove_leftovers("stages/bus");
  top.remove_leftovers("stages/missing");  // nothing there: no error
  EXPECT_FALSE(fs::exists(dir / ".satlayout-staging-zzz999"));
  EXPECT_FALSE(fs::exists(dir / "stages" / "bus" / ".satlayout-staging-abc123"));
  EXPECT_TRUE(fs::is_directory(dir / "stages" / "bus"));
  EXPECT_EQ(read(dir / "notes.txt"), "the user's");
  EXPECT_EQ(read(user / "m5.txt"), "the user's");
  EXPECT_EQ(read(user / "summary.json"), "the user's");
}

TEST(OutputFolder, AnUnusablePathIsAnOutputPathError) {
  const auto dir = fresh_dir("unusable");
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  EXPECT_THROW(OutputFolder(dir / "file"), OutputPathError);
  EXPECT_THROW(OutputFolder(dir / "file" / "below"), OutputPathError);
  EXPECT_THROW(write_file_atomically((dir / "no" / "such" / "x.json").string(), "x"), OutputPathError);
  EXPECT_THROW(write_file_atomically(dir.string(), "x"), OutputPathError);  // a folder where a file goes
}

TEST(OutputFolder, SetNamesArePlainRelativePaths) {
  for (const char* good : {"a.svg", "compare/summary.json", "launch-slew/error.svg"}) EXPECT_TRUE(is_set_name(good)) << good;
  for (const char* bad : {"", "../x", "/abs", "a//b", "a/", "./a", "a/./b", "a/../b", ".hidden", "a/.hidden",
                          "a/b/c/d/e/f/g/h/i/j"})
    EXPECT_FALSE(is_set_name(bad)) << bad;
}
