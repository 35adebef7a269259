#include "client/result_json.h"

#include "client/json_writer.h"

namespace ridgeline {

void WriteParameters(const DetectOptions& o, JsonWriter* w) {
  w->BeginObject();
  w->Key("face_angle_upper_deg"); w->Double(o.face_angle_upper_deg);
  w->Key("face_angle_lower_deg"); w->Double(o.face_angle_lower_deg);
  w->Key("face_angle_ratio"); w->Double(o.face_angle_ratio);
  w->Key("angle_defect_upper_deg"); w->Double(o.angle_defect_upper_deg);
  w->Key("angle_defect_lower_deg"); w->Double(o.angle_defect_lower_deg);
  w->Key("angle_defect_ratio"); w->Double(o.angle_defect_ratio);
  w->Key("edge_angle_upper_deg"); w->Double(o.edge_angle_upper_deg);
  w->Key("edge_angle_lower_deg"); w->Double(o.edge_angle_lower_deg);
  w->Key("edge_angle_ratio"); w->Double(o.edge_angle_ratio);
  w->Key("short_length_edges"); w->Int(o.short_length_edges);
  w->Key("adaptive_rules"); w->Bool(o.adaptive_rules);
  w->EndObject();
}

void WriteIntake(const IntakeReport& r, JsonWriter* w) {
  w->BeginObject();
  w->Key("input_vertices"); w->Int(r.input_vertices);
  w->Key("input_faces"); w->Int(r.input_faces);
  w->Key("unreferenced_vertices"); w->Int(r.unreferenced_vertices);
  w->Key("repeated_index_faces"); w->Int(r.repeated_index_faces);
  w->Key("first_repeated_index_face"); w->Int(r.first_repeated_index_face);
  w->Key("zero_area_faces"); w->Int(r.zero_area_faces);
  w->Key("first_zero_area_face"); w->Int(r.first_zero_area_face);
  w->Key("duplicate_faces"); w->Int(r.duplicate_faces);
  w->Key("first_duplicate_face"); w->Int(r.first_duplicate_face);
  w->Key("flipped_faces"); w->Int(r.flipped_faces);
  w->Key("non_orientable_components"); w->Int(r.non_orientable_components);
  w->Key("orientation_cut_edges"); w->Int(r.orientation_cut_edges);
  w->Key("non_manifold_edges"); w->Int(r.non_manifold_edges);
  w->Key("non_manifold_vertices"); w->Int(r.non_manifold_vertices);
  w->Key("split_vertex_copies"); w->Int(r.split_vertex_copies);
  w->Key("boundary_edges"); w->Int(r.boundary_edges);
  w->Key("components"); w->Int(r.components);
  w->Key("mesh_vertices"); w->Int(r.mesh_vertices);
  w->Key("mesh_faces"); w->Int(r.mesh_faces);
  w->EndObject();
}

void WriteStats(const DetectStats& s, JsonWriter* w) {
  w->BeginObject();
  w->Key("strong_edges"); w->Int(s.strong_edges);
  w->Key("seeds"); w->Int(s.seeds);
  w->Key("curves_grown"); w->Int(s.curves_grown);
  w->Key("relaxed_steps"); w->Int(s.relaxed_steps);
  w->Key("subcurves"); w->Int(s.subcurves);
  w->Key("dropped_short"); w->Int(s.dropped_short);
  w->Key("dropped_long"); w->Int(s.dropped_long);
  w->Key("asserted_subcurves"); w->Int(s.asserted_subcurves);
  w->Key("merges"); w->Int(s.merges);
  w->Key("line_averaged_edges"); w->Int(s.line_averaged_edges);
  w->EndObject();
}

std::string DetectionResultToJson(const DetectionResult& result,
                                  const ResultJsonOptions& options) {
  JsonWriter w;
  w.BeginObject();
  w.Key("mesh");
  w.BeginObject();
  w.Key("vertices"); w.Int(result.vertices);
  w.Key("faces"); w.Int(result.faces);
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

  w.Key("feature_vertices");
  w.BeginArray();
  for (const Corner& c : result.corners) {
    w.BeginObject();
    w.Key("vertex"); w.Int(c.vertex);
    w.Key("rank"); w.Int(c.rank);
    w.Key("kind"); w.String(CornerKindName(c.kind));
    w.EndObject();
  }
  w.EndArray();

  w.Key("curves");
  w.BeginArray();
  for (const FeatureCurve& c : result.curves) {
    w.BeginObject();
    w.Key("vertices");
    w.BeginArray();
    for (uint32_t v : c.vertices) w.Int(v);
    w.EndArray();
    w.Key("closed"); w.Bool(c.closed);
    w.Key("front_corner");
    if (c.front_corner) w.Int(*c.front_corner); else w.Null();
    w.Key("back_corner");
    if (c.back_corner) w.Int(*c.back_corner); else w.Null();
    w.EndObject();
  }
  w.EndArray();

  w.Key("intake");
  WriteIntake(result.intake, &w);
  w.Key("stats");
  WriteStats(result.stats, &w);
  if (options.include_timings) {
    w.Key("timings");
    w.BeginArray();
    for (const StageTiming& t : result.timings) {
      w.BeginObject();
      w.Key("stage"); w.String(t.stage);
      w.Key("seconds"); w.Double(t.seconds);
      w.EndObject();
    }
    w.EndArray();
  }
  w.EndObject();
  return w.text() + "\n";
}

}  // namespace ridgeline
