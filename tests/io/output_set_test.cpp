#include "satlayout/io/output_set.hpp"

#include "satlayout/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <vector>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

using namespace satlayout;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& tag) {
  auto d = fs::temp_directory_path() / ("satlayout-output-set-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The entries of the folder, hidden ones included, but for the lock file
// (io/output_folder: it stays, as the lock of the folder).
std::set<std::string> listing(const fs::path& d) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(d))
    if (e.path().filename() != kLockName) out.insert(e.path().filename().string());
  return out;
}

// A user's folder outside the output folder, with files named as the tool's.
fs::path users_folder(const std::string& tag) {
  const auto d = fresh_dir(tag + "-user");
  fs::create_directories(d);
  std::ofstream(d / "m5.txt") << "the user's";
  std::ofstream(d / "summary.json") << "the user's";
  std::ofstream(d / "plot.svg") << "the user's";
  return d;
}

// A run's set: result.json naming the run, and one SVG per face, each
// holding the run's tag so a mixed set is visible.
void write_run(const fs::path& dir, const std::string& run, const std::vector<std::string>& faces,
               const std::function<void(const std::string&)>& hook = {}) {
  OutputSet set(dir, "result.json");
  for (const auto& f : faces) set.add(f + ".svg", run);
  set.add("result.json", run);
  set.commit(hook);
}

}  // namespace

TEST(OutputSet, SecondRunWithAnotherSpecLeavesNoFileOfTheFirst) {
  const auto dir = fresh_dir("second");
  write_run(dir, "run-1", {"deck", "floor2"});
  EXPECT_EQ(listing(dir), (std::set<std::string>{"deck.svg", "floor2.svg", "result.json", kManifestName}));
  write_run(dir, "run-2", {"panel"});
  EXPECT_EQ(listing(dir), (std::set<std::string>{"panel.svg", "result.json", kManifestName}));
  EXPECT_EQ(read(dir / "result.json"), "run-2");
  EXPECT_EQ(read(dir / "panel.svg"), "run-2");
  EXPECT_EQ(OutputSet::manifest(dir), (std::vector<std::string>{"panel.svg", "result.json"}));
}

TEST(OutputSet, NeverRemovesAFileItDidNotWrite) {
  const auto dir = fresh_dir("foreign");
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine";
  std::ofstream(dir / "deck.svg") << "user's own picture";
  write_run(dir, "run-1", {"floor"});
  write_run(dir, "run-2", {"panel"});
  EXPECT_EQ(read(dir / "notes.txt"), "mine");
  EXPECT_EQ(read(dir / "deck.svg"), "user's own picture");
  EXPECT_FALSE(fs::exists(dir / "floor.svg"));
}

TEST(OutputSet, InterruptionBetweenRenamesNeverLeavesAMixedSet) {
  // Interrupt the second run before each of its renames in turn: the folder
  // then has no result.json (the set reads as incomplete) or a complete set
  // of one run, never result.json beside a file of another run.
  const std::vector<std::string> first_faces{"deck", "floor2"}, second_faces{"deck", "panel", "tray"};
  for (int stop = 0; stop < 4; ++stop) {
    const auto dir = fresh_dir("interrupt" + std::to_string(stop));
    write_run(dir, "run-1", first_faces);
    int renames = 0;
    EXPECT_THROW(write_run(dir, "run-2", second_faces,
                           [&](const std::string&) {
                             if (renames++ == stop) throw std::runtime_error("interrupted");
                           }),
                 std::runtime_error);
    EXPECT_FALSE(fs::exists(dir / "result.json")) << stop;
    for (const auto& name : listing(dir))
      EXPECT_EQ(name.rfind(kStagingPrefix, 0), std::string::npos) << "staging folder left: " << name;
    // The next run cleans up everything the interrupted runs wrote.
    write_run(dir, "run-3", {"solo"});
    EXPECT_EQ(listing(dir), (std::set<std::string>{"solo.svg", "result.json", kManifestName})) << stop;
    for (const auto& name : listing(dir))
      if (name != kManifestName) {
        EXPECT_EQ(read(dir / name), "run-3");
      }
  }
}

