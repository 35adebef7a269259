#include "core/lone_crease.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/bend_sign.h"
#include "core/bounded_valence.h"
#include "core/edge_contrast.h"
#include "core/straight_lines.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;
using HalfedgeHandle = TriMesh::HalfedgeHandle;

// +1 convex, -1 concave, 0 flat or boundary, from the geometry alone (as
// EdgeConvexity, without the precomputed normals).
int Convexity(const TriMesh& mesh, HalfedgeHandle h) {
  const auto o = mesh.opposite_halfedge_handle(h);
  if (!mesh.face_handle(h).is_valid() || !mesh.face_handle(o).is_valid()) {
    return 0;
  }
  const Vec3 n = mesh.calc_face_normal(mesh.face_handle(h));
  const Vec3& a = mesh.point(mesh.to_vertex_handle(h));
  const Vec3& far =
      mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(o)));
  return HeightBendSign(OpenMesh::dot(far - a, n), (far - a).norm());
}

// Whether the face of h has a corner of at least kSliverCornerDeg: its
// three vertices lie nearly on one line.
bool IsSliver(const TriMesh& mesh, HalfedgeHandle h) {
  const double flat = std::cos(kSliverCornerDeg * kRadPerDeg);
  HalfedgeHandle g = h;
  for (int i = 0; i < 3; ++i, g = mesh.next_halfedge_handle(g)) {
    const Vec3& v = mesh.point(mesh.to_vertex_handle(g));
    const Vec3 a = mesh.point(mesh.from_vertex_handle(g)) - v;
    const Vec3 b =
        mesh.point(mesh.to_vertex_handle(mesh.next_halfedge_handle(g))) - v;
    const double n = a.norm() * b.norm();
    if (n > 0 && OpenMesh::dot(a, b) <= flat * n) return true;
  }
  return false;
}

// Edge g paired with e (along `dir`, of length `len`, from `a`): see
// IsLoneCrease.
bool Pairs(const TriMesh& mesh, const std::vector<double>& angle,
           HalfedgeHandle g, int e, const Vec3& a, const Vec3& dir, double len,
           int convexity, double ratio) {
  const int ge = mesh.edge_handle(g).idx();
  if (ge == e || angle[ge] < angle[e] / ratio) return false;
  const Vec3& p = mesh.point(mesh.from_vertex_handle(g));
  const Vec3& q = mesh.point(mesh.to_vertex_handle(g));
  const Vec3 d = q - p;
  const double dn = d.norm();
  if (dn <= 0 || std::abs(OpenMesh::dot(d, dir)) <
                     dn * std::cos(kAcrossMaxDeg * kRadPerDeg)) {
    return false;
  }
  const Vec3 m = 0.5 * (p + q) - a;
  const double off = (m - OpenMesh::dot(m, dir) * dir).norm();
  if (off >= kLoneBandAspect * len) return false;
  return Convexity(mesh, g) * convexity > 0;
}

// Whether edge e has a paired neighbour on either side.
bool HasPair(const TriMesh& mesh, const std::vector<double>& angle, int e,
             double ratio, double length) {
  const HalfedgeHandle h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const Vec3& a = mesh.point(mesh.from_vertex_handle(h0));
  Vec3 dir = mesh.point(mesh.to_vertex_handle(h0)) - a;
  const double norm = dir.norm();
  if (norm <= 0) return true;
  dir /= norm;
  const double len = length;
  const int convexity = Convexity(mesh, h0);
  for (HalfedgeHandle h : {h0, mesh.opposite_halfedge_handle(h0)}) {
    // A sliver beside e is no band of the surface but a fold along e's
    // line; what lies across it runs along the same crease.
    if (!mesh.face_handle(h).is_valid() || IsSliver(mesh, h)) continue;
    const HalfedgeHandle n1 = mesh.next_halfedge_handle(h);
    const HalfedgeHandle n2 = mesh.next_halfedge_handle(n1);
    if (Pairs(mesh, angle, n1, e, a, dir, len, convexity, ratio) ||
        Pairs(mesh, angle, n2, e, a, dir, len, convexity, ratio)) {
      return true;
    }
    const auto o = mesh.to_vertex_handle(n1);
    if (ValenceAbove(mesh, o, kMaxScanValence)) continue;
    for (HalfedgeHandle g : mesh.voh_range(o)) {
      if (Pairs(mesh, angle, g, e, a, dir, len, convexity, ratio)) return true;
    }
  }
  return false;
}

// Whether edge g lies in a sliver face of edge e.
bool InSliverOf(const TriMesh& mesh, int g, int e) {
  const HalfedgeHandle h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  for (HalfedgeHandle h : {h0, mesh.opposite_halfedge_handle(h0)}) {
    if (!mesh.face_handle(h).is_valid() || !IsSliver(mesh, h)) continue;
    const HalfedgeHandle n1 = mesh.next_halfedge_handle(h);
    if (mesh.edge_handle(n1).idx() == g ||
        mesh.edge_handle(mesh.next_halfedge_handle(n1)).idx() == g) {
      return true;
    }
  }
  return false;
}

