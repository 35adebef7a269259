#include "core/detect.h"

#include <algorithm>
#include <iterator>
#include <optional>
#include <thread>
#include <tuple>
#include <utility>

#include "core/angles.h"
#include "core/asserted_features.h"
#include "core/chord_flats.h"
#include "core/circle_bands.h"
#include "core/contrast_rules_of.h"
#include "core/corner_bridges.h"
#include "core/corner_connectors.h"
#include "core/crease_gaps.h"
#include "core/curve_detection.h"
#include "core/curve_growing.h"
#include "core/edge_contrast.h"
#include "core/falseness.h"
#include "core/feature_geometry.h"
#include "core/feature_topology.h"
#include "core/hub_index.h"
#include "core/inscribed_cylinder.h"
#include "core/line_smoothing.h"
#include "core/local_noise.h"
#include "core/measures.h"
#include "core/mesh_intake.h"
#include "core/noisy_growing.h"
#include "core/patch_segmentation.h"
#include "core/prepared_mesh.h"
#include "core/profile_circles.h"
#include "core/revolved_folds.h"
#include "core/ring_folds.h"
#include "core/run_in_halves.h"
#include "core/second_look.h"
#include "core/smooth_turning.h"
#include "core/stage_clock.h"
#include "core/status_macros.h"
#include "core/strip_lines.h"
#include "core/topology_to_input.h"
#include "core/uniform_circles.h"
#include "core/url_thresholds.h"
#include "core/vertex_strength.h"

namespace ridgeline {
namespace {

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
    result.edges.push_back(FeatureEdge{a, b, RadToDeg(measures.face_angle[e])});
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

// What Ridgeline's rules make of each edge before any curve grows
// (docs/DETECTOR.md, "Departures from the paper"). Empty members are rules
// that did not run.
struct EdgeJudgement {
  LocalNoise noise;
  LineAverage line;
  EdgeContrast contrast;
  // Edges flattened as inscribed in a cylinder (core/inscribed_cylinder.h).
  std::vector<int> inscribed;
  // Uniform circles (core/uniform_circles.h), as halfedge loops.
  std::vector<std::vector<int>> circles;
  // Profile arcs (core/profile_circles.h), each as its halfedges in walk
  // order: open, so a curve along one stops at its ends.
  std::vector<std::vector<int>> arcs;
  // Chord flats' lines (core/chord_flats.h), ascending.
  std::vector<int> chord_flats;
  // Edges raised to their ring fold (core/ring_folds.h) as flags by edge
  // index; empty: none.
  std::vector<uint8_t> ring_folded;

