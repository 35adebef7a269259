#include "core/inscribed_cylinder.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angles.h"
#include "core/axis_frame.h"
#include "core/edges_taken.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;

constexpr size_t kCheckEvery = 1 << 14;
// A best candidate this far off is not refined: on abc_00007974_5's pins
// the best candidate fits to 0.08 of the radius, on a tube twisted so that
// no edge runs along it to about 0.4.
constexpr double kRefineMaxResidual = 0.5;
// The tilt allowed to the best candidate, a few degrees off the axis.
constexpr double kCandidateSlackDeg = 10;

struct Circle {
  double cx = 0, cy = 0, r = 0;
  double residual = INFINITY;  // Largest |distance - r| / r.
};

double Det3(const std::array<std::array<double, 3>, 3>& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
         m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// The algebraic (Kasa) circle through the points projected along `axis`:
// least squares of x^2 + y^2 + D x + E y + F, a 3 x 3 linear system.
Circle FitCircle(const std::vector<Vec3>& points, const Vec3& axis) {
  const std::array<Vec3, 2> f = AxisFrame(axis);
  std::array<std::array<double, 3>, 3> s{};
  std::array<double, 3> b{};
  for (const Vec3& p : points) {
    const double row[3] = {OpenMesh::dot(p, f[0]), OpenMesh::dot(p, f[1]), 1};
    const double z = -(row[0] * row[0] + row[1] * row[1]);
    for (int i = 0; i < 3; ++i) {
      b[i] += row[i] * z;
      for (int j = 0; j < 3; ++j) s[i][j] += row[i] * row[j];
    }
  }
  const double det = Det3(s);
  Circle c;
  if (!(std::fabs(det) > 0)) return c;
  double sol[3];
  for (int k = 0; k < 3; ++k) {
    auto m = s;
    for (int i = 0; i < 3; ++i) m[i][k] = b[i];
    sol[k] = Det3(m) / det;
  }
  c.cx = -sol[0] / 2;
  c.cy = -sol[1] / 2;
  const double r2 = c.cx * c.cx + c.cy * c.cy - sol[2];
  if (!(r2 > 0)) return c;
  c.r = std::sqrt(r2);
  double worst = 0;
  for (const Vec3& p : points) {
    const double d = std::hypot(OpenMesh::dot(p, f[0]) - c.cx,
                                OpenMesh::dot(p, f[1]) - c.cy);
    worst = std::max(worst, std::fabs(d - c.r));
  }
  c.residual = worst / c.r;
  return c;
}

// The candidate direction whose projection fits the points best.
Vec3 BestCandidate(const std::vector<Vec3>& points,
                   const std::vector<Vec3>& candidates, Circle& circle) {
  Vec3 axis = candidates.front();
  for (const Vec3& a : candidates) {
    const Circle c = FitCircle(points, a);
    if (c.residual < circle.residual) circle = c, axis = a;
  }
  return axis;
}

// Does no face turn its normal more than `max_deg` off the plane normal to
// `axis`?
bool FacesRoundTheAxis(const MeshMeasures& m,
                       const std::vector<TriMesh::FaceHandle>& faces,
                       const Vec3& axis, double max_deg) {
  const double max_tilt = std::sin(max_deg * kRadPerDeg);
  return std::all_of(faces.begin(), faces.end(), [&](auto f) {
    return std::fabs(OpenMesh::dot(m.face_normal[f.idx()], axis)) <= max_tilt;
  });
}

// The unit direction a least tilted from the faces' normals (least sum of
// (n . a)^2: the smallest eigenvector of the sum of n n^T), by power
// iteration on trace - that sum.
Vec3 LeastTiltAxis(const MeshMeasures& m,
                   const std::vector<TriMesh::FaceHandle>& faces) {
  double s[3][3] = {};
  for (auto f : faces) {
    const Vec3& n = m.face_normal[f.idx()];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) s[i][j] -= n[i] * n[j];
    }
  }
  return LeastScatterDirection(s);
}

// The cover test of the header: span, inner gaps and distinct positions of
// the points' angles round the circle.
bool CoversTheCircle(const std::vector<Vec3>& points, const Vec3& axis,
                     const Circle& c) {
  std::vector<double> gap = AngleGapsRound(points, axis, c.cx, c.cy);
  std::sort(gap.begin(), gap.end());
  const int positions = static_cast<int>(
      gap.end() - std::upper_bound(gap.begin(), gap.end(), kInscribedSameDeg));
  return 360 - gap.back() >= kInscribedMinSpanDeg &&
         gap[gap.size() - 2] <= kInscribedMaxGapDeg &&
         positions >= kInscribedMinPositions;
}

