#include "core/feature_matching.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <tuple>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/box_tree.h"
#include "core/feature_topology.h"
#include "core/measures.h"
#include "core/mesh_intake.h"
#include "core/status_macros.h"
#include "core/topology_to_input.h"
#include "core/url_thresholds.h"
#include "core/vertex_strength.h"

namespace ridgeline {
namespace {

using Vec = std::array<double, 3>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRadPerDeg = M_PI / 180.0;
// Edges within this much of a curve's strongest count as equally strong
// when choosing its test point (a CAD ridge has one angle all along).
constexpr double kStrengthTieRad = 1.0 * kRadPerDeg;

Vec Sub(const Vec& a, const Vec& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double Dot(const Vec& a, const Vec& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double Norm(const Vec& a) { return std::sqrt(Dot(a, a)); }
double InfNorm(const Vec& a) {
  return std::max({std::fabs(a[0]), std::fabs(a[1]), std::fabs(a[2])});
}
Vec Lerp(const Vec& a, const Vec& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
          a[2] + t * (b[2] - a[2])};
}

// The parameter in [0, 1] of the point of segment a-b nearest to p.
double ClosestParameter(const Vec& p, const Vec& a, const Vec& b) {
  const Vec d = Sub(b, a);
  const double dd = Dot(d, d);
  if (!(dd > 0)) return 0;
  return std::clamp(Dot(Sub(p, a), d) / dd, 0.0, 1.0);
}

uint64_t PairKey(uint32_t u, uint32_t v) {
  if (u > v) std::swap(u, v);
  return (static_cast<uint64_t>(u) << 32) | v;
}

// A feature curve of one side as a polyline: points in chain order, the
// closing edge of a loop included by repeating the first vertex.
struct Polyline {
  std::vector<uint32_t> ids;
  std::vector<Vec> points;
  std::vector<double> arc;  // arc[i]: length from points[0] to points[i].
  double length() const { return arc.empty() ? 0 : arc.back(); }
};

Polyline MakePolyline(const FeatureCurve& curve, const MeshArrays& arrays) {
  Polyline line;
  line.ids = curve.vertices;
  if (curve.closed && !line.ids.empty()) line.ids.push_back(line.ids.front());
  double s = 0;
  for (size_t i = 0; i < line.ids.size(); ++i) {
    line.points.push_back(arrays.positions[line.ids[i]]);
    if (i > 0) s += Norm(Sub(line.points[i], line.points[i - 1]));
    line.arc.push_back(s);
  }
  return line;
}

// The arc-length parameter of the point of `line` nearest to p (the first
// such on ties) and its distance.
std::pair<double, double> Project(const Polyline& line, const Vec& p) {
  double best_s = 0, best_d = kInf;
  for (size_t k = 0; k + 1 < line.points.size(); ++k) {
    const double t = ClosestParameter(p, line.points[k], line.points[k + 1]);
    const double d = Norm(Sub(p, Lerp(line.points[k], line.points[k + 1], t)));
    if (d < best_d) {
      best_d = d;
      best_s = line.arc[k] + t * (line.arc[k + 1] - line.arc[k]);
    }
  }
  if (line.points.size() == 1) best_d = Norm(Sub(p, line.points[0]));
  return {best_s, best_d};
}

// The point of `line` at arc length s (clamped), as a CurvePoint for
// `vertex` at `from`.
CurvePoint PointAt(const Polyline& line, double s, uint32_t vertex,
                   const Vec& from) {
  CurvePoint cp;
  cp.vertex = vertex;
  if (line.points.size() < 2) {
    cp.edge_from = cp.edge_to = line.ids.empty() ? 0 : line.ids[0];
    cp.distance = line.points.empty() ? 0 : Norm(Sub(from, line.points[0]));
    return cp;
  }
  s = std::clamp(s, 0.0, line.length());
  size_t k = std::upper_bound(line.arc.begin(), line.arc.end(), s) -
             line.arc.begin();
  k = std::clamp<size_t>(k, 1, line.points.size() - 1) - 1;
  const double len = line.arc[k + 1] - line.arc[k];
  cp.edge_from = line.ids[k];
  cp.edge_to = line.ids[k + 1];
  cp.t = len > 0 ? std::clamp((s - line.arc[k]) / len, 0.0, 1.0) : 0.0;
  cp.distance =
      Norm(Sub(from, Lerp(line.points[k], line.points[k + 1], cp.t)));
  return cp;
}

// Cuts loop `line` open at its vertex nearest to p: the result starts and
// ends there.
Polyline CutLoopAt(const Polyline& line, const Vec& p) {
  const size_t n = line.ids.size() - 1;  // Distinct vertices.
  size_t at = 0;
  double best = kInf;
  for (size_t i = 0; i < n; ++i) {
    const double d = Norm(Sub(line.points[i], p));
    if (d < best) {
      best = d;
      at = i;
    }
  }
  FeatureCurve open;
  for (size_t i = 0; i <= n; ++i) open.vertices.push_back(line.ids[(at + i) % n]);
  Polyline out;
  out.ids = open.vertices;
  double s = 0;
  for (size_t i = 0; i < out.ids.size(); ++i) {
    out.points.push_back(line.points[(at + i) % n]);
    if (i > 0) s += Norm(Sub(out.points[i], out.points[i - 1]));
    out.arc.push_back(s);
  }
  return out;
}

// The correspondence of a matched pair (see MatchedCurve).
void Correspond(Polyline a, bool a_closed, Polyline b, bool b_closed,
                MatchedCurve& m) {
  m.length_a = a.length();
  m.length_b = b.length();
  const size_t na = a_closed ? a.ids.size() - 1 : a.ids.size();
  const size_t nb = b_closed ? b.ids.size() - 1 : b.ids.size();
  if (a.points.size() < 2 || b.points.size() < 2) return;

  if (a_closed && b_closed) {
    const double la = a.length(), lb = b.length();
    const double start = Project(b, a.points[0]).first;
    // Direction: where a quarter of the way along a lands on b.
    size_t quarter = std::lower_bound(a.arc.begin(), a.arc.end(), 0.25 * la) -
                     a.arc.begin();
    quarter = std::min(quarter, na - 1);
    const double q = Project(b, a.points[quarter]).first;
    const double ahead = std::fmod(q - start + 2 * lb, lb);
    m.reversed = ahead > 0.5 * lb;
    const double sign = m.reversed ? -1 : 1;
    auto wrap = [](double x, double l) { return std::fmod(std::fmod(x, l) + l, l); };
    for (size_t i = 0; i < na; ++i) {
      const double u = wrap(start + sign * a.arc[i] / la * lb, lb);
      m.a_on_b.push_back(PointAt(b, u, a.ids[i], a.points[i]));
    }
    for (size_t j = 0; j < nb; ++j) {
      const double off = wrap(sign * (b.arc[j] - start), lb);
      m.b_on_a.push_back(PointAt(a, off / lb * la, b.ids[j], b.points[j]));
    }
    return;
  }
  // A loop against a link: cut the loop where the link begins.
  if (a_closed) a = CutLoopAt(a, b.points.front());
  if (b_closed) b = CutLoopAt(b, a.points.front());

  const double lb = b.length();
  const double front_on_b = Project(b, a.points.front()).first;
  const double back_on_b = Project(b, a.points.back()).first;
  m.reversed = front_on_b > back_on_b;
  // w: arc length along b in a's direction.
  auto to_w = [&](double u) { return m.reversed ? lb - u : u; };
  const double b0 = to_w(front_on_b), b1 = to_w(back_on_b);
  const Vec& b_start = m.reversed ? b.points.back() : b.points.front();
  const Vec& b_end = m.reversed ? b.points.front() : b.points.back();
  const double a0 = Project(a, b_start).first, a1 = Project(a, b_end).first;
  for (size_t i = 0; i < na; ++i) {
    const double f =
        a1 > a0 ? std::clamp((a.arc[i] - a0) / (a1 - a0), 0.0, 1.0) : 0.0;
    const double w = b0 + f * (b1 - b0);
    m.a_on_b.push_back(
        PointAt(b, m.reversed ? lb - w : w, a.ids[i], a.points[i]));
  }
  for (size_t j = 0; j < nb; ++j) {
    const double w = to_w(b.arc[j]);
    const double f = b1 > b0 ? std::clamp((w - b0) / (b1 - b0), 0.0, 1.0) : 0.0;
    m.b_on_a.push_back(PointAt(a, a0 + f * (a1 - a0), b.ids[j], b.points[j]));
  }
}

// One mesh's working state: its half-edge mesh and measures rebuilt from the
// arrays, its feature edges, and the topology that matching keeps redoing.
class Side {
 public:
  Side(const MeshArrays& arrays, const DetectionResult& detection,
       const char* name, const StopToken* stop)
      : arrays_(arrays),
        detection_(detection),
        name_(name),
        intake_(BuildIntakeMesh(arrays, stop)) {}

  // Checks the detection against the arrays, computes the measures and
  // the first topology. Must be called once, before anything else.
  absl::Status Prepare(const StopToken* stop) {
    if (!intake_.ok()) {
      return absl::Status(intake_.status().code(),
                          absl::StrCat("mesh ", name_, ": ",
                                       intake_.status().message()));
    }
    if (detection_.vertices != static_cast<int64_t>(arrays_.positions.size()) ||
        detection_.faces != static_cast<int64_t>(arrays_.triangles.size())) {
      return absl::InvalidArgumentError(absl::StrCat(
          "detection ", name_, " is of a mesh with ", detection_.vertices,
          " vertices and ", detection_.faces, " faces, mesh ", name_, " has ",
          arrays_.positions.size(), " and ", arrays_.triangles.size()));
    }
    if (absl::Status s = ValidateDetectOptions(detection_.options); !s.ok()) {
      return absl::InvalidArgumentError(
          absl::StrCat("detection ", name_, ": ", s.message()));
    }
    thresholds_ = ToDetectorThresholds(detection_.options);
    const TriMesh& mesh = intake_->mesh;
    RIDGELINE_ASSIGN_OR_RETURN(
        measures_, ComputeMeasures(mesh, intake_->non_manifold_edge,
                                   intake_->normal_source_face, stop));
    defect_strength_ = std::make_unique<AngleDefectStrength>(
        mesh, measures_.angle_defect, thresholds_.angle_defect);

    const std::vector<uint32_t>& id = intake_->input_vertex;
    local_length_.assign(arrays_.positions.size(), kInf);
    pair_edges_.reserve(mesh.n_edges());
    for (const auto e : mesh.edges()) {
      const auto h = mesh.halfedge_handle(e, 0);
      const int u = mesh.from_vertex_handle(h).idx();
      const int v = mesh.to_vertex_handle(h).idx();
      if (id[u] == id[v]) continue;
      pair_edges_.emplace_back(PairKey(id[u], id[v]), e.idx());
      const double len = Norm(Sub(arrays_.positions[id[u]],
                                  arrays_.positions[id[v]]));
      if (len > 0) {
        local_length_[id[u]] = std::min(local_length_[id[u]], len);
        local_length_[id[v]] = std::min(local_length_[id[v]], len);
      }
    }
    std::sort(pair_edges_.begin(), pair_edges_.end());

    feature_.assign(mesh.n_edges(), 0);
    for (const FeatureEdge& fe : detection_.edges) {
      if (fe.v0 >= arrays_.positions.size() ||
          fe.v1 >= arrays_.positions.size()) {
        return absl::InvalidArgumentError(absl::StrCat(
            "detection ", name_, ": feature edge (", fe.v0, ", ", fe.v1,
            ") names a vertex out of range"));
      }
      bool found = false;
      for (int e : MeshEdges(fe.v0, fe.v1)) {
        feature_[e] = 1;
        found = true;
      }
      if (!found) {
        return absl::InvalidArgumentError(absl::StrCat(
            "detection ", name_, ": feature edge (", fe.v0, ", ", fe.v1,
            ") is not an edge of mesh ", name_));
      }
    }
    false_corner_.assign(mesh.n_vertices(), 0);
    Redo();
    return absl::OkStatus();
  }

  // Ranks, breaking and merging (Figure 7, step 6) over the current
  // feature edges, honouring the 0-features found false.
  void Redo() {
    std::vector<int> edges;
    for (size_t e = 0; e < feature_.size(); ++e) {
      if (feature_[e]) edges.push_back(static_cast<int>(e));
    }
    const FeatureTopology topology = BuildFeatureTopology(
        intake_->mesh, edges, measures_.angle_defect, *defect_strength_,
        thresholds_.angle_defect, thresholds_.edge_angle, {},
        thresholds_.adaptive_rules, false_corner_);
    TopologyToInput(*intake_, topology, corners_, curves_);
  }

  // Marks input vertices as false 0-features (all their mesh copies).
  void MarkFalseCorners(const std::vector<uint32_t>& vertices) {
    std::vector<uint8_t> flag(arrays_.positions.size(), 0);
    for (uint32_t v : vertices) flag[v] = 1;
    const std::vector<uint32_t>& id = intake_->input_vertex;
    for (size_t v = 0; v < id.size(); ++v) {
      if (flag[id[v]]) false_corner_[v] = 1;
    }
  }

  // Drops the feature edges of `curve`; returns how many.
  int64_t RemoveCurve(const FeatureCurve& curve) {
    int64_t removed = 0;
    ForEachChainEdge(curve, [&](uint32_t u, uint32_t v) {
      for (int e : MeshEdges(u, v)) {
        removed += feature_[e];
        feature_[e] = 0;
      }
    });
    return removed;
  }

  // The face angle of chain edge u-v (its strongest feature copy), radians.
  double FaceAngle(uint32_t u, uint32_t v) const {
    double a = 0;
    for (int e : MeshEdges(u, v)) {
      if (feature_[e]) a = std::max(a, measures_.face_angle[e]);
    }
    return a;
  }

  template <typename F>
  static void ForEachChainEdge(const FeatureCurve& curve, F f) {
    const auto& v = curve.vertices;
    for (size_t i = 0; i + 1 < v.size(); ++i) f(v[i], v[i + 1]);
    if (curve.closed && v.size() > 2) f(v.back(), v.front());
  }

  const MeshArrays& arrays() const { return arrays_; }
  const std::vector<Corner>& corners() const { return corners_; }
  const std::vector<FeatureCurve>& curves() const { return curves_; }
  double local_length(uint32_t v) const { return local_length_[v]; }

 private:
  std::vector<int> MeshEdges(uint32_t u, uint32_t v) const {
    const uint64_t key = PairKey(u, v);
    auto it = std::lower_bound(pair_edges_.begin(), pair_edges_.end(),
                               std::make_pair(key, -1));
    std::vector<int> out;
    for (; it != pair_edges_.end() && it->first == key; ++it) {
      out.push_back(it->second);
    }
    return out;
  }

  const MeshArrays& arrays_;
  const DetectionResult& detection_;
  const char* name_;
  absl::StatusOr<IntakeMesh> intake_;  // Used in place (no moves).
  MeshMeasures measures_;
  DetectorThresholds thresholds_;
  std::unique_ptr<AngleDefectStrength> defect_strength_;
  // (input vertex pair key, mesh edge), sorted: the way from input ids to
  // mesh edges, copies of a split edge included.
  std::vector<std::pair<uint64_t, int>> pair_edges_;
  std::vector<double> local_length_;  // By input vertex; inf if no edge.
  std::vector<uint8_t> feature_;       // By mesh edge.
  std::vector<uint8_t> false_corner_;  // By mesh vertex.
  std::vector<Corner> corners_;
  std::vector<FeatureCurve> curves_;
};

// For each corner of `from`, the index of the corner of `to` nearest in
// infinity norm within the pair's tolerance (ties: smaller index), if any.
std::vector<std::optional<size_t>> NearestCorners(const Side& from,
                                                  const Side& to,
                                                  double tolerance_rel) {
  const std::vector<Corner>& fc = from.corners();
  const std::vector<Corner>& tc = to.corners();
  std::vector<Box3> boxes;
  boxes.reserve(tc.size());
  for (const Corner& c : tc) {
    boxes.push_back(Box3::Point(to.arrays().positions[c.vertex]));
  }
  const BoxTree tree(std::move(boxes));
  std::vector<std::optional<size_t>> out(fc.size());
  for (size_t i = 0; i < fc.size(); ++i) {
    const Vec& p = from.arrays().positions[fc[i].vertex];
    const double h = from.local_length(fc[i].vertex);
    if (!(h < kInf)) continue;
    double best = kInf;
    tree.ForEachOverlapping(
        Box3::Around(p, tolerance_rel * h), [&](int j) {
          const double tol =
              tolerance_rel * std::min(h, to.local_length(tc[j].vertex));
          const double d = InfNorm(Sub(p, to.arrays().positions[tc[j].vertex]));
          if (d > tol) return;
          if (d < best || (d == best && static_cast<size_t>(j) < *out[i])) {
            best = d;
            out[i] = static_cast<size_t>(j);
          }
        });
  }
  return out;
}

struct CornerPairs {
  std::vector<MatchedCorner> pairs;
  std::vector<uint8_t> matched_a, matched_b;  // By corner index.
};

CornerPairs MatchCorners(const Side& a, const Side& b, double tolerance_rel) {
  const auto ab = NearestCorners(a, b, tolerance_rel);
  const auto ba = NearestCorners(b, a, tolerance_rel);
  CornerPairs out;
  out.matched_a.assign(a.corners().size(), 0);
  out.matched_b.assign(b.corners().size(), 0);
  for (size_t i = 0; i < ab.size(); ++i) {
    if (!ab[i] || !ba[*ab[i]] || *ba[*ab[i]] != i) continue;
    const uint32_t va = a.corners()[i].vertex, vb = b.corners()[*ab[i]].vertex;
    out.pairs.push_back(MatchedCorner{
        va, vb, InfNorm(Sub(a.arrays().positions[va], b.arrays().positions[vb]))});
    out.matched_a[i] = 1;
    out.matched_b[*ab[i]] = 1;
  }
  return out;
}

// The segments of one side's curves, for nearest-curve queries.
class CurveIndex {
 public:
  explicit CurveIndex(const Side& side) : side_(side) {
    std::vector<Box3> boxes;
    for (size_t c = 0; c < side.curves().size(); ++c) {
      const FeatureCurve& curve = side.curves()[c];
      Side::ForEachChainEdge(curve, [&](uint32_t u, uint32_t v) {
        segments_.push_back(Segment{static_cast<int>(c), u, v});
        boxes.push_back(Box3::Segment(side.arrays().positions[u],
                                      side.arrays().positions[v]));
      });
    }
    tree_ = std::make_unique<BoxTree>(std::move(boxes));
  }

  struct Nearest {
    int curve = -1;
    Vec point{};
    double distance = kInf;  // Euclidean.
    double edge_length = 0;  // Of the segment holding `point`.
  };
  std::optional<Nearest> Find(const Vec& p) const {
    const auto& pos = side_.arrays().positions;
    auto dist = [&](int s) {
      const Segment& g = segments_[s];
      const double t = ClosestParameter(p, pos[g.u], pos[g.v]);
      return Norm(Sub(p, Lerp(pos[g.u], pos[g.v], t)));
    };
    const auto hit = tree_->Nearest(p, dist);
    if (!hit) return std::nullopt;
    const Segment& g = segments_[hit->item];
    Nearest n;
    n.curve = g.curve;
    n.point = Lerp(pos[g.u], pos[g.v], ClosestParameter(p, pos[g.u], pos[g.v]));
    n.distance = hit->distance;
    n.edge_length = Norm(Sub(pos[g.u], pos[g.v]));
    return n;
  }

 private:
  struct Segment {
    int curve;
    uint32_t u, v;
  };
  const Side& side_;
  std::vector<Segment> segments_;
  std::unique_ptr<BoxTree> tree_;
};

// A curve's strength and test point (see MatchFeatures).
struct Probe {
  double strength = 0;  // Face angle of its strongest edge, radians.
  double length = 0;
  Vec point{};          // Midpoint of the chosen edge.
  double edge_length = 0;
};

Probe MakeProbe(const Side& side, const FeatureCurve& curve) {
  struct ChainEdge {
    uint32_t u, v;
    double angle;
  };
  std::vector<ChainEdge> edges;
  Side::ForEachChainEdge(curve, [&](uint32_t u, uint32_t v) {
    edges.push_back(ChainEdge{u, v, side.FaceAngle(u, v)});
  });
  Probe probe;
  if (edges.empty()) return probe;
  const auto& pos = side.arrays().positions;
  for (const ChainEdge& e : edges) {
    probe.strength = std::max(probe.strength, e.angle);
    probe.length += Norm(Sub(pos[e.u], pos[e.v]));
  }
  const double middle = 0.5 * static_cast<double>(edges.size() - 1);
  size_t chosen = 0;
  double chosen_off = kInf;
  for (size_t i = 0; i < edges.size(); ++i) {
    if (edges[i].angle < probe.strength - kStrengthTieRad) continue;
    const double off = std::fabs(static_cast<double>(i) - middle);
    if (off < chosen_off) {
      chosen_off = off;
      chosen = i;
    }
  }
  probe.point = Lerp(pos[edges[chosen].u], pos[edges[chosen].v], 0.5);
  probe.edge_length = Norm(Sub(pos[edges[chosen].u], pos[edges[chosen].v]));
  return probe;
}

class StageClock {
 public:
  StageClock(const RunControl& control, std::vector<StageTiming>& timings)
      : control_(control), timings_(timings) {}
  absl::Status Start(const char* stage, double fraction) {
    Close();
    RIDGELINE_RETURN_IF_ERROR(Check());
    if (control_.progress) control_.progress(stage, fraction);
    stage_ = stage;
    started_ = absl::Now();
    return absl::OkStatus();
  }
  absl::Status Check() const {
    return control_.stop != nullptr ? control_.stop->Check()
                                    : absl::OkStatus();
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

void SortUnmatchedCorners(std::vector<UnmatchedCorner>& v) {
  // A vertex judged twice keeps its standing verdict.
  std::stable_sort(v.begin(), v.end(),
                   [](const UnmatchedCorner& x, const UnmatchedCorner& y) {
                     return std::tie(x.vertex, x.removed) <
                            std::tie(y.vertex, y.removed);
                   });
  v.erase(std::unique(v.begin(), v.end(),
                      [](const UnmatchedCorner& x, const UnmatchedCorner& y) {
                        return x.vertex == y.vertex;
                      }),
          v.end());
}

}  // namespace

const char* UnmatchedReasonName(UnmatchedReason reason) {
  switch (reason) {
    case UnmatchedReason::kNoCornerWithinTolerance:
      return "no_corner_within_tolerance";
    case UnmatchedReason::kNoCurveWithinTolerance:
      return "no_curve_within_tolerance";
    case UnmatchedReason::kCloserCurveInOwnMesh:
      return "closer_curve_in_own_mesh";
    case UnmatchedReason::kPartnerTaken:
      return "partner_taken";
    case UnmatchedReason::kCurveRemoved:
      return "curve_removed";
  }
  return "unknown";
}

absl::Status ValidateMatchOptions(const MatchOptions& options) {
  auto positive = [](const char* field, double v) {
    if (std::isfinite(v) && v > 0) return absl::OkStatus();
    return absl::InvalidArgumentError(
        absl::StrCat(field, " must be finite and > 0, got ", v));
  };
  RIDGELINE_RETURN_IF_ERROR(
      positive("corner_tolerance_rel", options.corner_tolerance_rel));
  return positive("curve_tolerance_rel", options.curve_tolerance_rel);
}

absl::StatusOr<MatchResult> MatchFeatures(const MeshArrays& mesh_a,
                                          const DetectionResult& detection_a,
                                          const MeshArrays& mesh_b,
                                          const DetectionResult& detection_b,
                                          const MatchOptions& options,
                                          const RunControl& control) {
  RIDGELINE_RETURN_IF_ERROR(ValidateMatchOptions(options));
  MatchResult result;
  result.options = options;
  StageClock clock(control, result.timings);

  RIDGELINE_RETURN_IF_ERROR(clock.Start("prepare", 0.0));
  Side a(mesh_a, detection_a, "a", control.stop);
  RIDGELINE_RETURN_IF_ERROR(a.Prepare(control.stop));
  RIDGELINE_RETURN_IF_ERROR(clock.Check());
  Side b(mesh_b, detection_b, "b", control.stop);
  RIDGELINE_RETURN_IF_ERROR(b.Prepare(control.stop));
  Side* sides[2] = {&a, &b};
  MatchSide* out[2] = {&result.a, &result.b};

  // Step 1: 0-features. Removing false turns merges curves, which moves no
  // other corner, but loop until nothing changes all the same.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("corners", 0.3));
  for (;;) {
    RIDGELINE_RETURN_IF_ERROR(clock.Check());
    ++result.stats.corner_rounds;
    const CornerPairs pairs = MatchCorners(a, b, options.corner_tolerance_rel);
    bool changed = false;
    for (int s = 0; s < 2; ++s) {
      const std::vector<uint8_t>& matched = s == 0 ? pairs.matched_a
                                                   : pairs.matched_b;
      std::vector<uint32_t> false_corners;
      for (size_t i = 0; i < matched.size(); ++i) {
        const Corner& c = sides[s]->corners()[i];
        if (matched[i] || (c.rank != 0 && c.rank != 2)) continue;
        false_corners.push_back(c.vertex);
        out[s]->unmatched_corners.push_back(UnmatchedCorner{
            c.vertex, c.rank, c.kind,
            UnmatchedReason::kNoCornerWithinTolerance, true});
      }
      if (false_corners.empty()) continue;
      sides[s]->MarkFalseCorners(false_corners);
      sides[s]->Redo();
      changed = true;
    }
    if (!changed) break;
  }
  // The corners as step 2 found them, to tell which ones it took away.
  const std::vector<Corner> corners_before[2] = {a.corners(), b.corners()};

  // Step 2: 1-features, strongest first; each false one removed before the
  // next is judged.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("curves", 0.5));
  std::vector<std::pair<uint32_t, uint32_t>> curve_pairs;  // (a, b) indices.
  std::vector<std::pair<uint32_t, double>> pair_distance;  // By curve_pairs.
  for (;;) {
    RIDGELINE_RETURN_IF_ERROR(clock.Check());
    ++result.stats.curve_rounds;
    const CurveIndex index[2] = {CurveIndex(a), CurveIndex(b)};
    struct Entry {
      int side;
      uint32_t curve;
      Probe probe;
    };
    std::vector<Entry> order;
    for (int s = 0; s < 2; ++s) {
      for (size_t c = 0; c < sides[s]->curves().size(); ++c) {
        order.push_back(Entry{s, static_cast<uint32_t>(c),
                              MakeProbe(*sides[s], sides[s]->curves()[c])});
      }
    }
    std::sort(order.begin(), order.end(), [](const Entry& x, const Entry& y) {
      return std::make_tuple(-x.probe.strength, -x.probe.length, x.side,
                             x.curve) < std::make_tuple(-y.probe.strength,
                                                        -y.probe.length,
                                                        y.side, y.curve);
    });
    std::vector<int> partner[2] = {
        std::vector<int>(a.curves().size(), -1),
        std::vector<int>(b.curves().size(), -1)};
    curve_pairs.clear();
    pair_distance.clear();
    std::vector<UnmatchedCurve> taken[2];
    bool removed = false;
    for (const Entry& e : order) {
      const int s = e.side, o = 1 - e.side;
      if (partner[s][e.curve] >= 0) continue;
      const FeatureCurve& gamma = sides[s]->curves()[e.curve];
      UnmatchedCurve verdict;
      verdict.curve = gamma;
      verdict.curve.front_corner.reset();
      verdict.curve.back_corner.reset();
      const auto tau = index[o].Find(e.probe.point);
      bool is_false = true;
      if (!tau) {
        verdict.reason = UnmatchedReason::kNoCurveWithinTolerance;
      } else {
        const double d = InfNorm(Sub(e.probe.point, tau->point));
        verdict.distance = d;
        const double tol = options.curve_tolerance_rel *
                           std::max(e.probe.edge_length, tau->edge_length);
        if (d > tol) {
          verdict.reason = UnmatchedReason::kNoCurveWithinTolerance;
        } else {
          // Mutual: gamma is its own mesh's curve nearest to q (ties pass).
          const auto own = index[s].Find(tau->point);
          const Polyline line =
              MakePolyline(gamma, sides[s]->arrays());
          const double own_d = Project(line, tau->point).second;
          if (own && own->curve != static_cast<int>(e.curve) &&
              own_d > own->distance) {
            verdict.reason = UnmatchedReason::kCloserCurveInOwnMesh;
          } else if (partner[o][tau->curve] >= 0) {
            verdict.reason = UnmatchedReason::kPartnerTaken;
            verdict.index = e.curve;
            is_false = false;
            taken[s].push_back(verdict);
            continue;
          } else {
            partner[s][e.curve] = tau->curve;
            partner[o][tau->curve] = static_cast<int>(e.curve);
            const uint32_t ca = s == 0 ? e.curve : tau->curve;
            const uint32_t cb = s == 0 ? tau->curve : e.curve;
            curve_pairs.emplace_back(ca, cb);
            pair_distance.emplace_back(ca, d);
            continue;
          }
        }
      }
      if (is_false) {
        verdict.removed = true;
        out[s]->removed_edges += sides[s]->RemoveCurve(gamma);
        out[s]->unmatched_curves.push_back(std::move(verdict));
        sides[s]->Redo();
        removed = true;
        break;
      }
    }
    if (!removed) {
      for (int s = 0; s < 2; ++s) {
        for (UnmatchedCurve& u : taken[s]) {
          out[s]->unmatched_curves.push_back(std::move(u));
        }
      }
      break;
    }
  }

  // Step 3: the final pairs and correspondences.
  RIDGELINE_RETURN_IF_ERROR(clock.Start("correspondence", 0.8));
  const CornerPairs pairs = MatchCorners(a, b, options.corner_tolerance_rel);
  result.corners = pairs.pairs;
  for (int s = 0; s < 2; ++s) {
    const std::vector<uint8_t>& matched = s == 0 ? pairs.matched_a
                                                 : pairs.matched_b;
    const std::vector<Corner>& now = sides[s]->corners();
    for (size_t i = 0; i < now.size(); ++i) {
      if (matched[i]) continue;
      out[s]->unmatched_corners.push_back(
          UnmatchedCorner{now[i].vertex, now[i].rank, now[i].kind,
                          UnmatchedReason::kNoCornerWithinTolerance, false});
    }
    for (const Corner& c : corners_before[s]) {
      const bool still = std::binary_search(
          now.begin(), now.end(), c,
          [](const Corner& x, const Corner& y) { return x.vertex < y.vertex; });
      if (still) continue;
      out[s]->unmatched_corners.push_back(UnmatchedCorner{
          c.vertex, c.rank, c.kind, UnmatchedReason::kCurveRemoved, true});
    }
    SortUnmatchedCorners(out[s]->unmatched_corners);
    out[s]->corners = now;
    out[s]->curves = sides[s]->curves();
  }
  std::sort(curve_pairs.begin(), curve_pairs.end());
  std::sort(pair_distance.begin(), pair_distance.end());
  for (size_t k = 0; k < curve_pairs.size(); ++k) {
    if (k % 64 == 0) RIDGELINE_RETURN_IF_ERROR(clock.Check());
    const auto [ca, cb] = curve_pairs[k];
    MatchedCurve m;
    m.curve_a = ca;
    m.curve_b = cb;
    m.distance = pair_distance[k].second;
    const FeatureCurve& ga = a.curves()[ca];
    const FeatureCurve& gb = b.curves()[cb];
    Correspond(MakePolyline(ga, mesh_a), ga.closed, MakePolyline(gb, mesh_b),
               gb.closed, m);
    result.curves.push_back(std::move(m));
  }
  clock.Close();
  if (control.progress) control.progress("done", 1.0);
  return result;
}

}  // namespace ridgeline
