#ifndef RIDGELINE_CORE_PATCH_SEGMENTATION_H_
#define RIDGELINE_CORE_PATCH_SEGMENTATION_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "core/detection_result.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

struct IntakeMesh;    // core/mesh_intake.h
struct MeshMeasures;  // core/measures.h

// Per input face: -1 for a repeated index, the first face with the same
// vertex set for a duplicate, else the face itself (intake's rules, read
// from what intake represented). No table when intake kept every face.
class Represented {
 public:
  Represented(const IntakeMesh& intake, const MeshArrays& mesh);
  int64_t operator[](uint32_t f) const { return rep_.empty() ? f : rep_[f]; }

 private:
  std::vector<int64_t> rep_;
};

// The faces around chosen input vertices (compressed rows, faces
// ascending), so the faces on an edge between two chosen vertices are found
// by scanning the fewer faces of its two ends instead of sorting all edges.
// Faces with a repeated index are left out (intake does not represent
// them). `intake` must be BuildIntakeMesh(mesh)'s. Cost: O(V) to build, plus
// the chosen vertices' faces, where intake represented every other face
// (no duplicates): the rows are read from its half-edge mesh. Else O(F + V),
// two passes over the faces.
class VertexFaces {
 public:
  // `chosen[v]` (by input vertex) != 0 for the vertices whose faces are
  // kept.
  VertexFaces(const MeshArrays& mesh, const IntakeMesh& intake,
              const std::vector<uint8_t>& chosen);

  // Calls visit(face) for each face at chosen vertex v, ascending.
  template <typename Visit>
  void ForEachFaceAt(uint32_t v, const Visit& visit) const {
    for (uint32_t i = start_[v]; i < start_[v + 1]; ++i) visit(faces_[i]);
  }

  // Calls visit(face) for each face holding both a and b, ascending. Both
  // must be chosen. O(min(faces at a, faces at b)).
  template <typename Visit>
  void ForEachFaceOnEdge(uint32_t a, uint32_t b, const Visit& visit) const {
    if (start_[a + 1] - start_[a] > start_[b + 1] - start_[b]) std::swap(a, b);
    for (uint32_t i = start_[a]; i < start_[a + 1]; ++i) {
      const auto& t = mesh_.triangles[faces_[i]];
      if (t[0] == b || t[1] == b || t[2] == b) visit(faces_[i]);
    }
  }

 private:
  void FromIntake(const IntakeMesh& intake, const std::vector<uint8_t>& chosen);
  void FromArrays(const std::vector<uint8_t>& chosen);

  const MeshArrays& mesh_;
  std::vector<uint32_t> start_;  // Per vertex, into faces_; one extra.
  std::vector<uint32_t> faces_;
};

// Per input vertex, 1 on a feature edge, a curve or a corner: the vertices
// whose faces SegmentPatches and the curve signs need (VertexFaces'
// `chosen`).
std::vector<uint8_t> FeatureVertices(
    size_t n_vertices, const std::vector<FeatureEdge>& feature_edges,
    const std::vector<FeatureCurve>& curves,
    const std::vector<Corner>& corners = {});

// The surface split into patches bounded by feature curves, with the graph
// of which patch touches which curve and corner (what CAD extraction
// pipelines call a sharp-edge segmentation).
//
// Two input faces are in one patch when a chain of faces joins them, each
// step across an edge that (a) is shared by exactly two represented faces
// and (b) is not a feature edge. So boundary, non-manifold and feature
// edges cut; a curve with a free end (open end or terminus inside a patch)
// does not separate anything, because faces join around its end, and it
// lists the same patch on both sides.
//
// Faces follow mesh intake's representation rules (core/mesh_intake.h): a
// face with a repeated index is not represented and gets no patch (-1); a
// face with the same vertex set as an earlier face takes that face's patch
// and never joins anything itself, as intake drops it before detection.
// `intake` must be BuildIntakeMesh(mesh)'s: the joins are read from its
// half-edge links, so no adjacency is built again. `around` must hold the
// faces of FeatureVertices(feature_edges, curves, corners) at least.
//
// Patch ids are 0.. in the order of each patch's first input face, so the
// result is a pure function of the input.
// Cost: O(F) for F faces, plus sorts of the intake mesh's boundary edges
// and of the faces intake dropped as duplicates; a curve edge's faces are
// found from its end with fewer faces, so no vertex's valence is ever
// squared (a fan of 100k triangles costs as 100k triangles).
PatchGraph SegmentPatches(const IntakeMesh& intake, const MeshArrays& mesh,
                          const VertexFaces& around,
                          const std::vector<FeatureEdge>& feature_edges,
                          const std::vector<Corner>& corners,
                          const std::vector<FeatureCurve>& curves);

