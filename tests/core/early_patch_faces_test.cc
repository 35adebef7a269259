// EarlyPatchFaces (core/patch_segmentation.h) against JoinPatchFaces on
// meshes large enough for the early joins, along each of its ways: no
// steep edge but the features, steep edges that are no features (a dent),
// a feature between flat faces (it starts over), too many steep edges (it
// gives up), and shuffled face ids.
#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "core/measures.h"
#include "core/mesh_intake.h"
#include "core/patch_segmentation.h"
#include "core/run_in_halves.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"

namespace ridgeline {
namespace {

std::vector<FeatureEdge> Edges(const std::set<VertexPair>& pairs) {
  std::vector<FeatureEdge> edges;
  for (const auto& [a, b] : pairs) edges.push_back({a, b, 90});
  return edges;
}

// The patches of `mesh` cut by `edges`, early and not; expects them equal
// face for face and patch for patch (areas bitwise).
PatchGraph ExpectEarlyAgrees(const MeshArrays& mesh,
                             const std::vector<FeatureEdge>& edges) {
  EXPECT_GE(mesh.triangles.size(), kParallelMin);
  const absl::StatusOr<IntakeMesh> intake = BuildIntakeMesh(mesh);
  EXPECT_TRUE(intake.ok()) << intake.status();
  if (!intake.ok()) return {};
  const absl::StatusOr<MeshMeasures> measures = ComputeMeasures(
      intake->mesh, intake->non_manifold_edge, intake->normal_source_face);
  EXPECT_TRUE(measures.ok()) << measures.status();
  if (!measures.ok()) return {};
  const PatchGraph plain = JoinPatchFaces(*intake, mesh, edges);
  EarlyPatchFaces early(*intake, mesh, *measures);
  const PatchGraph g = early.Finish(edges);
  EXPECT_EQ(g.face_patch, plain.face_patch);
  EXPECT_EQ(g.patches.size(), plain.patches.size());
  for (size_t p = 0; p < g.patches.size() && p < plain.patches.size(); ++p) {
    EXPECT_EQ(g.patches[p].faces, plain.patches[p].faces) << p;
    EXPECT_EQ(g.patches[p].area, plain.patches[p].area) << p;
  }
  return g;
}

TEST(EarlyPatchFacesTest, LargeCubeHasSixPatches) {
  const Fixture cube = Cube(74);
  EXPECT_EQ(
      ExpectEarlyAgrees(cube.mesh, Edges(cube.truth.edges)).patches.size(), 6u);
}

TEST(EarlyPatchFacesTest, FeatureBetweenFlatFacesStartsOver) {
  // A line of grid edges across the top face (z = 1, x = 0) splits it in
  // two: the early joins took those flat edges and must not be used.
  const Fixture cube = Cube(74);
  std::set<VertexPair> cut = cube.truth.edges;
  const auto on_line = [&](uint32_t v) {
    return std::fabs(cube.mesh.positions[v][0]) < 1e-9 &&
           std::fabs(cube.mesh.positions[v][2] - 1) < 1e-9;
  };
  size_t added = 0;
  for (const auto& t : cube.mesh.triangles) {
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = t[i], b = t[(i + 1) % 3];
      if (on_line(a) && on_line(b)) added += cut.insert(MakePair(a, b)).second;
    }
  }
  ASSERT_EQ(added, 74u);
  EXPECT_EQ(ExpectEarlyAgrees(cube.mesh, Edges(cut)).patches.size(), 7u);
}

TEST(EarlyPatchFacesTest, DentIsJoinedLate) {
  // The middle of the top face raised: its edges fold by degrees but are no
  // features, so they are joined after the early numbering, which changes.
  Fixture cube = Cube(74);
  size_t raised = 0;
  for (auto& p : cube.mesh.positions) {
    if (std::hypot(p[0], p[1]) < 1e-9 && std::fabs(p[2] - 1) < 1e-9) {
      p[2] += 0.01;
      ++raised;
    }
  }
  ASSERT_EQ(raised, 1u);
  EXPECT_EQ(
      ExpectEarlyAgrees(cube.mesh, Edges(cube.truth.edges)).patches.size(), 6u);
}

TEST(EarlyPatchFacesTest, ShuffledFacesGiveTheSamePatches) {
  std::vector<uint32_t> new_to_old;
  const Fixture cube = Cube(74);
  const MeshArrays shuffled = ShuffledMesh(cube.mesh, 5, &new_to_old);
  std::vector<uint32_t> old_to_new(new_to_old.size());
  for (uint32_t v = 0; v < new_to_old.size(); ++v)
    old_to_new[new_to_old[v]] = v;
  std::set<VertexPair> cut;
  for (const auto& [a, b] : cube.truth.edges) {
    cut.insert(MakePair(old_to_new[a], old_to_new[b]));
  }
  EXPECT_EQ(ExpectEarlyAgrees(shuffled, Edges(cut)).patches.size(), 6u);
}

TEST(EarlyPatchFacesTest, CoarselyFacetedSphereGivesUp) {
  // Every edge folds by degrees: nothing to join early.
  EXPECT_EQ(ExpectEarlyAgrees(Sphere(200).mesh, {}).patches.size(), 1u);
}

// Volume6 of a large mesh: the helper's sum and the faces' serial sum, bit
// for bit; Finish still gives JoinPatchFaces' patches after it.
std::optional<double> ExpectVolumeIsTheSerialSum(
    const MeshArrays& mesh, const std::vector<FeatureEdge>& edges) {
  const absl::StatusOr<IntakeMesh> intake = BuildIntakeMesh(mesh);
  EXPECT_TRUE(intake.ok()) << intake.status();
  if (!intake.ok()) return std::nullopt;
  const absl::StatusOr<MeshMeasures> measures = ComputeMeasures(
      intake->mesh, intake->non_manifold_edge, intake->normal_source_face);
  EXPECT_TRUE(measures.ok()) << measures.status();
  if (!measures.ok()) return std::nullopt;
  EarlyPatchFaces early(*intake, mesh, *measures);
  const std::optional<double> volume6 = early.Volume6();
  double serial = 0;
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    serial += VolumeTerm6(mesh, f);
  }
  if (volume6) {
    EXPECT_EQ(*volume6, serial);
  }
  EXPECT_EQ(early.Finish(edges).face_patch,
            JoinPatchFaces(*intake, mesh, edges).face_patch);
  return volume6;
}

TEST(EarlyPatchFacesTest, VolumeIsSummedWhileNumbering) {
  const Fixture cube = Cube(74);
  const std::optional<double> volume6 =
      ExpectVolumeIsTheSerialSum(cube.mesh, Edges(cube.truth.edges));
  ASSERT_TRUE(volume6.has_value());
  EXPECT_GT(*volume6, 0);  // Outward faces.
}

TEST(EarlyPatchFacesTest, NoVolumeWhenGivenUp) {
  EXPECT_FALSE(ExpectVolumeIsTheSerialSum(Sphere(200).mesh, {}).has_value());
}

}  // namespace
}  // namespace ridgeline
