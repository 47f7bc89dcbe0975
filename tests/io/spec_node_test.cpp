#include "satlayout/io/spec_node.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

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

// A small definition: a is a positive length, b a number in [0, 1], c a
// choice, d a list of at least two lengths, e a nested map.
const MapDef& inner_fields() {
  static const MapDef def{"inner", "inner", {req("x", fields::integer().in(1, 3, "must lie in [1, 3]"), "x")}};
  return def;
}
const MapDef& test_fields() {
  static const MapDef def{"test",
                          "test",
                          {req("a", fields::quantity(dim::length).positive(), "a length"),
                           opt("b", fields::number().in(0, 1, "must lie in [0, 1]"), "a share"),
                           opt("c", fields::choice({"pinv", "lp"}), "a method"),
                           opt("d", fields::list(fields::quantity(dim::length)).items(2, std::nullopt, "at least two"), "lengths"),
                           opt("e", fields::map(inner_fields()), "nested")}};
  return def;
}

TEST(SpecNode, UnknownKeyIsAnErrorListingAllowedKeys) {
  const auto root = load_spec_text("a: 1\nbogus: 2\n", "t.yaml");
  const std::string msg = error_of([&] { root.allow_keys(test_fields()); });
  EXPECT_EQ(msg, "t.yaml:2:1: bogus: unknown key (allowed here: a, b, c, d, e)");
}

TEST(SpecNode, DuplicateKeyIsAnError) {
  const auto root = load_spec_text("a: 1\na: 2\n", "t.yaml");
  const std::string msg = error_of([&] { root.allow_keys(test_fields()); });
  EXPECT_NE(msg.find("duplicate key"), std::string::npos) << msg;
}

TEST(SpecNode, ADefinedNodeEnforcesTheDeclaredBoundsWithTheDeclaredRule) {
  const auto root = load_spec_text("a: -2 mm\nb: 1.5\nd: [1]\ne: {x: 4}\n", "t.yaml").typed(test_fields());
  EXPECT_EQ(error_of([&] { root.at("a").quantity(dim::length); }), "t.yaml:1:4: a = -2 mm: must be positive (m)");
  EXPECT_EQ(error_of([&] { root.at("b").number(); }), "t.yaml:2:4: b = 1.5: must lie in [0, 1]");
  EXPECT_EQ(error_of([&] { root.at("d").items(); }), "t.yaml:3:4: d = [1]: at least two");
  EXPECT_EQ(error_of([&] { root.at("e").at("x").integer(); }), "t.yaml:4:8: e.x = 4: must lie in [1, 3]");
  // The same node read without definitions takes any value.
  EXPECT_DOUBLE_EQ(load_spec_text("b: 1.5\n", "t.yaml").at("b").number(), 1.5);
}

TEST(SpecNode, AReaderThatDriftsFromItsDefinitionsFailsAsABug) {
  const auto root = load_spec_text("a: 1 m\nb: 0.5\nc: lp\ne: {x: 2}\n", "t.yaml").typed(test_fields());
  EXPECT_THROW(root.at("zz"), std::logic_error);                          // a key not declared
  EXPECT_THROW(root.has("zz"), std::logic_error);
  EXPECT_THROW(root.at("a").number(), std::logic_error);                  // a quantity read as a number
  EXPECT_THROW(root.at("a").quantity(dim::mass), std::logic_error);       // of another dimension
  EXPECT_THROW(root.at("b").integer(), std::logic_error);
  EXPECT_THROW(root.at("c").choice({"pinv", "lp", "qp"}), std::logic_error);  // other words
  EXPECT_THROW(root.at("e").at("y"), std::logic_error);
  EXPECT_THROW(root.at("b").allow_keys(inner_fields()), std::logic_error);
  EXPECT_THROW(root.at("e").allow_keys(test_fields()), std::logic_error);  // another map
  EXPECT_THROW(root.positive("b", dim::none), std::logic_error);
  // Read as declared, all is well.
  EXPECT_DOUBLE_EQ(root.positive("a", dim::length), 1.0);
  EXPECT_EQ(root.at("c").choice({"pinv", "lp"}), "lp");
  EXPECT_TRUE(root.declares("d"));
  EXPECT_FALSE(root.declares("zz"));
}

