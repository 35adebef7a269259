#include "core/patch_segmentation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <utility>

#include "core/measures.h"
#include "core/mesh_intake.h"
#include "core/run_in_halves.h"

namespace ridgeline {
namespace {

// Disjoint sets over faces, each face's parent an earlier face of its set
// (so a set's root is its first face), joined by Rem's algorithm.
class FaceSets {
 public:
  explicit FaceSets(size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), uint32_t{0});
  }
  // A face of f's set no later than f (f itself only at its root), so
  // numbered before f in a pass in face order.
  uint32_t Parent(uint32_t f) const { return parent_[f]; }
  // True when a and b were in two sets. Rem's union with splicing: both
  // paths are climbed at once, the face with the later parent each step
  // taking the other's parent, until the parents meet (one set) or a root
  // takes the other's parent (the sets joined, the smaller root winning).
  // Each step keeps every parent at or before its face and moves a face
  // only within the set the two are joined into, so the sets are any
  // union's of the same pairs; it reads and writes fewer parents than two
  // finds with path halving.
  bool Join(uint32_t a, uint32_t b) {
    while (parent_[a] != parent_[b]) {
      if (parent_[a] < parent_[b]) std::swap(a, b);
      const uint32_t up = parent_[a];
      parent_[a] = parent_[b];
      if (up == a) return true;
      a = up;
    }
    return false;
  }

 private:
  std::vector<uint32_t> parent_;
};

bool Repeated(const std::array<uint32_t, 3>& t) {
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
}

std::array<uint32_t, 3> Sorted(std::array<uint32_t, 3> t) {
  std::sort(t.begin(), t.end());
  return t;
}

// Each face intake dropped as a copy (no repeated index, not represented)
// takes the represented face with its vertex set: the first in input
// order, the one intake kept.
void TakeFirstCopies(const MeshArrays& mesh, std::vector<int64_t>& rep) {
  std::vector<std::pair<std::array<uint32_t, 3>, uint32_t>> copies;
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    if (rep[f] < 0 && !Repeated(t)) copies.push_back({Sorted(t), f});
  }
  std::sort(copies.begin(), copies.end());
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    if (rep[f] != f) continue;
    const std::array<uint32_t, 3> mine = Sorted(mesh.triangles[f]);
    for (auto it = std::lower_bound(copies.begin(), copies.end(),
                                    std::make_pair(mine, uint32_t{0}));
         it != copies.end() && it->first == mine; ++it) {
      rep[it->second] = f;
    }
  }
}

}  // namespace

Represented::Represented(const IntakeMesh& intake, const MeshArrays& mesh) {
  // Intake kept every face: each represents itself, and no table is needed.
  if (intake.input_face.size() == mesh.triangles.size()) return;
  rep_.assign(mesh.triangles.size(), -1);
  for (uint32_t f : intake.input_face) rep_[f] = f;
  if (intake.report.duplicate_faces > 0) TakeFirstCopies(mesh, rep_);
}

namespace {

// The feature edges as cuts, by input ids. Most edges have an end on no
// feature, which a flag per vertex answers without the search.
class Cuts {
 public:
  Cuts(size_t n_vertices, const std::vector<FeatureEdge>& edges)
      : on_feature_(n_vertices, 0) {
    keys_.reserve(edges.size());
    for (const FeatureEdge& e : edges) {
      keys_.push_back(EdgeKey(e.v0, e.v1));
      on_feature_[e.v0] = on_feature_[e.v1] = 1;
    }
    std::sort(keys_.begin(), keys_.end());
  }
  bool Cut(uint32_t a, uint32_t b) const {
    return on_feature_[a] && on_feature_[b] &&
           std::binary_search(keys_.begin(), keys_.end(), EdgeKey(a, b));
  }