  bool noisy() const { return noise.noisy_edges > 0; }
  // The angle every later stage judges an edge by: its line average where
  // that ran, else the face angle (`measures`'s, which the smooth-turning
  // rule may have flattened in place).
  std::vector<double>& CreaseAngle(MeshMeasures& measures) {
    return line.crease_angle.empty() ? measures.face_angle : line.crease_angle;
  }
};

// The chords of profile circles and arcs leave the smooth-turning edges:
// their profile says they are creases.
void KeepUnflattened(const TriMesh& mesh,
                     const std::vector<std::vector<int>>& loops,
                     EdgeJudgement& j) {
  if (loops.empty()) return;
  const std::vector<int> chords = CircleEdges(mesh, loops);
  std::vector<int>& smooth = j.contrast.smooth_turning;
  std::vector<int> kept;
  std::set_difference(smooth.begin(), smooth.end(), chords.begin(),
                      chords.end(), std::back_inserter(kept));
  smooth.swap(kept);
}

// Uniform circles (core/uniform_circles.h) join the crisp seeds: never on
// smooth-turning edges, on noisy ones for at most kCircleNoisyShare of a
// circle, by the true face angles (before the smooth-turning rule flattens
// any). Then profile circles (core/profile_circles.h) on any chords: their
// profile says they are creases, and their chords are not flattened; then
// profile arcs, likewise, on chords of neither.
void AddUniformCircles(const TriMesh& mesh, const MeshMeasures& measures,
                       double max_rad, const DetectOptions::Rules& rules,
                       EdgeJudgement& j) {
  const bool uniform = rules.crisp_seeds && rules.uniform_circles;
  const bool profile = rules.crisp_seeds && rules.profile_circles;
  // The edges any of the walks may start from, found in one pass: among the
  // edges local noise found not flat where it listed them, as no stage
  // since has changed a face angle (flattening comes after the walks).
  static_assert(kNoiseFlatDeg <= std::min(kCircleMinDeg, kProfileStartDeg));
  const std::vector<int> starts =
      WalkStarts(measures.face_angle,
                 std::min(kCircleMinDeg, kProfileStartDeg) * kRadPerDeg,
                 max_rad, j.noise.not_flat_known ? &j.noise.not_flat : nullptr);
  if (uniform) {
    std::vector<uint8_t> skip(mesh.n_edges(), 0);
    if (j.noisy()) {
      for (size_t e = 0; e < skip.size(); ++e) {
        if (j.noise.noisy_edge[e]) skip[e] = kCircleNoisy;
      }
    }
    for (int e : j.contrast.smooth_turning) skip[e] = kCircleNoCrease;
    j.circles = UniformCircles(mesh, measures, measures.face_angle, skip,
                               max_rad, rules.next_facet_rings, &starts);
  }
  if (profile) {
    const std::vector<std::vector<int>> more =
        ProfileCircles(mesh, measures, measures.face_angle,
                       j.circles.empty() ? std::vector<uint8_t>{}
                                         : CircleChords(mesh, j.circles),
                       max_rad, rules.steep_profile_circles, &starts);
    KeepUnflattened(mesh, more, j);
    j.circles.insert(j.circles.end(), more.begin(), more.end());
  }
  if (profile && rules.profile_arcs) {
    j.arcs = ProfileArcs(mesh, measures, measures.face_angle,
                         j.circles.empty() ? std::vector<uint8_t>{}
                                           : CircleChords(mesh, j.circles),
                         max_rad, rules.steep_profile_circles, &starts);
    KeepUnflattened(mesh, j.arcs, j);
  }
  if (j.circles.empty() && j.arcs.empty()) return;
  std::vector<std::vector<int>> all = j.circles;
  all.insert(all.end(), j.arcs.begin(), j.arcs.end());
  const std::vector<int> circles = CircleEdges(mesh, all);
  std::vector<int>& crisp = j.contrast.crisp;
  std::vector<int> merged;
  merged.reserve(crisp.size() + circles.size());
  std::set_union(crisp.begin(), crisp.end(), circles.begin(), circles.end(),
                 std::back_inserter(merged));
  crisp.swap(merged);
}

// Circle bands (core/circle_bands.h): the facet lines between two coaxial
// circles found leave the crisp seeds and are flattened, as inscribed
// edges are, so that no later stage reads them as strong.
void DropCircleBands(const TriMesh& mesh, std::vector<double>& crease,
                     EdgeJudgement& j) {
  const std::vector<int> band = CircleBandEdges(mesh, j.circles);
  if (band.empty()) return;
  std::vector<int>& crisp = j.contrast.crisp;
  std::vector<int> kept;
  std::set_difference(crisp.begin(), crisp.end(), band.begin(), band.end(),
                      std::back_inserter(kept));
  crisp.swap(kept);
  for (int e : band) crease[e] = 0;
}

// Edge contrast's last rules: uniform circles join the crisp seeds, then
// smooth-turning edges are flattened and edges inscribed in a cylinder
// found and flattened. An edge is inscribed by its faces alone, and the
// scan for them takes only edges at or above theta_u, which no flattened
// edge is: so the inscribed edges are those found before the flattening
// less the flattened ones. On a large mesh they are found on a second core
// while the circles walk, both reading the angles unflattened.
absl::Status CirclesAndCylinders(const TriMesh& mesh,
                                 const MeshMeasures& measures,
                                 std::vector<double>& crease,
                                 const DetectorThresholds& t,
                                 const RunControl& control, EdgeJudgement& j) {
  const DetectOptions::Rules& rules = t.rules;
  const double upper = t.face_angle.upper_rad;
  const bool circles =
      rules.crisp_seeds && (rules.uniform_circles || rules.profile_circles);
  if (!rules.smooth_turning) {
    if (circles) {
      AddUniformCircles(mesh, measures, upper, rules, j);
      if (rules.circle_bands) DropCircleBands(mesh, crease, j);
    }
    return absl::OkStatus();
  }
  // Inscribed edges are of theta_u or more: among those edge contrast
  // judged when theta_l is no higher (flattening only lowers angles).
  const std::vector<int>* judged =
      t.face_angle.lower_rad <= upper ? &j.contrast.judged : nullptr;
  absl::StatusOr<std::vector<int>> inscribed;
  if (circles && upper > 0 && mesh.n_edges() >= kParallelMin) {
    std::thread helper([&] {
      inscribed = InscribedCylinderEdges(mesh, measures, crease, upper,
                                         control.stop, judged);
    });
    AddUniformCircles(mesh, measures, upper, rules, j);
    helper.join();
    RIDGELINE_RETURN_IF_ERROR(inscribed.status());
    FlattenSmoothTurning(j.contrast, crease);
    const std::vector<int>& flat = j.contrast.smooth_turning;
    std::set_difference(inscribed->begin(), inscribed->end(), flat.begin(),
                        flat.end(), std::back_inserter(j.inscribed));
  } else {
    if (circles) AddUniformCircles(mesh, measures, upper, rules, j);
    FlattenSmoothTurning(j.contrast, crease);
    RIDGELINE_ASSIGN_OR_RETURN(
        j.inscribed, InscribedCylinderEdges(mesh, measures, crease, upper,
                                            control.stop, judged));
  }
  for (int e : j.inscribed) crease[e] = 0;
  if (circles && rules.circle_bands) DropCircleBands(mesh, crease, j);
  return absl::OkStatus();
}

// Revolved folds (core/revolved_folds.h) leave the crisp seeds: on clean
// ground only (a noisy band's points lie on no surface).
void DropRevolvedFolds(const TriMesh& mesh, const MeshMeasures& measures,
                       const std::vector<double>& crease, double max_rad,
                       bool wide_bands, EdgeJudgement& j) {
  std::vector<int>& crisp = j.contrast.crisp;
  std::vector<int> clean;
  if (j.noisy()) {
    std::copy_if(crisp.begin(), crisp.end(), std::back_inserter(clean),
                 [&](int e) { return !j.noise.noisy_edge[e]; });
  }
  const std::vector<int> folds = RevolvedFoldEdges(
      mesh, measures, crease, max_rad, j.noisy() ? clean : crisp, wide_bands);
  if (folds.empty()) return;
  std::vector<int> kept;
  std::set_difference(crisp.begin(), crisp.end(), folds.begin(), folds.end(),
                      std::back_inserter(kept));
  crisp.swap(kept);
}

// Chord flats' lines (core/chord_flats.h) join the crisp seeds and are no
// facet lines; they are no rungs either (DetectAllCurves). They are asked
// only among the edges edge contrast judged when theta_l is at most
// kCrispMinDeg, which then holds every edge they take.
void AddChordFlats(const TriMesh& mesh, const MeshMeasures& measures,
                   const std::vector<double>& crease, const UrlThresholds& face,
                   bool holed, EdgeJudgement& j) {
  const std::vector<int> lines = ChordFlatEdges(
      mesh, measures, crease, face.upper_rad,
      j.noisy() ? &j.noise.noisy_edge : nullptr, j.contrast.crisp, holed,
      face.lower_rad <= kCrispMinDeg * kRadPerDeg ? &j.contrast.judged
                                                  : nullptr);
  if (lines.empty()) return;
  j.chord_flats = lines;
  std::vector<int> crisp, smooth;
  std::set_union(j.contrast.crisp.begin(), j.contrast.crisp.end(),
                 lines.begin(), lines.end(), std::back_inserter(crisp));
  j.contrast.crisp.swap(crisp);
  std::set_difference(j.contrast.smooth_turning.begin(),
                      j.contrast.smooth_turning.end(), lines.begin(),
                      lines.end(), std::back_inserter(smooth));
  j.contrast.smooth_turning.swap(smooth);
}

// Edges whose pieces are no rungs, as flags by edge index (empty: none):
// edges between two broad flats, sheet bends, and a chord flat's lines,
// which meet a flat's end face at the corner where its outline turns by as
// little as the line folds.
std::vector<uint8_t> BetweenPlanes(const TriMesh& mesh,
                                   const EdgeJudgement& j) {
  std::vector<uint8_t> flags;
  if (j.contrast.between_flats.empty() && j.contrast.sheet_bends.empty() &&
      j.chord_flats.empty()) {
    return flags;
  }
  flags.assign(mesh.n_edges(), 0);
  for (int e : j.contrast.between_flats) flags[e] = 1;
  for (int e : j.contrast.sheet_bends) flags[e] = 1;
  for (int e : j.chord_flats) flags[e] = 1;
  return flags;
}

// Ridgeline's stages before the paper's curves, each as its rule says
// (DetectorThresholds::rules): local noise, line averaging on noisy edges,
// edge contrast (smooth-turning facet lines flattened, crisp creases found
// for seeding).
absl::StatusOr<EdgeJudgement> JudgeEdges(
    const TriMesh& mesh, MeshMeasures& measures, const DetectorThresholds& t,
    const RunControl& control, StageClock& clock, DetectStats& stats) {
  const DetectOptions::Rules& rules = t.rules;
  EdgeJudgement j;
  if (rules.local_noise) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("local_noise", 0.35));
    RIDGELINE_ASSIGN_OR_RETURN(
        j.noise,
        FindLocalNoise(mesh, measures, control.stop, rules.fitted_noise,
                       rules.regular_stars,
                       rules.crease_sides ? t.face_angle.upper_rad : 0));
  }
  if (rules.line_averaging && j.noisy()) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("line_average", 0.4));
    RIDGELINE_ASSIGN_OR_RETURN(
        j.line,
        AverageAlongLines(mesh, measures, t.face_angle.upper_rad, control.stop,
                          j.noise.noisy_edge, rules.round_lines,
                          rules.sharp_line_gaps, rules.corner_lines));
    stats.line_averaged_edges = j.line.averaged_edges;
    if (rules.ring_folds) {
      j.ring_folded = RaiseByRingFolds(mesh, measures, t.face_angle.upper_rad,
                                       j.noise.noisy_edge, j.line.convexity,
                                       j.line.crease_angle);
    }
  }
  if (rules.smooth_turning || rules.crisp_seeds) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("edge_contrast", 0.5));
    std::vector<double>& crease = j.CreaseAngle(measures);
    // The edges local noise found not flat hold every edge judged while the
    // crease angles are its face angles (no line averaging).
    const bool not_flat = j.noise.not_flat_known &&
                          j.line.crease_angle.empty() &&
                          t.face_angle.lower_rad >= DegToRad(kNoiseFlatDeg);
    RIDGELINE_ASSIGN_OR_RETURN(
        j.contrast,
        ClassifyEdgeContrast(
            mesh, measures, crease, t.face_angle, control.stop,
            j.line.convexity.empty() ? nullptr : &j.line.convexity,
            rules.noisy_crisp_floor && j.noisy() ? &j.noise.noisy_edge
                                                 : nullptr,
            ContrastRulesOf(rules), not_flat ? &j.noise.not_flat : nullptr));
    if (rules.crisp_seeds && rules.revolved_folds) {
      DropRevolvedFolds(mesh, measures, crease, t.face_angle.upper_rad,
                        rules.wide_fold_bands, j);
    }
    if (rules.crisp_seeds && rules.chord_flats) {
      AddChordFlats(mesh, measures, crease, t.face_angle, rules.holed_flats, j);
    }
    RIDGELINE_RETURN_IF_ERROR(
        CirclesAndCylinders(mesh, measures, crease, t, control, j));
    if (rules.crisp_seeds && rules.strip_lines && j.noisy() &&
        !j.line.crease_angle.empty()) {
      AddStripLines(mesh,
                    FindStripLines(mesh, measures, crease, j.line.convexity,
                                   j.noise.noisy_edge, t.face_angle.upper_rad),
                    crease, j.ring_folded, j.contrast.crisp, j.arcs);
    }
  }
  return j;
}

