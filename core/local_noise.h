#ifndef RIDGELINE_CORE_LOCAL_NOISE_H_
#define RIDGELINE_CORE_LOCAL_NOISE_H_

#include <array>
#include <cstdint>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/status/statusor.h"
#include "core/measures.h"
#include "core/stop_token.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Where the mesh is noisy, judged from each vertex's own neighbourhood
// (docs/DETECTOR.md, "Local noise"): no mesh-wide statistic decides it, so
// a crisp chamfer keeps its clean-mesh rules however coarse or noisy other
// parts of the mesh are.
//
// Noise tilts facets at random, so the small edges near a noisy vertex bend
// both ways, and almost none is flat. Over a vertex and its neighbours, sum
// the face angles of the edges below kNoiseMaxDeg (sharp edges are what
// noise is judged beside, not noise) by convexity (EdgeConvexity) into P
// and N, and count them. The neighbourhood alternates when min(P, N) >=
// kNoiseBalance * max(P, N), (P + N) / count >= kNoiseAlternationDeg, and
// at least kNoiseBentFraction of them are bent (kFlatRad or more), and when
// a quarter of those vertices alternate on their own edges too. A clean
// export's planar fans and planar strip quads read 0 (float noise of far
// less than a degree), a strip of a cylinder, a cone or a crease bends one
// way only, and a narrow face between a convex and a concave strip is
// mostly flat. A vertex is noisy when its neighbourhood alternates or a
// neighbour's does: a crease through noise, and a chamfer two or three
// faces wide beside it, bend one way, while the noise on both sides of
// them does not; a crease vertex that kept the clean rules (ratio r) among
// noisy rivals stopped its curve there. An edge is noisy when either end
// is.
//
// With `fitted` (DetectOptions::Rules::fitted_noise), a vertex balances on
// its own edges only where its star also lies off one smooth surface
// (StarFitResidual above kNoiseFitMinResidual, core/star_fit.h): the
// diagonals of an unstructured mesh of a coarse cylinder balance too, but
// its vertices lie on the cylinder, and noise of 1% of the edges moves
// them off by more than this. With `regular` (DetectOptions::Rules::
// regular_stars), neither does a vertex whose star repeats at two of its
// neighbours (IsRegularStar, core/regular_stars.h): the rings of a clean
// coarse revolved round, whose diagonals balance and which is no quadric.
//
// With `crease_sides` > 0 (DetectOptions::Rules::crease_sides; theta_u),
// neither does a vertex on a shallow crease whose sides each bend one way:
// its edges of kNoiseMaxDeg or more, all under `crease_sides`, cut its star
// (in rotational order) into sides, and no side holds bent edges of both
// signs in balance. Noise tilts facets at random on each side of a crease;
// a clean crease between a convex and a concave surface (a chamfer cone
// meeting an oil groove's cylinder, tests/data/cad_holdout13's thrust
// washer) balances over the whole star only because its two sides are two
// surfaces. A theta_u-strong crease grows by the paper's rules whatever
// the reading, and the reading beside it is left as it was: a coarse dome's
// next facet ring is known for a round's by it (next facet rings,
// core/uniform_circles.h).
inline constexpr double kNoiseAlternationDeg = 1.0;
inline constexpr double kNoiseBalance = 0.25;
inline constexpr double kNoiseBentFraction = 0.6;
inline constexpr double kNoiseMaxDeg = 20.0;
inline constexpr double kNoiseFitMinResidual = 0.004;

// Edges flatter than this take no part in the alternation: a clean
// export's flat fans read float noise of about 1e-5 rad.
inline constexpr double kNoiseFlatDeg = 0.5;
// LocalNoise::not_flat is kept while at most one edge in this many is not
// flat: a clean mesh's few bends, not a noisy mesh's every edge.
inline constexpr int kNotFlatSparseShare = 8;

struct LocalNoise {
  std::vector<uint8_t> noisy_vertex;  // By vertex index, 0 / 1.
  std::vector<uint8_t> noisy_edge;    // By edge index, 0 / 1.
  int64_t noisy_vertices = 0;
  int64_t noisy_edges = 0;
  // With not_flat_known: every edge whose face angle is not below
  // kNoiseFlatDeg (NaN too), ascending, found by the one scan of the face
  // angles local noise makes anyway: a later stage that takes only such
  // edges reads them here instead of scanning every edge again. Not known
  // where more than one edge in kNotFlatSparseShare is not flat.
  std::vector<int> not_flat;
  bool not_flat_known = false;
};

// Cost: one pass over the edges, with one EdgeConvexity per edge that is
// not flat, in two fixed halves on two threads (deterministic); then, only
// where some vertex has edges bending both ways (no vertex can alternate
// without), O(n) over the halfedges, and with `fitted` one StarFitResidual
// per vertex that balances on its own edges.
// Errors: Cancelled / DeadlineExceeded from `stop`.
absl::StatusOr<LocalNoise> FindLocalNoise(const TriMesh& mesh,
                                          const MeshMeasures& measures,
                                          const StopToken* stop = nullptr,
                                          bool fitted = true,
                                          bool regular = true,
                                          double crease_sides = 0);

// The median of `angle` (by edge index) over the interior edges at
// `vertex`, the lower one of an even count; 0 without any. O(valence).
double LocalMedianAngle(const TriMesh& mesh, const std::vector<double>& angle,
                        int vertex);

// The noise's own level near `vertex`: the least LocalMedianAngle over (at
// most kLevelNeighbours of) its neighbours. A vertex on a crease has the
// crease's edges in its own star; some neighbour off the crease has none.
// O(kLevelNeighbours * valence).
inline constexpr int kLevelNeighbours = 16;
double LocalNoiseLevel(const TriMesh& mesh, const std::vector<double>& angle,
                       int vertex);

// LocalNoiseLevel for many vertices of one mesh: each vertex's median, line
// edges (straight_lines.h) and level are worked out once and kept. Every
// spoke of a hub asks for the hub's level and its rim vertices' levels ask
// for the hub's median: without the memo that is O(valence) each time,
// quadratic in the hub's valence. Memory: only the vertices asked about
// and their neighbours. Not thread-safe. `mesh` and `angle` must outlive it.
class NoiseLevels {
 public:
  NoiseLevels(const TriMesh& mesh, const std::vector<double>& angle)
      : mesh_(mesh), angle_(angle) {}

  // LocalNoiseLevel(mesh, angle, vertex).
  double Level(int vertex);

 private:
  const std::array<int, 2>& LineEdges(int vertex);
  int Along(int from, int edge);
  double Median(int vertex);
  double OffLines(int vertex);

  const TriMesh& mesh_;
  const std::vector<double>& angle_;
  absl::flat_hash_map<int, std::array<int, 2>> line_edges_;
  absl::flat_hash_map<int, double> median_, off_lines_, level_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_LOCAL_NOISE_H_