// SegmentPatches in its two halves: the faces joined and numbered
// (face_patch, and each patch's faces and area), then each patch's curves
// and corners.
PatchGraph JoinPatchFaces(const IntakeMesh& intake, const MeshArrays& mesh,
                          const std::vector<FeatureEdge>& feature_edges);
void LinkPatches(const IntakeMesh& intake, const MeshArrays& mesh,
                 const VertexFaces& around, const std::vector<Corner>& corners,
                 const std::vector<FeatureCurve>& curves, PatchGraph& graph);

// JoinPatchFaces begun before the features are known, so that on a large
// mesh its O(F) joins run on a second core while detection decides them.
// Almost every edge of a CAD mesh lies between faces within
// kEarlyJoinMaxDeg of each other (a plane's, a finely tessellated round's);
// no feature edge ever seen does. A helper thread joins the faces across
// those edges at once and numbers the patches; Finish then joins across the
// steeper edges that are not features. Finish checks that no feature edge
// was joined early and otherwise starts over as JoinPatchFaces, so the
// result is always JoinPatchFaces' (a pure function of the partition).
// Only on a large closed mesh intake kept whole (no boundary, split vertex,
// repeated or duplicate face): there an input edge is one mesh edge.
class EarlyPatchFaces {
 public:
  static constexpr double kEarlyJoinMaxDeg = 0.5;

  // `measures` (face normals) must outlive Finish; they are only read.
  EarlyPatchFaces(const IntakeMesh& intake, const MeshArrays& mesh,
                  const MeshMeasures& measures);
  ~EarlyPatchFaces();
  EarlyPatchFaces(const EarlyPatchFaces&) = delete;
  EarlyPatchFaces& operator=(const EarlyPatchFaces&) = delete;

  // JoinPatchFaces(intake, mesh, feature_edges). Call once.
  PatchGraph Finish(const std::vector<FeatureEdge>& feature_edges);

  // The sum of VolumeTerm6 over every face in face order, when the helper
  // added it up while numbering (it did unless it gave up or never began):
  // the faces' corners are then read once for both. Call before Finish.
  std::optional<double> Volume6();

 private:
  struct Work;
  const IntakeMesh& intake_;
  const MeshArrays& mesh_;
  // Made by the helper (none when not begun early); read after it joins.
  std::unique_ptr<Work> work_;
  std::thread helper_;
};

// Every edge of `curve` as a (low id, high id) key, in chain order, its
// closing edge last for a loop. The one definition of a curve's edges for
// patches, geometry and exports.
std::vector<uint64_t> CurveEdgeKeys(const FeatureCurve& curve);

// Six times the signed volume of the tetrahedron from the origin to face
// f: p0 . (p1 x p2). Summed over a closed mesh's faces, six times the
// volume it encloses; one definition, so that every sum of it is the same
// bit for bit.
inline double VolumeTerm6(const MeshArrays& mesh, uint32_t f) {
  const auto& t = mesh.triangles[f];
  const auto& a = mesh.positions[t[0]];
  const auto& b = mesh.positions[t[1]];
  const auto& c = mesh.positions[t[2]];
  return a[0] * (b[1] * c[2] - b[2] * c[1]) +
         a[1] * (b[2] * c[0] - b[0] * c[2]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// The undirected key of edge (a, b): (min << 32) | max.
inline uint64_t EdgeKey(uint32_t a, uint32_t b) {
  return a < b ? (uint64_t{a} << 32) | b : (uint64_t{b} << 32) | a;
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_PATCH_SEGMENTATION_H_
