#include "core/measures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "core/bend_sign.h"
#include "core/mesh_intake.h"
#include "core/run_in_halves.h"
#include "core/status_macros.h"
#include "core/vector_angle.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;

// A face's cross product is normalized only when |cross| > this * (sum of
// its squared edge lengths): below it the direction is rounding noise.
// Relative, so that scaling the mesh changes nothing. Not intake's
// zero-area rule (kZeroAreaRel, on the longest edge squared) but a guard
// that must stay stricter than it: the sum is at most 3 L^2 for the longest
// edge L, so a face intake gives area (|cross| > kZeroAreaRel L^2) has
// |cross| > (kZeroAreaRel / 3) sum > kNormalizableAreaRel sum and gets its
// own normal here; every normal source face (IntakeMesh) then has one.
// Raising it to kZeroAreaRel would drop normals of faces intake kept.
constexpr double kNormalizableAreaRel = 1e-14;
static_assert(3 * kNormalizableAreaRel < kZeroAreaRel,
              "every face with area by intake's rule must get a normal");

// Per-half sums of the facet angles at each vertex (the face pass writes
// its own half's, so the threads never share a slot), and the faces whose
// normal could not be normalized.
struct FacePassSums {
  std::array<std::vector<double>, 2> angle_sum;
  std::array<std::vector<uint32_t>, 2> zero_area;
};

// Pass 1, faces: normals and corner angles.
absl::Status FacePass(const TriMesh& mesh, const StopToken* stop,
                      MeshMeasures& out, FacePassSums& sums) {
  const size_t n_vertices = mesh.n_vertices();
  const Vec3* points = mesh.points();
  sums.angle_sum[0].assign(n_vertices, 0.0);
  sums.angle_sum[1].assign(n_vertices, 0.0);
  return RunInHalves(
      mesh.n_faces(), stop, [&](size_t begin, size_t end, int half) {
        std::vector<double>& sum = sums.angle_sum[half];
        for (size_t f = begin; f < end; ++f) {
          const auto h0 = mesh.halfedge_handle(TriMesh::FaceHandle(f));
          const auto h1 = mesh.next_halfedge_handle(h0);
          const auto h2 = mesh.next_halfedge_handle(h1);
          const int i0 = mesh.to_vertex_handle(h2).idx();
          const int i1 = mesh.to_vertex_handle(h0).idx();
          const int i2 = mesh.to_vertex_handle(h1).idx();
          const Vec3& p0 = points[i0];
          const Vec3& p1 = points[i1];
          const Vec3& p2 = points[i2];
          const Vec3 e01 = p1 - p0;
          const Vec3 e12 = p2 - p1;
          const Vec3 e20 = p0 - p2;
          const Vec3 cross = OpenMesh::cross(e01, -e20);
          const double area2 = cross.norm();
          const double scale = e01.sqrnorm() + e12.sqrnorm() + e20.sqrnorm();
          if (area2 > kNormalizableAreaRel * scale) {
            out.face_normal[f] = cross / area2;
          } else {
            sums.zero_area[half].push_back(static_cast<uint32_t>(f));
          }
          // atan2 keeps precision near 0 and pi and gives 0, not NaN, for
          // coincident corners.
          sum[i0] += std::atan2(area2, -OpenMesh::dot(e01, e20));
          sum[i1] += std::atan2(area2, -OpenMesh::dot(e12, e01));
          sum[i2] += std::atan2(area2, -OpenMesh::dot(e20, e12));
        }
      });
}

// Intake's zero-area rule: face f takes face normal_source_face[f]'s
// normal. kNormalizableAreaRel is stricter than intake's threshold, so every
// face without a normal here has a source there (or none has area near
// it), and a source face always has its own normal.
void ApplyNormalSources(const std::vector<uint32_t>& normal_source_face,
                        MeshMeasures& out) {
  out.zero_area_faces = 0;
  for (size_t f = 0; f < out.face_normal.size(); ++f) {
    const uint32_t source = normal_source_face[f];
    if (source == f) {
      if (out.face_normal[f].sqrnorm() == 0) ++out.zero_area_faces;
      continue;
    }
    ++out.zero_area_faces;
    ++out.borrowed_normals;
    out.face_normal[f] = out.face_normal[source];
  }
}

// Without intake's rule: zero-area faces (rare) borrow serially, in index
// order, repeating until no face gains a normal (a sliver strip fills from
// its ends).
void BorrowFromNeighbours(const TriMesh& mesh, std::vector<uint32_t> pending,
                          MeshMeasures& out) {
  for (bool changed = true; changed && !pending.empty();) {
    changed = false;
    std::vector<uint32_t> still;
    for (uint32_t f : pending) {
      bool found = false;
      for (auto h : mesh.fh_range(TriMesh::FaceHandle(f))) {
        const auto g = mesh.opposite_face_handle(h);
        if (g.is_valid() && out.face_normal[g.idx()].sqrnorm() > 0) {
          out.face_normal[f] = out.face_normal[g.idx()];
          found = true;
          break;
        }
      }
      if (found) {
        ++out.borrowed_normals;
        changed = true;
      } else {
        still.push_back(f);
      }
    }
    pending.swap(still);
  }
}

