#include "proto/match_conversion.h"

#include <algorithm>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

// Upper bounds of encoded sizes (tags, widest varints, length prefixes), as
// in wire_conversion.cc: batches are cut on these.
constexpr size_t kCornerBytes = 2 + 6 + 11 + 2;
constexpr size_t kCurveOverheadBytes = 2 + 6 + 2 + 2 * 6 + 2 + 6;
constexpr size_t kVertexBytes = 5;
constexpr size_t kUnmatchedCornerBytes = 2 + 6 + 2 + 6 + 11 + 2 + 2 + 2;
constexpr size_t kUnmatchedCurveOverheadBytes =
    2 + 6 + 2 + kCurveOverheadBytes + 2 + 2 + 6 + 9;
constexpr size_t kMatchedCornerBytes = 2 + 6 + 6 + 9;
constexpr size_t kCurvePointBytes = 2 + 6 + 6 + 6 + 9 + 9 + 2;
constexpr size_t kMatchedCurveOverheadBytes = 2 + 6 + 6 + 6 + 2 + 3 * 9 + 2;
// A part shorter than this many elements is not worth its overhead.
constexpr size_t kMinPartElements = 16;

v1::MatchSide SideToProto(int side) {
  return side == 0 ? v1::MATCH_SIDE_A : v1::MATCH_SIDE_B;
}

v1::UnmatchedReason ReasonToProto(UnmatchedReason r) {
  switch (r) {
    case UnmatchedReason::kNoCornerWithinTolerance:
      return v1::UNMATCHED_REASON_NO_CORNER_WITHIN_TOLERANCE;
    case UnmatchedReason::kNoCurveWithinTolerance:
      return v1::UNMATCHED_REASON_NO_CURVE_WITHIN_TOLERANCE;
    case UnmatchedReason::kCloserCurveInOwnMesh:
      return v1::UNMATCHED_REASON_CLOSER_CURVE_IN_OWN_MESH;
    case UnmatchedReason::kPartnerTaken:
      return v1::UNMATCHED_REASON_PARTNER_TAKEN;
    case UnmatchedReason::kCurveRemoved:
      return v1::UNMATCHED_REASON_CURVE_REMOVED;
  }
  return v1::UNMATCHED_REASON_UNSPECIFIED;
}

absl::StatusOr<UnmatchedReason> ReasonFromProto(v1::UnmatchedReason r) {
  switch (r) {
    case v1::UNMATCHED_REASON_NO_CORNER_WITHIN_TOLERANCE:
      return UnmatchedReason::kNoCornerWithinTolerance;
    case v1::UNMATCHED_REASON_NO_CURVE_WITHIN_TOLERANCE:
      return UnmatchedReason::kNoCurveWithinTolerance;
    case v1::UNMATCHED_REASON_CLOSER_CURVE_IN_OWN_MESH:
      return UnmatchedReason::kCloserCurveInOwnMesh;
    case v1::UNMATCHED_REASON_PARTNER_TAKEN:
      return UnmatchedReason::kPartnerTaken;
    case v1::UNMATCHED_REASON_CURVE_REMOVED:
      return UnmatchedReason::kCurveRemoved;
    default:
      return absl::InvalidArgumentError(
          absl::StrCat("unknown unmatched reason ", static_cast<int>(r)));
  }
}

void CornerToProto(const Corner& c, v1::FeatureVertex* p) {
  p->set_vertex(c.vertex);
  p->set_rank(c.rank);
  p->set_kind(CornerKindToProto(c.kind));
}

absl::StatusOr<Corner> CornerFromProto(const v1::FeatureVertex& p) {
  RIDGELINE_ASSIGN_OR_RETURN(CornerKind kind, CornerKindFromProto(p.kind()));
  return Corner{p.vertex(), p.rank(), kind};
}

void PointToProto(const CurvePoint& c, v1::CurvePoint* p) {
  p->set_vertex(c.vertex);
  p->set_edge_from(c.edge_from);
  p->set_edge_to(c.edge_to);
  p->set_t(c.t);
  p->set_distance(c.distance);
}

CurvePoint PointFromProto(const v1::CurvePoint& p) {
  return CurvePoint{p.vertex(), p.edge_from(), p.edge_to(), p.t(),
                    p.distance()};
}

