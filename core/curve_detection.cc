#include "core/curve_detection.h"

#include <algorithm>
#include <array>

#include "core/angles.h"
#include "core/curve_breaking.h"
#include "core/curve_growing.h"
#include "core/falseness.h"
#include "core/fitted_creases.h"
#include "core/lone_crease.h"
#include "core/piece_spans.h"
#include "core/ring_folds.h"
#include "core/sector_corners.h"
#include "core/smooth_folds.h"
#include "core/status_macros.h"
#include "core/trihedral_corners.h"
#include "core/turn_corners.h"
#include "core/turned_sectors.h"

namespace ridgeline {
namespace {

// `s`'s size for short-falseness (core/falseness.h, 0: its edges): the
// larger of its edges and its length in `in.edge_length_unit` (with
// edge_samples, edge by edge: PieceSamples). When an end
// lies in local noise, its edges alone, counted past line points with
// piece_spans (core/piece_spans.h): there a fragment's length says nothing
// about a tessellator's spacing (a noisy height field's fragments read
// long), and its count doubled when a 1-to-4 split halved its edges.
// With samples_per_span, a clean-ended piece through line points (more
// than one span, fewer spans than edges) counts its samples per span:
// split, its samples double with its edges and its spans do not, so the
// size is the whole mesh's (docs/DETECTOR.md, "Samples per span").
double CleanLengthInEdges(const CurveInputs& in, const Subcurve& s) {
  if (in.edge_length_unit == nullptr) return 0;
  const bool noisy = in.growing.Noisy(s.vertices.front()) ||
                     in.growing.Noisy(s.vertices.back());
  // Every size below on clean ground is at least the edge count (or 0,
  // read as the count), and a piece of 2 l edges is not short whatever its
  // ends (at most two weak): its verdict needs no unit, so the mesh's median
  // is not asked. Not so for a piece sized per span, which may be less.
  const int n = static_cast<int>(s.edges.size());
  const bool per_span = !noisy && in.thresholds.rules.samples_per_span &&
                        in.thresholds.rules.edge_samples;
  const int spans = per_span ? PieceSpans(in.mesh, in.face_angle, s) : n;
  const bool through_lines = spans > 1 && spans < n;
  if (!noisy && !through_lines &&
      n >= 2 * std::max(0, in.thresholds.short_length_edges)) {
    return static_cast<double>(n);
  }
  const double unit = in.edge_length_unit->Get();
  if (!(unit > 0)) return 0;
  if (noisy) {
    return in.thresholds.rules.piece_spans
               ? PieceSpans(in.mesh, in.face_angle, s)
               : 0;
  }
  if (in.thresholds.rules.edge_samples) {
    const double samples = PieceSamples(in.mesh, s, unit);
    return through_lines ? samples * spans / n : samples;
  }
  return std::max(static_cast<double>(s.edges.size()),
                  PieceLengthInEdges(in.mesh, s, unit));
}

// Is every edge of `s` a uniform circle's chord?
bool OnCircle(const CurveInputs& in, const Subcurve& s) {
  if (in.circle == nullptr) return false;
  for (int e : s.edges) {
    if (!(*in.circle)[e]) return false;
  }
  return true;
}

// Figure 7, lines 9-11, for the pieces of one grown curve: every piece is
// judged against the features known before the curve, so the verdicts do
// not depend on the order of its pieces.
void FilterAndAssert(const CurveInputs& in, const std::vector<Subcurve>& pieces,
                     AssertedFeatures& features, SecondLook* second_look,
                     DetectStats& stats) {
  const DetectorThresholds& t = in.thresholds;
  static const std::vector<uint8_t> kNoFeatures;
  const std::vector<uint8_t>& beside =
      t.rules.parallel_curves ? features.feature() : kNoFeatures;
  std::vector<const Subcurve*> kept;
  for (const Subcurve& s : pieces) {
    const int short_edges =
        in.ring_folded != nullptr &&
                RingFoldedPiece(s.edges, *in.ring_folded, in.crease_angle)
            ? std::min(t.short_length_edges, kRingFoldShortEdges)
            : t.short_length_edges;
    if (IsShortFalse(s, features.known(), in.defect_strength, short_edges, true,
                     CleanLengthInEdges(in, s)) &&
        !(t.rules.lone_creases &&
          IsLoneCrease(in.mesh, s, in.crease_angle, in.growing))) {
      ++stats.dropped_short;
      if (second_look != nullptr) second_look->Keep(s);
    } else if ((IsLongFalse(
                    in.mesh, s, features.known(), in.defect_strength,
                    in.crease_angle, beside, in.crisp,
                    t.rules.near_past_lines ? &in.face_angle : nullptr) &&
                !(in.fitted != nullptr && t.rules.fitted_creases &&
                  FittedAlong(in.mesh, *in.fitted, s.edges))) ||
               (in.fitted != nullptr && t.rules.smooth_folds &&
                !OnCircle(in, s) &&
                SmoothFoldAlong(in.mesh, *in.fitted, s.edges,
                                t.face_angle.upper_rad,
                                t.rules.cornered_folds)) ||
               (t.rules.rungs &&
                IsRung(in.mesh, s, in.crease_angle, features.feature(),
                       in.between_planes))) {
      ++stats.dropped_long;
    } else {
      kept.push_back(&s);
      continue;
    }
    for (int e : s.edges) {
      if (features.IsFeatureByDefinition(e)) features.AssertEdge(e);
    }
  }
  for (const Subcurve* s : kept) features.AssertSubcurve(*s);
}

// Figure 7, lines 3-11, for one seed.
void DetectCurveAt(const CurveInputs& in, int seed,
                   std::vector<uint8_t>& visited, AssertedFeatures& features,
                   SecondLook* second_look, DetectStats& stats) {
  const DetectorThresholds& t = in.thresholds;
  auto known_or_strong = [&](int v) {
    return features.known()[v] != 0 || in.defect_strength.IsStrong(v);
  };
  auto thresholds_at = [&](int v) { return in.growing.At(v); };
  const GrownCurve gamma =
      GrowCurve(in.mesh, in.crease_angle, thresholds_at, seed, visited,
                known_or_strong, in.hubs, in.continuation,
                t.rules.relaxed_past_lines ? &in.face_angle : nullptr,
                t.rules.corner_stops);
  if (gamma.edges.size() > 1) ++stats.curves_grown;
  stats.relaxed_steps += gamma.relaxed_steps;
  std::vector<Subcurve> pieces = BreakAtStrongVertices(
      in.mesh, gamma, t.edge_angle,
      t.rules.wide_curve_strength ? kCurveNeighbourhood : 1,
      t.rules.strength_past_lines ? &in.face_angle : nullptr);
  // The ends where the curve turned sharply, before the turn rule asks
  // them for defect (core/turned_sectors.h).
  const std::vector<std::array<bool, 2>> turned =
      t.rules.turned_sectors && in.face_normal != nullptr
          ? CornerEnds(pieces)
          : std::vector<std::array<bool, 2>>();
  if (t.rules.turn_corners) {
    KeepTurnCornersWithDefect(in.angle_defect, t.angle_defect.lower_rad,
                              pieces);
  } else {
    ClearTurnCorners(pieces);
  }
  if (t.rules.trihedral_corners) {
    const double defect_floor =
        t.rules.small_defect_corners
            ? std::min(t.angle_defect.lower_rad,
                       kSmallCornerDefectDeg * kRadPerDeg)
            : t.angle_defect.lower_rad;
    MarkTrihedralCorners(in.mesh, in.crease_angle, in.face_angle,
                         t.face_angle.upper_rad, in.angle_defect, defect_floor,
                         pieces, t.rules.three_edge_corners);
  }
  if (in.face_normal != nullptr && t.rules.sector_corners) {
    MarkSectorCorners(
        in.mesh, in.crease_angle, in.face_angle, *in.face_normal,
        t.face_angle.upper_rad, in.angle_defect,
        std::min(t.angle_defect.lower_rad, kSmallCornerDefectDeg * kRadPerDeg),
        pieces);
  }
  if (!turned.empty()) {
    MarkTurnedSectorCorners(
        in.mesh, in.crease_angle, in.face_angle, *in.face_normal,
        t.face_angle.upper_rad, in.angle_defect,
        std::min(t.angle_defect.lower_rad, kSmallCornerDefectDeg * kRadPerDeg),
        turned, pieces);
  }
  if (second_look != nullptr) second_look->CountCurveEnds(pieces);
  stats.subcurves += static_cast<int64_t>(pieces.size());
  FilterAndAssert(in, pieces, features, second_look, stats);
}

}  // namespace

absl::Status DetectCurves(const CurveInputs& in, const std::vector<int>& seeds,
                          const StageClock& clock, AssertedFeatures& features,
                          SecondLook* second_look, DetectStats& stats) {
  std::vector<uint8_t> visited(in.mesh.n_edges(), 0);
  for (size_t i = 0; i < seeds.size(); ++i) {
    if (i % kSeedsPerCheck == 0 && i > 0) {
      RIDGELINE_RETURN_IF_ERROR(clock.Check());
      clock.Progress("curves", 0.6 + 0.3 * static_cast<double>(i) /
                                         static_cast<double>(seeds.size()));
    }
    if (visited[seeds[i]]) continue;
    ++stats.seeds;
    DetectCurveAt(in, seeds[i], visited, features, second_look, stats);
  }
  return absl::OkStatus();
}

}  // namespace ridgeline