 private:
  std::vector<uint8_t> on_feature_;
  std::vector<uint64_t> keys_;
};

// Joins the two input faces of every interior edge of the intake mesh that
// is not a feature. Intake links two faces only across an input edge that
// has exactly those two represented faces, so these are such edges.
void JoinLinkedFaces(const IntakeMesh& intake, const Cuts& cuts,
                     FaceSets& sets) {
  const TriMesh& m = intake.mesh;
  // By index, not m.edges(): that range asks the edge status (deleted?) and
  // the virtual edge count at every step, and intake deletes nothing.
  const int n_edges = static_cast<int>(m.n_edges());
  for (int e = 0; e < n_edges; ++e) {
    const TriMesh::HalfedgeHandle h0(2 * e), h1(2 * e + 1);
    const auto f0 = m.face_handle(h0), f1 = m.face_handle(h1);
    if (!f0.is_valid() || !f1.is_valid()) continue;
    const uint32_t a = intake.input_vertex[m.to_vertex_handle(h0).idx()];
    const uint32_t b = intake.input_vertex[m.to_vertex_handle(h1).idx()];
    if (!cuts.Cut(a, b)) {
      sets.Join(intake.input_face[f0.idx()], intake.input_face[f1.idx()]);
    }
  }
}

// Joins across the input edges with exactly two represented faces that
// intake did not link (an orientation cut, a detached face): on the mesh,
// exactly two boundary edges with that input edge's ends. An input edge
// with one face has one, a non-manifold one three or more, and an edge
// intake linked none.
void JoinUnlinkedPairs(const IntakeMesh& intake, const Cuts& cuts,
                       FaceSets& sets) {
  if (intake.report.boundary_edges == 0) return;
  const TriMesh& m = intake.mesh;
  std::vector<std::pair<uint64_t, uint32_t>> sides;  // (input edge, face).
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(m.opposite_halfedge_handle(h)) || m.is_boundary(h))
      continue;
    const uint32_t a = intake.input_vertex[m.from_vertex_handle(h).idx()];
    const uint32_t b = intake.input_vertex[m.to_vertex_handle(h).idx()];
    sides.push_back({EdgeKey(a, b), intake.input_face[m.face_handle(h).idx()]});
  }
  std::sort(sides.begin(), sides.end());
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].first == sides[i].first) ++j;
    const auto a = static_cast<uint32_t>(sides[i].first >> 32);
    const auto b = static_cast<uint32_t>(sides[i].first);
    if (j - i == 2 && !cuts.Cut(a, b)) {
      sets.Join(sides[i].second, sides[i + 1].second);
    }
    i = j;
  }
}

