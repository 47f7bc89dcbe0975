// The family's CSV rows and gap table: a row reads back as written (also a
// row of the earlier 11-column form), a bad row is refused with its file and
// line, and the table's rel and "within 1 %" follow their definition, with
// objectives below the inertia resolution counted as equal.
#include "family/family_table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace {

using namespace satlayout::layout_family;

std::string write_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("satlayout_family_table_" + name);
  std::ofstream(path) << text;
  return path.string();
}

FamilyOutcome outcome(const std::string& name, double objective, double known, double resolution = 0) {
  FamilyOutcome o;
  o.name = name;
  o.shape = FamilyShape::rect;
  o.n = 20;
  o.fill = 0.65;
  o.feasible = true;
  o.objective = objective;
  o.known_objective = known;
  o.resolution = resolution;
  return o;
}

TEST(FamilyTable, RelativeObjectiveRaisesBothToTheResolution) {
  EXPECT_DOUBLE_EQ(relative_objective(2.0, 1.0, 0), 1.0);
  EXPECT_NEAR(relative_objective(1.01, 1.0, 1e-4), 0.01, 1e-12);
  // Both at the zero optimum, at different round-off: no gap.
  EXPECT_DOUBLE_EQ(relative_objective(3.6e-13, 1.9e-15, 2e-4), 0.0);
  // A run that missed the zero optimum: judged against the resolution, not the round-off.
  EXPECT_DOUBLE_EQ(relative_objective(0.05, 1e-15, 2e-4), 0.05 / 2e-4 - 1);
  EXPECT_DOUBLE_EQ(relative_objective(0, 0, 0), 0.0);
}

TEST(FamilyTable, RowsReadBackAsWritten) {
  FamilyOutcome a = outcome("rect-n020-f0.65-s1", 1.8625027024821419, 5.2316109401378714, 0.000199215);
  a.wall = 1.252;
  a.cpu = 2.415;
  a.stop = "refine_work";
  FamilyOutcome b = outcome("circ-n010-f0.70-s2", 51.5, 60.25);
  b.shape = FamilyShape::circ;
  b.n = 10;
  b.fill = 0.7;
  b.feasible = false;
  b.most_violated = "overlap \"P1\", P2 (-0.00012 m)";
  const auto path = write_file("rows.csv", family_csv_header() + family_csv_row(a) + family_csv_row(b));
  const auto rows = read_family_csv(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].name, a.name);
  EXPECT_EQ(rows[0].shape, FamilyShape::rect);
  EXPECT_EQ(rows[0].n, 20);
  EXPECT_DOUBLE_EQ(rows[0].fill, 0.65);
  EXPECT_TRUE(rows[0].feasible);
  EXPECT_EQ(rows[0].objective, a.objective);  // 17 digits: exact
  EXPECT_EQ(rows[0].known_objective, a.known_objective);
  EXPECT_DOUBLE_EQ(rows[0].wall, 1.252);
  EXPECT_DOUBLE_EQ(rows[0].cpu, 2.415);
  EXPECT_EQ(rows[0].stop, "refine_work");
  EXPECT_DOUBLE_EQ(rows[0].resolution, 0.000199215);
  EXPECT_EQ(rows[1].shape, FamilyShape::circ);
  EXPECT_FALSE(rows[1].feasible);
  EXPECT_EQ(rows[1].most_violated, b.most_violated);
  EXPECT_DOUBLE_EQ(rows[1].resolution, 0.0);
}

TEST(FamilyTable, ReadsTheElevenColumnFormWithoutResolution) {
  const auto path = write_file("old.csv",
                               "name,shape,n,fill,feasible,objective,known_objective,wall_s,cpu_s,stop,most_violated\n"
                               "rect-n010-f0.65-s1,rect,10,0.65,1,2.7316155170779055,10.104346949694001,8.499,16.005,"
                               "stall,\"\"\n");
  const auto rows = read_family_csv(path);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].objective, 2.7316155170779055);
  EXPECT_EQ(rows[0].resolution, 0.0);
}

