// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/chamfer_bands.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/detect.h"
#include "core/detect_options.h"
#include "core/edge_contrast.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{30 * kRadPerDeg, 5 * kRadPerDeg, 4};
constexpr double kLength = 60;

// A block swept along x (0 to kLength) whose section is the bottom z = 0
// and `top`, a chain (y, z) from the right wall's top (y largest) to the
// left wall's (y = 0), y falling, z above 0; every face a quad of two
// triangles, so each line is one edge from one end's outline to the
// other's, as a loose CAD export cuts it. The bottom carries a vertex
// below each top vertex, so the end caps are quads. Loop vertex k is k at
// x = 0 and k + n at x = kLength; bottom k (y rising) lies below top
// n - 1 - k. Returns the loop index of top[i] in `top_index`.
MeshArrays SweptBlock(const std::vector<std::array<double, 2>>& top) {
  const uint32_t t = static_cast<uint32_t>(top.size());
  const uint32_t n = 2 * t;
  std::vector<std::array<double, 2>> loop;
  for (uint32_t k = 0; k < t; ++k) loop.push_back({top[t - 1 - k][0], 0});
  for (const auto& p : top) loop.push_back(p);
  MeshArrays m;
  for (double x : {0.0, kLength}) {
    for (const auto& p : loop) m.positions.push_back({x, p[0], p[1]});
  }
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t j = (i + 1) % n;
    m.triangles.push_back({i, j, j + n});
    m.triangles.push_back({i, j + n, i + n});
  }
  for (uint32_t b = 0; b + 1 < t; ++b) {
    const uint32_t c = b + 1, tb = n - 1 - b, tc = n - 2 - b;
    m.triangles.push_back({b, tc, c});
    m.triangles.push_back({b, tb, tc});
    m.triangles.push_back({b + n, c + n, tc + n});
    m.triangles.push_back({b + n, tc + n, tb + n});
  }
  return m;
}

// The edge along x at top vertex i of a SweptBlock of `t` top vertices.
int LineAt(const TriMesh& mesh, int t, int i) {
  return EdgeBetween(mesh, t + i, 3 * t + i);
}

std::vector<int> Crisp(const TriMesh& mesh, bool bands, bool beads = true) {
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  ContrastRules rules{true, true};
  rules.ended_lines = true;
  rules.unlike_sides = true;
  rules.sheet_bends = true;
  rules.chamfer_bands = bands;
  rules.bead_bands = beads;
  return ClassifyEdgeContrast(mesh, m, m.face_angle, kFace, nullptr, nullptr,
                              nullptr, rules)
      ->crisp;
}

bool Has(const std::vector<int>& v, int e) {
  return std::find(v.begin(), v.end(), e) != v.end();
}

// tests/data/cad_holdout7's saddle block, loose: a coarse r14 cradle along
// the top, its edges chamfered 1, the chamfer's lines folding 29 (into the
// top) and 19 degrees (into the cradle, whose facet lines fold 16 and 14
// degrees the other way). Section from that mesh.
const std::vector<std::array<double, 2>> kSaddle = {
    {36, 30},         {31.124, 30},     {29.594, 29.152}, {26.987, 26.265},
    {23.685, 24.206}, {20.995, 23.324}, {18, 23},         {15.005, 23.324},
    {12.315, 24.206}, {9.013, 26.265},  {6.406, 29.152},  {4.876, 30},
    {0, 30}};

TEST(ChamferBandsTest, AChamferBetweenATopAndATroughTurningBackIsCrisp) {
  const TriMesh mesh = ToTriMesh(SweptBlock(kSaddle));
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const int t = static_cast<int>(kSaddle.size());
  const int chamfer[4] = {LineAt(mesh, t, 1), LineAt(mesh, t, 2),
                          LineAt(mesh, t, 10), LineAt(mesh, t, 11)};
  EXPECT_NEAR(m.face_angle[chamfer[0]] / kRadPerDeg, 29.0, 0.1);
  EXPECT_NEAR(m.face_angle[chamfer[1]] / kRadPerDeg, 18.9, 0.1);
  // Each line's rival is the other, alike, 1.75 across the chamfer: no
  // contrast. The top line lies beside the top face and folds more than
  // the lower line (an ended line); the lower line folds less than the top
  // line, and a like fold makes no ended line.
  const std::vector<int> without = Crisp(mesh, false);
  const std::vector<int> with = Crisp(mesh, true);
  for (int k = 0; k < 4; ++k) {
    const bool top = k == 0 || k == 3;
    EXPECT_EQ(Has(without, chamfer[k]), top) << k;
    EXPECT_TRUE(Has(with, chamfer[k])) << k;
  }
  // The cradle's facet lines beside the chamfer stay no creases: beyond
  // each like pair of them lies no flank that explains none of it.
  for (int i : {3, 4, 8, 9}) EXPECT_FALSE(Has(with, LineAt(mesh, t, i))) << i;
}

TEST(ChamferBandsTest, AChamferBandOneEdgeLongIsNoRung) {
  // One edge from one end's outline to the other's, which turn by the
  // line's own angle there: the rung rule would drop it.
  const MeshArrays arrays = SweptBlock(kSaddle);
  const int t = static_cast<int>(kSaddle.size());
  for (const bool bands : {false, true}) {
    DetectOptions options;
    options.rules.chamfer_bands = bands;
    // Round rivals keep two of the four on their own (the band's far line
    // is a like facet line beyond it): this test is chamfer bands' alone.
    options.rules.round_rivals = false;
    const absl::StatusOr<DetectionResult> result =
        DetectFeatures(arrays, options);
    ASSERT_TRUE(result.ok());
    int found = 0;
    for (const FeatureEdge& e : result->edges) {
      const uint32_t a = std::min(e.v0, e.v1), b = std::max(e.v0, e.v1);
      for (int i : {1, 2, 10, 11}) {
        found += a == static_cast<uint32_t>(t + i) &&
                 b == static_cast<uint32_t>(3 * t + i);
      }
    }
    EXPECT_EQ(found, bands ? 4 : 0) << bands;
  }
}