// Pass 2, edges: face angles.
absl::Status EdgePass(const TriMesh& mesh,
                      const std::vector<bool>& non_manifold_edge,
                      const StopToken* stop, MeshMeasures& out) {
  const bool has_nm = !non_manifold_edge.empty();
  return RunInHalves(mesh.n_edges(), stop, [&](size_t begin, size_t end, int) {
    for (size_t e = begin; e < end; ++e) {
      const auto h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
      const auto f0 = mesh.face_handle(h0);
      const auto f1 = mesh.face_handle(mesh.opposite_halfedge_handle(h0));
      if (!f0.is_valid() || !f1.is_valid() ||
          (has_nm && non_manifold_edge[e])) {
        out.face_angle[e] = M_PI;
        continue;
      }
      const Vec3& n0 = out.face_normal[f0.idx()];
      const Vec3& n1 = out.face_normal[f1.idx()];
      // A zero normal (no area anywhere near) would give dot 0, i.e. 90
      // degrees; such an edge has no geometry to fold, so it is flat.
      if (n0.sqrnorm() == 0 || n1.sqrnorm() == 0) continue;
      out.face_angle[e] =
          std::acos(std::clamp(OpenMesh::dot(n0, n1), -1.0, 1.0));
    }
  });
}

// Pass 3, vertices: defects from the face pass's two halves' sums.
absl::Status VertexPass(const TriMesh& mesh, const FacePassSums& sums,
                        const StopToken* stop, MeshMeasures& out) {
  const std::array<std::vector<double>, 2>& angle_sum = sums.angle_sum;
  return RunInHalves(
      mesh.n_vertices(), stop, [&](size_t begin, size_t end, int) {
        for (size_t v = begin; v < end; ++v) {
          const auto vh = TriMesh::VertexHandle(v);
          const auto h = mesh.halfedge_handle(vh);
          if (!h.is_valid()) continue;  // Isolated: no facet angles, no defect.
          // OpenMesh keeps a boundary vertex's outgoing halfedge on the
          // boundary, so this is O(1).
          const double b = mesh.is_boundary(h) ? 1.0 : 2.0;
          out.angle_defect[v] = b * M_PI - (angle_sum[0][v] + angle_sum[1][v]);
        }
      });
}

}  // namespace

double TurningCosine(const Vec3& u, const Vec3& v, const Vec3& w) {
  const Vec3 in = v - u;
  const Vec3 out = w - v;
  const double len = in.norm() * out.norm();
  if (!(len > 0)) return 1.0;
  return std::clamp(OpenMesh::dot(in, out) / len, -1.0, 1.0);
}

int EdgeConvexity(const TriMesh& mesh, const MeshMeasures& m, int edge) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(edge), 0);
  const auto f0 = mesh.face_handle(h);
  const auto o = mesh.opposite_halfedge_handle(h);
  if (!f0.is_valid() || !mesh.face_handle(o).is_valid()) return 0;
  const Vec3& a = mesh.point(mesh.to_vertex_handle(h));
  const Vec3& far =
      mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(o)));
  return HeightBendSign(OpenMesh::dot(far - a, m.face_normal[f0.idx()]),
                        (far - a).norm());
}

double TurningAngle(const Vec3& u, const Vec3& v, const Vec3& w) {
  const Vec3 in = v - u;
  const Vec3 out = w - v;
  return VectorAngle(in, out);
}

absl::StatusOr<MeshMeasures> ComputeMeasures(
    const TriMesh& mesh, const std::vector<bool>& non_manifold_edge,
    const std::vector<uint32_t>& normal_source_face, const StopToken* stop) {
  MeshMeasures out;
  out.face_normal.assign(mesh.n_faces(), Vec3(0, 0, 0));
  out.face_angle.assign(mesh.n_edges(), 0.0);
  out.angle_defect.assign(mesh.n_vertices(), 0.0);
  FacePassSums sums;
  RIDGELINE_RETURN_IF_ERROR(FacePass(mesh, stop, out, sums));

  std::vector<uint32_t> pending = sums.zero_area[0];
  pending.insert(pending.end(), sums.zero_area[1].begin(),
                 sums.zero_area[1].end());
  out.zero_area_faces = static_cast<int64_t>(pending.size());
  if (!normal_source_face.empty()) {
    ApplyNormalSources(normal_source_face, out);
  } else {
    BorrowFromNeighbours(mesh, std::move(pending), out);
  }

  RIDGELINE_RETURN_IF_ERROR(EdgePass(mesh, non_manifold_edge, stop, out));
  RIDGELINE_RETURN_IF_ERROR(VertexPass(mesh, sums, stop, out));
  return out;
}

}  // namespace ridgeline
