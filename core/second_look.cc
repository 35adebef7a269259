#include "core/second_look.h"

#include <algorithm>

#include "core/falseness.h"
#include "core/status_macros.h"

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
  if (2 * static_cast<int>(s.edges.size()) < short_length_edges &&
      !known[s.vertices.front()] && !known[s.vertices.back()]) {
    return false;
  }
  s.corner_front =
      s.corner_front || curve_ends_[s.vertices.front()] >= kCurveEndsForCorner;
  s.corner_back =
      s.corner_back || curve_ends_[s.vertices.back()] >= kCurveEndsForCorner;
  static const std::vector<uint8_t> kNoFeatures;
  return !IsShortFalse(s, known, defect_strength, short_length_edges) &&
         !IsLongFalse(mesh, s, known, defect_strength, crease_angle,
                      parallel_curves ? features.feature() : kNoFeatures,
                      crisp) &&
         !(rungs && IsRung(mesh, s, crease_angle, features.feature()));
}

absl::StatusOr<int64_t> SecondLook::Run(
    const TriMesh& mesh, const std::vector<double>& crease_angle,
    int short_length_edges, bool parallel_curves, bool rungs,
    const std::vector<uint8_t>& crisp, AngleDefectStrength& defect_strength,
    AssertedFeatures& features, const StopToken* stop) {
  int64_t asserted = 0;
  for (bool changed = true; changed;) {
    changed = false;
    if (stop != nullptr) RIDGELINE_RETURN_IF_ERROR(stop->Check());
    for (Subcurve& s : dropped_short_) {
      if (s.edges.empty() || features.feature()[s.edges.front()]) continue;
      if (!Passes(mesh, crease_angle, short_length_edges, parallel_curves,
                  rungs, crisp, defect_strength, features, s)) {
        continue;
      }
      features.AssertSubcurve(s);
      ++asserted;
      changed = true;
    }
  }
  return asserted;
}

}  // namespace ridgeline
