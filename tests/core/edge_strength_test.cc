// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/edge_strength.h"

#include <cmath>

#include "core/angles.h"
#include "core/geometric_order.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// A flat hexagonal fan: centre 0, rim 1..6 at 0, 60, ..., 300 degrees. A
// curve arrives at the centre along spoke 1 (heading west); spoke k leaves
// at 60(k-1) degrees, so spoke 4 goes straight on (B = 0), spokes 3 and 5
// turn by 60, spokes 2 and 6 by 120. Face angles are set by hand: the
// strongness rules only read A(e) and the geometry of the directions.
class HexFanTest : public ::testing::Test {
 protected:
  HexFanTest() : mesh_(ToTriMesh(DiskMesh(6))), angle_(mesh_.n_edges(), 0.0) {
    thresholds_ = UrlThresholds{40 * kRadPerDeg, 5 * kRadPerDeg, 4};
    arriving_ =
        mesh_.find_halfedge(TriMesh::VertexHandle(1), TriMesh::VertexHandle(0));
  }
  int Spoke(int k) const { return EdgeBetween(mesh_, 0, k); }
  void SetSpoke(int k, double deg) { angle_[Spoke(k)] = deg * kRadPerDeg; }
  std::optional<StrongestEdge> Strongest(bool far_end_ok) const {
    return UrlStrongestEdge(mesh_, angle_, thresholds_, arriving_,
                            [&](int) { return far_end_ok; });
  }
  int EdgeOf(const StrongestEdge& s) const {
    return mesh_.edge_handle(s.leaving).idx();
  }

  TriMesh mesh_;
  std::vector<double> angle_;
  UrlThresholds thresholds_;
  TriMesh::HalfedgeHandle arriving_;
};

TEST_F(HexFanTest, CandidatesCarryTurningAndWeightedAngles) {
  for (int k = 2; k <= 6; ++k) SetSpoke(k, 10);
  const auto c = EdgeCandidates(mesh_, angle_, arriving_);
  ASSERT_EQ(c.size(), 5u);  // Every spoke but the one arrived by.
  for (const EdgeCandidate& x : c) {
    const int w = mesh_.to_vertex_handle(x.leaving).idx();
    const double turn = w == 4 ? 0 : (w == 3 || w == 5) ? 60 : 120;
    EXPECT_NEAR(x.edge_angle, turn * kRadPerDeg, 1e-12);
    EXPECT_NEAR(x.weighted,
                std::fabs(std::cos(turn * kRadPerDeg)) * 10 * kRadPerDeg,
                1e-12);
  }
}

TEST_F(HexFanTest, StraightContinuationFarAboveRivalsIsRThetaStrong) {
  SetSpoke(4, 30);
  for (int k : {2, 3, 5, 6}) SetSpoke(k, 5);  // w = 2.5 deg each.
  const auto s = Strongest(false);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(EdgeOf(*s), Spoke(4));
  EXPECT_FALSE(s->relaxed);
}

TEST_F(HexFanTest, WeakButDominantEdgeIsRThetaStrong) {
  SetSpoke(4, 8);                             // Below theta_u, above theta_l.
  for (int k : {2, 3, 5, 6}) SetSpoke(k, 3);  // w = 1.5 < 8 / 4.
  const auto c = EdgeCandidates(mesh_, angle_, arriving_);
  for (size_t i = 0; i < c.size(); ++i) {
    const bool straight = mesh_.to_vertex_handle(c[i].leaving).idx() == 4;
    EXPECT_EQ(IsRThetaStrong(c, i, 4, 5 * kRadPerDeg), straight);
  }
  const auto s = Strongest(false);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(EdgeOf(*s), Spoke(4));
}

// A shallow crease that zig-zags by more than its own face angle (noise)
// fails the paper's A(g) >= B(g, e) unless the turn counts as straight on.
TEST(IsRThetaStrongTest, SmallTurnsCountAsStraightOnlyUpToStraightRad) {
  std::vector<EdgeCandidate> c(2);
  c[0].face_angle = 10 * kRadPerDeg;
  c[0].edge_angle = 13 * kRadPerDeg;
  c[0].weighted = std::cos(c[0].edge_angle) * c[0].face_angle;
  c[1].face_angle = 2 * kRadPerDeg;
  c[1].edge_angle = 60 * kRadPerDeg;
  c[1].weighted = std::cos(c[1].edge_angle) * c[1].face_angle;
  EXPECT_FALSE(IsRThetaStrong(c, 0, 4, 5 * kRadPerDeg));
  EXPECT_FALSE(IsRThetaStrong(c, 0, 4, 5 * kRadPerDeg, 10 * kRadPerDeg));
  EXPECT_TRUE(IsRThetaStrong(c, 0, 4, 5 * kRadPerDeg, 15 * kRadPerDeg));
  // The exemption is for the turn only: theta and the ratio still hold.
  EXPECT_FALSE(IsRThetaStrong(c, 0, 4, 12 * kRadPerDeg, 15 * kRadPerDeg));
  EXPECT_FALSE(IsRThetaStrong(c, 0, 20, 5 * kRadPerDeg, 15 * kRadPerDeg));
}

TEST_F(HexFanTest, RatioNotMetFallsBackToRelaxedStepOnlyNearKnownFeature) {
  SetSpoke(4, 8);
  SetSpoke(3, 6);  // w = 3: 8 < 4 * 3, so not r-strong; but 8 >= 1 * 3.
  EXPECT_FALSE(Strongest(false).has_value());
  const auto s = Strongest(true);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(EdgeOf(*s), Spoke(4));
  EXPECT_TRUE(s->relaxed);
}

TEST_F(HexFanTest, ThetaUStrongWinsWhenNothingIsRThetaStrong) {
  SetSpoke(3, 50);  // w = 25 deg.
  SetSpoke(4, 10);  // w = 10 deg: neither is 4x the other.
  const auto s = Strongest(false);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(EdgeOf(*s), Spoke(3));
  EXPECT_FALSE(s->relaxed);
}

// Not to the smaller index: the pick must not depend on the numbering.
TEST_F(HexFanTest, EqualThetaUStrongRivalsTieByGeometry) {
  SetSpoke(3, 50);
  SetSpoke(5, 50);
  const auto s = Strongest(false);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(EdgeOf(*s), EdgeBeforeByGeometry(mesh_, Spoke(3), Spoke(5))
                            ? Spoke(3)
                            : Spoke(5));
}

TEST_F(HexFanTest, FaceAngleBelowTurningAngleIsNotRThetaStrong) {
  SetSpoke(3, 20);  // B = 60 > A = 20, though w = 10 dominates.
  const auto c = EdgeCandidates(mesh_, angle_, arriving_);
  for (size_t i = 0; i < c.size(); ++i) {
    EXPECT_FALSE(IsRThetaStrong(c, i, 4, 5 * kRadPerDeg));
  }
  EXPECT_FALSE(Strongest(true).has_value());
}

TEST_F(HexFanTest, NothingAboveThetaLMeansNoEdge) {
  for (int k = 2; k <= 6; ++k) SetSpoke(k, 4);
  EXPECT_FALSE(Strongest(true).has_value());
}

}  // namespace
}  // namespace ridgeline
