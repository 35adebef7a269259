// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/smooth_turning.h"

#include <cmath>

#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

TEST(SmoothTurningTest, FlattensExactlyTheListedEdges) {
  std::vector<double> crease = {0.5, 0.6, 0.7, 0.8};
  EdgeContrast contrast;
  contrast.smooth_turning = {1, 3};
  FlattenSmoothTurning(contrast, crease);
  EXPECT_EQ(crease, (std::vector<double>{0.5, 0, 0.7, 0}));
}

// A 12-facet cylinder's 30-degree facet lines are flattened, its 90-degree
// rims are not; a cube's edges are not.
TEST(SmoothTurningTest, CoarseCylinderFacetLinesBecomeFlat) {
  const UrlThresholds face{40 * M_PI / 180, 5 * M_PI / 180, 4};
  for (const auto& [arrays, flat] :
       {std::pair{PrismMesh(RegularPolygon(12), 2.0), 12},
        std::pair{CubeMesh(2), 0}}) {
    const TriMesh mesh = ToTriMesh(arrays);
    auto measures = ComputeMeasures(mesh, {});
    ASSERT_TRUE(measures.ok());
    std::vector<double> crease = measures->face_angle;
    auto contrast = ClassifyEdgeContrast(mesh, *measures, crease, face);
    ASSERT_TRUE(contrast.ok());
    FlattenSmoothTurning(*contrast, crease);
    int flattened = 0, sharp_kept = 0;
    for (size_t e = 0; e < crease.size(); ++e) {
      if (measures->face_angle[e] > 0.1 && crease[e] == 0) ++flattened;
      if (measures->face_angle[e] > 80 * M_PI / 180 && crease[e] > 0) {
        ++sharp_kept;
      }
    }
    EXPECT_EQ(flattened, flat);
    EXPECT_GT(sharp_kept, 0);
  }
}

}  // namespace
}  // namespace ridgeline
