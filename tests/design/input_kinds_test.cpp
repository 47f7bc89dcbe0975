#include "satlayout/design/input_kinds.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "../support/run_command.hpp"

using namespace satlayout;
using namespace satlayout::testing;

namespace {
std::string committed(const std::string& kind) { return read_text(source_path("schemas/" + kind + ".schema.json")); }
}  // namespace

TEST(InputKinds, EveryInputKindIsListedOnce) {
  std::set<std::string_view> names;
  for (const auto& k : design::input_kinds()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    EXPECT_EQ(design::find_input_kind(k.name), &k);
  }
  for (const char* kind : {"parts", "thrusters", "thruster-design", "maneuver", "layout", "layout-result", "bus-design",
                           "mission", "mission-profile", "thermal", "harness"})
    EXPECT_TRUE(names.count(kind)) << kind;
  EXPECT_EQ(design::find_input_kind("nothing"), nullptr);
}

// The files under schemas/ (for editors) are the generated ones, and there is
// no file of a kind that does not exist. scripts/update-schemas.sh rewrites them.
TEST(InputKinds, TheCommittedSchemasAreTheGeneratedOnes) {
  std::set<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(source_path("schemas")))
    if (e.path().extension() == ".json") files.insert(e.path().filename().string());
  std::set<std::string> expected;
  for (const auto& k : design::input_kinds()) {
    const std::string name(k.name);
    expected.insert(name + ".schema.json");
    EXPECT_EQ(committed(name), design::input_kind_schema(k))
        << "schemas/" << name << ".schema.json is stale: run scripts/update-schemas.sh";
  }
  EXPECT_EQ(files, expected);
}

TEST(InputKinds, TheSchemaCommandPrintsAKindsSchemaAndTheList) {
  const auto parts = run_satlayout("schema parts");
  EXPECT_EQ(parts.exit_code, 0) << parts.err;
  EXPECT_EQ(parts.out, committed("parts"));
  const auto list = run_satlayout("schema --list");
  EXPECT_EQ(list.exit_code, 0) << list.err;
  for (const auto& k : design::input_kinds()) EXPECT_NE(list.out.find(std::string(k.name) + " "), std::string::npos);
  const auto dir = temp_dir("schema-cmd");
  const auto out = dir / "mission.schema.json";
  const auto written = run_satlayout("schema mission --out '" + out.string() + "'");
  EXPECT_EQ(written.exit_code, 0) << written.err;
  EXPECT_EQ(read_text(out), committed("mission"));
  const auto bad = run_satlayout("schema nothing");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no such input kind (one of: parts, thrusters,"), std::string::npos) << bad.err;
  std::filesystem::remove_all(dir);
}