// Whether a theta_u-strong edge at w (`upper`) leads, through line points,
// to another vertex than `a` and `b`: the crease goes on from w.
bool GoesOnFrom(const TriMesh& mesh, const std::vector<double>& angle, int w,
                int a, int b, double upper) {
  if (ValenceAbove(mesh, TriMesh::VertexHandle(w), kMaxScanValence)) {
    return true;
  }
  for (HalfedgeHandle h : mesh.voh_range(TriMesh::VertexHandle(w))) {
    const int g = mesh.edge_handle(h).idx();
    if (angle[g] < upper) continue;
    const int far = AlongLine(mesh, angle, w, g);
    if (far != a && far != b) return true;
  }
  return false;
}

// Whether another theta_u-strong edge than s's own meets s at its end v. An
// edge of a sliver that s's end edge lies in is the same fold: it counts
// only if the crease goes on from the sliver's far vertex (an isolated
// folded sliver is no crease), that vertex found past line points so that
// a split sliver is judged as the whole one.
bool MeetsCreaseAt(const TriMesh& mesh, const Subcurve& s,
                   const std::vector<double>& angle,
                   const GrowingThresholds& growing, int v) {
  const double upper = growing.At(v).upper_rad;
  const int end = v == s.vertices.front() ? s.edges.front() : s.edges.back();
  for (HalfedgeHandle h : mesh.voh_range(TriMesh::VertexHandle(v))) {
    const int e = mesh.edge_handle(h).idx();
    if (e == s.edges.front() || e == s.edges.back() || angle[e] < upper) {
      continue;
    }
    if (!InSliverOf(mesh, e, end)) return true;
    const int w = AlongLine(mesh, angle, v, e);
    if (GoesOnFrom(mesh, angle, w, s.vertices.front(), s.vertices.back(),
                   upper)) {
      return true;
    }
  }
  return false;
}

// Whether e lies in a face whose other two edges are theta_u-strong too
// (`upper`): a single folded facet (a spike on a smooth surface), no line.
// A folded sliver is no spike: it lies along the line its vertices are on.
bool InFoldedFacet(const TriMesh& mesh, const std::vector<double>& angle, int e,
                   double upper) {
  const HalfedgeHandle h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  for (HalfedgeHandle h : {h0, mesh.opposite_halfedge_handle(h0)}) {
    if (!mesh.face_handle(h).is_valid()) continue;
    const HalfedgeHandle n1 = mesh.next_halfedge_handle(h);
    const HalfedgeHandle n2 = mesh.next_halfedge_handle(n1);
    if (angle[mesh.edge_handle(n1).idx()] >= upper &&
        angle[mesh.edge_handle(n2).idx()] >= upper && !IsSliver(mesh, h)) {
      return true;
    }
  }
  return false;
}

}  // namespace

bool IsLoneCrease(const TriMesh& mesh, const Subcurve& s,
                  const std::vector<double>& angle,
                  const GrowingThresholds& growing) {
  if (s.edges.empty() || s.closed) return false;
  double length = 0;
  for (int e : s.edges) {
    length += mesh.calc_edge_length(TriMesh::EdgeHandle(e));
  }
  for (size_t i = 0; i < s.edges.size(); ++i) {
    const int e = s.edges[i];
    const UrlThresholds p = growing.At(s.vertices[i]);
    const UrlThresholds q = growing.At(s.vertices[i + 1]);
    if (angle[e] <
        std::max({p.upper_rad, q.upper_rad, kSmoothMaxDeg * kRadPerDeg})) {
      return false;
    }
    if (InFoldedFacet(mesh, angle, e, std::max(p.upper_rad, q.upper_rad)) ||
        HasPair(mesh, angle, e, std::max(p.ratio, q.ratio), length)) {
      return false;
    }
  }
  return MeetsCreaseAt(mesh, s, angle, growing, s.vertices.front()) &&
         MeetsCreaseAt(mesh, s, angle, growing, s.vertices.back());
}

bool IsLoneHead(const TriMesh& mesh, const Subcurve& s,
                const std::vector<double>& angle,
                const GrowingThresholds& growing,
                const std::vector<uint8_t>& known) {
  const int n = static_cast<int>(s.edges.size());
  if (s.closed || n < 2) return false;
  if (growing.Noisy(s.vertices.front()) || growing.Noisy(s.vertices.back())) {
    return false;
  }
  const double rise = kFadeRiseDeg * kRadPerDeg;
  for (const bool front : {true, false}) {
    const int start = front ? s.vertices.front() : s.vertices.back();
    if (!known[start]) continue;
    auto edge = [&](int i) { return s.edges[front ? i : n - 1 - i]; };
    // The tail fades: no edge sharper than the one before it by more than
    // kFadeRiseDeg, and it ends shallower than a lone crease can be.
    bool fades = angle[edge(n - 1)] < kSmoothMaxDeg * kRadPerDeg;
    for (int i = 1; i < n && fades; ++i) {
      fades = angle[edge(i)] <= angle[edge(i - 1)] + rise;
    }
    if (!fades) continue;
    Subcurve head;
    head.vertices = {start, s.vertices[front ? 1 : n - 1]};
    head.edges = {edge(0)};
    if (IsLoneCrease(mesh, head, angle, growing)) return true;
  }
  return false;
}

}  // namespace ridgeline
