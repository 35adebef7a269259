#include "core/ring_folds.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "core/angles.h"
#include "core/bend_sign.h"
#include "core/line_smoothing.h"
#include "core/star_fit.h"
#include "core/vector_angle.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;

// Vertex rings read round an edge: 0 (its ends) to kRings - 1. The fold
// reads the faces at rings 0 and 1; the flat side's far band is the faces
// whose nearest vertex is at ring kFarBand, the residual the vertices at
// rings kFitRings[0..1].
constexpr int kRings = 5;
constexpr int kFarBand = 3;
constexpr int kFitRings[2] = {2, 3};
// The across bands, in edge lengths from the edge's line: near [1, 2), far
// [2, 4), both within one edge length along it.
constexpr double kNearAcross = 1.0, kMidAcross = 2.0, kFarAcross = 4.0;
constexpr double kAlongMax = 1.0;
// A side's residual is the lower quartile of its vertices' fits, not the
// median: noise moves every vertex off its surface, while on a clean coarse
// mesh the vertices whose stars reach the next crease miss too (a chamfer
// box's top beside its one-face strip: medians up to 0.023, quartiles up
// to 0.0099), and a quarter of them on one surface read 0.
constexpr size_t kFitQuarter = 4;

// The least angle between a side's two band normals over the sides where
// both bands have faces; 1e9 where no side has.
double LeastBend(const Vec3 (&near)[2], const Vec3 (&far)[2]) {
  double least = 1e9;
  for (int k = 0; k < 2; ++k) {
    if (near[k].sqrnorm() <= 0 || far[k].sqrnorm() <= 0) continue;
    least = std::min(least, VectorAngle(near[k], far[k]));
  }
  return least;
}

// The rings round one edge at a time, with scratch marks sized to the mesh
// (cleared after each edge, so a mesh's many edges cost only their rings).
class RingWalk {
 public:
  RingWalk(const TriMesh& mesh, const MeshMeasures& measures, double upper_rad)
      : mesh_(mesh),
        m_(measures),
        cos_upper_(std::cos(upper_rad)),
        level_(mesh.n_vertices(), -1),
        face_seen_(mesh.n_faces(), 0),
        residual_(mesh.n_vertices(), -1.0) {}

  // Starts on edge `e`: its signed fold over rings 0 and 1, 0 where none.
  double Fold(int e);
  // After a nonzero Fold: the flatter side's bend (1e9: none read). Where
  // the ring-1/ring-3 bend alone exceeds `stop_above`, returns it without
  // growing the outer ring: the far band is complete at ring kFarBand, so
  // the across-band test can only raise the maximum.
  double Flat(double stop_above = 1e9);
  // After Flat: the less noisy side's lower-quartile star-fit residual (-1: a
  // side with fewer than three fits).
  double Residual();
  // Residual() >= `least`, reading the second side only where the first
  // passes.
  bool NoisyGround(double least);

 private:
  bool Grow(int ring);  // False at a vertex past kLineMaxValence.
  void AddFaces(int first_ring, int last_ring);
  void Add(TriMesh::FaceHandle f);
  void Clear();
  double SideResidual(int side);

  const TriMesh& mesh_;
  const MeshMeasures& m_;
  const double cos_upper_;
  std::vector<int8_t> level_;
  std::vector<uint8_t> face_seen_;
  std::vector<double> residual_;  // StarFitResidual by vertex, -1 unread.
  std::array<std::vector<int>, kRings> ring_;
  std::vector<std::pair<int, int>> faces_;  // (face, side), side -1: left out.
  std::vector<int> fit_vertices_;           // SideResidual's scratch.
  std::vector<double> fits_;
  Vec3 mid_, dir_, across_, normal_[2];
  double length_ = 0;
  bool first_up_ = true;
  Vec3 band_[2][kFarBand + 1], near_[2], far_[2], centre1_;
  double area1_ = 0;
};

void RingWalk::Clear() {
  for (auto& r : ring_) {
    for (int v : r) level_[v] = -1;
    r.clear();
  }
  for (const auto& [f, side] : faces_) face_seen_[f] = 0;
  faces_.clear();
}