// Cuts MatchBatch messages at a byte budget.
class Cutter {
 public:
  Cutter(size_t max_bytes, std::vector<v1::MatchResponse>* out)
      : max_bytes_(max_bytes), out_(out) {}

  v1::MatchBatch* Room(size_t bytes) {
    if (batch_ == nullptr || used_ + bytes > max_bytes_) {
      batch_ = out_->emplace_back().mutable_batch();
      used_ = 0;
    }
    used_ += bytes;
    return batch_;
  }

  // How many elements of `unit` bytes a part with `overhead` can take now
  // (starting a new batch when fewer than kMinPartElements would fit), at
  // most `remaining`.
  size_t Fit(size_t overhead, size_t unit, size_t remaining) {
    if (Space() < overhead + kMinPartElements * unit) batch_ = nullptr;
    return std::min((Space() - overhead) / unit, remaining);
  }

 private:
  size_t Space() const {
    return batch_ == nullptr ? max_bytes_
                             : max_bytes_ - std::min(max_bytes_, used_);
  }

  size_t max_bytes_;
  std::vector<v1::MatchResponse>* out_;
  v1::MatchBatch* batch_ = nullptr;
  size_t used_ = 0;
};

// Emits `curve` in parts, each made by `add` in the batch it fits.
template <typename Add>
void EmitCurve(Cutter& cutter, const FeatureCurve& curve, size_t overhead,
               Add add) {
  size_t next = 0;
  do {
    const size_t take =
        cutter.Fit(overhead, kVertexBytes, curve.vertices.size() - next);
    v1::FeatureCurve* p = add(cutter.Room(overhead + take * kVertexBytes));
    p->mutable_vertices()->Add(curve.vertices.begin() + next,
                               curve.vertices.begin() + next + take);
    next += take;
    if (next < curve.vertices.size()) {
      p->set_continued(true);
    } else {
      p->set_closed(curve.closed);
      if (curve.front_corner) p->set_front_corner(*curve.front_corner);
      if (curve.back_corner) p->set_back_corner(*curve.back_corner);
    }
  } while (next < curve.vertices.size());
}

// Appends a (possibly partial) curve message to the list's last curve if
// that one was continued, else as a new curve.
void AppendCurve(const v1::FeatureCurve& p, bool& open,
                 std::vector<FeatureCurve>& list) {
  if (!open) list.emplace_back();
  FeatureCurve& c = list.back();
  c.vertices.insert(c.vertices.end(), p.vertices().begin(), p.vertices().end());
  open = p.continued();
  if (!open) {
    c.closed = p.closed();
    if (p.has_front_corner()) c.front_corner = p.front_corner();
    if (p.has_back_corner()) c.back_corner = p.back_corner();
  }
}

}  // namespace

MatchOptions MatchOptionsFromProto(const v1::MatchParameters& p) {
  MatchOptions o;
  if (p.has_corner_tolerance_rel()) {
    o.corner_tolerance_rel = p.corner_tolerance_rel();
  }
  if (p.has_curve_tolerance_rel()) {
    o.curve_tolerance_rel = p.curve_tolerance_rel();
  }
  return o;
}

v1::MatchParameters MatchOptionsToProto(const MatchOptions& o) {
  v1::MatchParameters p;
  p.set_corner_tolerance_rel(o.corner_tolerance_rel);
  p.set_curve_tolerance_rel(o.curve_tolerance_rel);
  return p;
}

