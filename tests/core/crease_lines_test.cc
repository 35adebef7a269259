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
#include "core/detect.h"
#include "core/detect_options.h"
#include "core/edge_contrast.h"
#include "core/falseness.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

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

// A 2 mm sheet strap 24 wide pressed into a joggle, as
// tests/data/cad_holdout9's strap: the bottom bends up by 15 degrees at
// y = 20 (convex), runs up a ramp 3 high and bends back level (concave);
// the top does the same 2 higher. Profile (y, z) counter-clockwise, swept
// along x, every face a quad of two triangles: each bend line is one edge
// from one side wall's outline to the other's. Vertex i of the profile is
// i at x = 0 and i + 8 at x = 24.
MeshArrays JoggleMesh() {
  const double run = 3 / std::tan(15 * kRadPerDeg);
  const double back = 2 * std::tan(7.5 * kRadPerDeg);
  const std::array<double, 2> yz[8] = {{0, 0},         {20, 0},
                                       {20 + run, 3},  {44 + run, 3},
                                       {44 + run, 5},  {20 + run - back, 5},
                                       {20 - back, 2}, {0, 2}};
  MeshArrays m;
  for (double x : {0.0, 24.0}) {
    for (const auto& p : yz) m.positions.push_back({x, p[0], p[1]});
  }
  for (uint32_t i = 0; i < 8; ++i) {
    const uint32_t j = (i + 1) % 8;
    m.triangles.push_back({i, j, j + 8});
    m.triangles.push_back({i, j + 8, i + 8});
  }
  // The side walls: bottom vertex b against top vertex 7 - b.
  for (uint32_t b = 0; b < 3; ++b) {
    const uint32_t c = b + 1, tb = 7 - b, tc = 6 - b;
    m.triangles.push_back({b, tc, c});
    m.triangles.push_back({b, tb, tc});
    m.triangles.push_back({b + 8, c + 8, tc + 8});
    m.triangles.push_back({b + 8, tc + 8, tb + 8});
  }
  return m;
}

std::vector<int> UnlikeCrisp(const TriMesh& mesh, bool unlike_sides) {
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  ContrastRules rules{true, true};
  rules.ended_lines = true;
  rules.unlike_sides = unlike_sides;
  return ClassifyEdgeContrast(mesh, m, m.face_angle, kFace, nullptr, nullptr,
                              nullptr, rules)
      ->crisp;
}

TEST(CreaseLinesTest, AJoggleBendBesideARampTurningBackIsEnded) {
  const TriMesh mesh = ToTriMesh(JoggleMesh());
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  std::vector<int> bends = {EdgeBetween(mesh, 1, 9), EdgeBetween(mesh, 2, 10),
                            EdgeBetween(mesh, 5, 13), EdgeBetween(mesh, 6, 14)};
  std::sort(bends.begin(), bends.end());
  for (int e : bends) EXPECT_NEAR(m.face_angle[e] / kRadPerDeg, 15, 1e-6);
  // Each bend's rival across the ramp is the other bend, as sharp: crisp's
  // contrast refuses it, and a like fold makes no ended line.
  EXPECT_TRUE(UnlikeCrisp(mesh, false).empty());
  // That rival bends the other way: it explains none of the bend's turning.
  EXPECT_EQ(UnlikeCrisp(mesh, true), bends);
}

TEST(CreaseLinesTest, OnlyANeighbourBendingTheOtherWayIsUnlike) {
  // A side up to a sharp crease apart from the edge is a flat; the other
  // side's neighbour as sharp as the edge is a like fold (a coarse
  // cylinder's next facet line) unless it bends the other way.
  const TriMesh mesh = ToTriMesh(JoggleMesh());
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const int e = EdgeBetween(mesh, 1, 9);
  const edge_across::Neighbour side[2] = {{-1, 0, 20}, {7, 0.26, 11.6}};
  const double a = 0.26;
  EXPECT_FALSE(
      EndedLineContender(mesh, m.face_angle, a, kFace.upper_rad, e, side)
          .beside_flat);
  const SideBends like{1, {0, 1}}, unlike{1, {0, -1}}, none{1, {0, 0}};
  EXPECT_FALSE(
      EndedLineContender(mesh, m.face_angle, a, kFace.upper_rad, e, side, &like)
          .beside_flat);
  const CreaseLineContender c = EndedLineContender(
      mesh, m.face_angle, a, kFace.upper_rad, e, side, &unlike);
  EXPECT_TRUE(c.beside_flat);
  EXPECT_EQ(c.side_angle[1], 0);
  // Bending the other way, but far shallower than the edge: no bend and
  // its return.
  const edge_across::Neighbour shallow[2] = {{-1, 0, 20}, {7, 0.1, 11.6}};
  EXPECT_FALSE(EndedLineContender(mesh, m.face_angle, a, kFace.upper_rad, e,
                                  shallow, &unlike)
                   .beside_flat);
  // A convexity unknown (0) says nothing.
  EXPECT_FALSE(
      EndedLineContender(mesh, m.face_angle, a, kFace.upper_rad, e, side, &none)
          .beside_flat);
}

