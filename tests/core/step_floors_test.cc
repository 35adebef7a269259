// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/step_floors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/measures.h"
#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

const UrlThresholds kFace{40 * kRadPerDeg, 5 * kRadPerDeg, 4};

// A plate 40 x 20 x 5 with a pocket sunk `depth` into its top, as
// tests/data/cad_holdout14's con_rod: the rim a 24 x 10 rectangle, walls
// falling at `wall` degrees to a floor; each face cut as a loose CAD export
// cuts it, so that each rim, floor and corner line is one edge. Vertices:
// outline 0-3, rim 4-7, floor 8-11, bottom 12-15.
MeshArrays PocketPlate(double depth, double wall) {
  const double in = depth / std::tan(wall * kRadPerDeg);
  MeshArrays m;
  const double box[4][2] = {{0, 0}, {40, 0}, {40, 20}, {0, 20}};
  const double rim[4][2] = {{8, 5}, {32, 5}, {32, 15}, {8, 15}};
  const double to_in[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  for (const auto& p : box) m.positions.push_back({p[0], p[1], 5});
  for (const auto& p : rim) m.positions.push_back({p[0], p[1], 5});
  for (int i = 0; i < 4; ++i) {
    m.positions.push_back({rim[i][0] + in * to_in[i][0],
                           rim[i][1] + in * to_in[i][1], 5 - depth});
  }
  for (const auto& p : box) m.positions.push_back({p[0], p[1], 0});
  auto quad = [&](uint32_t a, uint32_t b, uint32_t c, uint32_t d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  for (uint32_t i = 0; i < 4; ++i) {
    const uint32_t j = (i + 1) % 4;
    quad(i, j, 4 + j, 4 + i);          // The top face round the pocket.
    quad(4 + i, 4 + j, 8 + j, 8 + i);  // A wall.
    quad(12 + i, 12 + j, j, i);        // A side.
  }
  quad(8, 9, 10, 11);
  quad(12, 15, 14, 13);
  return m;
}

struct Lines {
  int rim[4];
  int floor[4];
};

Lines PocketLines(const TriMesh& mesh) {
  Lines l;
  for (int i = 0; i < 4; ++i) {
    l.rim[i] = EdgeBetween(mesh, 4 + i, 4 + (i + 1) % 4);
    l.floor[i] = EdgeBetween(mesh, 8 + i, 8 + (i + 1) % 4);
  }
  return l;
}

ContrastRules Rules(bool corners, bool floors, bool beads) {
  ContrastRules rules{true, true};
  rules.ended_lines = true;
  rules.unlike_sides = true;
  rules.sheet_bends = true;
  rules.chamfer_bands = true;
  rules.bead_bands = beads;
  rules.sheet_corners = corners;
  rules.step_floors = floors;
  return rules;
}

std::vector<int> Crisp(const TriMesh& mesh, const ContrastRules& rules) {
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  return ClassifyEdgeContrast(mesh, m, m.face_angle, kFace, nullptr, nullptr,
                              nullptr, rules)
      ->crisp;
}

bool Has(const std::vector<int>& v, int e) {
  return std::find(v.begin(), v.end(), e) != v.end();
}

// Sheet corners: each rim line is a sheet bend (the top face flat up to the
// plate's outline beyond it, the floor line bending back across the wall),
// and meets the next rim line, as sharp, at the pocket's corner: without
// the rule the transverse test refuses all four.
TEST(StepFloorsTest, APocketsRimLinesAreCrispWithSheetCorners) {
  const TriMesh mesh = ToTriMesh(PocketPlate(1, 30));
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  const Lines l = PocketLines(mesh);
  const std::vector<int> with = Crisp(mesh, Rules(true, true, true));
  const std::vector<int> without = Crisp(mesh, Rules(false, true, true));
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(m.face_angle[l.rim[i]] / kRadPerDeg, 30.0, 1e-6);
    EXPECT_TRUE(Has(with, l.rim[i])) << i;
    EXPECT_FALSE(Has(without, l.rim[i])) << i;
  }
}

// Step floors: each floor line has its rim across the wall, bending back,
// and the opposite wall's floor line across the floor, alike: no contrast,
// no sum, no ended line. Bead bands off (they read the floor as a sunk
// band between the rims), the floor lines are crisp by step floors alone.
TEST(StepFloorsTest, APocketsFloorLinesAreCrispWithStepFloors) {
  const TriMesh mesh = ToTriMesh(PocketPlate(1, 30));
  const Lines l = PocketLines(mesh);
  const std::vector<int> with = Crisp(mesh, Rules(true, true, false));
  const std::vector<int> without = Crisp(mesh, Rules(true, false, false));
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(Has(with, l.floor[i])) << i;
    EXPECT_FALSE(Has(without, l.floor[i])) << i;
  }
}

// A staircase of 30-degree ramps one facet wide between treads as wide:
// each ramp's lines bend opposite ways, but beyond every tread lies the
// next ramp's line bending back, so no line is a rim (nothing flat up to
// a crease beyond it) and step floors take none. Nor a shallow wave.
TEST(StepFloorsTest, AStaircaseAndAWaveHaveNoStepFloors) {
  const double rise = std::tan(30 * kRadPerDeg);
  auto stairs = [&](double x, double) {
    const double k = std::floor(x);
    return rise *
           (std::floor(k / 2) + (static_cast<int>(k) % 2 == 1 ? x - k : 0.0));
  };
  auto wave = [&](double x, double) {
    const double k = std::floor(x);
    return (static_cast<int>(k) % 2 == 0 ? x - k : 1 - (x - k)) * 0.27;
  };
  for (const auto& f : {std::function<double(double, double)>(stairs),
                        std::function<double(double, double)>(wave)}) {
    const TriMesh mesh = ToTriMesh(HeightFieldMesh(f, 16, 0, 16, 0, 16));
    EXPECT_EQ(Crisp(mesh, Rules(true, true, false)),
              Crisp(mesh, Rules(true, false, false)));
  }
}

}  // namespace
}  // namespace ridgeline
