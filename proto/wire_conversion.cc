#include "proto/wire_conversion.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"

namespace ridgeline {
namespace {

// Upper bounds of each element's encoded size (tags, varints at their
// widest, length prefixes): batches are cut on these, so they never exceed
// max_batch_bytes by more than one element.
constexpr size_t kEdgeBytes = 2 + 2 * 6 + 9;
constexpr size_t kCornerBytes = 2 + 6 + 11 + 2;
// Including the last part's length, sign and (typically two) patches.
constexpr size_t kCurveOverheadBytes =
    2 + 6 + 2 + 2 * 6 + 2 + 6 + 9 + 2 + 2 + 4 * 5;
constexpr size_t kCurveVertexBytes = 5;
constexpr size_t kGeometryBytes = 3 * 9 + 4;  // Positions or length + sign.
constexpr size_t kFacePatchBytes = 5;
constexpr size_t kPatchOverheadBytes = 2 + 11 + 9 + 2 * 6;
constexpr size_t kIndexBytes = 5;

v1::CurveSign SignToProto(CurveSign sign) {
  switch (sign) {
    case CurveSign::kConvex:
      return v1::CURVE_SIGN_CONVEX;
    case CurveSign::kConcave:
      return v1::CURVE_SIGN_CONCAVE;
    case CurveSign::kNone:
      break;
  }
  return v1::CURVE_SIGN_UNSPECIFIED;
}

CurveSign SignFromProto(v1::CurveSign sign) {
  switch (sign) {
    case v1::CURVE_SIGN_CONVEX:
      return CurveSign::kConvex;
    case v1::CURVE_SIGN_CONCAVE:
      return CurveSign::kConcave;
    default:
      return CurveSign::kNone;
  }
}

v1::CornerKind KindToProto(CornerKind kind) {
  switch (kind) {
    case CornerKind::kTip:
      return v1::CORNER_KIND_TIP;
    case CornerKind::kTerminus:
      return v1::CORNER_KIND_TERMINUS;
    case CornerKind::kTurn:
      return v1::CORNER_KIND_TURN;
    case CornerKind::kJunction:
      return v1::CORNER_KIND_JUNCTION;
    case CornerKind::kOpenEnd:
      return v1::CORNER_KIND_OPEN_END;
  }
  return v1::CORNER_KIND_UNSPECIFIED;
}

absl::StatusOr<CornerKind> KindFromProto(v1::CornerKind kind) {
  switch (kind) {
    case v1::CORNER_KIND_TIP:
      return CornerKind::kTip;
    case v1::CORNER_KIND_TERMINUS:
      return CornerKind::kTerminus;
    case v1::CORNER_KIND_TURN:
      return CornerKind::kTurn;
    case v1::CORNER_KIND_JUNCTION:
      return CornerKind::kJunction;
    case v1::CORNER_KIND_OPEN_END:
      return CornerKind::kOpenEnd;
    default:
      return absl::InvalidArgumentError(
          absl::StrCat("unknown corner kind ", static_cast<int>(kind)));
  }
}

void IntakeToProto(const IntakeReport& r, v1::IntakeReport* p) {
  p->set_input_vertices(r.input_vertices);
  p->set_input_faces(r.input_faces);
  p->set_unreferenced_vertices(r.unreferenced_vertices);
  p->set_repeated_index_faces(r.repeated_index_faces);
  p->set_first_repeated_index_face(r.first_repeated_index_face);
  p->set_zero_area_faces(r.zero_area_faces);
  p->set_first_zero_area_face(r.first_zero_area_face);
  p->set_duplicate_faces(r.duplicate_faces);
  p->set_first_duplicate_face(r.first_duplicate_face);
  p->set_flipped_faces(r.flipped_faces);
  p->set_non_orientable_components(r.non_orientable_components);
  p->set_orientation_cut_edges(r.orientation_cut_edges);
  p->set_non_manifold_edges(r.non_manifold_edges);
  p->set_non_manifold_vertices(r.non_manifold_vertices);
  p->set_split_vertex_copies(r.split_vertex_copies);
  p->set_boundary_edges(r.boundary_edges);
  p->set_components(r.components);
  p->set_mesh_vertices(r.mesh_vertices);
  p->set_mesh_faces(r.mesh_faces);
}

IntakeReport IntakeFromProto(const v1::IntakeReport& p) {
  IntakeReport r;
  r.input_vertices = p.input_vertices();
  r.input_faces = p.input_faces();
  r.unreferenced_vertices = p.unreferenced_vertices();
  r.repeated_index_faces = p.repeated_index_faces();
  r.first_repeated_index_face = p.first_repeated_index_face();
  r.zero_area_faces = p.zero_area_faces();
  r.first_zero_area_face = p.first_zero_area_face();
  r.duplicate_faces = p.duplicate_faces();
  r.first_duplicate_face = p.first_duplicate_face();
  r.flipped_faces = p.flipped_faces();
  r.non_orientable_components = p.non_orientable_components();
  r.orientation_cut_edges = p.orientation_cut_edges();
  r.non_manifold_edges = p.non_manifold_edges();
  r.non_manifold_vertices = p.non_manifold_vertices();
  r.split_vertex_copies = p.split_vertex_copies();
  r.boundary_edges = p.boundary_edges();
  r.components = p.components();
  r.mesh_vertices = p.mesh_vertices();
  r.mesh_faces = p.mesh_faces();
  return r;
}

void StatsToProto(const DetectStats& s, v1::DetectStats* p) {
  p->set_strong_edges(s.strong_edges);
  p->set_seeds(s.seeds);
  p->set_curves_grown(s.curves_grown);
  p->set_relaxed_steps(s.relaxed_steps);
  p->set_subcurves(s.subcurves);
  p->set_dropped_short(s.dropped_short);
  p->set_dropped_long(s.dropped_long);
  p->set_asserted_subcurves(s.asserted_subcurves);
  p->set_merges(s.merges);
  p->set_line_averaged_edges(s.line_averaged_edges);
}

DetectStats StatsFromProto(const v1::DetectStats& p) {
  DetectStats s;
  s.strong_edges = p.strong_edges();
  s.seeds = p.seeds();
  s.curves_grown = p.curves_grown();
  s.relaxed_steps = p.relaxed_steps();
  s.subcurves = p.subcurves();
  s.dropped_short = p.dropped_short();
  s.dropped_long = p.dropped_long();
  s.asserted_subcurves = p.asserted_subcurves();
  s.merges = p.merges();
  s.line_averaged_edges = p.line_averaged_edges();
  return s;
}

// Accumulates batches no bigger than a byte budget.
class BatchCutter {
 public:
  BatchCutter(size_t max_bytes, std::vector<v1::DetectResponse>* out)
      : max_bytes_(max_bytes), out_(out) {}