inline double FaceArea(const MeshArrays& mesh, uint32_t f) {
  const auto& t = mesh.triangles[f];
  const auto& a = mesh.positions[t[0]];
  const auto& b = mesh.positions[t[1]];
  const auto& c = mesh.positions[t[2]];
  const std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const std::array<double, 3> v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double x = u[1] * v[2] - u[2] * v[1];
  const double y = u[2] * v[0] - u[0] * v[2];
  const double z = u[0] * v[1] - u[1] * v[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}

// The faces on edge (a, b) that represent themselves.
std::vector<uint32_t> EdgeFaces(const VertexFaces& around,
                                const Represented& rep, uint32_t a,
                                uint32_t b) {
  std::vector<uint32_t> faces;
  around.ForEachFaceOnEdge(a, b, [&](uint32_t g) {
    if (rep[g] == g) faces.push_back(g);
  });
  return faces;
}

void SortUnique(std::vector<uint32_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Each curve's patches and each patch's curves, from the faces on the
// curves' edges.
void LinkCurves(const std::vector<FeatureCurve>& curves,
                const VertexFaces& around, const Represented& rep,
                PatchGraph& graph) {
  graph.curve_patches.assign(curves.size(), {});
  for (uint32_t c = 0; c < curves.size(); ++c) {
    std::vector<uint32_t>& sides = graph.curve_patches[c];
    for (uint64_t key : CurveEdgeKeys(curves[c])) {
      const uint32_t a = static_cast<uint32_t>(key >> 32);
      const uint32_t b = static_cast<uint32_t>(key);
      for (uint32_t f : EdgeFaces(around, rep, a, b)) {
        sides.push_back(static_cast<uint32_t>(graph.face_patch[f]));
      }
    }
    SortUnique(sides);
    for (uint32_t p : sides) graph.patches[p].curves.push_back(c);
  }
}

// Each patch's corners: those at a vertex of one of its faces (a vertex
// with two corners counts as its last).
void LinkCorners(const MeshArrays& mesh, const std::vector<Corner>& corners,
                 const VertexFaces& around, PatchGraph& graph) {
  std::vector<std::pair<uint32_t, uint32_t>> at;  // (vertex, corner).
  for (uint32_t i = 0; i < corners.size(); ++i) {
    if (corners[i].vertex < mesh.positions.size()) {
      at.push_back({static_cast<uint32_t>(corners[i].vertex), i});
    }
  }
  std::sort(at.begin(), at.end());
  for (size_t k = 0; k < at.size(); ++k) {
    if (k + 1 < at.size() && at[k + 1].first == at[k].first) continue;
    around.ForEachFaceAt(at[k].first, [&](uint32_t f) {
      const int32_t p = graph.face_patch[f];
      if (p >= 0) graph.patches[p].corners.push_back(at[k].second);
    });
  }
  for (Patch& p : graph.patches) SortUnique(p.corners);
}

// Numbers the sets of the represented faces 0.. by their first face and
// gives every face with a patch its set's (a copy its first copy's, which
// comes earlier), counting faces and summing areas in face order.
void NumberPatches(const MeshArrays& mesh, const Represented& rep,
                   FaceSets& sets, PatchGraph& graph) {
  graph.face_patch.assign(mesh.triangles.size(), -1);
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const int64_t r = rep[f];
    if (r < 0) continue;
    int32_t p;
    if (r != f) {
      p = graph.face_patch[r];
    } else {
      // f's parent is an earlier face of its set, numbered already: no Find.
      const uint32_t up = sets.Parent(f);
      if (up == f) {
        p = static_cast<int32_t>(graph.patches.size());
        graph.patches.emplace_back();
      } else {
        p = graph.face_patch[up];
      }
    }
    graph.face_patch[f] = p;
    ++graph.patches[p].faces;
    if (r == f) graph.patches[p].area += FaceArea(mesh, f);
  }
}

// NumberPatches where every input face represents itself, in the same one
// pass over the faces that adds up their VolumeTerm6 (the signed volume
// DescribeFeatures orients the edge signs by, core/feature_geometry.cc),
// term for term in the same order: the corners are read once for both.
// The current patch's face count and area are held in locals, the same
// additions in the same order as through its Patch, stored when the patch
// changes: no store and reload per face.
void NumberWholeMesh(const MeshArrays& mesh, const FaceSets& sets,
                     PatchGraph& graph, double& volume6) {
  const uint32_t n = static_cast<uint32_t>(mesh.triangles.size());
  graph.face_patch.assign(n, -1);
  double sum = 0;
  int32_t cur = -1;
  int64_t faces = 0;
  double area = 0;
  for (uint32_t f = 0; f < n; ++f) {
    const uint32_t up = sets.Parent(f);  // As in NumberPatches.
    const int32_t p = up == f ? static_cast<int32_t>(graph.patches.size())
                              : graph.face_patch[up];
    if (p != cur) {
      if (cur >= 0) {
        graph.patches[cur].faces = faces;
        graph.patches[cur].area = area;
      }
      if (up == f) graph.patches.emplace_back();
      cur = p;
      faces = graph.patches[p].faces;
      area = graph.patches[p].area;
    }
    graph.face_patch[f] = p;
    ++faces;
    area += FaceArea(mesh, f);
    sum += VolumeTerm6(mesh, f);
  }
  if (cur >= 0) {
    graph.patches[cur].faces = faces;
    graph.patches[cur].area = area;
  }
  volume6 = sum;
}

}  // namespace

std::vector<uint64_t> CurveEdgeKeys(const FeatureCurve& curve) {
  std::vector<uint64_t> keys;
  const std::vector<uint32_t>& v = curve.vertices;
  for (size_t i = 0; i + 1 < v.size(); ++i)
    keys.push_back(EdgeKey(v[i], v[i + 1]));
  if (curve.closed && v.size() > 2)
    keys.push_back(EdgeKey(v.back(), v.front()));
  return keys;
}

VertexFaces::VertexFaces(const MeshArrays& mesh, const IntakeMesh& intake,
                         const std::vector<uint8_t>& chosen)
    : mesh_(mesh), start_(mesh.positions.size() + 1, 0) {
  // Intake drops only faces with a repeated index and later copies: without
  // copies, its faces at a vertex's copies are the vertex's faces.
  if (intake.report.duplicate_faces == 0 &&
      static_cast<int64_t>(intake.input_face.size()) +
              intake.report.repeated_index_faces ==
          static_cast<int64_t>(mesh.triangles.size())) {
    FromIntake(intake, chosen);
  } else {
    FromArrays(chosen);
  }
}

