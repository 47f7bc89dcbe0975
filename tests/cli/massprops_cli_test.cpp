// End-to-end: the satlayout program on files, its exit codes and messages.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "../support/reference_mass_properties.hpp"
#include "../support/run_command.hpp"
#include "satlayout/report/mass_json.hpp"
#include "satlayout/mass/parts_reader.hpp"
#include "satlayout/mass/mass_properties.hpp"

using namespace satlayout;
using namespace satlayout::testing;
using satlayout::testing::random_parts;

TEST(MasspropsCli, HelpAndVersion) {
  const auto help = run_satlayout("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("massprops"), std::string::npos);
  const auto version = run_satlayout("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("satlayout " SATLAYOUT_VERSION), std::string::npos);
}

TEST(MasspropsCli, ExampleMatchesLibraryAndHasContractKeys) {
  const std::string example = source_path("examples/parts/geo-bus.yaml");
  const auto r = run_satlayout("massprops '" + example + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"mass", "com", "inertia", "principal_moments", "principal_axes", "inertia_angles_rad",
                          "products_convention"})
    EXPECT_TRUE(j.contains(key)) << key;
  const auto parts = read_parts_file(example);
  const MassProperties mp = compute_mass_properties(parts);
  EXPECT_NEAR(j["mass"].get<double>(), mp.mass, 1e-12 * mp.mass);
  for (int r_ = 0; r_ < 3; ++r_)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(j["inertia"][r_][c].get<double>(), mp.inertia_C(r_, c), 1e-12 * mp.inertia_C.norm());
}

TEST(MasspropsCli, TableFormat) {
  const auto r = run_satlayout("massprops --format table '" + source_path("examples/parts/geo-bus.yaml") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("principal moments"), std::string::npos);
  EXPECT_NE(r.out.find("positive-sum"), std::string::npos);
}

TEST(MasspropsCli, OutFileIsWrittenAndNotTouchedOnError) {
  const auto dir = temp_dir("massprops-out");
  const auto out = dir / "mp.json";
  std::filesystem::remove(out);
  const auto ok = run_satlayout("massprops '" + source_path("examples/parts/geo-bus.yaml") + "' --out '" +
                                out.string() + "'");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(ok.out.empty());
  const std::string good = read_text(out);
  EXPECT_TRUE(nlohmann::json::accept(good));
  const auto bad = write_temp_file("bad.yaml", "parts:\n  - {name: a, shape: point, mass: -1, position: [0, 0, 0]}\n");
  const auto r = run_satlayout("massprops '" + bad.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_text(out), good);
}

TEST(MasspropsCli, BadInputClassesExitTwoWithLineNumber) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"parts:\n  - {name: a, shape: point, mass: -1, position: [0, 0, 0]}\n", ":2:"},
      {"parts:\n  - {name: a, shape: box, mass: 1, position: [0, 0, 0], size: [1, 1, 0]}\n", ":2:"},
      {"parts:\n  - {name: a, shape: box, mass: 1, position: [0, 0, 0], size: [1, 1, 1], oops: 1}\n", ":2:"},
      {"parts:\n  - {name: a, shape: point, mass: 1 s, position: [0, 0, 0]}\n", ":2:"},
      {"parts:\n  - {name: a, shape: point, mass: 1 zorks, position: [0, 0, 0]}\n", ":2:"},
      {"parts:\n  - {name: a, shape: point, mass: .inf, position: [0, 0, 0]}\n", ":2:"},
      {"parts:\n  - name: a\n    shape: hollow_cylinder\n    mass: 1\n    position: [0, 0, 0]\n"
       "    radius: 0.1\n    inner_radius: 0.2\n    height: 1\n",
       ":7:"},
      {"parts:\n  - {name: a, shape: point, mass: 1, position: [0, 0]}\n", ":2:"},
      {"parts: [\n", ":2:"},
      {"parts:\n  - {name: a, shape: point, mass: 1, position: [0, 0, 0]}\nextra: 1\n", ":3:"},
  };
  for (const auto& [yaml, where] : cases) {
    const auto file = write_temp_file("case.yaml", yaml);
    const auto r = run_satlayout("massprops '" + file.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << yaml << r.err;
    EXPECT_NE(r.err.find(file.string() + where), std::string::npos) << yaml << " -> " << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST(MasspropsCli, UsageErrorsExitTwo) {
  EXPECT_EQ(run_satlayout("").exit_code, 2);
  EXPECT_EQ(run_satlayout("massprops").exit_code, 2);
  EXPECT_EQ(run_satlayout("massprops x.yaml --format xml").exit_code, 2);
  EXPECT_EQ(run_satlayout("frobnicate").exit_code, 2);
  const auto missing = run_satlayout("massprops /nonexistent.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent.yaml: cannot open"), std::string::npos);
}

TEST(MasspropsCli, AgreesWithIndependentComputationOnRandomPartsFiles) {
  // JSON is YAML: write random parts in the input form, run the program,
  // compare with the independent computation to 1e-9 relative.
  Rng rng(2024);
  for (int trial = 0; trial < 20; ++trial) {
    auto parts = random_parts(rng, 1 + static_cast<int>(uniform_index(rng, 30)));
    nlohmann::json file;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      parts[i].name = "p" + std::to_string(i);
      file["parts"].push_back(to_json(parts[i]));
    }
    const auto path = write_temp_file("random.yaml", file.dump(1));
    const auto r = run_satlayout("massprops '" + path.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    Eigen::Vector3d com_ref;
    const Eigen::Matrix3d I_ref = reference_inertia_about_com(parts, &com_ref);
    const double scale = I_ref.cwiseAbs().maxCoeff();
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(j["com"][a].get<double>(), com_ref[a], 1e-9 * (1 + com_ref.norm()));
      for (int b = 0; b < 3; ++b) EXPECT_NEAR(j["inertia"][a][b].get<double>(), I_ref(a, b), 1e-9 * scale);
    }
  }
}