bool RingWalk::Grow(int ring) {
  for (int v : ring_[ring - 1]) {
    // The valence is counted on the way round (one circulation, not two);
    // a walk that stops is cleared by the next Fold.
    size_t valence = 0;
    for (auto w : mesh_.vv_range(TriMesh::VertexHandle(v))) {
      ++valence;
      if (level_[w.idx()] >= 0) continue;
      level_[w.idx()] = static_cast<int8_t>(ring);
      ring_[ring].push_back(w.idx());
    }
    if (valence > kLineMaxValence) return false;
  }
  return true;
}

// A face's side is that of its centroid from the plane through the edge
// between the edge's faces (the edge's first face on side 0).
void RingWalk::Add(TriMesh::FaceHandle f) {
  face_seen_[f.idx()] = 1;
  Vec3 p[3];
  int i = 0, nearest = kRings;
  for (auto v : mesh_.fv_range(f)) {
    p[i++] = mesh_.point(v);
    if (level_[v.idx()] >= 0) nearest = std::min<int>(nearest, level_[v.idx()]);
  }
  const Vec3 c = (p[0] + p[1] + p[2]) / 3.0 - mid_;
  // Past the far band a face counts only in the across bands (it has no
  // vertex the residual reads), so one outside them along is left out.
  if (nearest > kFarBand &&
      std::fabs(OpenMesh::dot(c, dir_)) / length_ > kAlongMax) {
    faces_.emplace_back(f.idx(), -1);
    return;
  }
  const int side = (OpenMesh::dot(c, across_) >= 0) == first_up_ ? 0 : 1;
  const Vec3& n = m_.face_normal[f.idx()];
  if (OpenMesh::dot(n, normal_[side]) < cos_upper_) {
    faces_.emplace_back(f.idx(), -1);
    return;
  }
  faces_.emplace_back(f.idx(), side);
  const double across = std::fabs(OpenMesh::dot(c, across_)) / length_;
  const bool along = std::fabs(OpenMesh::dot(c, dir_)) / length_ <= kAlongMax;
  const bool in_near = along && across >= kNearAcross && across < kMidAcross;
  const bool in_far = along && across >= kMidAcross && across < kFarAcross;
  // Only rings 0, 1 and kFarBand are read (the fold and Flat): a face of
  // ring 2 outside the across bands needs no area.
  const bool in_ring = nearest <= 1 || nearest == kFarBand;
  if (!in_ring && !in_near && !in_far) return;
  const double area = 0.5 * OpenMesh::cross(p[1] - p[0], p[2] - p[0]).norm();
  if (in_ring) band_[side][nearest] += n * area;
  if (in_near) near_[side] += n * area;
  if (in_far) far_[side] += n * area;
  if (side == 1 && nearest <= 1) {
    centre1_ += c * area;
    area1_ += area;
  }
}

void RingWalk::AddFaces(int first_ring, int last_ring) {
  for (int r = first_ring; r <= last_ring; ++r) {
    for (int v : ring_[r]) {
      for (auto f : mesh_.vf_range(TriMesh::VertexHandle(v))) {
        if (!face_seen_[f.idx()]) Add(f);
      }
    }
  }
}