void VertexFaces::FromIntake(const IntakeMesh& intake,
                             const std::vector<uint8_t>& chosen) {
  const TriMesh& m = intake.mesh;
  std::vector<TriMesh::VertexHandle> copies;  // Of chosen vertices.
  // By index: m.vertices() asks each vertex's status (deleted?).
  const int n_vertices = static_cast<int>(m.n_vertices());
  for (int i = 0; i < n_vertices; ++i) {
    const TriMesh::VertexHandle u(i);
    const uint32_t v = intake.input_vertex[i];
    if (!chosen[v]) continue;
    copies.push_back(u);
    for (auto f = m.cvf_begin(u); f.is_valid(); ++f) ++start_[v + 1];
  }
  for (size_t v = 0; v + 1 < start_.size(); ++v) start_[v + 1] += start_[v];
  faces_.resize(start_.back());
  if (faces_.empty()) return;
  std::vector<uint32_t> next(start_.begin(), start_.end() - 1);
  for (auto u : copies) {
    const uint32_t v = intake.input_vertex[u.idx()];
    for (auto f = m.cvf_begin(u); f.is_valid(); ++f) {
      faces_[next[v]++] = intake.input_face[f->idx()];
    }
  }
  // Ascending, as the faces pass leaves them; only a vertex with several
  // copies (split apart by intake) or a renumbered mesh needs the sort.
  for (auto u : copies) {
    const uint32_t v = intake.input_vertex[u.idx()];
    std::sort(faces_.begin() + start_[v], faces_.begin() + start_[v + 1]);
  }
}

void VertexFaces::FromArrays(const std::vector<uint8_t>& chosen) {
  const MeshArrays& mesh = mesh_;
  for (const auto& t : mesh.triangles) {
    if (Repeated(t)) continue;
    for (uint32_t v : t) start_[v + 1] += chosen[v] != 0;
  }
  for (size_t v = 0; v < mesh.positions.size(); ++v) start_[v + 1] += start_[v];
  faces_.resize(start_.back());
  if (faces_.empty()) return;
  std::vector<uint32_t> next(start_.begin(), start_.end() - 1);
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    if (Repeated(mesh.triangles[f])) continue;
    for (uint32_t v : mesh.triangles[f]) {
      if (chosen[v]) faces_[next[v]++] = f;
    }
  }
}

std::vector<uint8_t> FeatureVertices(
    size_t n_vertices, const std::vector<FeatureEdge>& feature_edges,
    const std::vector<FeatureCurve>& curves,
    const std::vector<Corner>& corners) {
  std::vector<uint8_t> on(n_vertices, 0);
  for (const FeatureEdge& e : feature_edges) on[e.v0] = on[e.v1] = 1;
  for (const FeatureCurve& c : curves) {
    for (uint32_t v : c.vertices) on[v] = 1;
  }
  for (const Corner& c : corners) {
    if (c.vertex < n_vertices) on[c.vertex] = 1;
  }
  return on;
}

PatchGraph JoinPatchFaces(const IntakeMesh& intake, const MeshArrays& mesh,
                          const std::vector<FeatureEdge>& feature_edges) {
  const Represented rep(intake, mesh);
  const Cuts cuts(mesh.positions.size(), feature_edges);
  FaceSets sets(mesh.triangles.size());
  JoinLinkedFaces(intake, cuts, sets);
  JoinUnlinkedPairs(intake, cuts, sets);
  PatchGraph graph;
  NumberPatches(mesh, rep, sets, graph);
  return graph;
}

void LinkPatches(const IntakeMesh& intake, const MeshArrays& mesh,
                 const VertexFaces& around, const std::vector<Corner>& corners,
                 const std::vector<FeatureCurve>& curves, PatchGraph& graph) {
  LinkCurves(curves, around, Represented(intake, mesh), graph);
  LinkCorners(mesh, corners, around, graph);
}

// The early joins (EarlyPatchFaces): the sets across the shallow edges, the
// steep edges left (by input key, ascending, with their two input faces),
// and the patches numbered as if every steep edge were a feature.
struct EarlyPatchFaces::Work {
  explicit Work(size_t n_faces) : sets(n_faces) {}
  FaceSets sets;
  std::vector<std::array<uint64_t, 2>> steep;  // (key, face << 32 | face).
  // Too many steep edges (a noisy mesh): early joins would save nothing.
  bool given_up = false;
  PatchGraph graph;
  // SignedVolume6 of the faces, summed in the numbering pass.
  double volume6 = 0;
};

namespace {

bool WholeMesh(const IntakeMesh& intake, const MeshArrays& mesh) {
  const IntakeReport& r = intake.report;
  return mesh.triangles.size() >= kParallelMin && r.boundary_edges == 0 &&
         r.split_vertex_copies == 0 &&
         intake.input_face.size() == mesh.triangles.size();
}

}  // namespace

