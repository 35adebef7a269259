#include "client/result_json_reader.h"

#include <fstream>

#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"

namespace ridgeline {
namespace {

using nlohmann::json;

CornerKind KindNamed(const std::string& name) {
  for (CornerKind k :
       {CornerKind::kTip, CornerKind::kTerminus, CornerKind::kTurn,
        CornerKind::kJunction, CornerKind::kOpenEnd}) {
    if (name == CornerKindName(k)) return k;
  }
  throw std::invalid_argument("unknown corner kind \"" + name + "\"");
}

// Throws nlohmann's exceptions on a missing key or a wrong type.
DetectionResult FromJson(const json& j) {
  DetectionResult r;
  r.vertices = j.at("mesh").at("vertices").get<int64_t>();
  r.faces = j.at("mesh").at("faces").get<int64_t>();
  const json& edges = j.at("feature_edges");
  const json& angles = j.at("feature_edge_angles_deg");
  for (size_t i = 0; i < edges.size(); ++i) {
    r.edges.push_back({edges[i].at(0).get<uint32_t>(),
                       edges[i].at(1).get<uint32_t>(),
                       angles.at(i).get<double>()});
  }
  if (j.contains("feature_edge_curves")) {
    r.feature_edge_curves =
        j["feature_edge_curves"].get<std::vector<int32_t>>();
  }
  for (const json& c : j.at("feature_vertices")) {
    r.corners.push_back({c.at("vertex").get<uint32_t>(),
                         c.at("rank").get<int>(),
                         KindNamed(c.at("kind").get<std::string>())});
  }
  for (const json& c : j.at("curves")) {
    FeatureCurve curve;
    curve.vertices = c.at("vertices").get<std::vector<uint32_t>>();
    curve.closed = c.at("closed").get<bool>();
    r.curves.push_back(std::move(curve));
  }
  if (j.contains("patches")) {
    r.patches.face_patch =
        j["patches"].at("face_patch").get<std::vector<int32_t>>();
    for (const json& p : j["patches"].at("list")) {
      Patch patch;
      patch.faces = p.at("faces").get<int64_t>();
      patch.area = p.at("area").get<double>();
      patch.curves = p.at("curves").get<std::vector<uint32_t>>();
      patch.corners = p.at("corners").get<std::vector<uint32_t>>();
      r.patches.patches.push_back(std::move(patch));
    }
  }
  return r;
}

absl::Status CheckIds(const DetectionResult& r) {
  auto bad_vertex = [&r](uint32_t v) {
    return static_cast<int64_t>(v) >= r.vertices;
  };
  for (const FeatureEdge& e : r.edges) {
    if (bad_vertex(e.v0) || bad_vertex(e.v1))
      return absl::InvalidArgumentError("an edge's vertex id is out of range");
  }
  for (const Corner& c : r.corners) {
    if (bad_vertex(c.vertex))
      return absl::InvalidArgumentError("a corner's vertex id is out of range");
  }
  if (!r.feature_edge_curves.empty() &&
      r.feature_edge_curves.size() != r.edges.size()) {
    return absl::InvalidArgumentError(
        "feature_edge_curves is not parallel to feature_edges");
  }
  if (!r.patches.face_patch.empty() &&
      static_cast<int64_t>(r.patches.face_patch.size()) != r.faces) {
    return absl::InvalidArgumentError(
        "patches.face_patch does not have one id per face");
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<DetectionResult> ReadResultJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat(path, ": cannot open"));
  DetectionResult result;
  try {
    result = FromJson(json::parse(in));
  } catch (const std::exception& e) {
    return absl::InvalidArgumentError(
        absl::StrCat(path, ": not a Ridgeline result: ", e.what()));
  }
  if (absl::Status ids = CheckIds(result); !ids.ok()) {
    return absl::InvalidArgumentError(absl::StrCat(path, ": ", ids.message()));
  }
  return result;
}

}  // namespace ridgeline