namespace {

// Each side's detected corners and curves, A then B.
void EmitSideFeatures(Cutter& cutter, const MatchResult& m) {
  const MatchSide* sides[2] = {&m.a, &m.b};
  for (int s = 0; s < 2; ++s) {
    for (const Corner& c : sides[s]->corners) {
      v1::MatchBatch* b = cutter.Room(kCornerBytes);
      CornerToProto(c, s == 0 ? b->add_corners_a() : b->add_corners_b());
    }
    for (const FeatureCurve& c : sides[s]->curves) {
      EmitCurve(cutter, c, kCurveOverheadBytes, [s](v1::MatchBatch* b) {
        return s == 0 ? b->add_curves_a() : b->add_curves_b();
      });
    }
  }
}

// The unmatched corners of A, then of B, then the unmatched curves.
void EmitUnmatched(Cutter& cutter, const MatchResult& m) {
  const MatchSide* sides[2] = {&m.a, &m.b};
  for (int s = 0; s < 2; ++s) {
    for (const UnmatchedCorner& u : sides[s]->unmatched_corners) {
      v1::UnmatchedCorner* p =
          cutter.Room(kUnmatchedCornerBytes)->add_unmatched_corners();
      p->set_side(SideToProto(s));
      p->set_vertex(u.vertex);
      p->set_rank(u.rank);
      p->set_kind(CornerKindToProto(u.kind));
      p->set_reason(ReasonToProto(u.reason));
      p->set_removed(u.removed);
    }
  }
  for (int s = 0; s < 2; ++s) {
    for (const UnmatchedCurve& u : sides[s]->unmatched_curves) {
      EmitCurve(cutter, u.curve, kUnmatchedCurveOverheadBytes,
                [&](v1::MatchBatch* b) {
                  v1::UnmatchedCurve* p = b->add_unmatched_curves();
                  p->set_side(SideToProto(s));
                  p->set_reason(ReasonToProto(u.reason));
                  p->set_removed(u.removed);
                  if (u.index) p->set_index(*u.index);
                  if (u.distance) p->set_distance(*u.distance);
                  return p->mutable_curve();
                });
    }
  }
}

// One matched curve in parts: its two point lists as one sequence, a_on_b
// then b_on_a, each part as many points as fit.
void EmitMatchedCurve(Cutter& cutter, const MatchedCurve& c) {
  const size_t total = c.a_on_b.size() + c.b_on_a.size();
  size_t next = 0;
  do {
    const size_t take =
        cutter.Fit(kMatchedCurveOverheadBytes, kCurvePointBytes, total - next);
    v1::MatchedCurve* p =
        cutter.Room(kMatchedCurveOverheadBytes + take * kCurvePointBytes)
            ->add_matched_curves();
    p->set_curve_a(c.curve_a);
    p->set_curve_b(c.curve_b);
    p->set_reversed(c.reversed);
    p->set_distance(c.distance);
    p->set_length_a(c.length_a);
    p->set_length_b(c.length_b);
    for (size_t k = next; k < next + take; ++k) {
      if (k < c.a_on_b.size()) {
        PointToProto(c.a_on_b[k], p->add_a_on_b());
      } else {
        PointToProto(c.b_on_a[k - c.a_on_b.size()], p->add_b_on_a());
      }
    }
    next += take;
    p->set_continued(next < total);
  } while (next < total);
}

// The summary closing the stream: every list's count, the stats, timings
// and the bytes received of each mesh.
void FillSummary(const MatchResult& m, absl::string_view request_id,
                 int64_t received_bytes_a, int64_t received_bytes_b,
                 v1::MatchSummary* s) {
  s->set_request_id(std::string(request_id));
  *s->mutable_parameters() = MatchOptionsToProto(m.options);
  s->set_corner_count_a(static_cast<int64_t>(m.a.corners.size()));
  s->set_curve_count_a(static_cast<int64_t>(m.a.curves.size()));
  s->set_corner_count_b(static_cast<int64_t>(m.b.corners.size()));
  s->set_curve_count_b(static_cast<int64_t>(m.b.curves.size()));
  s->set_unmatched_corner_count(static_cast<int64_t>(
      m.a.unmatched_corners.size() + m.b.unmatched_corners.size()));
  s->set_unmatched_curve_count(static_cast<int64_t>(
      m.a.unmatched_curves.size() + m.b.unmatched_curves.size()));
  s->set_matched_corner_count(static_cast<int64_t>(m.corners.size()));
  s->set_matched_curve_count(static_cast<int64_t>(m.curves.size()));
  v1::MatchStats* st = s->mutable_stats();
  st->set_corner_rounds(m.stats.corner_rounds);
  st->set_curve_rounds(m.stats.curve_rounds);
  st->set_removed_edges_a(m.a.removed_edges);
  st->set_removed_edges_b(m.b.removed_edges);
  for (const StageTiming& t : m.timings) {
    v1::StageTiming* p = s->add_timings();
    p->set_stage(t.stage);
    p->set_seconds(t.seconds);
  }
  s->set_received_bytes_a(received_bytes_a);
  s->set_received_bytes_b(received_bytes_b);
}

}  // namespace

