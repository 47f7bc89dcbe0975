// The decision vector <-> configuration map: bounds, round trips, the
// reference configuration inside the free-face tangential design space,
// mirror pairs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "design_test_support.hpp"
#include "satlayout/thruster_design/design_encoding.hpp"
#include "satlayout/thrusters/thruster_analysis.hpp"

using namespace satlayout;
using namespace satlayout::thruster_design;

TEST(DesignEncoding, DimensionAndBounds) {
  auto spec = satlayout::testing::study_t_spec();
  EXPECT_EQ(DesignEncoding(spec).dimension(), 3 * 5);  // mirror pairs about z = 0: one free thruster per pair
  spec.symmetry = Symmetry::none;
  spec.faces.assign(6, spec.faces.front());
  const DesignEncoding enc(spec);
  EXPECT_EQ(enc.dimension(), 6 * 5);  // face gene + u, v, p, q per thruster
  EXPECT_EQ(enc.face_genes().size(), 6u);
  EXPECT_EQ(enc.upper()[0], 6.0);
  EXPECT_EQ(enc.lower()[1], -1.0);
}

TEST(DesignEncoding, ReferenceIsExactlyInTheFreeFaceTangentialSpace) {
  // With and without the z = 0 mirror pairs (the reference lists T1, T2 but
  // T1's mirror is T4: the partners are matched, not taken in file order).
  auto spec = satlayout::testing::study_t_spec();
  for (Symmetry s : {Symmetry::z, Symmetry::none}) {
    spec.symmetry = s;
    spec.faces.assign(static_cast<std::size_t>(spec.free_thrusters()), spec.faces.front());
    const DesignEncoding enc(spec);
    bool exact = false;
    const auto x = enc.encode(spec.reference, &exact);
    EXPECT_TRUE(exact);
    const auto c = enc.decode(x);
    // Same set of torque columns (the order may differ with pairs).
    const Eigen::Matrix3Xd A = thrusters::torque_matrix(c, Eigen::Vector3d::Zero());
    const Eigen::Matrix3Xd A_ref = thrusters::torque_matrix(spec.reference, Eigen::Vector3d::Zero());
    for (int j = 0; j < 6; ++j) {
      double nearest = INFINITY;
      for (int k = 0; k < 6; ++k) nearest = std::min(nearest, (A.col(k) - A_ref.col(j)).norm());
      EXPECT_LT(nearest, 1e-12) << j;
    }
  }
  // Not symmetric about x = 0 pairwise with matching directions: T5 and T6 both fire +x.
  spec.symmetry = Symmetry::x;
  spec.faces.assign(3, spec.faces.front());
  bool exact = true;
  (void)DesignEncoding(spec).encode(spec.reference, &exact);
  EXPECT_FALSE(exact);
}

TEST(DesignEncoding, ReferenceIsOutsideAnEightyDegreeSpace) {
  auto spec = satlayout::testing::study_t_spec();
  spec.symmetry = Symmetry::none;
  spec.faces.assign(6, spec.faces.front());
  spec.max_exhaust_angle = 80 * M_PI / 180;  // T5, T6 fire tangentially (90 deg)
  const DesignEncoding enc(spec);
  bool exact = true;
  (void)enc.encode(spec.reference, &exact);
  EXPECT_FALSE(exact);
}

TEST(DesignEncoding, DecodeEncodeRoundTripAndGeometry) {
  auto spec = satlayout::testing::study_t_spec();
  spec.symmetry = Symmetry::none;
  spec.faces.assign(6, spec.faces.front());
  spec.edge_margin = 0.1;
  spec.max_exhaust_angle = 60 * M_PI / 180;
  const DesignEncoding enc(spec);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> x(static_cast<std::size_t>(enc.dimension()));
    for (int k = 0; k < enc.dimension(); ++k) x[static_cast<std::size_t>(k)] = U(rng);
    for (int g : enc.face_genes()) x[static_cast<std::size_t>(g)] = std::floor(3 * (U(rng) + 1)) + 0.5;
    const auto c = enc.decode(x);
    for (const auto& t : c.thrusters) {
      EXPECT_NEAR(t.direction_B.norm(), 1, 1e-12);
      EXPECT_LE((t.position_B.cwiseAbs().array() - 1).maxCoeff(), 1e-12);  // on the cube
      EXPECT_GE(t.position_B.cwiseAbs().maxCoeff(), 1 - 1e-12);             // on a face
    }
    bool exact = false;
    const auto y = enc.encode(c, &exact);
    EXPECT_TRUE(exact);
    const auto c2 = enc.decode(y);
    for (std::size_t i = 0; i < c.thrusters.size(); ++i) {
      EXPECT_LT((c.thrusters[i].position_B - c2.thrusters[i].position_B).norm(), 1e-12);
      EXPECT_LT((c.thrusters[i].direction_B - c2.thrusters[i].direction_B).norm(), 1e-9);
    }
  }
}

TEST(DesignEncoding, MirrorPairsReflectPositionAndDirection) {
  auto spec = satlayout::testing::study_t_spec();
  spec.symmetry = Symmetry::y;
  spec.faces.resize(3);
  spec.initial.clear();
  const DesignEncoding enc(spec);
  EXPECT_EQ(enc.dimension(), 3 * 5);
  std::vector<double> x(static_cast<std::size_t>(enc.dimension()), 0.3);
  x[0] = 2.5;  // +y face for the first pair: its mirror is on -y
  const auto c = enc.decode(x);
  ASSERT_EQ(c.thrusters.size(), 6u);
  EXPECT_NEAR(c.thrusters[0].position_B.y(), 1, 1e-15);
  EXPECT_NEAR(c.thrusters[1].position_B.y(), -1, 1e-15);
  for (std::size_t p = 0; p < 6; p += 2) {
    const auto& a = c.thrusters[p];
    const auto& b = c.thrusters[p + 1];
    EXPECT_EQ(a.position_B.x(), b.position_B.x());
    EXPECT_EQ(a.position_B.y(), -b.position_B.y());
    EXPECT_EQ(a.direction_B.y(), -b.direction_B.y());
    EXPECT_EQ(a.direction_B.z(), b.direction_B.z());
  }
}
