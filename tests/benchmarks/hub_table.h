#ifndef RIDGELINE_TESTS_BENCHMARKS_HUB_TABLE_H_
#define RIDGELINE_TESTS_BENCHMARKS_HUB_TABLE_H_

// ridgeline-bench's check that no stage is quadratic in a vertex's
// valence: every stage's CPU time on cones whose apex has a huge valence.

#include "core/mesh_arrays.h"

namespace ridgeline {

// A closed cone of `k` facets, its apex and base centre of valence k; with
// `star`, over a k-pointed star, so every spoke is a ridge or a valley
// arriving at the apex (a hub for curve growing).
MeshArrays HubCone(int k, bool star);

// HubCone's cone with its rim pleated in and out and jittered in height (by
// amounts proportional to the rim spacing, so every k looks alike): every
// spoke is noisy (local_noise.h) and three in four have the face angle of a
// noisy crisp contender (edge_contrast.h), whose floor asks for the noise
// level at the apex.
MeshArrays NoisyHubCone(int k);

// Each stage's CPU time on hub cones of valence kHubValence / 4 and
// kHubValence (smooth, star, noisy star): one linear in a vertex's valence
// takes about 4 times as long on the larger, one quadratic in it 16 times.
// Then crease gaps alone (core/crease_gaps.h) where every spoke of a bare
// hub is sharp and ends in an open end one edge from the apex, so every
// open end's search reaches the hub. Prints the tables (markdown, stdout;
// progress on stderr) and returns the largest ratio among stages of at
// least 1 ms on the larger (shorter ones are clock noise).
inline constexpr int kHubValence = 200000;
double PrintHubTable(int reps);

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_BENCHMARKS_HUB_TABLE_H_
