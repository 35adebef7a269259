#include "core/second_look.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "core/edge_strength.h"
#include "core/falseness.h"
#include "core/hub_index.h"
#include "core/lone_crease.h"
#include "core/piece_spans.h"
#include "core/status_macros.h"
#include "core/turned_ends.h"

namespace ridgeline {

SecondLook::SecondLook(int vertices) : curve_ends_(vertices, 0) {}

void SecondLook::CountCurveEnds(const std::vector<Subcurve>& pieces) {
  std::vector<int> ends;
  for (const Subcurve& s : pieces) {
    if (s.closed) continue;
    ends.push_back(s.vertices.front());
    ends.push_back(s.vertices.back());
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  for (int v : ends) {
    if (curve_ends_[v] < 255) ++curve_ends_[v];
  }
}

bool SecondLook::Passes(const TriMesh& mesh,
                        const std::vector<double>& crease_angle,
                        int short_length_edges, bool parallel_curves,
                        bool rungs, const std::vector<uint8_t>& crisp,
                        AngleDefectStrength& defect_strength,
                        const AssertedFeatures& features, Subcurve& s) const {
  const std::vector<uint8_t>& known = features.known();
  const int count = span_angle_ != nullptr ? PieceSpans(mesh, *span_angle_, s)
                                           : static_cast<int>(s.edges.size());
  if (2 * count < short_length_edges && !known[s.vertices.front()] &&
      !known[s.vertices.back()]) {
    return false;
  }
  auto corner = [&](int v) {
    return curve_ends_[v] >= kCurveEndsForCorner ||
           (!turned_.empty() && turned_[v]);
  };
  s.corner_front = s.corner_front || corner(s.vertices.front());
  s.corner_back = s.corner_back || corner(s.vertices.back());
  static const std::vector<uint8_t> kNoFeatures;
  return !(IsShortFalse(s, known, defect_strength, short_length_edges, true,
                        span_angle_ != nullptr ? count : 0) &&
           !(lone_growing_ != nullptr &&
             IsLoneHead(mesh, s, crease_angle, *lone_growing_, known))) &&
         !IsLongFalse(mesh, s, known, defect_strength, crease_angle,
                      parallel_curves ? features.feature() : kNoFeatures,
                      crisp) &&
         !(rungs && IsRung(mesh, s, crease_angle, features.feature()));
}

namespace {

// The halfedge of `s`'s last (`back`) or first edge that arrives at that
// end. O(1): read off the piece's own edge, not found by scanning a star
// (the piece's next-to-last vertex may be a hub).
TriMesh::HalfedgeHandle ArrivingAtEnd(const TriMesh& mesh, const Subcurve& s,
                                      bool back) {
  const int edge = back ? s.edges.back() : s.edges.front();
  const int end = back ? s.vertices.back() : s.vertices.front();
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(edge), 0);
  return mesh.to_vertex_handle(h).idx() == end
             ? h
             : mesh.opposite_halfedge_handle(h);
}

// How many asserted feature edges meet at vertex v.
int FeatureRank(const TriMesh& mesh, const AssertedFeatures& features, int v) {
  int rank = 0;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(v))) {
    rank += features.feature()[mesh.edge_handle(h).idx()] ? 1 : 0;
  }
  return rank;
}

// `t`'s vertices and edges, oriented to start at its end `w`.
void OrientFrom(int w, Subcurve& t) {
  if (t.vertices.front() == w) return;
  std::reverse(t.vertices.begin(), t.vertices.end());
  std::reverse(t.edges.begin(), t.edges.end());
  std::swap(t.corner_front, t.corner_back);
}

// Appends `edge` to w, then `join` (oriented to start at w) if any, at the
// back of `s` (or, mirrored, at its front).
void Append(int edge, int w, const Subcurve* join, bool back, Subcurve& s) {
  Subcurve tail;
  if (join != nullptr) {
    tail = *join;
    OrientFrom(w, tail);
  } else {
    tail.vertices = {w};
  }
  tail.edges.insert(tail.edges.begin(), edge);
  if (!back) {
    std::reverse(s.vertices.begin(), s.vertices.end());
    std::reverse(s.edges.begin(), s.edges.end());
    std::swap(s.corner_front, s.corner_back);
  }
  s.vertices.insert(s.vertices.end(), tail.vertices.begin(),
                    tail.vertices.end());
  s.edges.insert(s.edges.end(), tail.edges.begin(), tail.edges.end());
  s.corner_back = join != nullptr && tail.corner_back;
  if (!back) {
    std::reverse(s.vertices.begin(), s.vertices.end());
    std::reverse(s.edges.begin(), s.edges.end());
    std::swap(s.corner_front, s.corner_back);
  }
}

}  // namespace