  // The batch to add `bytes` more to, starting a new one when full.
  v1::ResultBatch* Room(size_t bytes) {
    if (batch_ == nullptr || used_ + bytes > max_bytes_) {
      batch_ = out_->emplace_back().mutable_batch();
      used_ = 0;
    }
    used_ += bytes;
    return batch_;
  }

  // Bytes the next Room() call can take without starting a new batch (a
  // whole batch when none is open).
  size_t space() const {
    return batch_ == nullptr ? max_bytes_
                             : max_bytes_ - std::min(max_bytes_, used_);
  }
  void StartNew() { batch_ = nullptr; }

 private:
  size_t max_bytes_;
  std::vector<v1::DetectResponse>* out_;
  v1::ResultBatch* batch_ = nullptr;
  size_t used_ = 0;
};

// A curve's last part carries its length, sign and patches.
void SetCurveGeometry(const DetectionResult& result, size_t index,
                      v1::FeatureCurve* p) {
  if (index < result.curve_geometry.size()) {
    p->set_length(result.curve_geometry[index].length);
    p->set_sign(SignToProto(result.curve_geometry[index].sign));
  }
  if (index < result.patches.curve_patches.size()) {
    const std::vector<uint32_t>& sides = result.patches.curve_patches[index];
    p->mutable_patches()->Add(sides.begin(), sides.end());
  }
}

// Curves, each split into `continued` parts where it would overflow a
// batch.
void AddCurves(const DetectionResult& result, BatchCutter& cutter) {
  for (size_t index = 0; index < result.curves.size(); ++index) {
    const FeatureCurve& c = result.curves[index];
    size_t next = 0;
    do {
      // A part shorter than this is not worth its overhead: start a batch.
      constexpr size_t kMinPartBytes =
          kCurveOverheadBytes + 16 * kCurveVertexBytes;
      if (cutter.space() < kMinPartBytes) cutter.StartNew();
      const size_t take =
          std::min((cutter.space() - kCurveOverheadBytes) / kCurveVertexBytes,
                   c.vertices.size() - next);
      v1::FeatureCurve* p =
          cutter.Room(kCurveOverheadBytes + take * kCurveVertexBytes)
              ->add_curves();
      p->mutable_vertices()->Add(c.vertices.begin() + next,
                                 c.vertices.begin() + next + take);
      next += take;
      if (next < c.vertices.size()) {
        p->set_continued(true);
      } else {
        p->set_closed(c.closed);
        if (c.front_corner) p->set_front_corner(*c.front_corner);
        if (c.back_corner) p->set_back_corner(*c.back_corner);
        SetCurveGeometry(result, index, p);
      }
    } while (next < c.vertices.size());
  }
}

// face_patch in slices, then the patches (their lists are short: a
// patch's curves and corners).
void AddPatches(const PatchGraph& graph, BatchCutter& cutter) {
  const std::vector<int32_t>& ids = graph.face_patch;
  for (size_t at = 0; at < ids.size();) {
    if (cutter.space() < 64 * kFacePatchBytes) cutter.StartNew();
    const size_t take =
        std::min(ids.size() - at, cutter.space() / kFacePatchBytes);
    cutter.Room(take * kFacePatchBytes)
        ->mutable_face_patch()
        ->Add(ids.begin() + at, ids.begin() + at + take);
    at += take;
  }
  for (const Patch& patch : graph.patches) {
    const size_t bytes =
        kPatchOverheadBytes +
        (patch.curves.size() + patch.corners.size()) * kIndexBytes;
    v1::Patch* p = cutter.Room(bytes)->add_patches();
    p->set_faces(patch.faces);
    p->set_area(patch.area);
    p->mutable_curves()->Add(patch.curves.begin(), patch.curves.end());
    p->mutable_corners()->Add(patch.corners.begin(), patch.corners.end());
  }
}

}  // namespace

v1::CornerKind CornerKindToProto(CornerKind kind) { return KindToProto(kind); }

absl::StatusOr<CornerKind> CornerKindFromProto(v1::CornerKind kind) {
  return KindFromProto(kind);
}

absl::StatusOr<DetectOptions> OptionsFromProto(const v1::DetectParameters& p) {
  DetectOptions o;
  if (p.has_face_angle_upper_deg())
    o.face_angle_upper_deg = p.face_angle_upper_deg();
  if (p.has_face_angle_lower_deg())
    o.face_angle_lower_deg = p.face_angle_lower_deg();
  if (p.has_face_angle_ratio()) o.face_angle_ratio = p.face_angle_ratio();
  if (p.has_angle_defect_upper_deg())
    o.angle_defect_upper_deg = p.angle_defect_upper_deg();
  if (p.has_angle_defect_lower_deg())
    o.angle_defect_lower_deg = p.angle_defect_lower_deg();
  if (p.has_angle_defect_ratio()) o.angle_defect_ratio = p.angle_defect_ratio();
  if (p.has_edge_angle_upper_deg())
    o.edge_angle_upper_deg = p.edge_angle_upper_deg();
  if (p.has_edge_angle_lower_deg())
    o.edge_angle_lower_deg = p.edge_angle_lower_deg();
  if (p.has_edge_angle_ratio()) o.edge_angle_ratio = p.edge_angle_ratio();
  if (p.has_short_length_edges()) o.short_length_edges = p.short_length_edges();
  if (p.has_adaptive_rules()) o.adaptive_rules = p.adaptive_rules();
  for (const std::string& name : p.rules_off()) {
    if (absl::Status s = SetRule(name, false, o.rules); !s.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("rules_off: ", s.message()));
    }
  }
  return o;
}

