// What the caller's frame and numbering must not change: a mesh far from
// the origin (translated by 1e5, read from a file at full precision) gives
// the features it gives near it, and a mesh whose vertices and faces are
// shuffled (which intake renumbers for locality, core/locality_order.h)
// gives the same features in the caller's ids.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "core/detect.h"
#include "core/locality_order.h"
#include "core/mesh_file_reader.h"
#include "core/mesh_intake.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"

namespace ridgeline {
namespace {

// Features keyed by input ids, each mapped through `id` (identity if empty).
struct Features {
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  std::vector<std::tuple<uint32_t, int, CornerKind>> corners;
  size_t curves = 0;
  bool operator==(const Features& o) const {
    return edges == o.edges && corners == o.corners && curves == o.curves;
  }
};

Features Detect(const MeshArrays& mesh, const std::vector<uint32_t>& id = {}) {
  auto result = DetectFeatures(mesh, DetectOptions{});
  EXPECT_TRUE(result.ok()) << result.status();
  Features f;
  if (!result.ok()) return f;
  auto map = [&](uint32_t v) { return id.empty() ? v : id[v]; };
  for (const auto& e : result->edges) {
    f.edges.emplace_back(std::min(map(e.v0), map(e.v1)),
                         std::max(map(e.v0), map(e.v1)));
  }
  for (const auto& c : result->corners)
    f.corners.emplace_back(map(c.vertex), c.rank, c.kind);
  std::sort(f.edges.begin(), f.edges.end());
  std::sort(f.corners.begin(), f.corners.end());
  f.curves = result->curves.size();
  return f;
}

std::string WriteObj(const MeshArrays& mesh, const std::string& name) {
  const std::string path = ::testing::TempDir() + "/" + name;
  FILE* file = std::fopen(path.c_str(), "w");
  for (const auto& p : mesh.positions)
    std::fprintf(file, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
  for (const auto& t : mesh.triangles)
    std::fprintf(file, "f %u %u %u\n", t[0] + 1, t[1] + 1, t[2] + 1);
  std::fclose(file);
  return path;
}

TEST(InputOriginTest, TranslatedBy1e5ChangesNothing) {
  for (const Fixture& f :
       {Cube(4), ChamferedBox(18, 8), CappedCylinder(24), PlateWithHole(32),
        BoxWithCylinder(32), HeightField(40)}) {
    SCOPED_TRACE(f.name);
    const Fixture near =
        WithRigidMotion(f, {1, 2, 3}, 0.7, {0, 0, 0}, 1, "_near");
    const Fixture far =
        WithRigidMotion(f, {1, 2, 3}, 0.7, {1e5, -1e5, 1e5}, 1, "_far");
    const Features want = Detect(near.mesh);
    EXPECT_FALSE(want.edges.empty());
    EXPECT_TRUE(Detect(far.mesh) == want);
    // Through a file: read back exactly, so the same again.
    auto read = ReadMeshFile(WriteObj(far.mesh, f.name + "_far.obj"));
    ASSERT_TRUE(read.ok()) << read.status();
    EXPECT_EQ(read->positions, far.mesh.positions);
    EXPECT_TRUE(Detect(*read) == want);
  }
}

TEST(InputOriginTest, IntakeRecentresTheMesh) {
  const Fixture far =
      WithRigidMotion(Cube(4), {0, 0, 1}, 0, {1e5, 2e5, -3e5}, 1, "_far");
  auto intake = BuildIntakeMesh(far.mesh);
  ASSERT_TRUE(intake.ok()) << intake.status();
  for (auto v : intake->mesh.vertices()) {
    const auto& p = intake->mesh.point(v);
    EXPECT_LE(std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])}), 10.0);
  }
  EXPECT_EQ(intake->report.zero_area_faces, 0);
}

// Vertex and face ids randomly permuted; new_id[v] is input vertex v's id
// in the result.
MeshArrays Shuffled(const MeshArrays& in, std::vector<uint32_t>& old_id) {
  std::mt19937 random(7);
  old_id.resize(in.positions.size());
  std::iota(old_id.begin(), old_id.end(), 0u);
  std::shuffle(old_id.begin(), old_id.end(), random);
  std::vector<uint32_t> new_id(old_id.size());
  MeshArrays out;
  for (size_t i = 0; i < old_id.size(); ++i) {
    new_id[old_id[i]] = static_cast<uint32_t>(i);
    out.positions.push_back(in.positions[old_id[i]]);
  }
  out.triangles = in.triangles;
  std::shuffle(out.triangles.begin(), out.triangles.end(), random);
  for (auto& t : out.triangles) {
    for (uint32_t& v : t) v = new_id[v];
  }
  return out;
}

TEST(InputOrderTest, ShuffledMeshGivesTheSameFeaturesInCallerIds) {
  const MeshArrays mesh =
      BoxWithCylinder(400).mesh;  // Eight windows of vertices.
  std::vector<uint32_t> old_id;
  const MeshArrays shuffled = Shuffled(mesh, old_id);
  ASSERT_FALSE(NeedsLocalityOrder(mesh));
  ASSERT_TRUE(NeedsLocalityOrder(shuffled));
  EXPECT_TRUE(Detect(shuffled, old_id) == Detect(mesh));
}

TEST(InputOrderTest, RenumberedIntakeMapsBackAndReportsFirstsInInputOrder) {
  MeshArrays mesh = BoxWithCylinder(400).mesh;
  std::vector<uint32_t> old_id;
  MeshArrays shuffled = Shuffled(mesh, old_id);
  const uint32_t nf = static_cast<uint32_t>(shuffled.triangles.size());
  shuffled.triangles.push_back(shuffled.triangles[nf / 2]);  // A duplicate.
  shuffled.triangles.push_back({1, 1, 2});  // A repeated index.
  ASSERT_TRUE(NeedsLocalityOrder(shuffled));
  auto intake = BuildIntakeMesh(shuffled);
  ASSERT_TRUE(intake.ok()) << intake.status();
  EXPECT_EQ(intake->report.duplicate_faces, 1);
  EXPECT_EQ(intake->report.first_duplicate_face, nf);
  EXPECT_EQ(intake->report.first_repeated_index_face, nf + 1);
  // Every mesh face stands for its input face: same corners (up to a flip).
  for (auto fh : intake->mesh.faces()) {
    std::vector<uint32_t> got;
    for (auto v : intake->mesh.fv_range(fh))
      got.push_back(intake->input_vertex[v.idx()]);
    std::array<uint32_t, 3> want =
        shuffled.triangles[intake->input_face[fh.idx()]];
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    ASSERT_TRUE(std::equal(got.begin(), got.end(), want.begin()));
  }
}

}  // namespace
}  // namespace ridgeline
