#include "client/result_json.h"

#include "client/json_writer.h"

namespace ridgeline {
namespace {

void WriteIndexList(const std::vector<uint32_t>& ids, JsonWriter* w) {
  w->BeginArray();
  for (uint32_t i : ids) w->Int(i);
  w->EndArray();
}

void WriteSource(const ResultSource& s, bool include_request_id,
                 JsonWriter* w) {
  w->BeginObject();
  w->Key("file");
  w->String(s.file);
  w->Key("sha256");
  w->String(s.sha256_hex);
  w->Key("ridgeline_version");
  w->String(RidgelineVersion());
  if (include_request_id) {
    w->Key("request_id");
    w->String(s.request_id);
  }
  w->EndObject();
}

void WriteCorners(const DetectionResult& result, JsonWriter* w) {
  w->BeginArray();
  for (size_t i = 0; i < result.corners.size(); ++i) {
    const Corner& c = result.corners[i];
    w->BeginObject();
    w->Key("vertex");
    w->Int(c.vertex);
    w->Key("rank");
    w->Int(c.rank);
    w->Key("kind");
    w->String(CornerKindName(c.kind));
    if (i < result.corner_positions.size()) {
      w->Key("position");
      w->BeginArray();
      for (double x : result.corner_positions[i]) w->Double(x);
      w->EndArray();
    }
    w->EndObject();
  }
  w->EndArray();
}

void WriteCurves(const DetectionResult& result, JsonWriter* w) {
  w->BeginArray();
  for (size_t i = 0; i < result.curves.size(); ++i) {
    const FeatureCurve& c = result.curves[i];
    w->BeginObject();
    w->Key("vertices");
    WriteIndexList(c.vertices, w);
    w->Key("closed");
    w->Bool(c.closed);
    w->Key("front_corner");
    w->IntOrNull(c.front_corner);
    w->Key("back_corner");
    w->IntOrNull(c.back_corner);
    if (i < result.curve_geometry.size()) {
      w->Key("length");
      w->Double(result.curve_geometry[i].length);
      w->Key("sign");
      w->String(CurveSignName(result.curve_geometry[i].sign));
    }
    if (i < result.patches.curve_patches.size()) {
      w->Key("patches");
      WriteIndexList(result.patches.curve_patches[i], w);
    }
    w->EndObject();
  }
  w->EndArray();
}

void WritePatches(const PatchGraph& graph, JsonWriter* w) {
  w->BeginObject();
  w->Key("face_patch");
  w->BeginArray();
  for (int32_t p : graph.face_patch) w->Int(p);
  w->EndArray();
  w->Key("list");
  w->BeginArray();
  for (const Patch& p : graph.patches) {
    w->BeginObject();
    w->Key("faces");
    w->Int(p.faces);
    w->Key("area");
    w->Double(p.area);
    w->Key("curves");
    WriteIndexList(p.curves, w);
    w->Key("corners");
    WriteIndexList(p.corners, w);
    w->EndObject();
  }
  w->EndArray();
  w->EndObject();
}

}  // namespace

const char* RidgelineVersion() { return RIDGELINE_VERSION; }

void WriteParameters(const DetectOptions& o, JsonWriter* w) {
  w->BeginObject();
  w->Key("face_angle_upper_deg");
  w->Double(o.face_angle_upper_deg);
  w->Key("face_angle_lower_deg");
  w->Double(o.face_angle_lower_deg);
  w->Key("face_angle_ratio");
  w->Double(o.face_angle_ratio);
  w->Key("angle_defect_upper_deg");
  w->Double(o.angle_defect_upper_deg);
  w->Key("angle_defect_lower_deg");
  w->Double(o.angle_defect_lower_deg);
  w->Key("angle_defect_ratio");
  w->Double(o.angle_defect_ratio);
  w->Key("edge_angle_upper_deg");
  w->Double(o.edge_angle_upper_deg);
  w->Key("edge_angle_lower_deg");
  w->Double(o.edge_angle_lower_deg);
  w->Key("edge_angle_ratio");
  w->Double(o.edge_angle_ratio);
  w->Key("short_length_edges");
  w->Int(o.short_length_edges);
  w->Key("adaptive_rules");
  w->Bool(o.adaptive_rules);
  // As the request said it (the wire's rules_off), then what it means: a
  // rule runs when adaptive_rules and its own switch are both on.
  w->Key("rules_off");
  w->BeginArray();
  for (const DetectOptions::NamedRule& r : DetectOptions::RuleFields()) {
    if (!(o.rules.*r.field)) w->String(r.name);
  }
  w->EndArray();
  w->Key("rules_run");
  w->BeginObject();
  for (const DetectOptions::NamedRule& r : DetectOptions::RuleFields()) {
    w->Key(r.name);
    w->Bool(o.adaptive_rules && o.rules.*r.field);
  }
  w->EndObject();
  w->EndObject();
}

void WriteIntake(const IntakeReport& r, JsonWriter* w) {
  w->BeginObject();
  w->Key("input_vertices");
  w->Int(r.input_vertices);
  w->Key("input_faces");
  w->Int(r.input_faces);
  w->Key("unreferenced_vertices");
  w->Int(r.unreferenced_vertices);
  w->Key("repeated_index_faces");
  w->Int(r.repeated_index_faces);
  w->Key("first_repeated_index_face");
  w->Int(r.first_repeated_index_face);
  w->Key("zero_area_faces");
  w->Int(r.zero_area_faces);
  w->Key("first_zero_area_face");
  w->Int(r.first_zero_area_face);
  w->Key("duplicate_faces");
  w->Int(r.duplicate_faces);
  w->Key("first_duplicate_face");
  w->Int(r.first_duplicate_face);
  w->Key("flipped_faces");
  w->Int(r.flipped_faces);
  w->Key("non_orientable_components");
  w->Int(r.non_orientable_components);
  w->Key("orientation_cut_edges");
  w->Int(r.orientation_cut_edges);
  w->Key("non_manifold_edges");
  w->Int(r.non_manifold_edges);
  w->Key("non_manifold_vertices");
  w->Int(r.non_manifold_vertices);
  w->Key("split_vertex_copies");
  w->Int(r.split_vertex_copies);
  w->Key("boundary_edges");
  w->Int(r.boundary_edges);
  w->Key("components");
  w->Int(r.components);
  w->Key("mesh_vertices");
  w->Int(r.mesh_vertices);
  w->Key("mesh_faces");
  w->Int(r.mesh_faces);
  w->EndObject();
}

void WriteStats(const DetectStats& s, JsonWriter* w) {
  w->BeginObject();
  w->Key("strong_edges");
  w->Int(s.strong_edges);
  w->Key("seeds");
  w->Int(s.seeds);
  w->Key("curves_grown");
  w->Int(s.curves_grown);
  w->Key("relaxed_steps");
  w->Int(s.relaxed_steps);
  w->Key("subcurves");
  w->Int(s.subcurves);
  w->Key("dropped_short");
  w->Int(s.dropped_short);
  w->Key("dropped_long");
  w->Int(s.dropped_long);
  w->Key("asserted_subcurves");
  w->Int(s.asserted_subcurves);
  w->Key("merges");
  w->Int(s.merges);
  w->Key("line_averaged_edges");
  w->Int(s.line_averaged_edges);
  w->EndObject();
}

void WriteTimings(const std::vector<StageTiming>& timings, JsonWriter* w) {
  w->BeginArray();
  for (const StageTiming& t : timings) {
    w->BeginObject();
    w->Key("stage");
    w->String(t.stage);
    w->Key("seconds");
    w->Double(t.seconds);
    w->EndObject();
  }
  w->EndArray();
}

std::string DetectionResultToJson(const DetectionResult& result,
                                  const ResultJsonOptions& options) {
  JsonWriter w;
  w.BeginObject();
  if (options.source) {
    w.Key("source");
    WriteSource(*options.source, options.include_timings, &w);
  }
  w.Key("mesh");
  w.BeginObject();
  w.Key("vertices");
  w.Int(result.vertices);
  w.Key("faces");
  w.Int(result.faces);
  w.EndObject();
  w.Key("parameters");
  WriteParameters(result.options, &w);

  w.Key("feature_edges");
  w.BeginArray();
  for (const FeatureEdge& e : result.edges) {
    w.BeginArray();
    w.Int(e.v0);
    w.Int(e.v1);
    w.EndArray();
  }
  w.EndArray();
  w.Key("feature_edge_angles_deg");
  w.BeginArray();
  for (const FeatureEdge& e : result.edges) w.Double(e.face_angle_deg);
  w.EndArray();
  w.Key("feature_edge_curves");
  w.BeginArray();
  for (int32_t c : result.feature_edge_curves) w.Int(c);
  w.EndArray();

  w.Key("feature_vertices");
  WriteCorners(result, &w);
  w.Key("curves");
  WriteCurves(result, &w);
  w.Key("patches");
  WritePatches(result.patches, &w);

  w.Key("intake");
  WriteIntake(result.intake, &w);
  w.Key("stats");
  WriteStats(result.stats, &w);
  if (options.include_timings) {
    w.Key("timings");
    WriteTimings(result.timings, &w);
  }
  w.EndObject();
  return w.text() + "\n";
}

}  // namespace ridgeline