v1::DetectParameters OptionsToProto(const DetectOptions& o) {
  v1::DetectParameters p;
  p.set_face_angle_upper_deg(o.face_angle_upper_deg);
  p.set_face_angle_lower_deg(o.face_angle_lower_deg);
  p.set_face_angle_ratio(o.face_angle_ratio);
  p.set_angle_defect_upper_deg(o.angle_defect_upper_deg);
  p.set_angle_defect_lower_deg(o.angle_defect_lower_deg);
  p.set_angle_defect_ratio(o.angle_defect_ratio);
  p.set_edge_angle_upper_deg(o.edge_angle_upper_deg);
  p.set_edge_angle_lower_deg(o.edge_angle_lower_deg);
  p.set_edge_angle_ratio(o.edge_angle_ratio);
  p.set_short_length_edges(o.short_length_edges);
  p.set_adaptive_rules(o.adaptive_rules);
  for (const DetectOptions::NamedRule& r : DetectOptions::RuleFields()) {
    if (!(o.rules.*r.field)) p.add_rules_off(r.name);
  }
  return p;
}

std::vector<v1::DetectResponse> ResultToResponses(const DetectionResult& result,
                                                  absl::string_view request_id,
                                                  int64_t received_bytes,
                                                  size_t max_batch_bytes) {
  std::vector<v1::DetectResponse> out;
  // A budget below one curve part's overhead could never make progress.
  max_batch_bytes = std::max<size_t>(max_batch_bytes, 4 * kCurveOverheadBytes);
  BatchCutter cutter(max_batch_bytes, &out);
  for (size_t i = 0; i < result.edges.size(); ++i) {
    const FeatureEdge& e = result.edges[i];
    v1::FeatureEdge* p = cutter.Room(kEdgeBytes + 6)->add_feature_edges();
    p->set_v0(e.v0);
    p->set_v1(e.v1);
    p->set_face_angle_deg(e.face_angle_deg);
    p->set_curve(i < result.feature_edge_curves.size()
                     ? result.feature_edge_curves[i]
                     : -1);
  }
  for (size_t i = 0; i < result.corners.size(); ++i) {
    const Corner& c = result.corners[i];
    v1::FeatureVertex* p =
        cutter.Room(kCornerBytes + kGeometryBytes)->add_feature_vertices();
    p->set_vertex(c.vertex);
    p->set_rank(c.rank);
    p->set_kind(KindToProto(c.kind));
    if (i < result.corner_positions.size()) {
      p->set_x(result.corner_positions[i][0]);
      p->set_y(result.corner_positions[i][1]);
      p->set_z(result.corner_positions[i][2]);
    }
  }
  AddCurves(result, cutter);
  AddPatches(result.patches, cutter);

  v1::DetectSummary* s = out.emplace_back().mutable_summary();
  s->set_request_id(std::string(request_id));
  s->set_vertices(result.vertices);
  s->set_faces(result.faces);
  *s->mutable_parameters() = OptionsToProto(result.options);
  s->set_feature_edge_count(static_cast<int64_t>(result.edges.size()));
  s->set_feature_vertex_count(static_cast<int64_t>(result.corners.size()));
  s->set_curve_count(static_cast<int64_t>(result.curves.size()));
  IntakeToProto(result.intake, s->mutable_intake());
  StatsToProto(result.stats, s->mutable_stats());
  for (const StageTiming& t : result.timings) {
    v1::StageTiming* p = s->add_timings();
    p->set_stage(t.stage);
    p->set_seconds(t.seconds);
  }
  s->set_received_bytes(received_bytes);
  s->set_patch_count(static_cast<int64_t>(result.patches.patches.size()));
  s->set_face_patch_count(
      static_cast<int64_t>(result.patches.face_patch.size()));
  return out;
}

