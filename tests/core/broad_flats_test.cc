// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/broad_flats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr int kSides = 16;
constexpr double kHeight = 2.0;
const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

enum class Top { kStraight, kFlatCurve, kOnCylinder };

// A band of kSides sides round the z axis, corners on the unit circle, from
// z = 0 to z = kHeight, each side cut from its bottom corners as a CAD export
// cuts a planar face from its boundary. Its top: the straight chord (a
// kSides-facet cylinder, one strip of two triangles a side), or three more
// points a side, in the side's plane on a curve rising to the middle (a
// prism's flat cut by a cone, as on a knob), or on the unit cylinder at the
// corners' height (a cylinder whose rim was sampled finer than its facets).
// Vertex 2 i is side i's bottom corner, 2 i + 1 its top corner.
MeshArrays Band(Top top) {
  MeshArrays m;
  const auto corner = [](int i) {
    const double p = 2 * M_PI * i / kSides;
    return std::array<double, 2>{std::cos(p), std::sin(p)};
  };
  for (int i = 0; i < kSides; ++i) {
    const auto c = corner(i);
    m.positions.push_back({c[0], c[1], 0});
    m.positions.push_back({c[0], c[1], kHeight});
  }
  for (int i = 0; i < kSides; ++i) {
    const uint32_t b0 = 2 * i, t0 = 2 * i + 1;
    const uint32_t b1 = 2 * ((i + 1) % kSides), t1 = b1 + 1;
    m.triangles.push_back({b0, b1, t1});
    std::vector<uint32_t> rim = {t1};
    if (top != Top::kStraight) {
      const auto c0 = corner(i), c1 = corner(i + 1);
      for (int k = 3; k >= 1; --k) {
        const double t = k / 4.0;
        std::array<double, 3> p = {c0[0] + t * (c1[0] - c0[0]),
                                   c0[1] + t * (c1[1] - c0[1]), kHeight};
        if (top == Top::kFlatCurve) {
          p[2] += 0.05 * std::sin(M_PI * t);
        } else {
          const double r = std::hypot(p[0], p[1]);
          p[0] /= r;
          p[1] /= r;
        }
        rim.push_back(static_cast<uint32_t>(m.positions.size()));
        m.positions.push_back(p);
      }
    }
    rim.push_back(t0);
    for (size_t k = 0; k + 1 < rim.size(); ++k) {
      m.triangles.push_back({b0, rim[k], rim[k + 1]});
    }
  }
  return m;
}

// The band's side lines (between vertices 2 i and 2 i + 1), ascending; split
// 1-to-4, both halves of each.
std::vector<int> SideLines(const TriMesh& mesh, const SubdividedMesh* split) {
  std::vector<int> out;
  for (int i = 0; i < kSides; ++i) {
    const int b = 2 * i;
    if (split == nullptr) {
      out.push_back(EdgeBetween(mesh, b, b + 1));
      continue;
    }
    const int mid = static_cast<int>(split->midpoint.at(VertexPair(b, b + 1)));
    out.push_back(EdgeBetween(mesh, b, mid));
    out.push_back(EdgeBetween(mesh, mid, b + 1));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> AllEdges(const TriMesh& mesh) {
  std::vector<int> out;
  for (auto e : mesh.edges()) out.push_back(e.idx());
  return out;
}

TEST(BroadFlatsTest, APrismsFlatsCutByACurveAreBroad) {
  for (bool split : {false, true}) {
    const MeshArrays band = Band(Top::kFlatCurve);
    const SubdividedMesh x4 = MidpointSubdivide(band);
    const TriMesh mesh = ToTriMesh(split ? x4.mesh : band);
    const MeshMeasures m = *ComputeMeasures(mesh, {});
    EXPECT_EQ(BroadFlatEdges(mesh, m, AllEdges(mesh)),
              SideLines(mesh, split ? &x4 : nullptr))
        << split;
  }
}

TEST(BroadFlatsTest, ACylindersFacetsAreNone) {
  // Strips of two triangles, and facets whose rim was sampled finer than
  // the facets (those points lie on the cylinder, off the facet's plane),
  // whole and split 1-to-4; and a prism cut square, corner for corner the
  // same mesh as a cylinder.
  for (Top top : {Top::kStraight, Top::kOnCylinder}) {
    for (bool split : {false, true}) {
      const MeshArrays band = Band(top);
      const TriMesh mesh =
          ToTriMesh(split ? MidpointSubdivide(band).mesh : band);
      const MeshMeasures m = *ComputeMeasures(mesh, {});
      EXPECT_TRUE(BroadFlatEdges(mesh, m, AllEdges(mesh)).empty())
          << static_cast<int>(top) << " " << split;
    }
  }
  const TriMesh prism = ToTriMesh(PrismMesh(RegularPolygon(kSides), 3));
  EXPECT_TRUE(
      BroadFlatEdges(prism, *ComputeMeasures(prism, {}), AllEdges(prism))
          .empty());
}

TEST(BroadFlatsTest, EdgeContrastKeepsTheFlatsCreases) {
  // The knob's side lines are a run of equal 22.5-degree lines: smooth-
  // turning without the rule, crisp creases with it.
  const TriMesh mesh = ToTriMesh(Band(Top::kFlatCurve));
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const std::vector<int> sides = SideLines(mesh, nullptr);
  EXPECT_NEAR(m.face_angle[sides[0]], 22.5 * kRadPerDeg, 1e-9);
  const auto judge = [&](bool broad_flats) {
    ContrastRules rules;
    rules.broad_flats = broad_flats;
    return *ClassifyEdgeContrast(mesh, m, m.face_angle, kFace, nullptr, nullptr,
                                 nullptr, rules);
  };
  const EdgeContrast off = judge(false), on = judge(true);
  for (int e : sides) {
    EXPECT_TRUE(std::binary_search(off.smooth_turning.begin(),
                                   off.smooth_turning.end(), e));
    EXPECT_FALSE(std::binary_search(on.smooth_turning.begin(),
                                    on.smooth_turning.end(), e));
    EXPECT_TRUE(std::binary_search(on.crisp.begin(), on.crisp.end(), e));
  }
}

}  // namespace
}  // namespace ridgeline
