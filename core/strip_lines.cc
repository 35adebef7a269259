#include "core/strip_lines.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/angles.h"
#include "core/line_smoothing.h"
#include "core/straight_lines.h"
#include "core/vector_angle.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;
using HH = TriMesh::HalfedgeHandle;

// A side's faces of one row: their area-weighted normal (the strip's
// mean), and their unit normals' sum and count (the scatter).
struct SideSum {
  Vec3 weighted{0, 0, 0};
  Vec3 unit{0, 0, 0};
  int count = 0;
  void Add(const Vec3& normal, double area) {
    weighted += normal * area;
    unit += normal;
    ++count;
  }
  // The angular spread of the mean of `count` normals, in radians: for
  // small scatter a unit normal's squared angle from the mean is about
  // 2 (1 - R), R the mean resultant length, and the mean's is that over
  // the count.
  double MeanSpread() const {
    if (count == 0) return 1e9;
    const double r = unit.norm() / count;
    return std::sqrt(std::max(0.0, 2 * (1 - r)) / count);
  }
};

double SignedAbout(const Vec3& a, const Vec3& b, const Vec3& axis);

class ChainReader {
 public:
  ChainReader(const TriMesh& mesh, const MeshMeasures& measures,
              double upper_rad)
      : mesh_(mesh),
        m_(measures),
        upper_rad_(upper_rad),
        level_(mesh.n_vertices(), -1),
        face_seen_(mesh.n_faces(), 0) {}

  // The chain's unsigned fold if it is a strip line, else 0.
  double Fold(const std::vector<int>& halfedges);

 private:
  void AddFaces(int v, int row);
  bool Steady(double fold, int sign) const;
  bool FlatSides(double fold, int edges) const;
  void Clear();

  const TriMesh& mesh_;
  const MeshMeasures& m_;
  const double upper_rad_;
  std::vector<int8_t> level_;
  std::vector<uint8_t> face_seen_;
  std::vector<int> vertices_, faces_;
  Vec3 p0_, dir_, across_;
  double length_ = 0;
  SideSum row_[3][2];   // [row][side]
  SideSum half_[2][2];  // Row 1 by [half][side].
};

void ChainReader::Clear() {
  for (int v : vertices_) level_[v] = -1;
  for (int f : faces_) face_seen_[f] = 0;
  vertices_.clear();
  faces_.clear();
  for (auto& r : row_) r[0] = r[1] = SideSum{};
  for (auto& h : half_) h[0] = h[1] = SideSum{};
}

// The unseen faces round `v` join `row` (0: row 1, 1: row 2) on the side of
// the chain their centroid lies on, if it lies along the chain.
void ChainReader::AddFaces(int v, int row) {
  for (auto f : mesh_.vf_range(TriMesh::VertexHandle(v))) {
    if (face_seen_[f.idx()]) continue;
    face_seen_[f.idx()] = 1;
    faces_.push_back(f.idx());
    Vec3 p[3];
    int i = 0;
    for (auto w : mesh_.fv_range(f)) p[i++] = mesh_.point(w);
    const Vec3 c = (p[0] + p[1] + p[2]) / 3.0 - p0_;
    const double along = OpenMesh::dot(c, dir_);
    if (along < 0 || along > length_) continue;
    const int side = OpenMesh::dot(c, across_) > 0 ? 0 : 1;
    const double area = OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
    const Vec3& n = m_.face_normal[f.idx()];
    // Row 3 keeps to row 2's surface: past a sharp crease (a chamfer's
    // other rim) lies another face of the part.
    if (row == 2 &&
        VectorAngle(n, row_[1][side].weighted) > DegToRad(kStripFarMaxDeg)) {
      continue;
    }
    row_[row][side].Add(n, area);
    if (row == 0) half_[2 * along < length_ ? 0 : 1][side].Add(n, area);
  }
}

// Each half of the chain folds the same way by kStripHalfShare of `fold`.
bool ChainReader::Steady(double fold, int sign) const {
  for (const auto& h : half_) {
    if (h[0].count == 0 || h[1].count == 0) return false;
    const Vec3 d = h[0].weighted - h[1].weighted;
    if ((OpenMesh::dot(d, across_) > 0 ? 1 : -1) != sign ||
        VectorAngle(h[0].weighted, h[1].weighted) < kStripHalfShare * fold) {
      return false;
    }
  }
  return true;
}

// Both sides flat beyond row 1 (the header's tests), for a chain of `edges`.
bool ChainReader::FlatSides(double fold, int edges) const {
  const Vec3& a = row_[0][0].weighted;
  const Vec3& b = row_[0][1].weighted;
  // The sides' turns, each signed by the fold's sense (side 1 to side 0
  // about the chain): a round's facet line turns on both sides its way.
  double turning = 0;
  for (int side = 0; side < 2; ++side) {
    const Vec3& near = row_[0][side].weighted;
    const Vec3& far = row_[1][side].weighted;
    if (row_[1][side].count == 0 ||
        VectorAngle(near, far) > kStripFlatShare * fold) {
      return false;
    }
    // Two rows out, where the side has them: a round's turn has doubled.
    const SideSum& third = row_[2][side];
    if (third.count >= edges &&
        VectorAngle(near, third.weighted) > kStripFlatShare * fold) {
      return false;
    }
    turning +=
        side == 0 ? SignedAbout(near, far, dir_) : SignedAbout(far, near, dir_);
  }
  if (SignedAbout(b, a, dir_) < 0) turning = -turning;
  return turning <= kStripTurnShare * fold;
}

