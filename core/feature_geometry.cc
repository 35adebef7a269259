#include "core/feature_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <thread>
#include <utility>

#include "core/bend_sign.h"
#include "core/patch_segmentation.h"
#include "core/run_in_halves.h"

namespace ridgeline {
namespace {

using Vec3 = std::array<double, 3>;

Vec3 Sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 Cross(const Vec3& u, const Vec3& v) {
  return {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
          u[0] * v[1] - u[1] * v[0]};
}
double Dot(const Vec3& u, const Vec3& v) {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

// Six times the signed volume the faces enclose (meaningful when closed).
double SignedVolume6(const MeshArrays& mesh) {
  double sum = 0;
  for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
    sum += VolumeTerm6(mesh, f);
  }
  return sum;
}

// +1 convex, -1 concave, 0 undecided, per key of `keys`: judged from the
// edge's two faces, 0 unless there are exactly two.
std::vector<int> EdgeSigns(const MeshArrays& mesh, const VertexFaces& around,
                           const std::vector<uint64_t>& keys) {
  std::vector<int> sign(keys.size(), 0);
  for (size_t i = 0; i < keys.size(); ++i) {
    std::array<uint32_t, 3> faces;
    int count = 0;
    around.ForEachFaceOnEdge(static_cast<uint32_t>(keys[i] >> 32),
                             static_cast<uint32_t>(keys[i]), [&](uint32_t f) {
                               if (count < 3) faces[count++] = f;
                             });
    if (count != 2) continue;
    const auto& t1 = mesh.triangles[faces[0]];
    const auto& t2 = mesh.triangles[faces[1]];
    const Vec3& a = mesh.positions[t1[0]];
    const Vec3 normal =
        Cross(Sub(mesh.positions[t1[1]], a), Sub(mesh.positions[t1[2]], a));
    uint32_t far = t2[0];
    for (uint32_t v : t2) {
      if (v != t1[0] && v != t1[1] && v != t1[2]) far = v;
    }
    const Vec3 to_far = Sub(mesh.positions[far], a);
    sign[i] =
        HeightBendSign(Dot(normal, to_far),
                       std::sqrt(Dot(normal, normal) * Dot(to_far, to_far)));
  }
  return sign;
}

double Distance(const MeshArrays& mesh, uint64_t key) {
  const Vec3 d =
      Sub(mesh.positions[key >> 32], mesh.positions[key & 0xffffffffu]);
  return std::sqrt(Dot(d, d));
}

}  // namespace

const char* CurveSignName(CurveSign sign) {
  switch (sign) {
    case CurveSign::kNone:
      return "none";
    case CurveSign::kConvex:
      return "convex";
    case CurveSign::kConcave:
      return "concave";
  }
  return "none";
}

void DescribeFeatures(const IntakeMesh& intake, const MeshArrays& mesh,
                      DetectionResult& result, EarlyPatchFaces* early) {
  result.corner_positions.clear();
  for (const Corner& c : result.corners) {
    result.corner_positions.push_back(mesh.positions[c.vertex]);
  }
  const bool closed = result.intake.boundary_edges == 0 &&
                      result.intake.non_manifold_edges == 0;
  // The volume is one serial sum over every face (its order kept, so its
  // sign is the same): the early patches' helper adds it up as it numbers
  // the faces; else, on a large mesh, a helper thread adds it up while this
  // one finds the edge signs.
  std::optional<double> early_volume6;
  if (closed && early != nullptr) early_volume6 = early->Volume6();
  double volume6 = early_volume6.value_or(0);
  std::thread volume;
  if (closed && !early_volume6) {
    if (mesh.triangles.size() >= kParallelMin) {
      volume = std::thread([&] { volume6 = SignedVolume6(mesh); });
    } else {
      volume6 = SignedVolume6(mesh);
    }
  }
  std::vector<uint64_t> keys;
  for (const FeatureEdge& e : result.edges) keys.push_back(EdgeKey(e.v0, e.v1));
  std::sort(keys.begin(), keys.end());
  // One table of the faces at feature vertices serves signs and patches.
  const VertexFaces around(mesh, intake,
                           FeatureVertices(mesh.positions.size(), result.edges,
                                           result.curves, result.corners));
  std::vector<int> sign = EdgeSigns(mesh, around, keys);
  if (volume.joinable()) volume.join();
  if (closed && volume6 < 0) {
    for (int& s : sign) s = -s;
  }
  // Edges sorted by (v0, v1) are sorted by key: index i is edge i.
  result.feature_edge_curves.assign(result.edges.size(), -1);
  result.curve_geometry.assign(result.curves.size(), {});
  for (size_t c = 0; c < result.curves.size(); ++c) {
    CurveGeometry& g = result.curve_geometry[c];
    double convex = 0, concave = 0;
    for (uint64_t key : CurveEdgeKeys(result.curves[c])) {
      const double length = Distance(mesh, key);
      g.length += length;
      auto it = std::lower_bound(keys.begin(), keys.end(), key);
      if (it == keys.end() || *it != key) continue;
      const size_t i = static_cast<size_t>(it - keys.begin());
      result.feature_edge_curves[i] = static_cast<int32_t>(c);
      if (sign[i] > 0) convex += length;
      if (sign[i] < 0) concave += length;
    }
    if (convex > 0 || concave > 0) {
      g.sign = convex >= concave ? CurveSign::kConvex : CurveSign::kConcave;
    }
  }
  result.patches = early != nullptr
                       ? early->Finish(result.edges)
                       : JoinPatchFaces(intake, mesh, result.edges);
  LinkPatches(intake, mesh, around, result.corners, result.curves,
              result.patches);
}

}  // namespace ridgeline