TEST(FamilyTable, BadRowsAreRefusedWithFileAndLine) {
  const std::string header = family_csv_header();
  const auto shape = write_file("shape.csv", header + family_csv_row(outcome("a", 1, 2)) +
                                                 "b,hexagon,20,0.65,1,1,2,0,0,,\"\",0\n");
  try {
    read_family_csv(shape);
    FAIL() << "a bad shape was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(shape + ":3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hexagon"), std::string::npos) << e.what();
  }
  const auto number = write_file("number.csv", header + "a,rect,20,0.65,1,abc,2,0,0,,\"\",0\n");
  EXPECT_THROW(read_family_csv(number), std::runtime_error);
  const auto short_row = write_file("short.csv", header + "a,rect,20\n");
  EXPECT_THROW(read_family_csv(short_row), std::runtime_error);
  EXPECT_THROW(read_family_csv(write_file("header.csv", "x,y\n")), std::runtime_error);
  EXPECT_THROW(read_family_csv("/nonexistent/satlayout_family.csv"), std::runtime_error);
}

TEST(FamilyTable, BestFeasibleIsTheLowestOfEveryFileAndSkipsInfeasibleRows) {
  FamilyOutcome infeasible = outcome("a", 0.5, 9);
  infeasible.feasible = false;
  const auto best = best_feasible({{outcome("a", 2.0, 9), outcome("b", 3.0, 9)}, {outcome("a", 1.5, 9), infeasible}});
  ASSERT_EQ(best.size(), 2u);
  EXPECT_DOUBLE_EQ(best.at("a"), 1.5);
  EXPECT_DOUBLE_EQ(best.at("b"), 3.0);
}

TEST(FamilyTable, TableCountsAgainstTheBestOfRunKnownAndReferences) {
  // a: 1.1 against a reference of 1.0 (+10 %); b: 2.0 against its known
  // packing's 1.98 (+1.01 %, not within); c: at the zero optimum like its
  // reference (0 %); d: infeasible (not solved).
  FamilyOutcome d = outcome("d", 7, 9);
  d.feasible = false;
  const std::vector<FamilyOutcome> run{outcome("a", 1.1, 5, 1e-4), outcome("b", 2.0, 1.98, 1e-4),
                                       outcome("c", 3e-13, 4, 1e-4), d};
  const std::string table = family_table(run, {{"a", 1.0}, {"c", 1e-15}});
  EXPECT_NE(table.find("| rect | 20 | 0.65 | 3/4 | 75 % | +1.01 % | 1/3 |"), std::string::npos) << table;
  // Without references a's best is its own objective.
  const std::string alone = family_table(run, {});
  EXPECT_NE(alone.find("| 3/4 | 75 % | +0.00 % | 2/3 |"), std::string::npos) << alone;
}

TEST(FamilyTable, PairedTablePoolsFilesByPositionAndCountsBetterAndWorse) {
  // Seed 1: a 10 % better, b 0.3 % worse (neither), c missing from the
  // base; seed 2: a 2 % worse, b at the zero optimum in both (no change).
  FamilyOutcome infeasible = outcome("b", 1, 9, 1e-4);
  infeasible.feasible = false;
  const std::vector<std::vector<FamilyOutcome>> runs{
      {outcome("a", 0.9, 5, 1e-4), outcome("b", 2.006, 5, 1e-4), outcome("c", 1, 5, 1e-4)},
      {outcome("a", 1.02, 5, 1e-4), outcome("b", 1e-13, 5, 1e-4)}};
  const std::vector<std::vector<FamilyOutcome>> bases{{outcome("a", 1.0, 5), outcome("b", 2.0, 5)},
                                                      {outcome("a", 1.0, 5), outcome("b", 1e-15, 5)}};
  const std::string table = paired_table(runs, bases);
  // Changes -10 %, +0.3 %, +2 %, 0 %: median +0.15 %; 1 better, 1 worse.
  EXPECT_NE(table.find("| rect | 20 | 0.65 | 4 (1 left out) | +0.15 % | 1 / 1 |"), std::string::npos) << table;
  // An infeasible base leaves its pair out.
  const std::string one = paired_table({{outcome("b", 2.0, 5, 1e-4)}}, {{infeasible}});
  EXPECT_NE(one.find("| 0 (1 left out) | – | 0 / 0 |"), std::string::npos) << one;
  EXPECT_THROW(paired_table(runs, {bases[0]}), std::invalid_argument);
}

}  // namespace
