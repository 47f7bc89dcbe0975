// Issue 39, item 2, through the CLI: output folders that cannot hurt. A run
// never removes or writes through a symbolic link inside --out; two runs
// into one folder: the second fails at once naming it, the first's output
// is whole; staging folders of a killed run go at the next run, also where
// it reuses a stage; an unusable --out is exit 2 for every command.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "../support/run_command.hpp"
#include "../support/signal_child.hpp"
#include "../support/small_mission.hpp"

using namespace satlayout::testing;
namespace fs = std::filesystem;

namespace {

std::string example(const std::string& f) { return source_path("examples/" + f); }

fs::path fresh(const std::string& tag) {
  const auto d = temp_dir("outfolder-" + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A user's folder outside --out, with files named as the tool's.
fs::path users_folder(const fs::path& base) {
  const auto d = base / "user";
  fs::create_directories(d);
  for (const char* f : {"summary.json", "error.svg", "m5.txt"}) std::ofstream(d / f) << "the user's";
  return d;
}

void expect_untouched(const fs::path& user) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(user)) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"summary.json", "error.svg", "m5.txt"}));
  for (const auto& n : names) EXPECT_EQ(read_text(user / n), "the user's") << n;
}

std::string simulate_args(const fs::path& out, bool compare) {
  return "thrusters simulate '" + example("thrusters/reference-6.yaml") + "' '" + example("maneuvers/slew-5deg.yaml") +
         "' --quiet --out '" + out.string() + "'" +
         (compare ? " --compare '" + example("thrusters/geo-12.yaml") + "'" : "");
}

// The set in dir is whole: its manifest lists exactly the files there (the
// lock file and the manifest aside, and `ignore`d subfolders), no staging folder.
void expect_whole_set(const fs::path& dir, const std::set<std::string>& ignore = {}) {
  std::set<std::string> listed, present;
  std::istringstream manifest(read_text(dir / ".satlayout-manifest"));
  for (std::string line; std::getline(manifest, line);)
    if (!line.empty() && line[0] != '#') listed.insert(line);
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const auto rel = fs::relative(e.path(), dir).generic_string();
    EXPECT_EQ(rel.find(".satlayout-staging-"), std::string::npos) << rel;
    if (e.is_regular_file() && rel != ".satlayout-manifest" && rel != ".satlayout-lock" &&
        !ignore.count(rel.substr(0, rel.find('/'))))
      present.insert(rel);
  }
  EXPECT_EQ(listed, present) << dir;
}

}  // namespace

// A run folder inside --out (compare/) replaced by a link to a user's folder
// holding files of the same names: nothing outside is removed or written.
TEST(OutputFolderCli, ARunFolderReplacedByALinkIsNeverFollowed) {
  const auto base = fresh("run-link");
  const auto out = base / "out";
  const auto user = users_folder(base);
  ASSERT_EQ(run_satlayout(simulate_args(out, true)).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "compare" / "summary.json"));
  fs::remove_all(out / "compare");
  fs::create_directory_symlink(user, out / "compare");
  // Without --compare the old compare/ files are stale: none is removed through the link.
  const auto plain = run_satlayout(simulate_args(out, false));
  EXPECT_EQ(plain.exit_code, 0) << plain.err;
  expect_untouched(user);
  // With it, the new compare/ files cannot be placed: exit 2, naming the link.
  const auto again = run_satlayout(simulate_args(out, true));
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_NE(again.err.find("symbolic link"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find((out / "compare").string()), std::string::npos) << again.err;
  expect_untouched(user);
  EXPECT_TRUE(fs::is_symlink(out / "compare"));
}

// A link to a user's folder plus the manifest line `vd/m5.txt`: the file outside survives.
TEST(OutputFolderCli, AManifestLineBelowALinkRemovesNothingOutside) {
  const auto base = fresh("manifest-link");
  const auto out = base / "out";
  const auto user = users_folder(base);
  ASSERT_EQ(run_satlayout(simulate_args(out, false)).exit_code, 0);
  fs::create_directory_symlink(user, out / "vd");
  std::ofstream(out / ".satlayout-manifest", std::ios::app) << "vd/m5.txt\nvd/summary.json\n";
  const auto r = run_satlayout(simulate_args(out, false));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  expect_untouched(user);
  expect_whole_set(out, {"vd"});
}