double ChainReader::Fold(const std::vector<int>& halfedges) {
  Clear();
  const HH first(halfedges.front());
  p0_ = mesh_.point(mesh_.from_vertex_handle(first));
  const Vec3 end = mesh_.point(mesh_.to_vertex_handle(HH(halfedges.back())));
  length_ = (end - p0_).norm();
  if (length_ <= 0) return 0;
  dir_ = (end - p0_) / length_;
  Vec3 up(0, 0, 0);
  vertices_.push_back(mesh_.from_vertex_handle(first).idx());
  double walked = 0;
  for (int h : halfedges) {
    const HH hh(h);
    walked += mesh_.calc_edge_length(hh);
    for (HH s : {hh, mesh_.opposite_halfedge_handle(hh)}) {
      const auto f = mesh_.face_handle(s);
      if (f.is_valid()) up += m_.face_normal[f.idx()];
    }
    vertices_.push_back(mesh_.to_vertex_handle(hh).idx());
  }
  // Straight as a whole, not only vertex by vertex: a sphere's meridian
  // turns by less than kStripStraightDeg at each vertex.
  if (walked > kStripMaxBow * length_) return 0;
  across_ = OpenMesh::cross(up, dir_);
  if (across_.sqrnorm() <= 0) return 0;
  for (int v : vertices_) level_[v] = 0;
  const size_t chain = vertices_.size();
  for (size_t i = 0; i < chain; ++i) {
    for (auto w : mesh_.vv_range(TriMesh::VertexHandle(vertices_[i]))) {
      if (level_[w.idx()] >= 0) continue;
      level_[w.idx()] = 1;
      vertices_.push_back(w.idx());
    }
  }
  const size_t rings = vertices_.size();
  for (size_t i = 0; i < rings; ++i) AddFaces(vertices_[i], i < chain ? 0 : 1);
  for (size_t i = chain; i < rings; ++i) {
    for (auto w : mesh_.vv_range(TriMesh::VertexHandle(vertices_[i]))) {
      if (level_[w.idx()] >= 0) continue;
      level_[w.idx()] = 2;
      vertices_.push_back(w.idx());
    }
  }
  for (size_t i = rings; i < vertices_.size(); ++i) AddFaces(vertices_[i], 2);
  const Vec3& a = row_[0][0].weighted;
  const Vec3& b = row_[0][1].weighted;
  // A strip has a face per edge on each side at least.
  const int edges = static_cast<int>(halfedges.size());
  if (row_[0][0].count < edges || row_[0][1].count < edges) return 0;
  if (a.sqrnorm() <= 0 || b.sqrnorm() <= 0) return 0;
  const double fold = VectorAngle(a, b);
  const int sign = OpenMesh::dot(a - b, across_ / across_.norm()) > 0 ? 1 : -1;
  const double spread =
      std::hypot(row_[0][0].MeanSpread(), row_[0][1].MeanSpread());
  if (fold < DegToRad(kStripMinDeg) || fold >= upper_rad_ ||
      fold < kStripSigmas * spread) {
    return 0;
  }
  if (!Steady(fold, sign) || !FlatSides(fold, edges)) return 0;
  return fold;
}

// The angle from `a` to `b` about `axis`, signed by the turn's sense.
double SignedAbout(const Vec3& a, const Vec3& b, const Vec3& axis) {
  return std::atan2(OpenMesh::dot(OpenMesh::cross(a, b), axis),
                    OpenMesh::dot(a, b));
}

// The straightest halfedge going on from `h` at its to-vertex among the
// candidate edges, turning by at most kStripStraightDeg, or -1. The turn
// is compared by its cosine (unit directions): no arc function per
// neighbour on a noisy mesh's every edge.
int StraightOn(const TriMesh& mesh, const std::vector<uint8_t>& candidate,
               HH h) {
  const auto v = mesh.to_vertex_handle(h);
  Vec3 d = mesh.point(v) - mesh.point(mesh.from_vertex_handle(h));
  const double length = d.norm();
  if (length <= 0) return -1;
  d /= length;
  const HH back = mesh.opposite_halfedge_handle(h);
  double best = std::cos(DegToRad(kStripStraightDeg));
  int found = -1;
  size_t valence = 0;
  for (HH g : mesh.voh_range(v)) {
    if (++valence > kLineMaxValence) return -1;
    if (g == back || !candidate[mesh.edge_handle(g).idx()]) continue;
    const Vec3 e = mesh.point(mesh.to_vertex_handle(g)) - mesh.point(v);
    const double n = e.norm();
    if (n <= 0) continue;
    const double c = OpenMesh::dot(d, e) / n;
    if (c >= best) {
      best = c;
      found = g.idx();
    }
  }
  return found;
}

