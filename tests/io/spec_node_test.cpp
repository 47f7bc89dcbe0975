#include "satlayout/io/spec_node.hpp"

#include <gtest/gtest.h>

using namespace satlayout;

namespace {
// Runs f and returns the InputError message, or "" if nothing was thrown.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(SpecNode, QuantityWithUnitAndBareNumber) {
  const auto root = load_spec_text("a: 1700 mm\nb: 2.5\n", "t.yaml");
  EXPECT_DOUBLE_EQ(root.quantity("a", dim::length), 1.7);
  EXPECT_DOUBLE_EQ(root.quantity("b", dim::length), 2.5);
}

TEST(SpecNode, WrongDimensionNamesFileLineKeyAndExpectedUnit) {
  const auto root = load_spec_text("top:\n  size: 90 deg\n", "t.yaml");
  const std::string msg = error_of([&] { root.at("top").quantity("size", dim::length); });
  EXPECT_EQ(msg, "t.yaml:2:9: top.size = 90 deg: unit 'deg' has dimension rad, expected m (m)");
}

TEST(SpecNode, UnknownKeyIsAnErrorListingAllowedKeys) {
  const auto root = load_spec_text("a: 1\nbogus: 2\n", "t.yaml");
  const std::string msg = error_of([&] { root.allow_keys({"a", "b"}); });
  EXPECT_EQ(msg, "t.yaml:2:1: bogus: unknown key (allowed here: a, b)");
}

TEST(SpecNode, DuplicateKeyIsAnError) {
  const auto root = load_spec_text("a: 1\na: 2\n", "t.yaml");
  const std::string msg = error_of([&] { root.allow_keys({"a"}); });
  EXPECT_NE(msg.find("duplicate key"), std::string::npos) << msg;
}

TEST(SpecNode, MissingKeyNamesThePath) {
  const auto root = load_spec_text("list:\n  - {x: 1}\n  - {y: 2}\n", "t.yaml");
  const auto items = root.at("list").items();
  const std::string msg = error_of([&] { items[1].at("x"); });
  EXPECT_EQ(msg, "t.yaml:3:5: list[1].x: required key is missing");
}

TEST(SpecNode, NonFiniteAndNonNumbers) {
  const auto root = load_spec_text("a: .nan\nb: .inf\nc: hello\nd: -1\n", "t.yaml");
  EXPECT_NE(error_of([&] { root.quantity("a", dim::mass); }), "");
  EXPECT_NE(error_of([&] { root.quantity("b", dim::mass); }), "");
  EXPECT_NE(error_of([&] { root.quantity("c", dim::mass); }).find("is not a number"), std::string::npos);
  EXPECT_EQ(error_of([&] { root.positive("d", dim::mass); }), "t.yaml:4:4: d = -1: must be positive (kg)");
}

TEST(SpecNode, SyntaxErrorHasLine) {
  const std::string msg = error_of([] { load_spec_text("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_EQ(msg.rfind("bad.yaml:", 0), 0u) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
}

TEST(SpecNode, MissingFile) {
  const std::string msg = error_of([] { load_spec_file("/nonexistent/x.yaml"); });
  EXPECT_EQ(msg.rfind("/nonexistent/x.yaml: cannot open the file for reading (", 0), 0u) << msg;
}

TEST(SpecNode, ChoiceVec3AndMatrix) {
  const auto root = load_spec_text("m: lp\nv: [1 m, 20 cm, 3]\nI: [[1, 0, 0], [0, 2, 0], [0, 0, 3]]\n", "t.yaml");
  EXPECT_EQ(root.at("m").choice({"pinv", "lp"}), "lp");
  EXPECT_NE(error_of([&] { root.at("m").choice({"pinv"}); }).find("must be one of: pinv"), std::string::npos);
  EXPECT_EQ(root.at("v").vec3(dim::length), Eigen::Vector3d(1, 0.2, 3));
  EXPECT_EQ(root.at("I").mat3(dim::inertia).diagonal(), Eigen::Vector3d(1, 2, 3));
  EXPECT_NE(error_of([&] { root.at("m").vec3(dim::length); }).find("list of 3"), std::string::npos);
}

TEST(SpecNode, QuantitiesBeyondTheirPhysicalBoundAreRefusedWhereRead) {
  const auto root = load_spec_text(
      "len: 1e308\nkm: 1.5 km\nok: 1 km\nm: 2e6 kg\nf: 1e300 kN\nang: 1e308 deg\nangdeg: 1e308\nfree: 1e308\n"
      "t: 1e10 s\n",
      "t.yaml");
  EXPECT_NE(error_of([&] { root.quantity("len", dim::length); }).find("len = 1e308: must not exceed 1000 m"),
            std::string::npos);
  EXPECT_NE(error_of([&] { root.quantity("km", dim::length); }).find("must not exceed"), std::string::npos);
  EXPECT_DOUBLE_EQ(root.quantity("ok", dim::length), 1000);
  EXPECT_NE(error_of([&] { root.quantity("m", dim::mass); }).find("must not exceed 1e+06 kg"), std::string::npos);
  EXPECT_NE(error_of([&] { root.quantity("f", dim::force); }).find("must not exceed"), std::string::npos);
  EXPECT_NE(error_of([&] { root.quantity("ang", dim::angle); }).find("must not exceed"), std::string::npos);
  EXPECT_NE(error_of([&] { root.at("angdeg").angle_deg(); }).find("must not exceed 3600 deg"), std::string::npos);
  EXPECT_NE(error_of([&] { root.quantity("t", dim::time); }).find("must not exceed"), std::string::npos);
  // A pure number keeps only the finiteness rule (a direction is normalised safely).
  EXPECT_DOUBLE_EQ(root.quantity("free", dim::none), 1e308);
}

TEST(SpecNode, NamesHaveALengthLimitAndNoControlCharacters) {
  const auto root = load_spec_text("a: " + std::string(kMaxNameBytes, 'n') + "\nb: " +
                                       std::string(kMaxNameBytes + 1, 'n') + "\nc: \"x\\ty\"\nd: ''\n",
                                   "t.yaml");
  EXPECT_EQ(root.at("a").name().size(), kMaxNameBytes);
  EXPECT_NE(error_of([&] { root.at("b").name(); }).find("longer than 64 bytes"), std::string::npos);
  EXPECT_NE(error_of([&] { root.at("c").name(); }).find("control characters"), std::string::npos);
  EXPECT_NE(error_of([&] { root.at("d").name(); }).find("must not be empty"), std::string::npos);
}