// Two `design` runs into one --out: the second fails at once (exit 2, naming
// the folder and the first run), the first finishes with a whole output.
TEST(OutputFolderCli, ASecondRunIntoABusyFolderFailsAtOnce) {
  const auto base = fresh("busy");
  const auto out = base / "out";
  const auto mission = write_temp_file("busy-mission.yaml", small_mission_text("busy", 3000, 40, "slew-5deg.yaml"));
  const pid_t first = start_satlayout({"design", mission.string(), "--quiet", "--out", out.string()});
  // The first run holds the lock from its start, before it makes out/stages.
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(out / "stages")) {
    ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60)) << "the first run never took the lock";
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto s0 = std::chrono::steady_clock::now();
  const auto second = run_satlayout("design '" + mission.string() + "' --quiet --out '" + out.string() + "'");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find("in use by another satlayout run"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find(out.string()), std::string::npos) << second.err;
  EXPECT_NE(second.err.find(std::to_string(first)), std::string::npos) << second.err;
  EXPECT_LT(seconds, 10.0) << "the second run must fail at once, not after its work";
  const int code = wait_exit_code(first);
  EXPECT_TRUE(code == 0 || code == 3) << code;
  ASSERT_TRUE(fs::exists(out / "design.json"));
  expect_whole_set(out, {"stages"});
  for (const char* stage : {"bus", "thrusters", "analyze", "simulate"}) {
    SCOPED_TRACE(stage);
    ASSERT_TRUE(fs::exists(out / "stages" / stage / "stage.json"));
    expect_whole_set(out / "stages" / stage);
  }
  EXPECT_TRUE(fs::exists(out / "stages" / "bus" / "result.json"));
  // Free again once the first run is over.
  const auto third = run_satlayout("design '" + mission.string() + "' --quiet --out '" + out.string() + "'");
  EXPECT_TRUE(third.exit_code == 0 || third.exit_code == 3) << third.err;
}

// A staging folder left by a killed run goes at the next run into that
// folder, also in a stage folder the next run reuses unchanged.
TEST(OutputFolderCli, LeftoverStagingFoldersAreRemovedAtTheNextRun) {
  const auto base = fresh("leftover");
  const auto out = base / "out";
  const auto mission = write_temp_file("leftover-mission.yaml", small_mission_text("leftover", 300, 5, "slew-5deg.yaml"));
  const std::string design = "design '" + mission.string() + "' --quiet --out '" + out.string() + "'";
  const auto first = run_satlayout(design);
  ASSERT_TRUE(first.exit_code == 0 || first.exit_code == 3) << first.err;
  for (const fs::path& d : {out, out / "stages" / "bus", out / "stages" / "simulate"}) {
    fs::create_directories(d / ".satlayout-staging-k1ll3d" / "plans");
    std::ofstream(d / ".satlayout-staging-k1ll3d" / "plans" / "floor1.svg") << "half written";
  }
  const auto second = run_satlayout(design);
  EXPECT_EQ(second.exit_code, first.exit_code) << second.err;
  const auto timing = nlohmann::json::parse(read_text(out / "timing.json"));
  for (const char* stage : {"bus", "simulate"}) EXPECT_TRUE(timing["stages"][stage]["reused"].get<bool>()) << stage;
  for (const fs::path& d : {out, out / "stages" / "bus", out / "stages" / "simulate"})
    EXPECT_FALSE(fs::exists(d / ".satlayout-staging-k1ll3d")) << d;
}

// --out a regular file (or below one): exit 2 naming it, for every command.
TEST(OutputFolderCli, AnUnusableOutIsExitTwoForEveryCommand) {
  const auto base = fresh("unusable");
  const auto file = base / "a-file";
  std::ofstream(file) << "not a folder";
  const std::string f = "'" + file.string() + "'", below = "'" + (file / "x.json").string() + "'";
  const std::string design_file = example("thrusters/study-t.yaml");
  const auto mission = write_temp_file("unusable-mission.yaml", small_mission_text("unusable", 300, 5, "slew-5deg.yaml"));
  const std::string commands[] = {
      "massprops '" + example("parts/geo-bus.yaml") + "' --out " + below,
      "layout optimize '" + example("layout/teng-2010.yaml") + "' --runs 1 --max-evaluations 200 --quiet --out " + f,
      "layout design '" + example("layout/geo-comsat.yaml") + "' --runs 1 --quiet --out " + f,
      "thrusters analyze '" + example("thrusters/reference-6.yaml") + "' --out " + below,
      "thrusters analyze '" + example("thrusters/reference-6.yaml") + "' --svg " + below,
      "thrusters allocate '" + example("thrusters/reference-6.yaml") + "' --torque 1,0,0 --out " + below,
      "thrusters optimize '" + design_file + "' --generations 2 --population 8 --quiet --out " + f,
      "thrusters study '" + design_file + "' --counts 6 --algorithms de --runs 1 --generations 2 --population 8 --quiet --out " + f,
      "thrusters compare '" + example("thrusters/reference-6.yaml") + "' '" + example("thrusters/reference-6.yaml") +
          "' --demands '" + design_file + "' --out " + f,
      "thrusters simulate '" + example("thrusters/reference-6.yaml") + "' '" + example("maneuvers/slew-5deg.yaml") +
          "' --quiet --out " + f,
      "design '" + mission.string() + "' --quiet --out " + f,
  };
  for (const auto& c : commands) {
    const auto r = run_satlayout_in("timeout 300 ", c);
    EXPECT_EQ(r.exit_code, 2) << c << "\n" << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << c << "\n" << r.err;
  }
  EXPECT_EQ(read_text(file), "not a folder");
}
