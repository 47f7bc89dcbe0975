// The output folder of a capability: made with its parents; a folder that
// cannot be made is an OutputFolderError naming it (never a CLI error).
#include <gtest/gtest.h>

#include "../support/run_command.hpp"
#include "satlayout/api/output_folder.hpp"
#include "satlayout/core/error.hpp"

#include <filesystem>
#include <fstream>

using namespace satlayout;
namespace fs = std::filesystem;

TEST(OutputFolder, MakesTheFolderAndItsParents) {
  const fs::path root = satlayout::testing::temp_dir("api-out");
  fs::remove_all(root / "a");
  EXPECT_EQ(api::prepare_output_folder(root / "a" / "b"), root / "a" / "b");
  EXPECT_TRUE(fs::is_directory(root / "a" / "b"));
  EXPECT_EQ(api::prepare_output_folder(""), fs::path("."));
}

TEST(OutputFolder, AFileInTheWayIsAnOutputFolderError) {
  const fs::path root = satlayout::testing::temp_dir("api-out");
  std::ofstream(root / "plain-file") << "x";
  try {
    api::prepare_output_folder(root / "plain-file" / "sub");
    FAIL() << "no error";
  } catch (const OutputFolderError& e) {
    EXPECT_EQ(e.folder(), (root / "plain-file" / "sub").string());
    EXPECT_NE(std::string(e.what()).find("cannot create the output folder"), std::string::npos) << e.what();
  }
}