void ResultAssembler::AddCurvePart(const v1::FeatureCurve& c) {
  if (!curve_open_) result_.curves.emplace_back();
  FeatureCurve& curve = result_.curves.back();
  curve.vertices.insert(curve.vertices.end(), c.vertices().begin(),
                        c.vertices().end());
  curve_open_ = c.continued();
  if (!curve_open_) {
    curve.closed = c.closed();
    if (c.has_front_corner()) curve.front_corner = c.front_corner();
    if (c.has_back_corner()) curve.back_corner = c.back_corner();
    result_.curve_geometry.push_back({c.length(), SignFromProto(c.sign())});
    result_.patches.curve_patches.emplace_back(c.patches().begin(),
                                               c.patches().end());
  }
}

absl::Status ResultAssembler::AddBatch(const v1::ResultBatch& b) {
  if (curve_open_ &&
      (b.feature_edges_size() > 0 || b.feature_vertices_size() > 0)) {
    return absl::InvalidArgumentError(
        "a continued curve was interrupted by other results");
  }
  for (const v1::FeatureEdge& e : b.feature_edges()) {
    result_.edges.push_back({e.v0(), e.v1(), e.face_angle_deg()});
    result_.feature_edge_curves.push_back(e.curve());
  }
  for (const v1::FeatureVertex& c : b.feature_vertices()) {
    absl::StatusOr<CornerKind> kind = KindFromProto(c.kind());
    if (!kind.ok()) return kind.status();
    result_.corners.push_back({c.vertex(), c.rank(), *kind});
    result_.corner_positions.push_back({c.x(), c.y(), c.z()});
  }
  for (const v1::FeatureCurve& c : b.curves()) AddCurvePart(c);
  if (curve_open_ && (b.face_patch_size() > 0 || b.patches_size() > 0)) {
    return absl::InvalidArgumentError(
        "a continued curve was interrupted by patches");
  }
  AddPatchBatch(b);
  return absl::OkStatus();
}

