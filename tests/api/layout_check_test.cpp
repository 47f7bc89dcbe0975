// Layout check through the API: a result written by layout optimize checks
// out; an edited claim is a disagreement (a result, not an error); a file
// that is not a layout result is an InputError.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../support/layout_test_problems.hpp"
#include "../support/run_command.hpp"
#include "api_test_support.hpp"
#include "satlayout/api/layout_check.hpp"
#include "satlayout/api/layout_optimize.hpp"

#include <filesystem>
#include <fstream>

using namespace satlayout;
using satlayout::testing::rejected_field;
namespace fs = std::filesystem;

namespace {
fs::path written_result() {
  api::LayoutOptimizeRequest req;
  auto [spec, settings] = satlayout::testing::three_mixed_parts();
  req.spec = std::move(spec);
  req.settings = std::move(settings);
  req.runs = 1;
  const auto r = api::run_layout_optimize(req);
  const auto dir = satlayout::testing::temp_dir("api-check") / "out";
  fs::remove_all(dir);
  OutputSet out(dir, "result.json");
  api::write_layout_optimize_files(r, out);
  out.commit();
  return dir / "result.json";
}
}  // namespace

TEST(LayoutCheckApi, AWrittenResultChecksOutAndAnEditedClaimDisagrees) {
  const fs::path file = written_result();
  const auto r = api::run_layout_check({file.string()});
  EXPECT_EQ(r.ok(), r.report.feasible);
  EXPECT_TRUE(r.disagreements.empty());
  EXPECT_NE(api::layout_check_verdict(r).find(file.string()), std::string::npos);
  EXPECT_NE(api::layout_check_table(r).find("constraint"), std::string::npos);

  auto j = nlohmann::json::parse(satlayout::testing::read_text(file));
  j["objective"] = j["objective"].get<double>() * 2 + 1;
  const fs::path edited = file.parent_path() / "edited.json";
  std::ofstream(edited) << j.dump(2);
  const auto e = api::run_layout_check({edited.string()});
  EXPECT_FALSE(e.ok());
  ASSERT_EQ(e.disagreements.size(), 1u);
  EXPECT_NE(e.disagreements[0].find("objective"), std::string::npos) << e.disagreements[0];
}

TEST(LayoutCheckApi, NotALayoutResultIsAnInputError) {
  const auto file = satlayout::testing::write_temp_file("not-a-result.json", "{\"feasible\": \"yes\"}\n");
  EXPECT_THROW(api::run_layout_check({file.string()}), InputError);
  EXPECT_EQ(rejected_field([] { api::run_layout_check({""}); }), "result_file");
}