EarlyPatchFaces::EarlyPatchFaces(const IntakeMesh& intake,
                                 const MeshArrays& mesh,
                                 const MeshMeasures& measures)
    : intake_(intake), mesh_(mesh) {
  if (!WholeMesh(intake, mesh)) return;
  // The sets are made on the helper too: their n-face fill is no work for
  // the main thread, which goes on to judge the edges.
  helper_ = std::thread([this, &measures] {
    work_ = std::make_unique<Work>(mesh_.triangles.size());
    const TriMesh& m = intake_.mesh;
    const double min_cos = std::cos(kEarlyJoinMaxDeg * M_PI / 180);
    const int n_edges = static_cast<int>(m.n_edges());
    const size_t max_steep = static_cast<size_t>(n_edges) / 16;
    for (int e = 0; e < n_edges; ++e) {
      const TriMesh::HalfedgeHandle h0(2 * e), h1(2 * e + 1);
      const int f0 = m.face_handle(h0).idx(), f1 = m.face_handle(h1).idx();
      const uint32_t a = intake_.input_face[f0], b = intake_.input_face[f1];
      if ((measures.face_normal[f0] | measures.face_normal[f1]) >= min_cos) {
        work_->sets.Join(a, b);
        continue;
      }
      if (work_->steep.size() > max_steep) {
        work_->given_up = true;
        return;
      }
      const uint32_t u = intake_.input_vertex[m.to_vertex_handle(h0).idx()];
      const uint32_t v = intake_.input_vertex[m.to_vertex_handle(h1).idx()];
      work_->steep.push_back({EdgeKey(u, v), uint64_t{a} << 32 | b});
    }
    std::sort(work_->steep.begin(), work_->steep.end());
    NumberWholeMesh(mesh_, work_->sets, work_->graph, work_->volume6);
  });
}

std::optional<double> EarlyPatchFaces::Volume6() {
  if (helper_.joinable()) helper_.join();
  if (work_ == nullptr || work_->given_up) return std::nullopt;
  return work_->volume6;
}

EarlyPatchFaces::~EarlyPatchFaces() {
  if (helper_.joinable()) helper_.join();
}

PatchGraph EarlyPatchFaces::Finish(
    const std::vector<FeatureEdge>& feature_edges) {
  if (helper_.joinable()) helper_.join();
  // No work: not a whole mesh (or Finish already called).
  if (work_ == nullptr) return JoinPatchFaces(intake_, mesh_, feature_edges);
  if (work_->given_up) {
    work_.reset();  // Its sets, before JoinPatchFaces makes its own.
    return JoinPatchFaces(intake_, mesh_, feature_edges);
  }
  std::vector<uint64_t> cut;
  cut.reserve(feature_edges.size());
  for (const FeatureEdge& e : feature_edges) cut.push_back(EdgeKey(e.v0, e.v1));
  std::sort(cut.begin(), cut.end());
  // Every feature must be a steep edge, and every steep edge that is no
  // feature is joined now; a join of two sets renumbers the patches.
  const std::vector<std::array<uint64_t, 2>>& steep = work_->steep;
  size_t i = 0;
  bool merged = false;
  auto join_steep = [&] {
    merged |= work_->sets.Join(static_cast<uint32_t>(steep[i][1] >> 32),
                               static_cast<uint32_t>(steep[i][1]));
  };
  for (uint64_t key : cut) {
    for (; i < steep.size() && steep[i][0] < key; ++i) join_steep();
    if (i < steep.size() && steep[i][0] == key) {
      ++i;
    } else if (i == 0 || steep[i - 1][0] != key) {  // Not a repeated key.
      work_.reset();
      return JoinPatchFaces(intake_, mesh_, feature_edges);
    }
  }
  for (; i < steep.size(); ++i) join_steep();
  PatchGraph graph;
  if (merged) {
    NumberPatches(mesh_, Represented(intake_, mesh_), work_->sets, graph);
  } else {
    graph = std::move(work_->graph);
  }
  work_.reset();  // The sets, areas and early numbering: not held longer.
  return graph;
}

PatchGraph SegmentPatches(const IntakeMesh& intake, const MeshArrays& mesh,
                          const VertexFaces& around,
                          const std::vector<FeatureEdge>& feature_edges,
                          const std::vector<Corner>& corners,
                          const std::vector<FeatureCurve>& curves) {
  PatchGraph graph = JoinPatchFaces(intake, mesh, feature_edges);
  LinkPatches(intake, mesh, around, corners, curves, graph);
  return graph;
}

}  // namespace ridgeline
