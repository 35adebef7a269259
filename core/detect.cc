#include "core/detect.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/curve_breaking.h"
#include "core/curve_growing.h"
#include "core/edge_contrast.h"
#include "core/falseness.h"
#include "core/feature_geometry.h"
#include "core/feature_topology.h"
#include "core/line_smoothing.h"
#include "core/local_noise.h"
#include "core/measures.h"
#include "core/mesh_intake.h"
#include "core/prepared_mesh.h"
#include "core/stage_clock.h"
#include "core/status_macros.h"
#include "core/topology_to_input.h"
#include "core/url_thresholds.h"
#include "core/vertex_strength.h"

namespace ridgeline {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
constexpr double kRadPerDeg = M_PI / 180.0;
// Seeds handled between two stop-token checks and progress reports.
constexpr size_t kSeedsPerCheck = 1024;
// See the use: how much angle defect, in units of theta_l, a sharp turn
// needs to count as a corner.
constexpr double kTurnCornerDefectFactor = 2.0;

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
    result.edges.push_back(
        FeatureEdge{a, b, measures.face_angle[e] * kDegPerRad});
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

  TopologyToInput(intake, topology, result.corners, result.curves);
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

namespace {

// The stages after the preparation. `measures` are prepared.measures (the
// one O(n) pass, docs/DETECTOR.md, "The algorithm"), detection's own copy:
// it overwrites crease angles in place.
absl::StatusOr<DetectionResult> DetectPrepared(const PreparedMesh& prepared,
                                               MeshMeasures measures,
                                               const DetectOptions& options,
                                               const RunControl& control) {
  RIDGELINE_RETURN_IF_ERROR(ValidateDetectOptions(options));
  DetectorThresholds t = ToDetectorThresholds(options);
  const MeshArrays& arrays = *prepared.arrays;
  DetectionResult result;
  result.vertices = static_cast<int64_t>(arrays.positions.size());
  result.faces = static_cast<int64_t>(arrays.triangles.size());
  result.options = options;
  result.timings = prepared.timings;
  StageClock clock(control, result.timings);
  const IntakeMesh& intake = *prepared.intake;
  result.intake = intake.report;
  const TriMesh& mesh = intake.mesh;

  // Ridgeline's additions (adaptive_rules). On a noisy mesh
  // (line_smoothing.h) every later stage judges edges by their crease angle
  // averaged along straight lines, and curves grow with the smaller ratio
  // kNoisyGrowRatio and go straight on through the noise's zig-zags
  // (kLineStraightMaxDeg); on a clean mesh the crease angle is the face angle
  // itself. Either way (edge_contrast.h) facet edges of coarsely tessellated
  // smooth surfaces are not features, so every later stage sees them as
  // flat (their crease angle is set to 0 in place: such an edge is never
  // output, so no true angle is lost), and crisp shallow creases seed
  // curves as theta_u-strong edges do. Output keeps the true face angle.
  LineAverage line;
  LocalNoise noise;
  if (t.adaptive_rules) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("local_noise", 0.35));
    RIDGELINE_ASSIGN_OR_RETURN(noise,
                               FindLocalNoise(mesh, measures, control.stop));
  }
  const bool noisy = noise.noisy_edges > 0;
  if (noisy) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("line_average", 0.4));
    RIDGELINE_ASSIGN_OR_RETURN(
        line, AverageAlongLines(mesh, measures, t.face_angle.upper_rad,
                                control.stop, noise.noisy_edge));
    result.stats.line_averaged_edges = line.averaged_edges;
  }
  std::vector<double>& crease_angle =
      noisy ? line.crease_angle : measures.face_angle;
  // Curves arriving on noisy ground grow by the noisy rules
  // (line_smoothing.h).
  auto grow_thresholds = [&](int v) {
    UrlThresholds g = t.face_angle;
    if (!noisy || !noise.noisy_vertex[v]) return g;
    g.ratio = std::min(g.ratio, kNoisyGrowRatio);
    g.lower_rad =
        std::max(g.lower_rad, kNoisyGrowLowerFactor *
                                  LocalNoiseLevel(mesh, crease_angle, v));
    g.straight_rad = kLineStraightMaxDeg * kRadPerDeg;
    return g;
  };
  EdgeContrast contrast;
  if (t.adaptive_rules) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("edge_contrast", 0.5));
    RIDGELINE_ASSIGN_OR_RETURN(
        contrast,
        ClassifyEdgeContrast(mesh, measures, crease_angle, t.face_angle,
                             control.stop, noisy ? &line.convexity : nullptr,
                             noisy ? &noise.noisy_edge : nullptr));
    for (int e : contrast.smooth_turning) crease_angle[e] = 0;
  }
  const int neighbourhood = t.adaptive_rules ? kCurveNeighbourhood : 1;

  // Steps 2-12: grow curves from the seeds in decreasing strength, break
  // them at strong vertices, assert the subcurves that are not false.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("curves", 0.6));
  AngleDefectStrength defect_strength(mesh, measures.angle_defect,
                                      t.angle_defect);
  const std::vector<int> seeds =
      SortedSeeds(crease_angle, t.face_angle.upper_rad, contrast.crisp);
  result.stats.strong_edges = static_cast<int64_t>(seeds.size());
  HubIndex hubs(mesh, crease_angle);
  std::vector<uint8_t> visited(mesh.n_edges(), 0);
  std::vector<uint8_t> feature(mesh.n_edges(), 0);
  std::vector<uint8_t> known(mesh.n_vertices(), 0);
  std::vector<uint8_t> subcurve_end(mesh.n_vertices(), 0);
  std::vector<int> feature_edges;
  const std::vector<uint8_t> kNoFeatures;
  auto known_or_strong = [&](int v) {
    return known[v] != 0 || defect_strength.IsStrong(v);
  };
  // Boundary and non-manifold edges are features by definition
  // (docs/DETECTOR.md, "Definitions"): the filtration rules may not drop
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
  auto assert_subcurve = [&](const Subcurve& s) {
    ++result.stats.asserted_subcurves;
    for (int e : s.edges) assert_edge(e);
    if (!s.closed) {
      subcurve_end[s.vertices.front()] = 1;
      subcurve_end[s.vertices.back()] = 1;
    }
  };
  // Pieces dropped as short, and how many grown curves have a piece ending
  // at each vertex, for the second look below.
  std::vector<Subcurve> dropped_short;
  std::vector<uint8_t> curve_ends(mesh.n_vertices(), 0);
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
    const GrownCurve gamma =
        GrowCurve(mesh, crease_angle, grow_thresholds, seeds[i], visited,
                  known_or_strong, &hubs);
    if (gamma.edges.size() > 1) ++result.stats.curves_grown;
    result.stats.relaxed_steps += gamma.relaxed_steps;
    std::vector<Subcurve> pieces =
        BreakAtStrongVertices(mesh, gamma, t.edge_angle, neighbourhood);
    // A sharp turn vouches for a corner only with some angle defect behind
    // it (kTurnCornerDefectFactor * theta_l): a noisy organic surface
    // zig-zags through sharp turns at vertices of small defect, a box
    // corner with noise still has 70-odd degrees and a CAD saddle 60-odd.
    for (Subcurve& s : pieces) {
      const double min_defect =
          kTurnCornerDefectFactor * t.angle_defect.lower_rad;
      if (std::fabs(measures.angle_defect[s.vertices.front()]) < min_defect) {
        s.corner_front = false;
      }
      if (std::fabs(measures.angle_defect[s.vertices.back()]) < min_defect) {
        s.corner_back = false;
      }
    }
    // Each grown curve counts once at each vertex where its pieces end.
    std::vector<int> ends;
    for (const Subcurve& s : pieces) {
      if (s.closed) continue;
      ends.push_back(s.vertices.front());
      ends.push_back(s.vertices.back());
    }
    std::sort(ends.begin(), ends.end());
    ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
    for (int v : ends) {
      if (curve_ends[v] < 255) ++curve_ends[v];
    }
    result.stats.subcurves += static_cast<int64_t>(pieces.size());
    // Every piece of gamma is judged against the features known before
    // gamma, so the verdicts do not depend on the order of its pieces.
    std::vector<const Subcurve*> kept;
    for (const Subcurve& s : pieces) {
      if (IsShortFalse(s, known, defect_strength, t.short_length_edges,
                       t.adaptive_rules)) {
        ++result.stats.dropped_short;
        if (t.adaptive_rules) dropped_short.push_back(s);
      } else if (IsLongFalse(mesh, s, known, defect_strength, crease_angle,
                             t.adaptive_rules ? feature : kNoFeatures)) {
        ++result.stats.dropped_long;
      } else {
        kept.push_back(&s);
        continue;
      }
      for (int e : s.edges) {
        if (by_definition(e)) assert_edge(e);
      }
    }
    for (const Subcurve* s : kept) assert_subcurve(*s);
  }

  // Ridgeline's second look at the short pieces (adaptive_rules; not in the
  // paper). Processing in decreasing strength judges a short piece before
  // the weaker curves that will end at it are known: a shallow chamfer's
  // corner edge comes before the chamfer's sides, and the corner where they
  // meet has almost no angle defect. Once every seed is grown, an end where
  // pieces of three or more grown curves meet is a corner on the curves' own
  // evidence (pieces of one curve meet at every break, so one curve counts
  // once), and
  // ends may have become known; dropped pieces are judged again until
  // nothing changes.
  for (bool changed = t.adaptive_rules; changed;) {
    changed = false;
    if (control.stop != nullptr) {
      RIDGELINE_RETURN_IF_ERROR(control.stop->Check());
    }
    for (Subcurve& s : dropped_short) {
      if (s.edges.empty() || feature[s.edges.front()]) continue;
      // A lone edge or two with no known end is too little evidence: noise
      // makes such pieces, several to a vertex.
      if (2 * static_cast<int>(s.edges.size()) < t.short_length_edges &&
          !known[s.vertices.front()] && !known[s.vertices.back()]) {
        continue;
      }
      s.corner_front = s.corner_front || curve_ends[s.vertices.front()] >= 3;
      s.corner_back = s.corner_back || curve_ends[s.vertices.back()] >= 3;
      if (IsShortFalse(s, known, defect_strength, t.short_length_edges) ||
          IsLongFalse(mesh, s, known, defect_strength, crease_angle, feature)) {
        continue;
      }
      --result.stats.dropped_short;
      assert_subcurve(s);
      changed = true;
    }
  }

  // Steps 13-14: ranks, breaking at rank >= 3, merging at weak rank-2
  // vertices; corners by kind.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("topology", 0.9));
  const FeatureTopology topology = BuildFeatureTopology(
      mesh, feature_edges, measures.angle_defect, defect_strength,
      t.angle_defect, t.edge_angle, subcurve_end, t.adaptive_rules);
  result.stats.merges = topology.merges;

  RIDGELINE_RETURN_IF_ERROR(clock.Start("output", 0.95));
  MapToInput(intake, measures, feature_edges, topology, result);
  RIDGELINE_RETURN_IF_ERROR(clock.Start("patches", 0.97));
  DescribeFeatures(arrays, result);
  clock.Close();
  clock.Progress("done", 1.0);
  return result;
}

}  // namespace

absl::StatusOr<DetectionResult> DetectFeatures(const MeshArrays& arrays,
                                               const DetectOptions& options,
                                               const RunControl& control) {
  // Bad options cost no intake.
  RIDGELINE_RETURN_IF_ERROR(ValidateDetectOptions(options));
  RIDGELINE_ASSIGN_OR_RETURN(PreparedMesh prepared,
                             PrepareMesh(arrays, control));
  // The measures are detection's own here: no copy.
  MeshMeasures measures = std::move(prepared.measures);
  return DetectPrepared(prepared, std::move(measures), options, control);
}

absl::StatusOr<DetectionResult> DetectFeatures(const PreparedMesh& prepared,
                                               const DetectOptions& options,
                                               const RunControl& control) {
  return DetectPrepared(prepared, prepared.measures, options, control);
}

}  // namespace ridgeline