// The faces at both ends of edge `e`; false if an end's valence is above
// kInscribedMaxValence.
bool EndFaces(const TriMesh& mesh, int e,
              std::vector<TriMesh::FaceHandle>& faces) {
  faces.clear();
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  for (auto v : {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)}) {
    // Counted no further than the bound (TriMesh::valence counts them all),
    // so that every spoke of a hub costs O(1), not O(valence).
    int valence = 0;
    for (auto g = mesh.cvoh_begin(v); g.is_valid(); ++g) {
      if (++valence > kInscribedMaxValence) return false;
    }
    for (auto f : mesh.vf_range(v)) faces.push_back(f);
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return true;
}

// Edge e judged by the header's rules over its end faces.
bool Inscribed(const TriMesh& mesh, const MeshMeasures& m, int e,
               const std::vector<TriMesh::FaceHandle>& faces) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const double same = std::cos(kInscribedSameDeg * kRadPerDeg);
  std::vector<Vec3> normals;
  for (auto f : faces) {
    const Vec3& n = m.face_normal[f.idx()];
    if (std::none_of(normals.begin(), normals.end(), [&](const Vec3& k) {
          return OpenMesh::dot(k, n) >= same;
        })) {
      normals.push_back(n);
    }
  }
  if (static_cast<int>(normals.size()) < kInscribedMinNormals) return false;
  std::vector<int> ids;
  for (auto f : faces) {
    for (auto v : mesh.fv_range(f)) ids.push_back(v.idx());
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (static_cast<int>(ids.size()) < kInscribedMinPoints) return false;
  // Relative to the first point: the fit is translation-invariant.
  const Vec3 origin = mesh.point(TriMesh::VertexHandle(ids.front()));
  std::vector<Vec3> points;
  for (int v : ids)
    points.push_back(mesh.point(TriMesh::VertexHandle(v)) - origin);
  // Candidate axes: the edges at e's two ends, and the direction most nearly
  // normal to every face normal there (a tube cut with no edge along its
  // axis).
  std::vector<Vec3> candidates;
  for (auto v : {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)}) {
    for (auto g : mesh.voh_range(v)) {
      const Vec3 d = mesh.calc_edge_vector(g);
      if (d.norm() > 0) candidates.push_back(d.normalized());
    }
  }
  candidates.push_back(LeastTiltAxis(m, faces));
  // The cheap tests first, on the best candidate (within a few degrees of
  // the axis on a pin), then the fit refined for the exact ones.
  Circle circle;
  Vec3 axis = BestCandidate(points, candidates, circle);
  if (!(circle.residual <= kRefineMaxResidual) ||
      !FacesRoundTheAxis(m, faces, axis,
                         kInscribedMaxTiltDeg + kCandidateSlackDeg) ||
      !CoversTheCircle(points, axis, circle)) {
    return false;
  }
  axis = RefinedAxis(axis, circle,
                     [&](const Vec3& a) { return FitCircle(points, a); });
  return circle.residual <= kInscribedResidual &&
         FacesRoundTheAxis(m, faces, axis, kInscribedMaxTiltDeg) &&
         CoversTheCircle(points, axis, circle);
}

}  // namespace

absl::StatusOr<std::vector<int>> InscribedCylinderEdges(
    const TriMesh& mesh, const MeshMeasures& measures,
    const std::vector<double>& crease, double min_angle_rad,
    const StopToken* stop, const std::vector<int>* among) {
  // The scan apart from the fits: in one loop with them, the index lives
  // on the stack and the scan of every edge costs three times as much.
  RIDGELINE_ASSIGN_OR_RETURN(
      const std::vector<int> examined,
      EdgesTaken(mesh.n_edges(), among, stop, [&](int e) {
        return !(crease[e] < min_angle_rad || crease[e] >= M_PI);
      }));
  std::vector<int> out;
  std::vector<TriMesh::FaceHandle> faces;
  for (size_t i = 0; i < examined.size(); ++i) {
    if (i % kCheckEvery == 0) RIDGELINE_RETURN_IF_ERROR(CheckStop(stop));
    const int e = examined[i];
    if (mesh.is_boundary(TriMesh::EdgeHandle(e))) continue;
    if (!EndFaces(mesh, e, faces)) continue;
    if (Inscribed(mesh, measures, e, faces)) out.push_back(e);
  }
  return out;
}

std::vector<uint8_t> InscribedCylinderPoints(
    const TriMesh& mesh, const std::vector<int>& inscribed) {
  std::vector<uint8_t> on(inscribed.empty() ? 0 : mesh.n_vertices(), 0);
  std::vector<TriMesh::FaceHandle> faces;
  for (int e : inscribed) {
    if (!EndFaces(mesh, e, faces)) continue;
    for (auto f : faces) {
      for (auto v : mesh.fv_range(f)) on[v.idx()] = 1;
    }
  }
  return on;
}

}  // namespace ridgeline