std::vector<v1::MatchResponse> MatchReportToResponses(
    const MatchReport& report, absl::string_view request_id,
    int64_t received_bytes_a, int64_t received_bytes_b,
    size_t max_batch_bytes) {
  std::vector<v1::MatchResponse> out;
  for (v1::DetectResponse& r : ResultToResponses(
           report.detection_a, request_id, received_bytes_a, max_batch_bytes)) {
    *out.emplace_back().mutable_detection_a() = std::move(r);
  }
  for (v1::DetectResponse& r : ResultToResponses(
           report.detection_b, request_id, received_bytes_b, max_batch_bytes)) {
    *out.emplace_back().mutable_detection_b() = std::move(r);
  }
  const MatchResult& m = report.match;
  max_batch_bytes = std::max<size_t>(
      max_batch_bytes,
      2 * (kMatchedCurveOverheadBytes + kMinPartElements * kCurvePointBytes));
  Cutter cutter(max_batch_bytes, &out);
  EmitSideFeatures(cutter, m);
  EmitUnmatched(cutter, m);
  for (const MatchedCorner& c : m.corners) {
    v1::MatchedCorner* p =
        cutter.Room(kMatchedCornerBytes)->add_matched_corners();
    p->set_vertex_a(c.vertex_a);
    p->set_vertex_b(c.vertex_b);
    p->set_distance(c.distance);
  }
  for (const MatchedCurve& c : m.curves) EmitMatchedCurve(cutter, c);
  FillSummary(m, request_id, received_bytes_a, received_bytes_b,
              out.emplace_back().mutable_summary());
  return out;
}

absl::Status MatchAssembler::AddUnmatchedCorner(const v1::UnmatchedCorner& p) {
  if (p.side() != v1::MATCH_SIDE_A && p.side() != v1::MATCH_SIDE_B) {
    return absl::InvalidArgumentError("an unmatched corner has no side");
  }
  RIDGELINE_ASSIGN_OR_RETURN(CornerKind kind, CornerKindFromProto(p.kind()));
  RIDGELINE_ASSIGN_OR_RETURN(UnmatchedReason reason,
                             ReasonFromProto(p.reason()));
  MatchSide& side = p.side() == v1::MATCH_SIDE_A ? match_.a : match_.b;
  side.unmatched_corners.push_back(
      UnmatchedCorner{p.vertex(), p.rank(), kind, reason, p.removed()});
  return absl::OkStatus();
}

absl::Status MatchAssembler::AddUnmatchedCurve(const v1::UnmatchedCurve& p) {
  if (p.side() != v1::MATCH_SIDE_A && p.side() != v1::MATCH_SIDE_B) {
    return absl::InvalidArgumentError("an unmatched curve has no side");
  }
  RIDGELINE_ASSIGN_OR_RETURN(UnmatchedReason reason,
                             ReasonFromProto(p.reason()));
  MatchSide& side = p.side() == v1::MATCH_SIDE_A ? match_.a : match_.b;
  const bool continuing = unmatched_open_;
  if (!continuing) side.unmatched_curves.emplace_back();
  UnmatchedCurve& u = side.unmatched_curves.back();
  u.reason = reason;
  u.removed = p.removed();
  if (p.has_index()) u.index = p.index();
  if (p.has_distance()) u.distance = p.distance();
  std::vector<FeatureCurve> one{std::move(u.curve)};
  bool open = continuing;
  AppendCurve(p.curve(), open, one);
  u.curve = std::move(one.back());
  unmatched_open_ = open;
  return absl::OkStatus();
}

void MatchAssembler::AddMatchedCurve(const v1::MatchedCurve& p) {
  if (!matched_open_) {
    MatchedCurve c;
    c.curve_a = p.curve_a();
    c.curve_b = p.curve_b();
    c.reversed = p.reversed();
    c.distance = p.distance();
    c.length_a = p.length_a();
    c.length_b = p.length_b();
    match_.curves.push_back(std::move(c));
  }
  MatchedCurve& c = match_.curves.back();
  for (const auto& q : p.a_on_b()) c.a_on_b.push_back(PointFromProto(q));
  for (const auto& q : p.b_on_a()) c.b_on_a.push_back(PointFromProto(q));
  matched_open_ = p.continued();
}