// RoofMesh's profile swept along z in `sections` equal sections of a
// length of 20, each side a strip of two triangles a section, the end faces
// fanned from their centroids: the ridge (profile vertex 3) is a straight
// line of `sections` edges from one end face's outline to the other's.
// Vertex i of section boundary k is k * 6 + i.
MeshArrays SweptRoofMesh(int sections) {
  const std::array<double, 2> yz[6] = {{0, 0},           {10, 0},
                                       {10, 5},          {5.1704, 6.2941},
                                       {2.2160, 5.7732}, {0, 4.9667}};
  MeshArrays m;
  for (int k = 0; k <= sections; ++k) {
    for (const auto& p : yz) {
      m.positions.push_back({p[0], p[1], 20.0 * k / sections});
    }
  }
  for (uint32_t k = 0; k < static_cast<uint32_t>(sections); ++k) {
    for (uint32_t i = 0; i < 6; ++i) {
      const uint32_t a = 6 * k + i, b = 6 * k + (i + 1) % 6;
      m.triangles.push_back({a, b, b + 6});
      m.triangles.push_back({a, b + 6, a + 6});
    }
  }
  for (int end = 0; end < 2; ++end) {
    const uint32_t base = end == 0 ? 0 : 6 * static_cast<uint32_t>(sections);
    const uint32_t c = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back({5, 3, end == 0 ? 0.0 : 20.0});
    for (uint32_t i = 0; i < 6; ++i) {
      const uint32_t a = base + i, b = base + (i + 1) % 6;
      if (end == 0) {
        m.triangles.push_back({c, b, a});
      } else {
        m.triangles.push_back({c, a, b});
      }
    }
  }
  return m;
}

TEST(CreaseLinesTest, AFlankedEdgeNeitherMakesNorBreaksAnEndedLine) {
  // The swept roof's ridge in three edges. Its middle edge has a slot's
  // rim on one side and the eave on the other (both sides flats up to
  // features): the line is ended with one edge beside a flat, never with
  // none, and with the rule off (flanked cleared) the middle edge breaks it.
  const TriMesh mesh = ToTriMesh(SweptRoofMesh(3));
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  std::vector<int> ridge = {EdgeBetween(mesh, 3, 9), EdgeBetween(mesh, 9, 15),
                            EdgeBetween(mesh, 15, 21)};
  for (int e : ridge) EXPECT_NEAR(m.face_angle[e] / kRadPerDeg, 25, 0.1);
  auto ended = [&](const std::vector<CreaseLineContender>& line) {
    return CreaseLineEdges(mesh, m.face_angle, m.face_angle, kFace.upper_rad,
                           line, true);
  };
  CreaseLineContender beside{0, {0, 0}, true}, flanked{0, {0, 0}, false, true};
  std::vector<CreaseLineContender> line = {beside, flanked, beside};
  for (int k = 0; k < 3; ++k) line[k].edge = ridge[k];
  std::sort(ridge.begin(), ridge.end());
  std::vector<int> kept = ended(line);
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(kept, ridge);
  line[1].flanked = false;
  EXPECT_TRUE(ended(line).empty());
  line = {flanked, flanked, flanked};
  for (int k = 0; k < 3; ++k) line[k].edge = ridge[k];
  EXPECT_TRUE(ended(line).empty());
}

