#include "core/patch_segmentation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <utility>

namespace ridgeline {
namespace {

// Disjoint sets over faces, joined with path halving.
class FaceSets {
 public:
  explicit FaceSets(size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), uint32_t{0});
  }
  uint32_t Find(uint32_t f) {
    while (parent_[f] != f) f = parent_[f] = parent_[parent_[f]];
    return f;
  }
  // The smaller root wins, so a set's root is its first face.
  void Join(uint32_t a, uint32_t b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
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

// Per input face: -1 for a repeated index, the first face with the same
// vertex set for a duplicate, else the face itself (intake's rules).
std::vector<int64_t> RepresentedFace(const MeshArrays& mesh,
                                     const VertexFaces& around) {
  std::vector<int64_t> rep(mesh.triangles.size());
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    if (Repeated(t)) {
      rep[f] = -1;
      continue;
    }
    rep[f] = f;
    const std::array<uint32_t, 3> mine = Sorted(t);
    for (const uint32_t* g = around.begin(mine[0]); *g < f; ++g) {
      if (Sorted(mesh.triangles[*g]) == mine) {
        rep[f] = rep[*g];
        break;
      }
    }
  }
  return rep;
}

double FaceArea(const MeshArrays& mesh, uint32_t f) {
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
                                const std::vector<int64_t>& rep, uint32_t a,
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
                const VertexFaces& around, const std::vector<int64_t>& rep,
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

// Each patch's corners: those at a vertex of one of its faces.
void LinkCorners(const MeshArrays& mesh, const std::vector<Corner>& corners,
                 PatchGraph& graph) {
  std::vector<int32_t> corner_at(mesh.positions.size(), -1);
  for (uint32_t i = 0; i < corners.size(); ++i) {
    if (corners[i].vertex < corner_at.size()) corner_at[corners[i].vertex] = i;
  }
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    const int32_t p = graph.face_patch[f];
    if (p < 0) continue;
    for (uint32_t v : mesh.triangles[f]) {
      if (corner_at[v] >= 0) {
        graph.patches[p].corners.push_back(static_cast<uint32_t>(corner_at[v]));
      }
    }
  }
  for (Patch& p : graph.patches) SortUnique(p.corners);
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

VertexFaces::VertexFaces(const MeshArrays& mesh)
    : mesh_(mesh), start_(mesh.positions.size() + 1, 0) {
  for (const auto& t : mesh.triangles) {
    if (Repeated(t)) continue;
    for (uint32_t v : t) ++start_[v + 1];
  }
  for (size_t v = 0; v < mesh.positions.size(); ++v) start_[v + 1] += start_[v];
  faces_.resize(start_.back());
  std::vector<uint32_t> next(start_.begin(), start_.end() - 1);
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    if (Repeated(mesh.triangles[f])) continue;
    for (uint32_t v : mesh.triangles[f]) faces_[next[v]++] = f;
  }
}

PatchGraph SegmentPatches(const MeshArrays& mesh,
                          const std::vector<FeatureEdge>& feature_edges,
                          const std::vector<Corner>& corners,
                          const std::vector<FeatureCurve>& curves) {
  const VertexFaces around(mesh);
  const std::vector<int64_t> rep = RepresentedFace(mesh, around);
  std::vector<uint64_t> cuts;
  cuts.reserve(feature_edges.size());
  for (const FeatureEdge& e : feature_edges)
    cuts.push_back(EdgeKey(e.v0, e.v1));
  std::sort(cuts.begin(), cuts.end());

  // Each edge is looked at from its faces; joining twice is harmless.
  FaceSets sets(mesh.triangles.size());
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    if (rep[f] != f) continue;
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      std::array<uint32_t, 3> on_edge;
      int count = 0;
      around.ForEachFaceOnEdge(a, b, [&](uint32_t g) {
        if (rep[g] == g && count < 3) on_edge[count++] = g;
      });
      if (count == 2 &&
          !std::binary_search(cuts.begin(), cuts.end(), EdgeKey(a, b))) {
        sets.Join(on_edge[0], on_edge[1]);
      }
    }
  }

  PatchGraph graph;
  graph.face_patch.assign(mesh.triangles.size(), -1);
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    if (rep[f] != f) continue;
    const uint32_t root = sets.Find(f);
    if (root == f) {
      graph.face_patch[f] = static_cast<int32_t>(graph.patches.size());
      graph.patches.emplace_back();
    } else {
      graph.face_patch[f] = graph.face_patch[root];  // Roots come first.
    }
  }
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    if (rep[f] >= 0 && rep[f] != f)
      graph.face_patch[f] = graph.face_patch[rep[f]];
    const int32_t p = graph.face_patch[f];
    if (p < 0) continue;
    ++graph.patches[p].faces;
    if (rep[f] == f) graph.patches[p].area += FaceArea(mesh, f);
  }
  LinkCurves(curves, around, rep, graph);
  LinkCorners(mesh, corners, graph);
  return graph;
}

}  // namespace ridgeline
