#include "core/corner_matching.h"

#include <algorithm>
#include <optional>
#include <tuple>

#include "core/box_tree.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

// For each corner of `from`, the index of the corner of `to` nearest in
// infinity norm within the pair's tolerance (ties: smaller index), if any.
std::vector<std::optional<size_t>> NearestCorners(const MatchingMesh& from,
                                                  const MatchingMesh& to,
                                                  double tolerance_rel) {
  const std::vector<Corner>& fc = from.corners();
  const std::vector<Corner>& tc = to.corners();
  std::vector<Box3> boxes;
  boxes.reserve(tc.size());
  for (const Corner& c : tc) {
    boxes.push_back(Box3::Point(to.positions()[c.vertex]));
  }
  const BoxTree tree(std::move(boxes));
  std::vector<std::optional<size_t>> out(fc.size());
  for (size_t i = 0; i < fc.size(); ++i) {
    const Vec3& p = from.positions()[fc[i].vertex];
    const double h = from.local_length(fc[i].vertex);
    if (!(h < kInfiniteDistance)) continue;
    double best = kInfiniteDistance;
    tree.ForEachOverlapping(Box3::Around(p, tolerance_rel * h), [&](int j) {
      const double tol =
          tolerance_rel * std::min(h, to.local_length(tc[j].vertex));
      const double d = InfDistance(p, to.positions()[tc[j].vertex]);
      if (d > tol) return;
      if (d < best || (d == best && static_cast<size_t>(j) < *out[i])) {
        best = d;
        out[i] = static_cast<size_t>(j);
      }
    });
  }
  return out;
}

bool ByVertex(const Corner& x, const Corner& y) { return x.vertex < y.vertex; }

}  // namespace

CornerPairs MatchCorners(const MatchingMesh& a, const MatchingMesh& b,
                         double tolerance_rel) {
  const auto ab = NearestCorners(a, b, tolerance_rel);
  const auto ba = NearestCorners(b, a, tolerance_rel);
  CornerPairs out;
  out.matched_a.assign(a.corners().size(), 0);
  out.matched_b.assign(b.corners().size(), 0);
  for (size_t i = 0; i < ab.size(); ++i) {
    if (!ab[i] || !ba[*ab[i]] || *ba[*ab[i]] != i) continue;
    const uint32_t va = a.corners()[i].vertex;
    const uint32_t vb = b.corners()[*ab[i]].vertex;
    out.pairs.push_back(MatchedCorner{
        va, vb, InfDistance(a.positions()[va], b.positions()[vb])});
    out.matched_a[i] = 1;
    out.matched_b[*ab[i]] = 1;
  }
  return out;
}

std::vector<UnmatchedCorner> FalseCorners(const std::vector<Corner>& corners,
                                          const std::vector<uint8_t>& matched) {
  std::vector<UnmatchedCorner> out;
  for (size_t i = 0; i < matched.size(); ++i) {
    const Corner& c = corners[i];
    if (matched[i] || (c.rank != 0 && c.rank != 2)) continue;
    out.push_back(UnmatchedCorner{c.vertex, c.rank, c.kind,
                                  UnmatchedReason::kNoCornerWithinTolerance,
                                  /*removed=*/true});
  }
  return out;
}

absl::StatusOr<int64_t> RemoveFalseCorners(
    const std::array<MatchingMesh*, 2>& meshes,
    const std::array<MatchSide*, 2>& sides, double tolerance_rel,
    const StopToken* stop) {
  // Removing false turns merges curves, which moves no other corner, but
  // loop until nothing changes all the same.
  for (int64_t rounds = 1;; ++rounds) {
    RIDGELINE_RETURN_IF_ERROR(CheckStop(stop));
    const CornerPairs pairs =
        MatchCorners(*meshes[0], *meshes[1], tolerance_rel);
    bool changed = false;
    for (int s = 0; s < 2; ++s) {
      const std::vector<UnmatchedCorner> found = FalseCorners(
          meshes[s]->corners(), s == 0 ? pairs.matched_a : pairs.matched_b);
      if (found.empty()) continue;
      std::vector<uint32_t> vertices;
      for (const UnmatchedCorner& u : found) vertices.push_back(u.vertex);
      meshes[s]->MarkFalseCorners(vertices);
      meshes[s]->RebuildTopology();
      std::vector<UnmatchedCorner>& judged = sides[s]->unmatched_corners;
      judged.insert(judged.end(), found.begin(), found.end());
      changed = true;
    }
    if (!changed) return rounds;
  }
}

std::vector<UnmatchedCorner> FinalUnmatchedCorners(
    std::vector<UnmatchedCorner> judged, const std::vector<Corner>& before,
    const std::vector<Corner>& now, const std::vector<uint8_t>& matched) {
  for (size_t i = 0; i < now.size(); ++i) {
    if (matched[i]) continue;
    judged.push_back(UnmatchedCorner{now[i].vertex, now[i].rank, now[i].kind,
                                     UnmatchedReason::kNoCornerWithinTolerance,
                                     /*removed=*/false});
  }
  for (const Corner& c : before) {
    if (std::binary_search(now.begin(), now.end(), c, ByVertex)) continue;
    judged.push_back(UnmatchedCorner{c.vertex, c.rank, c.kind,
                                     UnmatchedReason::kCurveRemoved,
                                     /*removed=*/true});
  }
  // A vertex judged twice keeps its standing verdict.
  std::stable_sort(judged.begin(), judged.end(),
                   [](const UnmatchedCorner& x, const UnmatchedCorner& y) {
                     return std::tie(x.vertex, x.removed) <
                            std::tie(y.vertex, y.removed);
                   });
  judged.erase(
      std::unique(judged.begin(), judged.end(),
                  [](const UnmatchedCorner& x, const UnmatchedCorner& y) {
                    return x.vertex == y.vertex;
                  }),
      judged.end());
  return judged;
}

}  // namespace ridgeline
