// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/crease_lines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

// The closed surface of revolution of `profile` ((radius, z) from the bottom
// pole to the top pole, both of radius 0) about the z axis, in `segments`
// sectors, each band cut into two triangles as a CAD export does.
MeshArrays RevolvedMesh(const std::vector<std::array<double, 2>>& profile,
                        int segments) {
  MeshArrays m;
  const int rings = static_cast<int>(profile.size()) - 2;
  m.positions.push_back({0, 0, profile.front()[1]});
  for (int r = 1; r <= rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const double p = 2 * M_PI * s / segments;
      m.positions.push_back({profile[r][0] * std::cos(p),
                             profile[r][0] * std::sin(p), profile[r][1]});
    }
  }
  m.positions.push_back({0, 0, profile.back()[1]});
  const uint32_t top = static_cast<uint32_t>(m.positions.size() - 1);
  auto id = [&](int r, int s) {
    return static_cast<uint32_t>(1 + (r - 1) * segments + (s % segments));
  };
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0, id(1, s + 1), id(1, s)});
    m.triangles.push_back({top, id(rings, s), id(rings, s + 1)});
  }
  for (int r = 1; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      m.triangles.push_back({id(r, s), id(r, s + 1), id(r + 1, s + 1)});
      m.triangles.push_back({id(r, s), id(r + 1, s + 1), id(r + 1, s)});
    }
  }
  return m;
}

// A cylinder of radius 1 and height 2.5 with a tangent hemisphere on top
// (9 bands) and underneath a spherical cap (4 bands) whose rim normal is
// 90 - crease_deg from the axis: a crease of crease_deg round z = 0, ring 5
// of the profile. crease_deg 0 is a hemisphere: no crease.
std::vector<std::array<double, 2>> DomedProfile(double crease_deg) {
  std::vector<std::array<double, 2>> p;
  const double a = (90 - crease_deg) * kRadPerDeg;
  const double big = 1 / std::sin(a), centre = big * std::cos(a);
  for (int i = 0; i <= 4; ++i) {
    const double phi = a * i / 4;
    p.push_back({big * std::sin(phi), centre - big * std::cos(phi)});
  }
  for (int i = 0; i <= 9; ++i) {
    const double theta = M_PI / 2 * (9 - i) / 9;
    p.push_back({std::sin(theta), 2.5 + std::cos(theta)});
  }
  return p;
}