// Does the chain go exactly straight on at a vertex (within
// kLineStraightRad)? Noise never puts a vertex on its neighbours' line; a
// 1-to-4 split or a mesher's line point does, and on such clean ground
// (read noisy in part: crank.off and casting.off split) the rule added
// 1-4% feature edges.
bool HasLinePoint(const TriMesh& mesh, const std::vector<int>& chain) {
  for (size_t i = 1; i < chain.size(); ++i) {
    const HH a(chain[i - 1]), b(chain[i]);
    const Vec3 d0 = mesh.point(mesh.to_vertex_handle(a)) -
                    mesh.point(mesh.from_vertex_handle(a));
    const Vec3 d1 = mesh.point(mesh.to_vertex_handle(b)) -
                    mesh.point(mesh.from_vertex_handle(b));
    if (VectorAngle(d0, d1) < kLineStraightRad) return true;
  }
  return false;
}

}  // namespace

std::vector<StripLine> FindStripLines(const TriMesh& mesh,
                                      const MeshMeasures& measures,
                                      const std::vector<double>& crease,
                                      const std::vector<int8_t>& convexity,
                                      const std::vector<uint8_t>& noisy_edge,
                                      double upper_rad) {
  std::vector<StripLine> lines;
  const int n = static_cast<int>(mesh.n_edges());
  std::vector<uint8_t> candidate(n, 0);
  for (int e = 0; e < n; ++e) {
    candidate[e] = noisy_edge[e] && crease[e] < upper_rad &&
                   !mesh.is_boundary(TriMesh::EdgeHandle(e));
  }
  // The mutual straight continuation of `h`, or -1.
  // Each halfedge's straightest continuation once (-2: not yet asked).
  std::vector<int> on(mesh.n_halfedges(), -2);
  const auto straight = [&](int h) {
    if (on[h] == -2) on[h] = StraightOn(mesh, candidate, HH(h));
    return on[h];
  };
  const auto next = [&](int h) {
    const int g = straight(h);
    if (g < 0) return -1;
    const int back = straight(mesh.opposite_halfedge_handle(HH(g)).idx());
    return back == mesh.opposite_halfedge_handle(HH(h)).idx() ? g : -1;
  };
  const auto opposite = [&](int h) {
    return mesh.opposite_halfedge_handle(HH(h)).idx();
  };
  std::vector<uint8_t> taken(n, 0);
  ChainReader reader(mesh, measures, upper_rad);
  std::vector<int> chain;
  for (int e = 0; e < n; ++e) {
    if (!candidate[e] || taken[e]) continue;
    // Walk back to the chain's start, then forward along it.
    const int h0 = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0).idx();
    int start = h0;
    for (int steps = 0; steps < n; ++steps) {
      const int p = next(opposite(start));
      if (p < 0 || opposite(p) == h0) break;
      start = opposite(p);
    }
    chain.assign(1, start);
    taken[mesh.edge_handle(HH(start)).idx()] = 1;
    for (int h = next(start); h >= 0; h = next(h)) {
      const int edge = mesh.edge_handle(HH(h)).idx();
      if (taken[edge]) break;
      taken[edge] = 1;
      chain.push_back(h);
    }
    if (static_cast<int>(chain.size()) < kStripMinEdges ||
        HasLinePoint(mesh, chain)) {
      continue;
    }
    double sum = 0;
    for (int h : chain) {
      const int edge = mesh.edge_handle(HH(h)).idx();
      sum += convexity[edge] * crease[edge];
    }
    if (std::fabs(sum) < DegToRad(kStripMeanDeg) * chain.size()) continue;
    const double fold = reader.Fold(chain);
    if (fold > 0) lines.push_back({chain, fold});
  }
  return lines;
}

int64_t AddStripLines(const TriMesh& mesh, const std::vector<StripLine>& lines,
                      std::vector<double>& crease, std::vector<uint8_t>& raised,
                      std::vector<int>& crisp,
                      std::vector<std::vector<int>>& arcs) {
  if (lines.empty()) return 0;
  if (raised.empty()) raised.assign(mesh.n_edges(), 0);
  std::vector<int> edges;
  for (const StripLine& line : lines) {
    for (int h : line.halfedges) {
      const int e = mesh.edge_handle(HH(h)).idx();
      crease[e] = std::max(crease[e], line.fold_rad);
      raised[e] = 1;
      edges.push_back(e);
    }
    arcs.push_back(line.halfedges);
  }
  std::sort(edges.begin(), edges.end());
  std::vector<int> merged;
  merged.reserve(crisp.size() + edges.size());
  std::set_union(crisp.begin(), crisp.end(), edges.begin(), edges.end(),
                 std::back_inserter(merged));
  crisp.swap(merged);
  return static_cast<int64_t>(edges.size());
}

}  // namespace ridgeline
