// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/asserted_features.h"

#include "gtest/gtest.h"
#include "tests/core/flat_grid.h"

namespace ridgeline {
namespace {

using ::ridgeline::testing::FlatGrid;
using ::ridgeline::testing::GridId;
using ::ridgeline::testing::GridRow;

TEST(AssertedFeaturesTest, BoundaryAndNonManifoldEdgesAreFeaturesByDefinition) {
  const TriMesh mesh = FlatGrid();
  const int rim = EdgeBetween(mesh, GridId(0, 0), GridId(1, 0));
  const int inner = EdgeBetween(mesh, GridId(4, 4), GridId(5, 4));
  const std::vector<bool> none;
  EXPECT_TRUE(AssertedFeatures(mesh, none).IsFeatureByDefinition(rim));
  EXPECT_FALSE(AssertedFeatures(mesh, none).IsFeatureByDefinition(inner));
  std::vector<bool> non_manifold(mesh.n_edges(), false);
  non_manifold[inner] = true;
  EXPECT_TRUE(
      AssertedFeatures(mesh, non_manifold).IsFeatureByDefinition(inner));
}

TEST(AssertedFeaturesTest, AssertingMarksEdgesOnceAndTheirEndsKnown) {
  const TriMesh mesh = FlatGrid();
  const std::vector<bool> none;
  AssertedFeatures features(mesh, none);
  const int e = EdgeBetween(mesh, GridId(4, 4), GridId(5, 4));
  features.AssertEdge(e);
  features.AssertEdge(e);
  EXPECT_EQ(features.edges(), std::vector<int>{e});
  EXPECT_TRUE(features.feature()[e]);
  EXPECT_TRUE(features.known()[GridId(4, 4)] && features.known()[GridId(5, 4)]);
  EXPECT_FALSE(features.known()[GridId(6, 4)]);
  EXPECT_FALSE(features.subcurve_end()[GridId(4, 4)]);
  EXPECT_EQ(features.asserted_subcurves(), 0);
}

TEST(AssertedFeaturesTest, OpenSubcurvesMarkTheirEndsClosedOnesDoNot) {
  const TriMesh mesh = FlatGrid();
  const std::vector<bool> none;
  AssertedFeatures features(mesh, none);
  features.AssertSubcurve(GridRow(mesh, 5, 2, 6));
  EXPECT_EQ(features.edges().size(), 4u);
  EXPECT_TRUE(features.subcurve_end()[GridId(2, 5)]);
  EXPECT_TRUE(features.subcurve_end()[GridId(6, 5)]);
  EXPECT_FALSE(features.subcurve_end()[GridId(4, 5)]);
  Subcurve loop = GridRow(mesh, 7, 2, 4);
  loop.closed = true;  // Not a real loop: only the flag is read.
  features.AssertSubcurve(loop);
  EXPECT_FALSE(features.subcurve_end()[GridId(2, 7)]);
  EXPECT_TRUE(features.known()[GridId(2, 7)]);
  EXPECT_EQ(features.asserted_subcurves(), 2);
}

}  // namespace
}  // namespace ridgeline