TEST(OutputSet, NothingChangesUntilCommit) {
  const auto dir = fresh_dir("uncommitted");
  write_run(dir, "run-1", {"deck"});
  {
    OutputSet set(dir, "result.json");
    set.add("deck.svg", "run-2");
    set.add("result.json", "run-2");
    // destroyed without commit: an error or a signal before the run succeeded
  }
  EXPECT_EQ(listing(dir), (std::set<std::string>{"deck.svg", "result.json", kManifestName}));
  EXPECT_EQ(read(dir / "result.json"), "run-1");
  EXPECT_EQ(read(dir / "deck.svg"), "run-1");
}

TEST(OutputSet, RefusesUnsafeNamesAndAMissingMainFile) {
  const auto dir = fresh_dir("names");
  OutputSet set(dir, "result.json");
  EXPECT_THROW(set.add("../escape.svg", "x"), std::invalid_argument);
  EXPECT_THROW(set.add(".hidden", "x"), std::invalid_argument);
  EXPECT_THROW(set.add("", "x"), std::invalid_argument);
  set.add("a.svg", "x");
  EXPECT_THROW(set.add("a.svg", "y"), std::invalid_argument);
  EXPECT_THROW(set.commit(), std::logic_error);
  EXPECT_FALSE(fs::exists(dir / "a.svg"));
}

TEST(OutputSet, SubfoldersAreOneSetWithTheirStaleFilesRemoved) {
  const auto dir = fresh_dir("subfolders");
  {
    OutputSet set(dir, "summary.json");
    set.add("compare/summary.json", "run-1");
    set.add("compare/deep/plot.svg", "run-1");
    set.add("summary.json", "run-1");
    set.commit();
  }
  EXPECT_EQ(read(dir / "compare/deep/plot.svg"), "run-1");
  fs::create_directories(dir / "notes");
  { std::ofstream(dir / "notes" / "mine.txt") << "the user's"; }
  {
    OutputSet set(dir, "summary.json");
    set.add("other/summary.json", "run-2");
    set.add("summary.json", "run-2");
    set.commit();
  }
  // The first run's subfolders went with their files; the user's stayed.
  EXPECT_FALSE(fs::exists(dir / "compare"));
  EXPECT_EQ(read(dir / "other/summary.json"), "run-2");
  EXPECT_EQ(read(dir / "notes/mine.txt"), "the user's");
  EXPECT_EQ(OutputSet::manifest(dir), (std::vector<std::string>{"other/summary.json", "summary.json"}));
  OutputSet set(dir, "summary.json");
  for (const char* bad : {"a//b.svg", "/abs.svg", "sub/", "sub/../x.svg", "sub/.hidden", "a/./b"})
    EXPECT_THROW(set.add(bad, "x"), std::invalid_argument) << bad;
}

TEST(OutputSet, DiscardRemovesOnlyTheToolsSet) {
  const auto dir = fresh_dir("discard");
  write_run(dir, "run-1", {"deck", "wall"});
  { std::ofstream(dir / "mine.txt") << "the user's"; }
  OutputSet::discard(dir, "result.json");
  EXPECT_EQ(listing(dir), (std::set<std::string>{"mine.txt"}));
  fs::remove(dir / "mine.txt");
  write_run(dir, "run-1", {"deck"});
  OutputSet::discard(dir, "result.json");
  EXPECT_EQ(listing(dir), std::set<std::string>{});  // only the lock file of the folder stays
  // A set inside a folder this process holds has no lock file: left empty, it goes.
  const OutputFolder held(dir);
  write_run(dir / "stage", "run-1", {"deck"});
  OutputSet::discard(dir / "stage", "result.json");
  EXPECT_FALSE(fs::exists(dir / "stage"));
}