// A face between two sharp creases cut into three facets by two lines of
// 9.33 degrees (a gear tooth's flank): from the right wall's top, facets
// of `outer`, 2 and `outer` across, then a 41-degree crease into a slope
// and a flat top.
std::vector<std::array<double, 2>> Flank(double outer) {
  std::vector<std::array<double, 2>> top = {{36, 20}};
  const double dir[3] = {150, 159.33, 168.66};
  const double len[3] = {outer, 2, outer};
  for (int k = 0; k < 3; ++k) {
    const auto& p = top.back();
    top.push_back({p[0] + len[k] * std::cos(dir[k] * kRadPerDeg),
                   p[1] + len[k] * std::sin(dir[k] * kRadPerDeg)});
  }
  const auto& p = top.back();
  top.push_back({p[0] - 4.33, p[1] - 2.5});
  top.push_back({0, top.back()[1]});
  return top;
}

TEST(ChamferBandsTest, FlatsUpToCreasesOnBothFlanksMakeNoBand) {
  for (const double outer : {2.0, 8.0}) {
    const std::vector<std::array<double, 2>> top = Flank(outer);
    const TriMesh mesh = ToTriMesh(SweptBlock(top));
    const MeshMeasures m = *ComputeMeasures(mesh, {});
    const int t = static_cast<int>(top.size());
    const int lines[2] = {LineAt(mesh, t, 1), LineAt(mesh, t, 2)};
    const std::vector<int> with = Crisp(mesh, true);
    for (int e : lines) {
      EXPECT_NEAR(m.face_angle[e] / kRadPerDeg, 9.33, 0.01);
      EXPECT_FALSE(Has(Crisp(mesh, false), e)) << outer;
      // Facets of one width are one face's tessellation (a gear's flank);
      // a band four times narrower than the flats beside it may be a
      // chamfer, but nothing here says which.
      EXPECT_FALSE(Has(with, e)) << outer;
    }
  }
}

// A strip 2 thick with `beads` stamped beads side by side along x, each
// 0.8 high with 25-degree flanks (1.716 across) and a top 4.568 wide, as
// tests/data/cad_holdout13's saddle clamp; beyond the outer feet, flat
// ground 8 wide up to the strip's 90-degree sides. Beads side by side
// share their feet's bottoms (0.5 wide): a corrugated sheet.
std::vector<std::array<double, 2>> Beads(int beads) {
  const double flank = 0.8 / std::tan(25 * kRadPerDeg), top = 4.568;
  const double pitch = 2 * flank + top + 0.5;
  std::vector<std::array<double, 2>> chain = {{16 + beads * pitch, 2}};
  double y = 8 + beads * pitch;
  for (int b = 0; b < beads; ++b) {
    if (b > 0) y -= 0.5;
    chain.push_back({y, 2});
    chain.push_back({y - flank, 2.8});
    chain.push_back({y - flank - top, 2.8});
    chain.push_back({y - 2 * flank - top, 2});
    y -= 2 * flank + top;
  }
  chain.push_back({0, 2});
  return chain;
}

// Bead bands: a bead's top lines (25 degrees each, the other line its
// like rival across the top, the feet bending back across the flanks) are
// crisp with bead bands, and lines of nothing else; not without it, nor
// on a corrugated sheet, whose feet have the next bead's feet beyond them.
TEST(ChamferBandsTest, ABeadsTopLinesAreCrispWithBeadBands) {
  const std::vector<std::array<double, 2>> one = Beads(1);
  const TriMesh mesh = ToTriMesh(SweptBlock(one));
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const int t = static_cast<int>(one.size());
  const int tops[2] = {LineAt(mesh, t, 2), LineAt(mesh, t, 3)};
  const int feet[2] = {LineAt(mesh, t, 1), LineAt(mesh, t, 4)};
  for (int e : tops) EXPECT_NEAR(m.face_angle[e] / kRadPerDeg, 25.0, 1e-6);
  const std::vector<int> with = Crisp(mesh, true, true);
  const std::vector<int> without = Crisp(mesh, true, false);
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(Has(with, tops[k])) << k;
    EXPECT_FALSE(Has(without, tops[k])) << k;
    // The feet are sheet bends either way.
    EXPECT_TRUE(Has(with, feet[k])) << k;
    EXPECT_TRUE(Has(without, feet[k])) << k;
  }
  EXPECT_FALSE(Has(Crisp(mesh, false, true), tops[0]));  // With chamfer bands.
  const std::vector<std::array<double, 2>> three = Beads(3);
  const TriMesh sheet = ToTriMesh(SweptBlock(three));
  const int n = static_cast<int>(three.size());
  const std::vector<int> corrugated = Crisp(sheet, true, true);
  // The middle bead's top lines: its feet have the next beads' feet beyond.
  EXPECT_FALSE(Has(corrugated, LineAt(sheet, n, 6)));
  EXPECT_FALSE(Has(corrugated, LineAt(sheet, n, 7)));
}

}  // namespace
}  // namespace ridgeline
