// Mass properties through the API: two point masses against the closed
// form; an empty or massless list is rejected naming `parts`; the JSON
// output carries the source and the part count.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api_test_support.hpp"
#include "satlayout/api/massprops.hpp"

using namespace satlayout;
using satlayout::testing::rejected_field;

namespace {
Part point(const std::string& name, double mass, const Eigen::Vector3d& at) {
  Part p;
  p.name = name;
  p.mass = mass;
  p.position_B = at;
  return p;
}
}  // namespace

TEST(MasspropsApi, TwoPointMassesMatchTheClosedForm) {
  // m1 = 2 kg at x = 0, m2 = 6 kg at x = 2 m: CoM at x = 1.5 m, I_yy = I_zz = m1 m2 / (m1 + m2) d^2 = 6 kg*m^2.
  const api::MassPropertiesRequest req{{point("a", 2, {0, 0, 0}), point("b", 6, {2, 0, 0})}, "two.yaml"};
  const auto r = api::run_mass_properties(req);
  EXPECT_DOUBLE_EQ(r.mass_properties.mass, 8);
  EXPECT_NEAR(r.mass_properties.com_B.x(), 1.5, 1e-15);
  EXPECT_NEAR(r.mass_properties.inertia_C(0, 0), 0, 1e-12);
  EXPECT_NEAR(r.mass_properties.inertia_C(1, 1), 6, 1e-12);
  EXPECT_NEAR(r.mass_properties.inertia_C(2, 2), 6, 1e-12);
  EXPECT_EQ(r.part_count, 2u);
  const auto j = nlohmann::json::parse(api::massprops_json_text(r));
  EXPECT_EQ(j["source"], "two.yaml");
  EXPECT_EQ(j["part_count"], 2);
  EXPECT_DOUBLE_EQ(j["mass"].get<double>(), 8);
  EXPECT_NE(api::massprops_table_text(r).find("8"), std::string::npos);
}

TEST(MasspropsApi, ValidationNamesThePartsField) {
  EXPECT_EQ(rejected_field([] { api::MassPropertiesRequest{}.validate(); }), "parts");
  const api::MassPropertiesRequest massless{{point("a", 0, {0, 0, 0})}, ""};
  EXPECT_EQ(rejected_field([&] { api::run_mass_properties(massless); }), "parts");
}

TEST(MasspropsApi, ReadsAPartsFile) {
  const auto req = api::read_massprops_request(satlayout::testing::example("parts/geo-bus.yaml"));
  EXPECT_FALSE(req.parts.empty());
  EXPECT_EQ(req.source, satlayout::testing::example("parts/geo-bus.yaml"));
  const auto r = api::run_mass_properties(req);
  double mass = 0;
  for (const auto& p : req.parts) mass += p.mass;
  EXPECT_NEAR(r.mass_properties.mass, mass, 1e-9 * mass);
}