// Issue 39: a run folder inside --out replaced by a symbolic link to a
// user's folder: the next runs remove nothing through it and write nothing
// into it; a new file that needs that folder is refused (exit 2) before any
// new file moves in.
TEST(OutputSet, ARunFolderReplacedByALinkIsNeverFollowed) {
  const auto dir = fresh_dir("run-link");
  const auto user = users_folder("run-link");
  {
    OutputSet set(dir, "summary.json");
    set.add("launch/summary.json", "run-1");
    set.add("launch/plot.svg", "run-1");
    set.add("summary.json", "run-1");
    set.commit();
  }
  fs::remove_all(dir / "launch");
  fs::create_directory_symlink(user, dir / "launch");
  {
    OutputSet set(dir, "summary.json");  // the stale launch/ files: not removed through the link
    set.add("other/summary.json", "run-2");
    set.add("summary.json", "run-2");
    set.commit();
  }
  EXPECT_EQ(read(dir / "summary.json"), "run-2");
  {
    OutputSet set(dir, "summary.json");  // a new file below the link: refused
    set.add("launch/summary.json", "run-3");
    set.add("summary.json", "run-3");
    EXPECT_THROW(set.commit(), OutputPathError);
  }
  EXPECT_FALSE(fs::exists(dir / "summary.json"));  // the set reads as incomplete
  for (const char* f : {"m5.txt", "summary.json", "plot.svg"}) EXPECT_EQ(read(user / f), "the user's") << f;
  EXPECT_EQ(std::distance(fs::directory_iterator(user), fs::directory_iterator()), 3);
}

// Issue 39: a symbolic link to a user's folder plus a manifest line
// `vd/m5.txt`: the file outside survives.
TEST(OutputSet, AManifestEntryBelowALinkIsNeverRemoved) {
  const auto dir = fresh_dir("manifest-link");
  const auto user = users_folder("manifest-link");
  write_run(dir, "run-1", {"deck"});
  fs::create_directory_symlink(user, dir / "vd");
  { std::ofstream(dir / kManifestName, std::ios::app) << "vd/m5.txt\nvd/summary.json\n"; }
  write_run(dir, "run-2", {"panel"});
  OutputSet::discard(dir, "result.json");
  EXPECT_EQ(read(user / "m5.txt"), "the user's");
  EXPECT_EQ(read(user / "summary.json"), "the user's");
  EXPECT_TRUE(fs::is_symlink(dir / "vd"));  // not the tool's to remove
}

TEST(OutputSet, AManifestThatIsALinkIsNotRead) {
  const auto dir = fresh_dir("manifest-is-link");
  const auto user = users_folder("manifest-is-link");
  fs::create_directories(dir);
  std::ofstream(user / "list") << "m5.txt\n";
  fs::create_symlink(user / "list", dir / kManifestName);
  std::ofstream(dir / "m5.txt") << "the user's own, in --out";
  write_run(dir, "run-1", {"deck"});
  EXPECT_EQ(read(dir / "m5.txt"), "the user's own, in --out");
  EXPECT_EQ(read(user / "m5.txt"), "the user's");
}

TEST(StagedFiles, RenamesOnlyWhenEveryFileWasStaged) {
  const auto dir = fresh_dir("staged");
  fs::create_directories(dir);
  std::ofstream(dir / "report.json") << "old";
  {
    StagedFiles files;
    files.stage((dir / "picture.svg").string(), "new");
    EXPECT_THROW(files.stage((dir / "missing" / "report.json").string(), "new"), std::runtime_error);
  }
  EXPECT_EQ(listing(dir), (std::set<std::string>{"report.json"}));
  EXPECT_EQ(read(dir / "report.json"), "old");
  StagedFiles files;
  files.stage((dir / "picture.svg").string(), "new");
  files.stage((dir / "report.json").string(), "new");
  files.commit();
  EXPECT_EQ(read(dir / "picture.svg"), "new");
  EXPECT_EQ(read(dir / "report.json"), "new");
  EXPECT_EQ(listing(dir).size(), 2u);
}
