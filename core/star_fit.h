#ifndef RIDGELINE_CORE_STAR_FIT_H_
#define RIDGELINE_CORE_STAR_FIT_H_

#include <limits>

#include "core/straight_lines.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// How far a vertex and its neighbours lie off one smooth surface
// (docs/DETECTOR.md, "Local noise"; DetectOptions::Rules::fitted_noise).
//
// A tessellation of a smooth CAD surface puts every vertex on the surface,
// however its triangles are cut: an unstructured (Delaunay, MeshAdapt) mesh
// of a coarse cylinder has diagonals that bend both ways by several
// degrees, yet its corners lie on the cylinder. Noise moves the vertices
// off it. So the points of the vertex's star are fitted by least squares
// with one quadric surface: the vertex, its neighbours and, at
// kStarFitOuterWeight, its neighbours' neighbours (the one-ring alone
// leaves nine terms free on a valence-6 star). The residual is the RMS of the
// fit's misses at the vertex and its neighbours, in mean edge lengths at the
// vertex: the unit the noise is measured in (noise of 1% of the edges reads
// 0.004-0.01).
//
// The surface is implicit, z + c . (1, x, y, x^2, y^2, x y, z^2, x z,
// y z) = 0 in the frame of the vertex's normal: a plane, cylinder, cone or
// sphere fits exactly however coarse the mesh (a quadric height field
// h(x, y) missed a 16-gon sphere's vertices by 0.017). The three terms in z are
// damped by kStarFitCurlRidge per point: left free they fit two parallel
// planes, and noise that moves each vertex the same distance one way or the
// other lies on two such planes. Points that miss the first fit by more than
// kStarFitTrim times the median miss (another surface across a crease
// near the vertex) are dropped and the fit made again; a crease in the
// star itself still reads large (a cube's edge about 0.013).
//
// With `lines` (straight_lines.h), neighbours are taken past line points,
// as local noise takes them: a 1-to-4 split puts a line point in the middle
// of every bent edge, on the chord and off the curved surface, and the
// split mesh must read as the whole one. `vertex` must be no line point.
//
// Returns +infinity where no fit is made: a boundary vertex, a vertex or
// neighbour of valence above kStarFitMaxValence (which keeps the cost
// O(kStarFitMaxValence^2) per vertex), a degenerate star, or a singular
// fit.
inline constexpr double kStarFitOuterWeight = 1.0;
inline constexpr int kStarFitMaxValence = 16;
inline constexpr double kStarFitCurlRidge = 1e-3;
inline constexpr double kStarFitTrim = 3.0;
double StarFitResidual(const TriMesh& mesh, int vertex,
                       const StraightLines* lines = nullptr,
                       double outer_weight = kStarFitOuterWeight,
                       double curl_ridge = kStarFitCurlRidge);

inline constexpr double kNoFit = std::numeric_limits<double>::infinity();

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_STAR_FIT_H_