TEST(SpecNode, AVariantMapAllowsTheKeysOfItsDiscriminatorsWord) {
  static const MapDef def{"shape",
                          "shape",
                          {req("shape", fields::choice({"circle", "square"}), "which"),
                           opt("radius", fields::quantity(dim::length), "r"), opt("side", fields::quantity(dim::length), "s")},
                          "shape",
                          {{"circle", {"shape", "radius"}, {"radius"}}, {"square", {"shape", "side"}, {"side"}}}};
  const auto ok = load_spec_text("shape: circle\nradius: 1\n", "t.yaml");
  EXPECT_EQ(ok.allow_variant_keys(def), "circle");
  EXPECT_EQ(error_of([&] { load_spec_text("shape: circle\nside: 1\n", "t.yaml").allow_variant_keys(def); }),
            "t.yaml:2:1: side: unknown key (allowed here: shape, radius)");
  EXPECT_EQ(error_of([&] { load_spec_text("shape: oval\n", "t.yaml").allow_variant_keys(def); }),
            "t.yaml:1:8: shape = oval: must be one of: circle, square");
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

// A dictionary: names of the user's choosing, each value read as the
// declared value type (bounds, dimension) at key path "map.key".
TEST(SpecNode, ADictionaryReadsItsEntriesInFileOrderAsTheValueType) {
  static const MapDef def{"with_modes",
                          "with modes",
                          {req("modes", fields::dictionary(fields::quantity(dim::power).non_negative())
                                            .items(1, std::nullopt, "must give at least one mode"),
                               "per mode")}};
  const auto root = load_spec_text("modes: {nominal: 120 W, safe: 0.015 kW}\n", "t.yaml").typed(def);
  root.allow_keys(def);
  const auto entries = root.at("modes").entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].first, "nominal");
  EXPECT_EQ(entries[1].first, "safe");
  EXPECT_DOUBLE_EQ(entries[0].second.quantity(dim::power), 120.0);
  EXPECT_DOUBLE_EQ(entries[1].second.quantity(dim::power), 15.0);
  EXPECT_EQ(entries[1].second.key_path(), "modes.safe");
  EXPECT_TRUE(root.at("modes").has("safe"));  // any name is a member
  EXPECT_DOUBLE_EQ(root.at("modes").at("nominal").quantity(dim::power), 120.0);
  const auto value_of = [&](const std::string& text) {
    return error_of([&] {
      const auto r = load_spec_text(text, "t.yaml").typed(def);
      for (const auto& e : r.at("modes").entries()) e.second.quantity(dim::power);
    });
  };
  EXPECT_EQ(value_of("modes: {nominal: -1 W}\n"), "t.yaml:1:18: modes.nominal = -1 W: must not be negative (W)");
  EXPECT_EQ(value_of("modes: {nominal: 3 kg}\n"),
            "t.yaml:1:18: modes.nominal = 3 kg: unit 'kg' has dimension kg, expected W (m^2*kg*s^-3)");
  EXPECT_NE(value_of("modes: {a: 1 W, a: 2 W}\n").find("modes.a: duplicate key"), std::string::npos);
  EXPECT_EQ(value_of("modes: {}\n"), "t.yaml:1:8: modes = {...}: must give at least one mode");
  EXPECT_NE(value_of("modes: 5 W\n").find("must be a map of names to values"), std::string::npos);
  EXPECT_NE(value_of("modes: {" + std::string(70, 'x') + ": 1 W}\n").find("not be longer than 64"), std::string::npos);
  EXPECT_THROW(root.at("modes").allow_keys(def), std::logic_error);  // a dictionary is no defined map
}

// A text file given for a YAML one is one scalar: the message names the file
// and the rule and echoes none of its text; a long value is cut.
TEST(SpecNode, AnErrorNeverEchoesAFilesContent) {
  const auto root = load_spec_text("root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:secret\n", "/etc/passwd");
  const std::string msg = error_of([&] { root.fail("the file must hold a YAML map at its top level"); });
  EXPECT_EQ(msg, "/etc/passwd:1:1: the file must hold a YAML map at its top level");
  const auto long_value = load_spec_text("a: " + std::string(500, 'w') + "\n", "t.yaml");
  const std::string cut = error_of([&] { long_value.at("a").fail("is wrong"); });
  EXPECT_NE(cut.find(std::string(60, 'w') + "... (500 bytes)"), std::string::npos) << cut;
  EXPECT_EQ(cut.find(std::string(61, 'w')), std::string::npos) << cut;
}

// Decimal notation only: what strtod would also read is not a number here.
TEST(SpecNode, NumbersAreDecimal) {
  const auto root = load_spec_text("a: 0x10\nb: inf\nc: 1e400\nd: +2.5e-3\ne: -.5\n", "t.yaml");
  EXPECT_NE(error_of([&] { root.at("a").number(); }).find("must be a number"), std::string::npos);
  EXPECT_NE(error_of([&] { root.at("b").number(); }).find("must be a number"), std::string::npos);
  EXPECT_NE(error_of([&] { root.at("c").number(); }).find("must be finite"), std::string::npos);
  EXPECT_EQ(root.at("d").number(), 2.5e-3);
  EXPECT_EQ(root.at("e").number(), -0.5);
  EXPECT_NE(error_of([&] { root.at("a").quantity(dim::length); }).find("not a number"), std::string::npos);
}
