// The optional mass_properties block of a thruster configuration: inline or a massprops JSON file.
#include "satlayout/thrusters/thruster_reader.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace satlayout;
using namespace satlayout::thrusters;

namespace {
const std::string kHead = R"(
body: {size: [2, 2, 2], frame_origin: body_centre}
thruster_defaults: {max_thrust: 10 N, mass_flow: 3.5 g/s, min_on_time: 3 ms}
thrusters: [{name: T1, position: [0, 0, 1], direction: [1, 0, 0]}]
)";
ThrusterConfig parse(const std::string& extra, const std::string& file = "c.yaml") {
  return read_thruster_config(load_spec_text(kHead + extra, file));
}
std::string error_of(const std::string& extra, const std::string& file = "c.yaml") {
  try {
    parse(extra, file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(ThrusterMassProperties, InlineBlockGivesTheNominalCom) {
  const auto c = parse("mass_properties: {mass: 900 kg, com: [0, 0, 0.1], inertia: [[1218.6, 0, 0], [0, 442.2, 0], [0, 0, 1429.4]]}\n");
  ASSERT_TRUE(c.mass_properties.has_value());
  EXPECT_EQ(c.mass_properties->mass, 900);
  EXPECT_EQ(c.mass_properties->inertia_C(2, 2), 1429.4);
  ASSERT_EQ(c.com_B.size(), 1u);
  EXPECT_EQ(c.com_B[0], Eigen::Vector3d(0, 0, 0.1));
}

TEST(ThrusterMassProperties, ComMustAgreeAndInertiaMustBePhysical) {
  const std::string mp = "mass_properties: {mass: 900, com: [0, 0, 0], inertia: ";
  EXPECT_NE(error_of("com: [0, 0, 0.2]\n" + mp + "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]}\n").find("nominal"), std::string::npos);
  EXPECT_NE(error_of(mp + "[[1, 0, 0], [0, 1, 0], [0, 0, 3]]}\n").find("triangle"), std::string::npos);
  EXPECT_NE(error_of(mp + "[[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]}\n").find("symmetric"), std::string::npos);
  EXPECT_NE(error_of(mp + "[[1, 0, 0], [0, -1, 0], [0, 0, 1]]}\n").find("positive definite"), std::string::npos);
  EXPECT_NE(error_of("").find("com"), std::string::npos);  // without mass_properties, com stays required
}

TEST(ThrusterMassProperties, MasspropsJsonFileRelativeToTheConfiguration) {
  const auto dir = std::filesystem::temp_directory_path() / "satlayout_thr_mp_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "mp.json") << R"({"mass": 850.5, "com": [0.01, 0, 0], "inertia": [[1200, 0, 0], [0, 450, 0], [0, 0, 1400]]})";
    std::ofstream(dir / "bad.json") << R"({"mass": 850.5, "com": [0.01, 0], "inertia": [[1200, 0, 0], [0, 450, 0], [0, 0, 1400]]})";
  }
  const std::string file = (dir / "c.yaml").string();
  const auto c = parse("mass_properties: {file: mp.json}\n", file);
  EXPECT_EQ(c.mass_properties->mass, 850.5);
  EXPECT_EQ(c.com_B[0], Eigen::Vector3d(0.01, 0, 0));
  const auto e = error_of("mass_properties: {file: bad.json}\n", file);
  EXPECT_NE(e.find("bad.json"), std::string::npos) << e;
  EXPECT_NE(e.find("com"), std::string::npos) << e;
  EXPECT_NE(error_of("mass_properties: {file: none.json}\n", file).find("cannot open"), std::string::npos);
  EXPECT_NE(error_of("mass_properties: {file: mp.json, mass: 3}\n", file).find("not both"), std::string::npos);
  std::filesystem::remove_all(dir);
}
