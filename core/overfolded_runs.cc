#include "core/overfolded_runs.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

namespace ridgeline {
namespace {

// The median of `values` (moved from; upper median for an even count).
double Median(std::vector<double> values) {
  const auto mid = values.begin() + static_cast<long>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

void KeepWholeRuns(const std::vector<const RunCandidate*>& lines,
                   std::vector<int>& taken) {
  auto in = [&](int e) {
    return std::binary_search(taken.begin(), taken.end(), e);
  };
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> kept;
    for (const RunCandidate* l : lines) {
      if (!in(l->edge)) continue;
      bool whole = true;
      for (int g : l->side) whole &= g < 0 || in(g);
      if (whole) {
        kept.push_back(l->edge);
      } else {
        changed = true;
      }
    }
    std::sort(kept.begin(), kept.end());
    taken = std::move(kept);
  }
}

double FacetSagitta(double angle, double width) {
  return 0.5 * width * std::tan(0.25 * angle);
}

std::vector<int> OverfoldedEdges(const std::vector<RunCandidate>& candidates,
                                 const std::vector<double>& angle,
                                 const std::vector<uint8_t>* noisy_edge,
                                 double min_angle_rad) {
  std::vector<const RunCandidate*> lines;
  for (const RunCandidate& c : candidates) {
    if (noisy_edge == nullptr || !(*noisy_edge)[c.edge]) lines.push_back(&c);
  }
  std::vector<int> out;
  if (lines.size() < static_cast<size_t>(kMinOverfoldSample)) return out;
  std::vector<double> angles, sagittas;
  for (const RunCandidate* l : lines) {
    angles.push_back(angle[l->edge]);
    sagittas.push_back(FacetSagitta(angle[l->edge], l->width));
  }
  const double median_angle = Median(angles);
  const double median_sagitta = Median(sagittas);
  for (const RunCandidate* l : lines) {
    const double a = angle[l->edge];
    if (a >= min_angle_rad && a >= kOverfoldRatio * median_angle &&
        FacetSagitta(a, l->width) >= kOverfoldRatio * median_sagitta) {
      out.push_back(l->edge);
    }
  }
  std::sort(out.begin(), out.end());
  KeepWholeRuns(lines, out);
  return out;
}

void DropOverfolded(const std::vector<RunCandidate>& candidates,
                    const std::vector<double>& angle,
                    const std::vector<uint8_t>* noisy_edge,
                    double min_angle_rad, std::vector<int>& smooth_turning) {
  // Only the smooth-turning candidates speak for the mesh's facet lines.
  std::vector<RunCandidate> smooth;
  auto c = candidates.begin();
  for (int e : smooth_turning) {
    while (c != candidates.end() && c->edge < e) ++c;
    if (c != candidates.end() && c->edge == e) smooth.push_back(*c);
  }
  const std::vector<int> overfolded =
      OverfoldedEdges(smooth, angle, noisy_edge, min_angle_rad);
  if (overfolded.empty()) return;
  std::vector<int> kept;
  std::set_difference(smooth_turning.begin(), smooth_turning.end(),
                      overfolded.begin(), overfolded.end(),
                      std::back_inserter(kept));
  smooth_turning = std::move(kept);
}

}  // namespace ridgeline