// The paper's Figure 7, lines 1-12 (core/curve_detection.h), then
// Ridgeline's second look at the short pieces: the asserted features.
absl::Status DetectAllCurves(const IntakeMesh& intake,
                             const MeshMeasures& measures,
                             const std::vector<double>& crease,
                             EdgeJudgement& j, const DetectorThresholds& t,
                             const RunControl& control, StageClock& clock,
                             AngleDefectStrength& defect_strength,
                             AssertedFeatures& features, DetectStats& stats) {
  const TriMesh& mesh = intake.mesh;
  const DetectOptions::Rules& rules = t.rules;
  RIDGELINE_RETURN_IF_ERROR(clock.Start("curves", 0.6));
  const std::vector<int> seeds =
      SortedSeeds(mesh, crease, t.face_angle.upper_rad,
                  rules.crisp_seeds ? j.contrast.crisp : std::vector<int>{});
  stats.strong_edges = static_cast<int64_t>(seeds.size());
  const GrowingThresholds growing(
      mesh, crease, t.face_angle,
      rules.noisy_growing && j.noisy() ? &j.noise.noisy_vertex : nullptr);
  std::optional<HubIndex> hubs;
  if (t.hub_index) hubs.emplace(mesh, crease);
  std::vector<uint8_t> crisp;
  if (rules.crisp_curves && rules.parallel_curves) {
    crisp.assign(mesh.n_edges(), 0);
    for (int e : j.contrast.crisp) crisp[e] = 1;
  }
  const std::vector<uint8_t> between_planes = BetweenPlanes(mesh, j);
  // A curve along a uniform circle goes round it (core/uniform_circles.h).
  const CircleSteps circle_steps(mesh, j.circles, j.arcs);
  std::vector<std::vector<int>> all = j.circles;
  all.insert(all.end(), j.arcs.begin(), j.arcs.end());
  const std::vector<uint8_t> circle =
      all.empty() ? std::vector<uint8_t>{} : CircleChords(mesh, all);
  std::optional<CurveContinuation> continuation;
  if (rules.curve_continuation) {
    continuation.emplace(mesh, crease, growing,
                         j.noisy() ? &j.noise.noisy_vertex : nullptr,
                         circle_steps.empty() ? nullptr : &circle_steps);
  }
  MedianEdgeLengthOnce median_edge(mesh);
  const bool fit = rules.fitted_creases || rules.smooth_folds;
  const CurveInputs in{mesh,
                       crease,
                       measures.face_angle,
                       measures.angle_defect,
                       crisp,
                       t,
                       growing,
                       defect_strength,
                       hubs ? &*hubs : nullptr,
                       continuation ? &*continuation : nullptr,
                       rules.short_by_length ? &median_edge : nullptr,
                       between_planes.empty() ? nullptr : &between_planes,
                       fit ? &measures : nullptr,
                       circle.empty() ? nullptr : &circle,
                       rules.sector_corners || rules.turned_sectors
                           ? &measures.face_normal
                           : nullptr,
                       j.ring_folded.empty() ? nullptr : &j.ring_folded};
  SecondLook second_look(static_cast<int>(mesh.n_vertices()));
  SecondLook* look = rules.second_look ? &second_look : nullptr;
  if (rules.short_by_length && rules.piece_spans) {
    second_look.CountSpansBy(measures.face_angle);
  }
  if (rules.lone_creases && rules.lone_heads) {
    second_look.KeepLoneHeadsBy(growing);
  }
  if (rules.turned_ends) second_look.CornersAtTurnedEnds(rules);
  RIDGELINE_RETURN_IF_ERROR(
      DetectCurves(in, seeds, clock, features, look, stats));
  if (look != nullptr) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("second_look", 0.9));
    RIDGELINE_ASSIGN_OR_RETURN(
        const int64_t again,
        second_look.Run(mesh, crease, t.short_length_edges,
                        rules.parallel_curves, rules.rungs, crisp,
                        defect_strength, features, control.stop, &growing));
    stats.dropped_short -= again;
  }
  stats.asserted_subcurves = features.asserted_subcurves();
  return absl::OkStatus();
}

