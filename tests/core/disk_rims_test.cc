// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/disk_rims.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

// A drill point turned inside out: a cylinder of radius 3.5 in k facets,
// 5 high, whose top is a 118-degree cone ground to a flat disk of radius
// 0.8, fanned from its first rim vertex as CAD exports fan a planar face.
// The cylinder meets the cone at 59 degrees, the cone the disk at 31;
// across the disk the 31-degree rim sees its own far side, 1.6 away.
MeshArrays FlatTippedPoint(int k) {
  const double tip = (3.5 - 0.8) / std::tan(59 * kRadPerDeg);
  return SteppedDiskMesh(k, 0.8, tip, 3.5, 0, -5);
}

// The smooth-turning edges of `arrays`, the rules as the detector runs
// them, disk_rims as asked.
std::vector<int> SmoothTurning(const MeshArrays& arrays, bool disk_rims) {
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures m = ComputeMeasures(mesh, {}).value();
  ContrastRules rules{true, true, true, true, true, true, true};
  rules.disk_rims = disk_rims;
  return ClassifyEdgeContrast(mesh, m, m.face_angle, kFace, nullptr, nullptr,
                              nullptr, rules)
      .value()
      .smooth_turning;
}

// Without the rule the flat's rim is a run's middle (its far side and the
// cone's foot both like it, the bands within a factor 3) and both circles
// are flattened as facet lines; with it, no edge of either circle is (the
// cylinder's and the cone's own facet lines stay smooth-turning).
TEST(DiskRimsTest, ADrillPointsFlatAndFootAreNoFacetLines) {
  for (int k : {12, 32}) {
    const MeshArrays point = FlatTippedPoint(k);
    const TriMesh mesh = ToTriMesh(point);
    const MeshMeasures m = ComputeMeasures(mesh, {}).value();
    std::vector<int> circles;
    for (int i = 0; i < k; ++i) {
      circles.push_back(EdgeBetween(mesh, i, (i + 1) % k));
      circles.push_back(EdgeBetween(mesh, k + i, k + (i + 1) % k));
    }
    EXPECT_NEAR(m.face_angle[circles[0]] / kRadPerDeg, 31, 1) << k;
    EXPECT_NEAR(m.face_angle[circles[1]] / kRadPerDeg, 59, 1) << k;
    auto on_circles = [&](const std::vector<int>& smooth) {
      return std::count_if(smooth.begin(), smooth.end(), [&](int e) {
        return std::count(circles.begin(), circles.end(), e) > 0;
      });
    };
    EXPECT_EQ(on_circles(SmoothTurning(point, false)), 2 * k) << k;
    const std::vector<int> on = SmoothTurning(point, true);
    EXPECT_EQ(on_circles(on), 0) << k;
    // The wall's and the cone's facet lines.
    EXPECT_EQ(on.size(), static_cast<size_t>(2 * k)) << k;
  }
}

// A coarse cylinder's facet lines, short (a washer) or long, and a sphere's
// are smooth-turning as before: their like neighbours are other lines, not
// reached along their own curve.
TEST(DiskRimsTest, FacetLinesStaySmooth) {
  for (const MeshArrays& arrays :
       {PrismMesh(RegularPolygon(12), 0.1), PrismMesh(RegularPolygon(12), 3),
        SphereMesh(8, 12)}) {
    const std::vector<int> off = SmoothTurning(arrays, false);
    EXPECT_FALSE(off.empty());
    EXPECT_EQ(SmoothTurning(arrays, true), off);
  }
}

}  // namespace
}  // namespace ridgeline
