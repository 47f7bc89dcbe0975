// The benchmark family: every generated instance is a valid input file (it
// reads back through the reader, which validates it) and the packing it was
// built from is exactly feasible (the exact verifier), at the fill asked for.
#include "family/layout_family.hpp"

#include "satlayout/io/spec_node.hpp"
#include "satlayout/layout/layout_spec_reader.hpp"
#include "satlayout/layout/layout_verifier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace satlayout;
using namespace satlayout::layout_family;

double footprint_area(const layout::Component& c) {
  return c.shape == layout::ComponentShape::box ? c.size.x() * c.size.y() : std::numbers::pi * c.radius * c.radius;
}

double available_area(const layout::LayoutSpec& spec) {
  double a = 0;
  for (const auto& d : spec.domains) {
    auto area = [](const layout::Footprint& f) {
      if (const auto* c = std::get_if<layout::Circle>(&f)) return std::numbers::pi * c->radius * c->radius;
      const auto& r = std::get<layout::Rect>(f);
      return 4 * r.half_size.x() * r.half_size.y();
    };
    a += area(d.outline);
    for (const auto& k : d.keep_outs) a -= area(k);
  }
  return a;
}

void expect_valid_and_feasible(FamilyShape shape, int n, double fill, std::uint64_t seed) {
  SCOPED_TRACE(::testing::Message() << family_shape_name(shape) << " N " << n << " fill " << fill << " seed " << seed);
  const FamilyInstance inst = make_family_instance(shape, n, fill, seed);
  ASSERT_EQ(inst.spec.components.size(), static_cast<std::size_t>(n));
  // The written file reads back to the same problem.
  const layout::LayoutSpec read =
      layout::read_layout_spec(load_spec_text(layout_family::layout_spec_yaml(inst.spec), inst.name + ".yaml"));
  ASSERT_EQ(read.components.size(), inst.spec.components.size());
  for (const auto& c : read.components) EXPECT_FALSE(c.has_position) << c.name;
  // Fill as asked, measured from the file's own sizes.
  double area = 0;
  for (const auto& c : read.components) area += footprint_area(c);
  EXPECT_NEAR(area / available_area(read), fill, 1e-9);
  // Boxes: aspect at most 1:6.
  for (const auto& c : read.components) {
    if (c.shape == layout::ComponentShape::box) {
      EXPECT_LE(std::max(c.size.x(), c.size.y()) / std::min(c.size.x(), c.size.y()), 6 + 1e-9) << c.name;
    }
  }
  // The known packing satisfies every constraint exactly.
  const layout::VerificationReport report = layout::verify_layout(read, inst.known);
  for (const auto& c : report.constraints) EXPECT_TRUE(c.satisfied) << c.name << " margin " << c.margin();
  EXPECT_TRUE(report.feasible);
}

TEST(LayoutFamily, RoundPlateInstancesAreValidAndTheirPackingFeasible) {
  for (const int n : {10, 40, 160})
    for (const double fill : {0.3, 0.65}) expect_valid_and_feasible(FamilyShape::circ, n, fill, 1 + n);
  expect_valid_and_feasible(FamilyShape::circ, 40, 0.75, 4);
  expect_valid_and_feasible(FamilyShape::circ, 160, 0.8, 5);
  expect_valid_and_feasible(FamilyShape::circ, 320, 0.8, 2);
}

TEST(LayoutFamily, DeckInstancesAreValidAndTheirPackingFeasible) {
  for (const int n : {10, 40, 160})
    for (const double fill : {0.3, 0.7, 0.8}) expect_valid_and_feasible(FamilyShape::rect, n, fill, 3 + n);
}

TEST(LayoutFamily, SameSeedSameInstanceOtherSeedOther) {
  const auto a = make_family_instance(FamilyShape::rect, 20, 0.6, 7);
  const auto b = make_family_instance(FamilyShape::rect, 20, 0.6, 7);
  const auto c = make_family_instance(FamilyShape::rect, 20, 0.6, 8);
  EXPECT_EQ(layout_family::layout_spec_yaml(a.spec), layout_family::layout_spec_yaml(b.spec));
  EXPECT_EQ(a.known, b.known);
  EXPECT_NE(layout_family::layout_spec_yaml(a.spec), layout_family::layout_spec_yaml(c.spec));
  // Neighbouring seeds are not shifted copies of one stream (they once gave
  // the same round-plate instance).
  const auto d = make_family_instance(FamilyShape::circ, 20, 0.7, 2);
  const auto e = make_family_instance(FamilyShape::circ, 20, 0.7, 3);
  EXPECT_NE(d.known, e.known);
}

TEST(LayoutFamily, OutOfRangeRequestsAreRefused) {
  EXPECT_THROW(make_family_instance(FamilyShape::circ, 9, 0.5, 1), std::invalid_argument);
  EXPECT_THROW(make_family_instance(FamilyShape::circ, 20, 0.85, 1), std::invalid_argument);
  // Five parts a face cannot cover 80 % of a disc by this construction: refused, not lowered.
  EXPECT_THROW(make_family_instance(FamilyShape::circ, 10, 0.8, 1), std::invalid_argument);
}

}  // namespace