TEST(CreaseLinesTest, BothSidesUpToFeaturesIsFlankedNotBesideAFlat) {
  // The joggle's first bend with the part's two end faces' outlines (90
  // degrees, apart from it) for sides: nothing explains its turning, but
  // no shallower side says it is sharper than its surroundings.
  const TriMesh mesh = ToTriMesh(JoggleMesh());
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const int e = EdgeBetween(mesh, 1, 9);
  const double a = m.face_angle[e], right = M_PI / 2;
  const edge_across::Neighbour ends[2] = {{EdgeBetween(mesh, 0, 7), right, 20},
                                          {EdgeBetween(mesh, 3, 4), right, 35}};
  CreaseLineContender c =
      EndedLineContender(mesh, m.face_angle, a, kFace.upper_rad, e, ends);
  EXPECT_FALSE(c.beside_flat);
  EXPECT_TRUE(c.flanked);
  EXPECT_TRUE(c.unexplained);
  EXPECT_EQ(c.side_angle[0], 0);
  EXPECT_EQ(c.side_angle[1], 0);
  // The rule off: not flanked (the same sides otherwise).
  c = EndedLineContender(mesh, m, nullptr, true, false, false, a,
                         kFace.upper_rad, e, ends);
  EXPECT_FALSE(c.flanked);
  EXPECT_TRUE(c.unexplained);
  // A like fold shallower by 1.25 on one side: beside a flat, and that
  // side explains part of its turning.
  const edge_across::Neighbour like[2] = {ends[0], {7, a / 2, 11.6}};
  c = EndedLineContender(mesh, m.face_angle, a, kFace.upper_rad, e, like);
  EXPECT_TRUE(c.beside_flat);
  EXPECT_FALSE(c.flanked);
  EXPECT_FALSE(c.unexplained);
}

std::vector<int> SheetBends(const TriMesh& mesh, bool sheet_bends) {
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  ContrastRules rules{true, true};
  rules.ended_lines = true;
  rules.unlike_sides = true;
  rules.sheet_bends = sheet_bends;
  return ClassifyEdgeContrast(mesh, m, m.face_angle, kFace, nullptr, nullptr,
                              nullptr, rules)
      ->sheet_bends;
}

// The feature edges DetectFeatures finds on `arrays` with `sheet_bends`.
std::vector<std::array<uint32_t, 2>> Features(const MeshArrays& arrays,
                                              bool sheet_bends) {
  DetectOptions options;
  options.rules.sheet_bends = sheet_bends;
  // Held: a range-for over a temporary StatusOr's member would read it
  // after it is gone.
  const absl::StatusOr<DetectionResult> result =
      DetectFeatures(arrays, options);
  std::vector<std::array<uint32_t, 2>> out;
  for (const FeatureEdge& e : result->edges) {
    out.push_back({std::min(e.v0, e.v1), std::max(e.v0, e.v1)});
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CreaseLinesTest, AJoggleBendIsASheetBendAndNoRung) {
  // Each bend lies between a flat up to the far end's outline and the
  // ramp's other bend going back: nothing beside it explains its turning.
  const TriMesh mesh = ToTriMesh(JoggleMesh());
  std::vector<int> bends = {EdgeBetween(mesh, 1, 9), EdgeBetween(mesh, 2, 10),
                            EdgeBetween(mesh, 5, 13), EdgeBetween(mesh, 6, 14)};
  std::sort(bends.begin(), bends.end());
  EXPECT_EQ(SheetBends(mesh, true), bends);
  EXPECT_TRUE(SheetBends(mesh, false).empty());
  // One edge from one side wall's outline to the other's, which turn by
  // its own 15 degrees there: a rung by its ends, unless a sheet bend.
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  std::vector<uint8_t> feature(mesh.n_edges(), 0);
  for (uint32_t i = 0; i < 8; ++i) {
    feature[EdgeBetween(mesh, i, (i + 1) % 8)] = 1;
    feature[EdgeBetween(mesh, i + 8, (i + 1) % 8 + 8)] = 1;
  }
  Subcurve bend;
  bend.vertices = {1, 9};
  bend.edges = {EdgeBetween(mesh, 1, 9)};
  EXPECT_TRUE(IsRung(mesh, bend, m.face_angle, feature));
  std::vector<uint8_t> planes(mesh.n_edges(), 0);
  for (int e : bends) planes[e] = 1;
  EXPECT_FALSE(IsRung(mesh, bend, m.face_angle, feature, &planes));
  // The detector: the four bends found with the rule, not without.
  const std::vector<std::array<uint32_t, 2>> with =
      Features(JoggleMesh(), true);
  const std::vector<std::array<uint32_t, 2>> without =
      Features(JoggleMesh(), false);
  for (const std::array<uint32_t, 2> bend_vertices :
       {std::array<uint32_t, 2>{1, 9}, {2, 10}, {5, 13}, {6, 14}}) {
    EXPECT_TRUE(std::binary_search(with.begin(), with.end(), bend_vertices));
    EXPECT_FALSE(
        std::binary_search(without.begin(), without.end(), bend_vertices));
  }
}

}  // namespace
}  // namespace ridgeline
