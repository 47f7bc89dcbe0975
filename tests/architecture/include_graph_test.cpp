// The folders of src/satlayout form layers; an #include may point only down.
// The build enforces the same order by linking (src/satlayout/CMakeLists.txt);
// this test names the offending file and line, which a link error does not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Lower number = lower layer. Folders of equal rank must not include each other.
// Models of one rank (thrusters, layout; attitude, thruster_design, bus,
// propulsion, thermal, harness) are independent of each other; the typed API
// (api) sits above the writers and the pipeline (design) above it.
const std::map<std::string, int> kLayer = {
    {"core", 0},      {"io", 1},     {"mass", 2},
    {"thrusters", 3}, {"layout", 3},
    {"attitude", 4},  {"thruster_design", 4}, {"bus", 4}, {"propulsion", 4}, {"thermal", 4}, {"harness", 4},
    {"optimize", 5},  {"report", 6}, {"api", 7}, {"design", 8},
};

struct Edge {
  std::string from, to, where;
};

std::vector<Edge> include_edges(const fs::path& root) {
  std::vector<Edge> edges;
  const std::regex inc(R"re(^\s*#\s*include\s*"satlayout/([a-z_]+)/)re");
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const auto ext = entry.path().extension();
    if (ext != ".hpp" && ext != ".cpp") continue;
    const std::string from = fs::relative(entry.path(), root).begin()->string();
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      std::smatch m;
      if (std::regex_search(line, m, inc) && m[1] != from)
        edges.push_back({from, m[1], entry.path().string() + ":" + std::to_string(n)});
    }
  }
  return edges;
}

fs::path source_root() { return fs::path(SATLAYOUT_SOURCE_DIR) / "src" / "satlayout"; }

}  // namespace

TEST(IncludeGraph, EveryFolderIsALayer) {
  for (const auto& entry : fs::directory_iterator(source_root()))
    if (entry.is_directory()) {
      EXPECT_TRUE(kLayer.count(entry.path().filename().string()))
          << entry.path() << " is not in the layer table";
    }
}

TEST(IncludeGraph, IncludesPointOnlyDown) {
  const auto edges = include_edges(source_root());
  ASSERT_FALSE(edges.empty());
  for (const auto& e : edges) {
    ASSERT_TRUE(kLayer.count(e.from) && kLayer.count(e.to)) << e.where;
    EXPECT_LT(kLayer.at(e.to), kLayer.at(e.from))
        << e.where << ": " << e.from << " includes " << e.to << " (layer order "
        << "see kLayer)";
  }
}

TEST(IncludeGraph, FolderGraphHasNoCycle) {
  std::map<std::string, std::set<std::string>> graph;
  for (const auto& e : include_edges(source_root())) graph[e.from].insert(e.to);
  // Depth-first search with colours; a grey node reached again is a cycle.
  std::map<std::string, int> colour;
  std::vector<std::string> path;
  std::function<bool(const std::string&)> visit = [&](const std::string& n) {
    colour[n] = 1;
    path.push_back(n);
    for (const auto& m : graph[n]) {
      if (colour[m] == 1) { path.push_back(m); return true; }
      if (colour[m] == 0 && visit(m)) return true;
    }
    colour[n] = 2;
    path.pop_back();
    return false;
  };
  for (const auto& [n, _] : graph) {
    if (colour[n] == 0 && visit(n)) {
      std::string cycle;
      for (const auto& p : path) cycle += p + " -> ";
      FAIL() << "include cycle: " << cycle;
    }
  }
}
