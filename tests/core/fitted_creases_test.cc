// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/fitted_creases.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/measures.h"
#include "core/mesh_file_reader.h"
#include "gtest/gtest.h"
#include "tests/fixtures/jittered_grid.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

constexpr int kHalf = 5;  // Columns and rows either side of x = 0, y = 0.
constexpr double kCurvature = 0.3;

// A fixed jitter in [-1, 1] from two integers.
double Jitter(int i, int j, int k) {
  const double v = std::sin(12.9898 * i + 78.233 * j + 37.719 * k) * 43758.5;
  return 2 * (v - std::floor(v)) - 1;
}

// A bowl z = -kCurvature (x^2 + y^2) / 2 over a unit grid whose vertices
// are moved by up to a third of the spacing (those of the column x = 0
// along y only), every vertex on the surface, each square cut by the
// diagonal the jitter picks: doubly curved, badly shaped triangles whose
// facets fold by up to 43 degrees.
MeshArrays Bowl() {
  return JitteredGrid(kHalf, Jitter, [](double x, double y) {
    return -kCurvature * (x * x + y * y) / 2;
  });
}

// How many edges of `arrays` fit as a crease, and the largest face angle of
// an edge, in degrees.
struct Fits {
  int crease = 0;
  double max_deg = 0;
};

Fits CountFits(const MeshArrays& arrays) {
  const TriMesh mesh = ToTriMesh(arrays);
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  Fits out;
  for (TriMesh::EdgeHandle e : mesh.edges()) {
    if (mesh.is_boundary(e)) continue;
    out.max_deg = std::max(out.max_deg, m.face_angle[e.idx()] / kRadPerDeg);
    out.crease += FitsAsCrease(mesh, m, e.idx());
  }
  return out;
}

TEST(FittedCreasesTest, ASmoothBowlOfSliversFitsNoCrease) {
  const Fits fits = CountFits(Bowl());
  // The facets fold as much as a shallow crease would: no threshold on the
  // face angle tells the bowl from a creased one.
  EXPECT_GE(fits.max_deg, 40.0);
  EXPECT_EQ(fits.crease, 0);
}

// The edge of `mesh` between the vertices at `a` and `b`; -1 if none.
int EdgeAt(const TriMesh& mesh, const std::array<float, 3>& a,
           const std::array<float, 3>& b) {
  auto vertex = [&](const std::array<float, 3>& p) -> TriMesh::VertexHandle {
    for (auto v : mesh.vertices()) {
      const auto q = mesh.point(v);
      if (static_cast<float>(q[0]) == p[0] &&
          static_cast<float>(q[1]) == p[1] &&
          static_cast<float>(q[2]) == p[2]) {
        return v;
      }
    }
    return TriMesh::VertexHandle();
  };
  const auto h = mesh.find_halfedge(vertex(a), vertex(b));
  return h.is_valid() ? mesh.edge_handle(h).idx() : -1;
}

// cad_holdout4's bearing housing (FreeCAD, fine): the two 30-degree circles
// where its spherical seat meets the bores read 23-34 degrees in the mesh,
// and the seat's own slivers fold by up to 42.8. Every circle edge fits as
// a crease; of the seat's other edges folding by 15 degrees or more, few.
TEST(FittedCreasesTest, TheBearingSeatsCirclesFitAsCreases) {
  const std::string dir = std::string(RIDGELINE_TEST_DATA_DIR) +
                          "/cad_holdout4/bearing_housing_fine";
  const auto arrays = ReadMeshFile(dir + ".stl");
  ASSERT_TRUE(arrays.ok()) << arrays.status();
  const TriMesh mesh = ToTriMesh(*arrays);
  const MeshMeasures m = *ComputeMeasures(mesh, {});
  std::ifstream truth(dir + ".truth");
  std::string line;
  std::vector<int> circle;
  std::vector<uint8_t> sharp(mesh.n_edges(), 0);
  while (std::getline(truth, line)) {
    std::istringstream in(line);
    std::string kind;
    std::array<float, 3> a, b;
    double brep_deg, mesh_deg;
    int brep = -1;
    if (!(in >> kind >> a[0] >> a[1] >> a[2] >> b[0] >> b[1] >> b[2] >>
          brep_deg >> mesh_deg >> brep)) {
      continue;
    }
    const int e = EdgeAt(mesh, a, b);
    ASSERT_GE(e, 0) << line;
    sharp[e] = 1;
    if (brep == 41 || brep == 46) circle.push_back(e);
  }
  ASSERT_EQ(circle.size(), 84u);
  EXPECT_TRUE(FittedAlong(mesh, m, circle));
  int circle_fits = 0, folding = 0, other_fits = 0;
  for (int e : circle) circle_fits += FitsAsCrease(mesh, m, e);
  for (TriMesh::EdgeHandle e : mesh.edges()) {
    const double a = m.face_angle[e.idx()];
    if (sharp[e.idx()] || a >= M_PI || a < DegToRad(kFitMinDeg)) continue;
    ++folding;
    other_fits += FitsAsCrease(mesh, m, e.idx());
  }
  EXPECT_EQ(circle_fits, 84);
  EXPECT_GT(folding, 20);
  EXPECT_LT(other_fits * 4, folding);
}

}  // namespace
}  // namespace ridgeline