double RingWalk::Fold(int e) {
  Clear();
  const TriMesh::EdgeHandle eh(e);
  if (mesh_.is_boundary(eh)) return 0;
  const auto h = mesh_.halfedge_handle(eh, 0);
  const auto o = mesh_.opposite_halfedge_handle(h);
  const auto va = mesh_.from_vertex_handle(h), vb = mesh_.to_vertex_handle(h);
  const Vec3 a = mesh_.point(va), b = mesh_.point(vb);
  mid_ = (a + b) * 0.5;
  length_ = (b - a).norm();
  dir_ = (b - a) / length_;
  const auto f0 = mesh_.face_handle(h), f1 = mesh_.face_handle(o);
  normal_[0] = m_.face_normal[f0.idx()];
  normal_[1] = m_.face_normal[f1.idx()];
  across_ = OpenMesh::cross(normal_[0] + normal_[1], dir_);
  Vec3 c0(0, 0, 0);
  for (auto v : mesh_.fv_range(f0)) c0 += mesh_.point(v);
  first_up_ = OpenMesh::dot(c0 / 3.0 - mid_, across_) >= 0;
  across_ /= across_.norm();
  for (int k = 0; k < 2; ++k) {
    for (Vec3& s : band_[k]) s = Vec3(0, 0, 0);
    near_[k] = far_[k] = Vec3(0, 0, 0);
  }
  centre1_ = Vec3(0, 0, 0);
  area1_ = 0;
  for (const auto v : {va, vb}) {
    level_[v.idx()] = 0;
    ring_[0].push_back(v.idx());
  }
  if (!Grow(1)) return 0;
  AddFaces(0, 1);
  const Vec3 s0 = band_[0][0] + band_[0][1], s1 = band_[1][0] + band_[1][1];
  if (s0.sqrnorm() <= 0 || s1.sqrnorm() <= 0 || area1_ <= 0) return 0;
  const Vec3 left = s0.normalized();
  return BendSign(-OpenMesh::dot(centre1_ / area1_, left)) *
         VectorAngle(left, s1.normalized());
}

double RingWalk::Flat(double stop_above) {
  for (int r = 2; r <= kFarBand; ++r) {
    if (!Grow(r)) return 1e9;
  }
  // A face's nearest ring is final once the rings below it are grown: the
  // faces the outer ring adds all have their nearest vertex there.
  AddFaces(2, kFarBand);
  const Vec3 ring1[2] = {band_[0][1], band_[1][1]};
  const Vec3 ring3[2] = {band_[0][kFarBand], band_[1][kFarBand]};
  const double rings = LeastBend(ring1, ring3);
  if (rings > stop_above) return rings;
  for (int r = kFarBand + 1; r < kRings; ++r) {
    if (!Grow(r)) return 1e9;
  }
  AddFaces(kFarBand + 1, kRings - 1);
  return std::max(rings, LeastBend(near_, far_));
}

double RingWalk::SideResidual(int side) {
  std::vector<int>& vs = fit_vertices_;
  vs.clear();
  for (const auto& [f, s] : faces_) {
    if (s != side) continue;
    for (auto v : mesh_.fv_range(TriMesh::FaceHandle(f))) {
      const int l = level_[v.idx()];
      if (l >= kFitRings[0] && l <= kFitRings[1]) vs.push_back(v.idx());
    }
  }
  std::sort(vs.begin(), vs.end());
  vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
  std::vector<double>& fits = fits_;
  fits.clear();
  for (int v : vs) {
    if (residual_[v] < 0) residual_[v] = StarFitResidual(mesh_, v);
    if (std::isfinite(residual_[v])) fits.push_back(residual_[v]);
  }
  if (fits.size() < 3) return -1;
  const size_t q = fits.size() / kFitQuarter;
  std::nth_element(fits.begin(), fits.begin() + q, fits.end());
  return fits[q];
}

double RingWalk::Residual() {
  return std::min(SideResidual(0), SideResidual(1));
}

bool RingWalk::NoisyGround(double least) {
  return SideResidual(0) >= least && SideResidual(1) >= least;
}