absl::Status ResultAssembler::AddSummary(const v1::DetectSummary& s) {
  if (curve_open_) {
    return absl::InvalidArgumentError(
        "the summary arrived while a curve was still continued");
  }
  have_summary_ = true;
  request_id_ = s.request_id();
  result_.vertices = s.vertices();
  result_.faces = s.faces();
  absl::StatusOr<DetectOptions> options = OptionsFromProto(s.parameters());
  if (!options.ok()) return options.status();
  result_.options = *std::move(options);
  result_.intake = IntakeFromProto(s.intake());
  result_.stats = StatsFromProto(s.stats());
  for (const v1::StageTiming& t : s.timings()) {
    result_.timings.push_back({t.stage(), t.seconds()});
  }
  expected_edges_ = s.feature_edge_count();
  expected_corners_ = s.feature_vertex_count();
  expected_curves_ = s.curve_count();
  expected_patches_ = s.patch_count();
  expected_face_patches_ = s.face_patch_count();
  return absl::OkStatus();
}

absl::Status ResultAssembler::Add(const v1::DetectResponse& response) {
  if (have_summary_) {
    return absl::InvalidArgumentError("a response followed the summary");
  }
  switch (response.kind_case()) {
    case v1::DetectResponse::kProgress:
      return absl::OkStatus();
    case v1::DetectResponse::kBatch:
      return AddBatch(response.batch());
    case v1::DetectResponse::kSummary:
      return AddSummary(response.summary());
    default:
      return absl::InvalidArgumentError("an empty response message");
  }
}

absl::StatusOr<DetectionResult> ResultAssembler::Finish() && {
  if (!have_summary_) {
    return absl::InvalidArgumentError("the response stream had no summary");
  }
  if (expected_edges_ != static_cast<int64_t>(result_.edges.size()) ||
      expected_corners_ != static_cast<int64_t>(result_.corners.size()) ||
      expected_curves_ != static_cast<int64_t>(result_.curves.size())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the summary counts ", expected_edges_, " edges, ", expected_corners_,
        " corners and ", expected_curves_, " curves but the batches held ",
        result_.edges.size(), ", ", result_.corners.size(), " and ",
        result_.curves.size()));
  }
  const int64_t patches = static_cast<int64_t>(result_.patches.patches.size());
  if (expected_patches_ != patches ||
      expected_face_patches_ !=
          static_cast<int64_t>(result_.patches.face_patch.size())) {
    return absl::InvalidArgumentError(absl::StrCat(
        "the summary counts ", expected_patches_, " patches and ",
        expected_face_patches_, " face patch ids but the batches held ",
        patches, " and ", result_.patches.face_patch.size()));
  }
  for (int32_t p : result_.patches.face_patch) {
    if (p < -1 || p >= patches) {
      return absl::InvalidArgumentError(
          absl::StrCat("a face's patch id ", p, " is out of range"));
    }
  }
  return std::move(result_);
}

void ResultAssembler::AddPatchBatch(const v1::ResultBatch& b) {
  PatchGraph& graph = result_.patches;
  graph.face_patch.insert(graph.face_patch.end(), b.face_patch().begin(),
                          b.face_patch().end());
  for (const v1::Patch& p : b.patches()) {
    Patch& patch = graph.patches.emplace_back();
    patch.faces = p.faces();
    patch.area = p.area();
    patch.curves.assign(p.curves().begin(), p.curves().end());
    patch.corners.assign(p.corners().begin(), p.corners().end());
  }
}

}  // namespace ridgeline
