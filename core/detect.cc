#include "core/detect.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/curve_breaking.h"
#include "core/curve_growing.h"
#include "core/falseness.h"
#include "core/feature_topology.h"
#include "core/measures.h"
#include "core/mesh_intake.h"
#include "core/status_macros.h"
#include "core/url_thresholds.h"
#include "core/vertex_strength.h"

namespace ridgeline {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
// Seeds handled between two stop-token checks and progress reports.
constexpr size_t kSeedsPerCheck = 1024;

// Times the stages and reports progress as they start.
class StageClock {
 public:
  StageClock(const RunControl& control, std::vector<StageTiming>& timings)
      : control_(control), timings_(timings) {}

  // Closes the running stage (if any) and opens `stage` at `fraction` of
  // the whole detection. Fails if the caller asked to stop.
  absl::Status Start(const char* stage, double fraction) {
    Close();
    if (control_.stop != nullptr) {
      RIDGELINE_RETURN_IF_ERROR(control_.stop->Check());
    }
    Progress(stage, fraction);
    stage_ = stage;
    started_ = absl::Now();
    return absl::OkStatus();
  }
  void Progress(const char* stage, double fraction) const {
    if (control_.progress) control_.progress(stage, fraction);
  }
  void Close() {
    if (stage_ == nullptr) return;
    timings_.push_back(
        StageTiming{stage_, absl::ToDoubleSeconds(absl::Now() - started_)});
    stage_ = nullptr;
  }

 private:
  const RunControl& control_;
  std::vector<StageTiming>& timings_;
  const char* stage_ = nullptr;
  absl::Time started_;
};

// Turns a chain of input ids into its canonical form, so that the same
// curve always prints the same: a link runs from its smaller end (its
// smaller second vertex if both ends are one vertex); a loop starts at its
// smallest vertex and goes towards the smaller of that vertex's neighbours.
void Canonicalize(FeatureCurve& curve) {
  std::vector<uint32_t>& v = curve.vertices;
  if (v.size() < 2) return;
  if (curve.closed) {
    std::rotate(v.begin(), std::min_element(v.begin(), v.end()), v.end());
    if (v.size() > 2 && v.back() < v[1]) std::reverse(v.begin() + 1, v.end());
    return;
  }
  if (v.back() < v.front() ||
      (v.back() == v.front() && v.size() > 2 && v[v.size() - 2] < v[1])) {
    std::reverse(v.begin(), v.end());
  }
}

// Maps the mesh-side features to the caller's ids, removing the copies
// that vertex splitting made, and sorts everything as DetectionResult says.
void MapToInput(const IntakeMesh& intake, const MeshMeasures& measures,
                const std::vector<int>& feature_edges,
                const FeatureTopology& topology, DetectionResult& result) {
  const TriMesh& mesh = intake.mesh;
  const std::vector<uint32_t>& id = intake.input_vertex;

  for (int e : feature_edges) {
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    uint32_t a = id[mesh.from_vertex_handle(h).idx()];
    uint32_t b = id[mesh.to_vertex_handle(h).idx()];
    if (a == b) continue;
    if (a > b) std::swap(a, b);
    result.edges.push_back(FeatureEdge{a, b, measures.face_angle[e] * kDegPerRad});
  }
  // Copies of one input edge (split non-manifold edges) keep the largest
  // face angle.
  std::sort(result.edges.begin(), result.edges.end(),
            [](const FeatureEdge& x, const FeatureEdge& y) {
              return std::tie(x.v0, x.v1, y.face_angle_deg) <
                     std::tie(y.v0, y.v1, x.face_angle_deg);
            });
  result.edges.erase(
      std::unique(result.edges.begin(), result.edges.end(),
                  [](const FeatureEdge& x, const FeatureEdge& y) {
                    return x.v0 == y.v0 && x.v1 == y.v1;
                  }),
      result.edges.end());

  for (const MeshCorner& c : topology.corners) {
    result.corners.push_back(Corner{id[c.vertex], c.rank, c.kind});
  }
  // Copies of one input vertex keep the highest rank (an open end, -1,
  // loses to everything).
  std::sort(result.corners.begin(), result.corners.end(),
            [](const Corner& x, const Corner& y) {
              return std::tie(x.vertex, y.rank) < std::tie(y.vertex, x.rank);
            });
  result.corners.erase(std::unique(result.corners.begin(), result.corners.end(),
                                   [](const Corner& x, const Corner& y) {
                                     return x.vertex == y.vertex;
                                   }),
                       result.corners.end());

  for (const MeshCurve& mc : topology.curves) {
    FeatureCurve curve;
    curve.closed = mc.closed;
    for (int v : mc.vertices) curve.vertices.push_back(id[v]);
    Canonicalize(curve);
    result.curves.push_back(std::move(curve));
  }
  std::sort(result.curves.begin(), result.curves.end(),
            [](const FeatureCurve& x, const FeatureCurve& y) {
              return std::tie(x.vertices, x.closed) <
                     std::tie(y.vertices, y.closed);
            });
  result.curves.erase(std::unique(result.curves.begin(), result.curves.end(),
                                  [](const FeatureCurve& x,
                                     const FeatureCurve& y) {
                                    return x.vertices == y.vertices &&
                                           x.closed == y.closed;
                                  }),
                      result.curves.end());
  auto corner_index = [&](uint32_t v) -> std::optional<uint32_t> {
    auto it = std::lower_bound(
        result.corners.begin(), result.corners.end(), v,
        [](const Corner& c, uint32_t x) { return c.vertex < x; });
    if (it == result.corners.end() || it->vertex != v) return std::nullopt;
    return static_cast<uint32_t>(it - result.corners.begin());
  };
  for (FeatureCurve& curve : result.curves) {
    if (curve.closed || curve.vertices.empty()) continue;
    curve.front_corner = corner_index(curve.vertices.front());
    curve.back_corner = corner_index(curve.vertices.back());
  }
}

}  // namespace

