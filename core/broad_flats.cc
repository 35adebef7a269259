#include "core/broad_flats.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "core/angles.h"

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;
using FaceHandle = TriMesh::FaceHandle;
using Vec3 = OpenMesh::Vec3d;

bool Contains(const std::vector<int>& faces, int f) {
  return std::find(faces.begin(), faces.end(), f) != faces.end();
}

bool Coplanar(const MeshMeasures& m, int f, int g) {
  static const double kCos = std::cos(kFlatNormalDeg * kRadPerDeg);
  return dot(m.face_normal[f], m.face_normal[g]) >= kCos;
}

// The faces of f's patch (header), f first, at most `max_faces`; `capped`
// when a coplanar face was left out for the cap.
std::vector<int> Patch(const TriMesh& mesh, const MeshMeasures& m, int f,
                       int max_faces, bool& capped) {
  std::vector<int> faces = {f};
  capped = false;
  for (size_t i = 0; i < faces.size(); ++i) {
    for (HalfedgeHandle h : mesh.fh_range(FaceHandle(faces[i]))) {
      const FaceHandle g = mesh.opposite_face_handle(h);
      if (!g.is_valid() || Contains(faces, g.idx()) ||
          !Coplanar(m, f, g.idx())) {
        continue;
      }
      if (static_cast<int>(faces.size()) >= max_faces) {
        capped = true;
        continue;
      }
      faces.push_back(g.idx());
    }
  }
  return faces;
}

// The patch's corners (header). A vertex on an edge the cap cut is left
// out: the boundary there is unknown.
std::vector<Vec3> Corners(const TriMesh& mesh, const MeshMeasures& m,
                          const std::vector<int>& faces) {
  // By vertex: the boundary halfedges arriving and leaving (-1: none, -2:
  // more than one), and whether the cap cut an edge there.
  struct Ends {
    int in = -1, out = -1;
    bool open = false;
  };
  std::map<int, Ends> ends;
  const auto note = [](int& slot, int h) { slot = slot == -1 ? h : -2; };
  for (int f : faces) {
    for (HalfedgeHandle h : mesh.fh_range(FaceHandle(f))) {
      const FaceHandle g = mesh.opposite_face_handle(h);
      if (g.is_valid() && Contains(faces, g.idx())) continue;
      const int from = mesh.from_vertex_handle(h).idx();
      const int to = mesh.to_vertex_handle(h).idx();
      if (g.is_valid() && Coplanar(m, f, g.idx())) {
        ends[from].open = ends[to].open = true;
        continue;
      }
      note(ends[from].out, h.idx());
      note(ends[to].in, h.idx());
    }
  }
  const double min_turn_cos = std::cos(kFlatCornerDeg * kRadPerDeg);
  std::vector<Vec3> corners;
  for (const auto& [v, e] : ends) {
    if (e.open) continue;
    const Vec3 p = mesh.point(TriMesh::VertexHandle(v));
    if (e.in < 0 || e.out < 0) {  // A pinch: two boundaries meet.
      corners.push_back(p);
      continue;
    }
    const Vec3 a =
        p - mesh.point(mesh.from_vertex_handle(HalfedgeHandle(e.in)));
    const Vec3 b = mesh.point(mesh.to_vertex_handle(HalfedgeHandle(e.out))) - p;
    const double n = a.norm() * b.norm();
    if (!(n > 0) || dot(a, b) < min_turn_cos * n) corners.push_back(p);
  }
  return corners;
}

// The distance of p from the line through a along the unit direction d.
double FromLine(const Vec3& p, const Vec3& a, const Vec3& d) {
  const Vec3 r = p - a;
  return (r - dot(r, d) * d).norm();
}

// Are the points not all within `tol` of one line (the line through the two
// farthest apart)?
bool NotOnOneLine(const std::vector<Vec3>& points, double tol) {
  if (points.size() < 3) return false;
  size_t i = 0, j = 0;
  double far = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    for (size_t l = k + 1; l < points.size(); ++l) {
      const double d = (points[k] - points[l]).sqrnorm();
      if (d > far) far = d, i = k, j = l;
    }
  }
  if (!(far > 0)) return false;
  const Vec3 d = (points[j] - points[i]) / std::sqrt(far);
  for (const Vec3& p : points) {
    if (FromLine(p, points[i], d) > tol) return true;
  }
  return false;
}

}  // namespace

bool InBroadFlat(const TriMesh& mesh, const MeshMeasures& measures,
                 HalfedgeHandle h, int max_faces) {
  const FaceHandle f = mesh.face_handle(h);
  if (!f.is_valid()) return false;
  bool capped = false;
  const std::vector<int> faces =
      Patch(mesh, measures, f.idx(), max_faces, capped);
  if (faces.size() < 2) return false;  // One triangle: three corners, a strip.
  const Vec3 a = mesh.point(mesh.from_vertex_handle(h));
  const Vec3 along = mesh.point(mesh.to_vertex_handle(h)) - a;
  if (!(along.norm() > 0)) return false;
  const Vec3 d = along / along.norm();
  double width = 0;
  for (int g : faces) {
    for (auto v : mesh.fv_range(FaceHandle(g))) {
      width = std::max(width, FromLine(mesh.point(v), a, d));
    }
  }
  const double tol = kFlatOffLineFraction * width;
  std::vector<Vec3> off;
  for (const Vec3& p : Corners(mesh, measures, faces)) {
    if (FromLine(p, a, d) > tol) off.push_back(p);
  }
  return NotOnOneLine(off, tol);
}

std::vector<int> BroadFlatEdges(const TriMesh& mesh,
                                const MeshMeasures& measures,
                                const std::vector<int>& edges) {
  std::vector<int> out;
  for (int e : edges) {
    const HalfedgeHandle h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    const FaceHandle f = mesh.face_handle(h);
    const FaceHandle g = mesh.opposite_face_handle(h);
    if (!f.is_valid() || !g.is_valid() || Coplanar(measures, f.idx(), g.idx()))
      continue;
    if (InBroadFlat(mesh, measures, h) &&
        InBroadFlat(mesh, measures, mesh.opposite_halfedge_handle(h))) {
      out.push_back(e);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ridgeline