bool SecondLook::GapStep(const TriMesh& mesh,
                         const std::vector<double>& crease_angle,
                         const GrowingThresholds& growing,
                         const AssertedFeatures& features, const Subcurve& s,
                         bool back, int short_length_edges, int& edge, int& w,
                         const Subcurve*& join) const {
  const std::vector<uint8_t>& known = features.known();
  const size_t n = s.vertices.size();
  const int end = back ? s.vertices[n - 1] : s.vertices[0];
  const int other = back ? s.vertices[0] : s.vertices[n - 1];
  // No step at or into a hub: its star would be scanned once for every
  // piece ending there (quadratic in its valence, ridgeline-bench --hubs).
  if (known[end] || !growing.Noisy(end) ||
      HubIndex::IsHub(mesh, TriMesh::VertexHandle(end))) {
    return false;
  }
  const auto arriving = ArrivingAtEnd(mesh, s, back);
  const std::vector<EdgeCandidate> c =
      EdgeCandidates(mesh, crease_angle, arriving);
  if (c.empty()) return false;
  size_t best = 0;
  for (size_t i = 1; i < c.size(); ++i) {
    if (c[i].weighted > c[best].weighted) best = i;
  }
  const UrlThresholds t = growing.At(end);
  edge = mesh.edge_handle(c[best].leaving).idx();
  w = mesh.to_vertex_handle(c[best].leaving).idx();
  if (features.feature()[edge] || c[best].face_angle >= t.upper_rad ||
      !IsRThetaStrong(c, best, 1.0, t.lower_rad, t.straight_rad)) {
    return false;
  }
  join = nullptr;
  if (HubIndex::IsHub(mesh, TriMesh::VertexHandle(w))) return false;
  if (known[w]) return FeatureRank(mesh, features, w) == 1;
  if (!known[other] || static_cast<int>(s.edges.size()) < short_length_edges) {
    return false;
  }
  const auto range = std::equal_range(
      ends_.begin(), ends_.end(), std::make_pair(w, -1),
      [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto it = range.first; it != range.second; ++it) {
    const Subcurve& piece = dropped_short_[it->second];
    if (&piece == &s || features.feature()[piece.edges.front()] ||
        static_cast<int>(piece.edges.size()) < short_length_edges) {
      continue;
    }
    const bool shares =
        std::any_of(piece.vertices.begin(), piece.vertices.end(), [&](int u) {
          return u != w && std::find(s.vertices.begin(), s.vertices.end(), u) !=
                               s.vertices.end();
        });
    if (shares) continue;
    join = &piece;
    return true;
  }
  return false;
}

std::optional<Subcurve> SecondLook::WithGapSteps(
    const TriMesh& mesh, const std::vector<double>& crease_angle,
    const GrowingThresholds& growing, const AssertedFeatures& features,
    const Subcurve& s, int short_length_edges) const {
  if (s.closed || s.edges.empty()) return std::nullopt;
  Subcurve out = s;
  bool stepped = false;
  bool joined = false;
  for (bool back : {false, true}) {
    int edge = -1, w = -1;
    const Subcurve* join = nullptr;
    if (!GapStep(mesh, crease_angle, growing, features, out, back,
                 short_length_edges, edge, w, join)) {
      continue;
    }
    Append(edge, w, join, back, out);
    stepped = true;
    joined = joined || join != nullptr;
  }
  const std::vector<uint8_t>& known = features.known();
  if (!stepped || (!joined && !(known[out.vertices.front()] &&
                                known[out.vertices.back()]))) {
    return std::nullopt;
  }
  return out;
}

absl::StatusOr<int64_t> SecondLook::Run(
    const TriMesh& mesh, const std::vector<double>& crease_angle,
    int short_length_edges, bool parallel_curves, bool rungs,
    const std::vector<uint8_t>& crisp, AngleDefectStrength& defect_strength,
    AssertedFeatures& features, const StopToken* stop,
    const GrowingThresholds* growing) {
  ends_.clear();
  for (size_t i = 0; i < dropped_short_.size(); ++i) {
    const Subcurve& s = dropped_short_[i];
    if (s.closed || s.edges.empty()) continue;
    ends_.emplace_back(s.vertices.front(), static_cast<int>(i));
    ends_.emplace_back(s.vertices.back(), static_cast<int>(i));
  }
  std::sort(ends_.begin(), ends_.end());
  turned_.clear();
  if (turned_ends_ && growing != nullptr) {
    turned_ = FindTurnedEnds(mesh, dropped_short_, curve_ends_, *growing,
                             short_length_edges, crisp, clean_turned_ends_);
  }
  int64_t asserted = 0;
  for (bool changed = true; changed;) {
    changed = false;
    if (stop != nullptr) RIDGELINE_RETURN_IF_ERROR(stop->Check());
    for (Subcurve& s : dropped_short_) {
      if (s.edges.empty() || features.feature()[s.edges.front()]) continue;
      std::optional<Subcurve> stepped;
      if (growing != nullptr) {
        stepped = WithGapSteps(mesh, crease_angle, *growing, features, s,
                               short_length_edges);
      }
      Subcurve& judged = stepped.has_value() ? *stepped : s;
      if (!Passes(mesh, crease_angle, short_length_edges, parallel_curves,
                  rungs, crisp, defect_strength, features, judged)) {
        continue;
      }
      features.AssertSubcurve(judged);
      ++asserted;
      changed = true;
    }
  }
  return asserted;
}

}  // namespace ridgeline