// Does edge `e` run on straight into a candidate or a crisp edge of its
// bend, at either end?
bool RunsOn(const TriMesh& mesh, int e, const std::vector<uint8_t>& candidate,
            const std::vector<uint8_t>& noisy,
            const std::vector<int8_t>& convexity,
            const std::vector<double>& crease) {
  const double cos_turn = std::cos(DegToRad(kRingFoldRunTurnDeg));
  const double crisp = DegToRad(kNoisyCrispMinDeg);
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
  const TriMesh::VertexHandle ends[2] = {mesh.from_vertex_handle(h),
                                         mesh.to_vertex_handle(h)};
  for (int k = 0; k < 2; ++k) {
    const auto v = ends[k];
    const Vec3 dir = (mesh.point(v) - mesh.point(ends[1 - k])).normalized();
    for (auto g : mesh.voh_range(v)) {
      const int ge = mesh.edge_handle(g).idx();
      if (ge == e) continue;
      const Vec3 gd =
          (mesh.point(mesh.to_vertex_handle(g)) - mesh.point(v)).normalized();
      if (OpenMesh::dot(dir, gd) < cos_turn) continue;
      if (candidate[ge] ||
          (noisy[ge] && crease[ge] >= crisp && convexity[ge] == convexity[e])) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

RingFoldReading ReadRingFold(const TriMesh& mesh, const MeshMeasures& measures,
                             double upper_rad, int e, bool full) {
  RingWalk walk(mesh, measures, upper_rad);
  RingFoldReading r;
  r.fold = walk.Fold(e);
  if (!full || r.fold == 0) return r;
  r.flat = walk.Flat();
  if (r.flat < 1e9) r.residual = walk.Residual();
  return r;
}

std::vector<uint8_t> RaiseByRingFolds(const TriMesh& mesh,
                                      const MeshMeasures& measures,
                                      double upper_rad,
                                      const std::vector<uint8_t>& noisy,
                                      const std::vector<int8_t>& convexity,
                                      std::vector<double>& crease) {
  const double low = DegToRad(kRingFoldLowDeg);
  const double high = DegToRad(kNoisyCrispMinDeg);
  const double need = DegToRad(kRingFoldMinDeg);
  const double flat_max = DegToRad(kRingFoldFlatDeg);
  // A raise must run on into a candidate or a crisp edge, and running on is
  // symmetric (the same two directions at the shared vertex). So an edge
  // with no such neighbour among the eligible edges is neither raised nor
  // needed by one that is: it is dropped before its rings are walked.
  std::vector<uint8_t> maybe(crease.size(), 0);
  bool any_maybe = false;
  for (size_t e = 0; e < crease.size(); ++e) {
    if (!noisy[e] || crease[e] < low || crease[e] >= high) continue;
    if (measures.face_angle[e] >= upper_rad || convexity[e] == 0) continue;
    maybe[e] = 1;
    any_maybe = true;
  }
  if (!any_maybe) return {};
  RingWalk walk(mesh, measures, upper_rad);
  std::vector<std::pair<int, double>> pending;
  for (size_t e = 0; e < crease.size(); ++e) {
    const int ei = static_cast<int>(e);
    if (!maybe[e] || !RunsOn(mesh, ei, maybe, noisy, convexity, crease)) {
      continue;
    }
    const double fold = walk.Fold(ei);
    if (BendSign(fold) != convexity[e] || std::fabs(fold) < need) continue;
    if (walk.Flat(flat_max) > flat_max) continue;
    if (!walk.NoisyGround(kRingFoldMinResidual)) continue;
    pending.emplace_back(ei, std::min(std::fabs(fold), upper_rad * 0.999));
  }
  if (pending.empty()) return {};
  std::vector<uint8_t> candidate(crease.size(), 0);
  for (const auto& [e, fold] : pending) candidate[e] = 1;
  std::vector<uint8_t> raised(crease.size(), 0);
  bool any = false;
  for (const auto& [e, fold] : pending) {
    if (!RunsOn(mesh, e, candidate, noisy, convexity, crease)) continue;
    raised[e] = 1;
    any = true;
  }
  if (!any) return {};
  for (const auto& [e, fold] : pending) {
    if (raised[e]) crease[e] = fold;
  }
  return raised;
}

bool RingFoldedPiece(const std::vector<int>& edges,
                     const std::vector<uint8_t>& raised,
                     const std::vector<double>& crease) {
  const double crisp = DegToRad(kNoisyCrispMinDeg);
  size_t n_raised = 0;
  for (int e : edges) {
    if (raised[e]) {
      ++n_raised;
    } else if (crease[e] < crisp) {
      return false;
    }
  }
  return !edges.empty() && 2 * n_raised >= edges.size();
}

}  // namespace ridgeline
