#ifndef RIDGELINE_CORE_NOISE_AMPLITUDE_H_
#define RIDGELINE_CORE_NOISE_AMPLITUDE_H_

#include <vector>

#include "absl/container/flat_hash_map.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// How far noise tilts the facets near a vertex, for the crisp floor on
// noisy ground (edge_contrast.h, DetectOptions::Rules::noise_scaled_floor;
// docs/DETECTOR.md, "Line averaging").
//
// The amplitude at a vertex is the kAmplitudeQuantile quantile of the face
// angles below kNoiseMaxDeg (local_noise.h: the edges noise is judged on) over
// the edges of its star and of its neighbours' stars (its two-ring of edges),
// the neighbours taken past line points (straight_lines.h), and a line
// point has the amplitude of its line's ends.
// Not the median of one star: where a vertex and its neighbours happen to be
// moved alike the star is flat while the noise around is full (plate_hole_64 at
// 3% noise has stars whose median reads 0 beside a facet line noise bent
// to 14.5 degrees), and a floor taken from that star let the line through as a
// crease. Over the two-ring the edges of one crease are a minority, and the
// upper quartile reads what the noise reaches, not what it happened to
// leave flat (the lower 60% quantile let the plate's facet line through at
// 3% again, and so did leaving out the edges from 8 degrees up at 5%).
// Flat edges (below kAmplitudeFlatDeg, local_noise.cc's flat) are left out
// too: a 1-to-4 split adds three flat edges inside every face, and with
// them the quartile of a split noisy mesh read lower than the whole mesh's
// (block.off split added 18 feature edges instead of 14); and so did the
// neighbours' stars when they were the split edges' midpoints (crank.off
// split added 352 instead of 340).
inline constexpr double kAmplitudeQuantile = 0.75;
inline constexpr double kAmplitudeFlatDeg = 0.5;

// The crisp floor on a noisy edge whose ends have amplitudes `a` and `b`
// (radians): kAmplitudeFloorFactor times the larger, between kCrispMinDeg
// (edge_contrast.h, the clean floor) and kNoisyCrispMinDeg
// (line_smoothing.h, the floor at the suite's 5% noise). At 1% noise the
// 18-degree chamfer's ring ends read 10-11 degrees in their line averages
// (the window runs past the chamfer's corner) and are needed to reach the
// corner; from 3% on the floor is kNoisyCrispMinDeg nearly everywhere, as
// before (at 1% over the eight seeds, 3.5 finds 218 of that ring's 320
// edges once flat edges are left out of the amplitude, 3 finds 286).
inline constexpr double kAmplitudeFloorFactor = 3.0;
double NoiseScaledCrispFloor(double a, double b);

// The amplitudes of many vertices of one mesh, each worked out once (a
// hub's spokes all ask for the hub's). Cost: O(valence^2) per vertex asked
// about, and O(kMaxLineSteps * valence) per neighbour to walk past line
// points. Not thread-safe; `mesh` and `face_angle` must outlive it.
class NoiseAmplitudes {
 public:
  NoiseAmplitudes(const TriMesh& mesh, const std::vector<double>& face_angle)
      : mesh_(mesh), face_angle_(face_angle) {}

  // The amplitude at `vertex` in radians; 0 where no edge is bent from
  // kAmplitudeFlatDeg up to below kNoiseMaxDeg.
  double At(int vertex);

 private:
  double OffLines(int vertex);

  const TriMesh& mesh_;
  const std::vector<double>& face_angle_;
  absl::flat_hash_map<int, double> amplitude_;
  std::vector<int> edges_;  // Scratch.
  std::vector<double> angles_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_NOISE_AMPLITUDE_H_