DetectionResult EmptyResult(const MeshArrays& arrays,
                            const DetectOptions& options) {
  DetectionResult result;
  result.vertices = static_cast<int64_t>(arrays.positions.size());
  result.faces = static_cast<int64_t>(arrays.triangles.size());
  result.options = options;
  return result;
}

// The paper's Figure 7 as stages (docs/DETECTOR.md, "The algorithm", maps
// each to its file and option), after the preparation (intake and the one
// O(n) pass, measures). `measures` are detection's own copy of
// prepared.measures: the edge judgement overwrites crease angles in place.
absl::StatusOr<DetectionResult> DetectPrepared(const PreparedMesh& prepared,
                                               MeshMeasures measures,
                                               const DetectOptions& options,
                                               const RunControl& control) {
  RIDGELINE_RETURN_IF_ERROR(ValidateDetectOptions(options));
  const DetectorThresholds t = ToDetectorThresholds(options);
  const MeshArrays& arrays = *prepared.arrays;
  DetectionResult result = EmptyResult(arrays, options);
  result.timings = prepared.timings;
  StageClock clock(control, result.timings);
  const IntakeMesh& intake = *prepared.intake;
  result.intake = intake.report;
  const TriMesh& mesh = intake.mesh;
  // On a second core while the features are decided (measures' normals are
  // never written by detection).
  EarlyPatchFaces early_patches(intake, arrays, measures);

  // Ridgeline's rules judge the edges before any curve grows.
  RIDGELINE_ASSIGN_OR_RETURN(
      EdgeJudgement judged,
      JudgeEdges(mesh, measures, t, control, clock, result.stats));
  const std::vector<double>& crease = judged.CreaseAngle(measures);

  // Lines 1-12: grow, break, filter and assert curves, seed by seed.
  AngleDefectStrength defect_strength(
      mesh, measures.angle_defect, t.angle_defect,
      t.rules.strength_past_lines ? &measures.face_angle : nullptr);
  AssertedFeatures features(mesh, intake.non_manifold_edge);
  RIDGELINE_RETURN_IF_ERROR(DetectAllCurves(intake, measures, crease, judged, t,
                                            control, clock, defect_strength,
                                            features, result.stats));

  if (t.rules.crease_gaps) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("crease_gaps", 0.91));
    for (int e : CreaseGapEdges(mesh, measures.face_normal, features.edges(),
                                defect_strength)) {
      features.AssertEdge(e);
    }
  }
  if (t.rules.corner_bridges) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("corner_bridges", 0.913));
    for (int e : CornerBridgeEdges(
             mesh, crease, features.feature(),
             judged.noisy() ? &judged.noise.noisy_vertex : nullptr)) {
      features.AssertEdge(e);
    }
  }
  if (t.rules.corner_connectors) {
    RIDGELINE_RETURN_IF_ERROR(clock.Start("corner_connectors", 0.916));
    for (int e : CornerConnectorEdges(
             mesh, crease, measures.face_normal, measures.angle_defect,
             t.face_angle, features.edges(),
             judged.noisy() ? &judged.noise.noisy_vertex : nullptr,
             t.rules.junction_connectors, t.rules.paired_connectors,
             t.rules.far_connectors, t.rules.open_connectors,
             t.rules.planar_connector_ends, t.rules.round_rivals))
      features.AssertEdge(e);
  }

  // Lines 13-14: ranks, breaking at rank >= 3, merging at weak rank-2
  // vertices; corners by kind.
  // Points on an inscribed cylinder are no turns (cylinder_rims).
  RIDGELINE_RETURN_IF_ERROR(clock.Start("topology", 0.92));
  const std::vector<uint8_t> no_turn =
      t.rules.cylinder_rims ? InscribedCylinderPoints(mesh, judged.inscribed)
                            : std::vector<uint8_t>{};
  const FeatureTopology topology = BuildFeatureTopology(
      mesh, features.edges(), measures.angle_defect, defect_strength,
      t.angle_defect, t.edge_angle, features.subcurve_end(),
      t.rules.topology_rules, no_turn);
  result.stats.merges = topology.merges;

  RIDGELINE_RETURN_IF_ERROR(clock.Start("output", 0.95));
  MapToInput(intake, measures, features.edges(), topology, result);
  RIDGELINE_RETURN_IF_ERROR(clock.Start("patches", 0.97));
  DescribeFeatures(intake, arrays, result, &early_patches);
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