absl::Status MatchAssembler::AddBatch(const v1::MatchBatch& b) {
  for (const auto& p : b.corners_a()) {
    RIDGELINE_ASSIGN_OR_RETURN(Corner c, CornerFromProto(p));
    match_.a.corners.push_back(c);
  }
  for (const auto& p : b.curves_a()) {
    AppendCurve(p, curve_a_open_, match_.a.curves);
  }
  for (const auto& p : b.corners_b()) {
    RIDGELINE_ASSIGN_OR_RETURN(Corner c, CornerFromProto(p));
    match_.b.corners.push_back(c);
  }
  for (const auto& p : b.curves_b()) {
    AppendCurve(p, curve_b_open_, match_.b.curves);
  }
  for (const auto& p : b.unmatched_corners()) {
    RIDGELINE_RETURN_IF_ERROR(AddUnmatchedCorner(p));
  }
  for (const auto& p : b.unmatched_curves()) {
    RIDGELINE_RETURN_IF_ERROR(AddUnmatchedCurve(p));
  }
  for (const auto& p : b.matched_corners()) {
    match_.corners.push_back(
        MatchedCorner{p.vertex_a(), p.vertex_b(), p.distance()});
  }
  for (const auto& p : b.matched_curves()) AddMatchedCurve(p);
  return absl::OkStatus();
}

absl::Status MatchAssembler::Add(const v1::MatchResponse& response) {
  if (have_summary_) {
    return absl::InvalidArgumentError("a response followed the summary");
  }
  switch (response.kind_case()) {
    case v1::MatchResponse::kProgress:
      return absl::OkStatus();
    case v1::MatchResponse::kDetectionA:
      return detection_a_.Add(response.detection_a());
    case v1::MatchResponse::kDetectionB:
      return detection_b_.Add(response.detection_b());
    case v1::MatchResponse::kBatch:
      return AddBatch(response.batch());
    case v1::MatchResponse::kSummary: {
      if (curve_a_open_ || curve_b_open_ || unmatched_open_ || matched_open_) {
        return absl::InvalidArgumentError(
            "the summary arrived while a curve was still continued");
      }
      have_summary_ = true;
      summary_ = response.summary();
      return absl::OkStatus();
    }
    default:
      return absl::InvalidArgumentError("an empty response message");
  }
}

absl::StatusOr<MatchReport> MatchAssembler::Finish() && {
  if (!have_summary_) {
    return absl::InvalidArgumentError("the response stream had no summary");
  }
  MatchReport report;
  absl::StatusOr<DetectionResult> a = std::move(detection_a_).Finish();
  if (!a.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("detection a: ", a.status().message()));
  }
  absl::StatusOr<DetectionResult> b = std::move(detection_b_).Finish();
  if (!b.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("detection b: ", b.status().message()));
  }
  report.detection_a = *std::move(a);
  report.detection_b = *std::move(b);
  const v1::MatchSummary& s = summary_;
  auto count = [](size_t n) { return static_cast<int64_t>(n); };
  if (s.corner_count_a() != count(match_.a.corners.size()) ||
      s.curve_count_a() != count(match_.a.curves.size()) ||
      s.corner_count_b() != count(match_.b.corners.size()) ||
      s.curve_count_b() != count(match_.b.curves.size()) ||
      s.unmatched_corner_count() != count(match_.a.unmatched_corners.size() +
                                          match_.b.unmatched_corners.size()) ||
      s.unmatched_curve_count() != count(match_.a.unmatched_curves.size() +
                                         match_.b.unmatched_curves.size()) ||
      s.matched_corner_count() != count(match_.corners.size()) ||
      s.matched_curve_count() != count(match_.curves.size())) {
    return absl::InvalidArgumentError(
        "the match summary's counts disagree with the batches");
  }
  match_.options = MatchOptionsFromProto(s.parameters());
  match_.stats.corner_rounds = s.stats().corner_rounds();
  match_.stats.curve_rounds = s.stats().curve_rounds();
  match_.a.removed_edges = s.stats().removed_edges_a();
  match_.b.removed_edges = s.stats().removed_edges_b();
  for (const v1::StageTiming& t : s.timings()) {
    match_.timings.push_back({t.stage(), t.seconds()});
  }
  report.match = std::move(match_);
  return report;
}

}  // namespace ridgeline