// The edges of ring `ring` (its vertices numbered as RevolvedMesh does).
std::vector<int> RingEdges(const TriMesh& mesh, int ring, int segments) {
  std::vector<int> out;
  for (int s = 0; s < segments; ++s) {
    out.push_back(EdgeBetween(mesh, 1 + (ring - 1) * segments + s,
                              1 + (ring - 1) * segments + (s + 1) % segments));
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> Crisp(const TriMesh& mesh, bool crease_lines) {
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  return ClassifyEdgeContrast(mesh, m, m.face_angle, kFace, nullptr, nullptr,
                              nullptr, ContrastRules{true, crease_lines})
      ->crisp;
}

TEST(CreaseLinesTest, AShallowRimBetweenTwoCurvedSurfacesIsACreaseLine) {
  const TriMesh mesh = ToTriMesh(RevolvedMesh(DomedProfile(25), 24));
  const std::vector<int> rim = RingEdges(mesh, 4, 24);
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  // Sharper than crisp's contrast allows: the cap's facet lines beside it
  // turn by more than a quarter of it.
  EXPECT_LT(m.face_angle[rim[0]], 40 * kRadPerDeg);
  EXPECT_GT(m.face_angle[RingEdges(mesh, 3, 24)[0]] * 4, m.face_angle[rim[0]]);
  EXPECT_TRUE(Crisp(mesh, false).empty());
  EXPECT_EQ(Crisp(mesh, true), rim);
}

TEST(CreaseLinesTest, TheFacetLinesOfSmoothSurfacesAreNone) {
  // The same body with a tangent hemisphere for a cap, at 24 and at 8
  // sectors, and UV spheres: crease lines add no crisp edge.
  for (const MeshArrays& smooth :
       {RevolvedMesh(DomedProfile(0), 24), RevolvedMesh(DomedProfile(0), 8),
        SphereMesh(8, 16), SphereMesh(5, 8)}) {
    const TriMesh mesh = ToTriMesh(smooth);
    EXPECT_EQ(Crisp(mesh, true), Crisp(mesh, false));
  }
}

TEST(CreaseLinesTest, ARingAsSharpAsItsMeridiansIsNoCrease) {
  // A UV sphere's rings with their across neighbours taken as flat: still
  // no crease line, since the meridians meeting them turn as much.
  const TriMesh mesh = ToTriMesh(SphereMesh(8, 16));
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  std::vector<CreaseLineContender> ring;
  for (int e : RingEdges(mesh, 4, 16)) ring.push_back({e, {0, 0}});
  EXPECT_TRUE(CreaseLineEdges(mesh, m.face_angle, m.face_angle, kFace.upper_rad,
                              ring, false)
                  .empty());
}

TEST(CreaseLinesTest, AnOpenLineMustBeLong) {
  // The domed rim without one of its edges: an open line of segments - 1
  // edges, kept from kCreaseLineMinEdges edges on.
  for (int segments : {10, 24}) {
    const TriMesh mesh = ToTriMesh(RevolvedMesh(DomedProfile(25), segments));
    const MeshMeasures m = *ComputeMeasures(mesh, {});
    std::vector<int> rim = RingEdges(mesh, 4, segments);
    rim.pop_back();
    std::vector<CreaseLineContender> line;
    for (int e : rim) line.push_back({e, {0, 0}});
    const std::vector<int> kept = CreaseLineEdges(
        mesh, m.face_angle, m.face_angle, kFace.upper_rad, line, false);
    if (segments - 1 >= kCreaseLineMinEdges) {
      EXPECT_EQ(kept, rim) << segments;
    } else {
      EXPECT_TRUE(kept.empty()) << segments;
    }
  }
}

// A prism 20 long whose roof rises from the right wall's eave (75 degrees)
// at 15 degrees to a ridge (vertex 3) folding 25, then a 10-degree fold
// (vertex 4) and a 70-degree eave on the left wall. The ridge is one edge
// from one end face's outline to the other's, a flat up to the right eave
// on one side, the 10-degree fold on the other.
MeshArrays RoofMesh() {
  return PrismMesh({{0, 0},
                    {10, 0},
                    {10, 5},
                    {5.1704, 6.2941},
                    {2.2160, 5.7732},
                    {0, 4.9667}},
                   20);
}

std::vector<int> EndedCrisp(const TriMesh& mesh, bool ended_lines) {
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  ContrastRules rules{true, true};
  rules.ended_lines = ended_lines;
  return ClassifyEdgeContrast(mesh, m, m.face_angle, kFace, nullptr, nullptr,
                              nullptr, rules)
      ->crisp;
}

TEST(CreaseLinesTest, AShortStraightLineBetweenStrongCreasesIsEnded) {
  const TriMesh mesh = ToTriMesh(RoofMesh());
  const int ridge = EdgeBetween(mesh, 3, 9);
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  EXPECT_NEAR(m.face_angle[ridge] / kRadPerDeg, 25, 0.1);
  // One edge, going on into no edge of its angle: crisp alone refuses it.
  EXPECT_TRUE(EndedCrisp(mesh, false).empty());
  EXPECT_EQ(EndedCrisp(mesh, true), std::vector<int>{ridge});
}

TEST(CreaseLinesTest, AnEndedLineNeedsAFlatBesideIt) {
  // The ridge's contender, and the same without a flat beside it (as a
  // coarse cylinder's facet line beside its neighbours): no line, however
  // its ends lie.
  const TriMesh mesh = ToTriMesh(RoofMesh());
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const int ridge = EdgeBetween(mesh, 3, 9);
  std::vector<CreaseLineContender> line{{ridge, {0, 0}, true}};
  EXPECT_EQ(CreaseLineEdges(mesh, m.face_angle, m.face_angle, kFace.upper_rad,
                            line, true),
            std::vector<int>{ridge});
  EXPECT_TRUE(CreaseLineEdges(mesh, m.face_angle, m.face_angle, kFace.upper_rad,
                              line, false)
                  .empty());
  line[0].beside_flat = false;
  EXPECT_TRUE(CreaseLineEdges(mesh, m.face_angle, m.face_angle, kFace.upper_rad,
                              line, true)
                  .empty());
}

}  // namespace
}  // namespace ridgeline
