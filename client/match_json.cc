#include "client/match_json.h"

#include "absl/strings/str_format.h"
#include "client/json_writer.h"

namespace ridgeline {
namespace {

// One mesh's detection, summarized (its features after matching are in the
// side objects).
void WriteDetection(const DetectionResult& d, const ResultJsonOptions& options,
                    JsonWriter* w) {
  w->BeginObject();
  w->Key("vertices");
  w->Int(d.vertices);
  w->Key("faces");
  w->Int(d.faces);
  w->Key("parameters");
  WriteParameters(d.options, w);
  w->Key("feature_edges");
  w->Int(static_cast<int64_t>(d.edges.size()));
  w->Key("feature_vertices");
  w->Int(static_cast<int64_t>(d.corners.size()));
  w->Key("curves");
  w->Int(static_cast<int64_t>(d.curves.size()));
  w->Key("intake");
  WriteIntake(d.intake, w);
  w->Key("stats");
  WriteStats(d.stats, w);
  if (options.include_timings) {
    w->Key("timings");
    WriteTimings(d.timings, w);
  }
  w->EndObject();
}

void WriteCurveBody(const FeatureCurve& c, JsonWriter* w) {
  w->Key("vertices");
  w->BeginArray();
  for (uint32_t v : c.vertices) w->Int(v);
  w->EndArray();
  w->Key("closed");
  w->Bool(c.closed);
}

void WriteSide(const MatchSide& s, JsonWriter* w) {
  w->BeginObject();
  w->Key("feature_vertices");
  w->BeginArray();
  for (const Corner& c : s.corners) {
    w->BeginObject();
    w->Key("vertex");
    w->Int(c.vertex);
    w->Key("rank");
    w->Int(c.rank);
    w->Key("kind");
    w->String(CornerKindName(c.kind));
    w->EndObject();
  }
  w->EndArray();
  w->Key("curves");
  w->BeginArray();
  for (const FeatureCurve& c : s.curves) {
    w->BeginObject();
    WriteCurveBody(c, w);
    w->Key("front_corner");
    w->IntOrNull(c.front_corner);
    w->Key("back_corner");
    w->IntOrNull(c.back_corner);
    w->EndObject();
  }
  w->EndArray();
  w->Key("unmatched_corners");
  w->BeginArray();
  for (const UnmatchedCorner& u : s.unmatched_corners) {
    w->BeginObject();
    w->Key("vertex");
    w->Int(u.vertex);
    w->Key("rank");
    w->Int(u.rank);
    w->Key("kind");
    w->String(CornerKindName(u.kind));
    w->Key("reason");
    w->String(UnmatchedReasonName(u.reason));
    w->Key("removed");
    w->Bool(u.removed);
    w->EndObject();
  }
  w->EndArray();
  w->Key("unmatched_curves");
  w->BeginArray();
  for (const UnmatchedCurve& u : s.unmatched_curves) {
    w->BeginObject();
    WriteCurveBody(u.curve, w);
    w->Key("reason");
    w->String(UnmatchedReasonName(u.reason));
    w->Key("removed");
    w->Bool(u.removed);
    w->Key("index");
    w->IntOrNull(u.index);
    w->Key("distance");
    w->DoubleOrNull(u.distance);
    w->EndObject();
  }
  w->EndArray();
  w->Key("removed_edges");
  w->Int(s.removed_edges);
  w->EndObject();
}

void WritePoints(const std::vector<CurvePoint>& points, JsonWriter* w) {
  w->BeginArray();
  for (const CurvePoint& p : points) {
    w->BeginArray();
    w->Int(p.vertex);
    w->Int(p.edge_from);
    w->Int(p.edge_to);
    w->Double(p.t);
    w->Double(p.distance);
    w->EndArray();
  }
  w->EndArray();
}

}  // namespace

std::string MatchReportToJson(const MatchReport& report,
                              const ResultJsonOptions& options) {
  const MatchResult& m = report.match;
  JsonWriter w;
  w.BeginObject();
  w.Key("mesh_a");
  WriteDetection(report.detection_a, options, &w);
  w.Key("mesh_b");
  WriteDetection(report.detection_b, options, &w);
  w.Key("match_parameters");
  w.BeginObject();
  w.Key("corner_tolerance_rel");
  w.Double(m.options.corner_tolerance_rel);
  w.Key("curve_tolerance_rel");
  w.Double(m.options.curve_tolerance_rel);
  w.EndObject();
  w.Key("a");
  WriteSide(m.a, &w);
  w.Key("b");
  WriteSide(m.b, &w);
  w.Key("matched_corners");
  w.BeginArray();
  for (const MatchedCorner& c : m.corners) {
    w.BeginObject();
    w.Key("a");
    w.Int(c.vertex_a);
    w.Key("b");
    w.Int(c.vertex_b);
    w.Key("distance");
    w.Double(c.distance);
    w.EndObject();
  }
  w.EndArray();
  w.Key("matched_curves");
  w.BeginArray();
  for (const MatchedCurve& c : m.curves) {
    w.BeginObject();
    w.Key("a");
    w.Int(c.curve_a);
    w.Key("b");
    w.Int(c.curve_b);
    w.Key("reversed");
    w.Bool(c.reversed);
    w.Key("distance");
    w.Double(c.distance);
    w.Key("length_a");
    w.Double(c.length_a);
    w.Key("length_b");
    w.Double(c.length_b);
    w.Key("a_on_b");
    WritePoints(c.a_on_b, &w);
    w.Key("b_on_a");
    WritePoints(c.b_on_a, &w);
    w.EndObject();
  }
  w.EndArray();
  w.Key("stats");
  w.BeginObject();
  w.Key("corner_rounds");
  w.Int(m.stats.corner_rounds);
  w.Key("curve_rounds");
  w.Int(m.stats.curve_rounds);
  w.EndObject();
  if (options.include_timings) {
    w.Key("timings");
    WriteTimings(m.timings, &w);
  }
  w.EndObject();
  return w.text() + "\n";
}

std::string MatchSummaryLine(const MatchReport& report) {
  const MatchResult& m = report.match;
  return absl::StrFormat(
      "matched %zu of %zu/%zu corners and %zu of %zu/%zu curves; "
      "unmatched: a %zu corners %zu curves, b %zu corners %zu curves",
      m.corners.size(), report.detection_a.corners.size(),
      report.detection_b.corners.size(), m.curves.size(),
      report.detection_a.curves.size(), report.detection_b.curves.size(),
      m.a.unmatched_corners.size(), m.a.unmatched_curves.size(),
      m.b.unmatched_corners.size(), m.b.unmatched_curves.size());
}

}  // namespace ridgeline