const char* CornerKindName(CornerKind kind) {
  switch (kind) {
    case CornerKind::kTip:
      return "tip";
    case CornerKind::kTerminus:
      return "terminus";
    case CornerKind::kTurn:
      return "turn";
    case CornerKind::kJunction:
      return "junction";
    case CornerKind::kOpenEnd:
      return "open_end";
  }
  return "unknown";
}

absl::StatusOr<DetectionResult> DetectFeatures(const MeshArrays& arrays,
                                               const DetectOptions& options,
                                               const RunControl& control) {
  RIDGELINE_RETURN_IF_ERROR(ValidateDetectOptions(options));
  const DetectorThresholds t = ToDetectorThresholds(options);
  DetectionResult result;
  result.vertices = static_cast<int64_t>(arrays.positions.size());
  result.faces = static_cast<int64_t>(arrays.triangles.size());
  result.options = options;
  StageClock clock(control, result.timings);

  RIDGELINE_RETURN_IF_ERROR(clock.Start("intake", 0.0));
  // Used in place: moving an IntakeMesh out of its StatusOr would copy the
  // whole OpenMesh mesh (see core/mesh_intake.h).
  absl::StatusOr<IntakeMesh> built = BuildIntakeMesh(arrays, control.stop);
  if (!built.ok()) return built.status();
  const IntakeMesh& intake = *built;
  result.intake = intake.report;
  const TriMesh& mesh = intake.mesh;

  // Figure 7, step 1: the one O(n) pass.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("measures", 0.2));
  RIDGELINE_ASSIGN_OR_RETURN(
      MeshMeasures measures,
      ComputeMeasures(mesh, intake.non_manifold_edge,
                      intake.normal_source_face, control.stop));

  // Steps 2-12: grow curves from the seeds in decreasing strength, break
  // them at strong vertices, assert the subcurves that are not false.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("curves", 0.6));
  AngleDefectStrength defect_strength(mesh, measures.angle_defect,
                                      t.angle_defect);
  const std::vector<int> seeds =
      SortedSeeds(measures.face_angle, t.face_angle.upper_rad);
  result.stats.strong_edges = static_cast<int64_t>(seeds.size());
  std::vector<uint8_t> visited(mesh.n_edges(), 0);
  std::vector<uint8_t> feature(mesh.n_edges(), 0);
  std::vector<uint8_t> known(mesh.n_vertices(), 0);
  std::vector<uint8_t> subcurve_end(mesh.n_vertices(), 0);
  std::vector<int> feature_edges;
  auto known_or_strong = [&](int v) {
    return known[v] != 0 || defect_strength.IsStrong(v);
  };
  // Boundary and non-manifold edges are features by definition
  // (ALGORITHM.md, "Input assumptions"): the filtration rules may not drop
  // them, though they still take part in growing and breaking.
  auto by_definition = [&](int e) {
    return !mesh.face_handle(mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0))
                .is_valid() ||
           !mesh.face_handle(mesh.halfedge_handle(TriMesh::EdgeHandle(e), 1))
                .is_valid() ||
           (!intake.non_manifold_edge.empty() && intake.non_manifold_edge[e]);
  };
  auto assert_edge = [&](int e) {
    if (feature[e]) return;
    feature[e] = 1;
    feature_edges.push_back(e);
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    known[mesh.from_vertex_handle(h).idx()] = 1;
    known[mesh.to_vertex_handle(h).idx()] = 1;
  };
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (i % kSeedsPerCheck == 0 && i > 0) {
      if (control.stop != nullptr) {
        RIDGELINE_RETURN_IF_ERROR(control.stop->Check());
      }
      clock.Progress("curves", 0.6 + 0.3 * static_cast<double>(i) /
                                         static_cast<double>(seeds.size()));
    }
    if (visited[seeds[i]]) continue;
    ++result.stats.seeds;
    const GrownCurve gamma = GrowCurve(mesh, measures.face_angle, t.face_angle,
                                       seeds[i], visited, known_or_strong);
    if (gamma.edges.size() > 1) ++result.stats.curves_grown;
    result.stats.relaxed_steps += gamma.relaxed_steps;
    const std::vector<Subcurve> pieces =
        BreakAtStrongVertices(mesh, gamma, t.edge_angle);
    result.stats.subcurves += static_cast<int64_t>(pieces.size());
    // Every piece of gamma is judged against the features known before
    // gamma, so the verdicts do not depend on the order of its pieces.
    std::vector<const Subcurve*> kept;
    for (const Subcurve& s : pieces) {
      if (IsShortFalse(s, known, defect_strength, t.short_length_edges)) {
        ++result.stats.dropped_short;
      } else if (IsLongFalse(mesh, s, known, defect_strength)) {
        ++result.stats.dropped_long;
      } else {
        kept.push_back(&s);
        continue;
      }
      for (int e : s.edges) {
        if (by_definition(e)) assert_edge(e);
      }
    }
    for (const Subcurve* s : kept) {
      ++result.stats.asserted_subcurves;
      for (int e : s->edges) assert_edge(e);
      if (!s->closed) {
        subcurve_end[s->vertices.front()] = 1;
        subcurve_end[s->vertices.back()] = 1;
      }
    }
  }

  // Steps 13-14: ranks, breaking at rank >= 3, merging at weak rank-2
  // vertices; corners by kind.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("topology", 0.9));
  const FeatureTopology topology = BuildFeatureTopology(
      mesh, feature_edges, measures.angle_defect, defect_strength,
      t.angle_defect, t.edge_angle, subcurve_end);
  result.stats.merges = topology.merges;

  RIDGELINE_RETURN_IF_ERROR(clock.Start("output", 0.95));
  MapToInput(intake, measures, feature_edges, topology, result);
  clock.Close();
  clock.Progress("done", 1.0);
  return result;
}

}  // namespace ridgeline
