#ifndef RIDGELINE_TESTS_CORE_FLAT_GRID_H_
#define RIDGELINE_TESTS_CORE_FLAT_GRID_H_

// A flat kGridN x kGridN grid of squares (open: its rim is boundary) and
// straight rows of its edges, for the tests of the curve stages.

#include <vector>

#include "core/curve_breaking.h"
#include "core/tri_mesh.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline::testing {

inline constexpr int kGridN = 10;

inline TriMesh FlatGrid() {
  return ToTriMesh(HeightFieldMesh([](double, double) { return 0.0; }, kGridN));
}

// The vertex id of grid point (i, j).
inline int GridId(int i, int j) { return j * (kGridN + 1) + i; }

// The open subcurve along row j from column i0 to i1 > i0.
inline Subcurve GridRow(const TriMesh& mesh, int j, int i0, int i1) {
  Subcurve s;
  for (int i = i0; i <= i1; ++i) s.vertices.push_back(GridId(i, j));
  for (int i = i0; i < i1; ++i) {
    s.edges.push_back(EdgeBetween(mesh, GridId(i, j), GridId(i + 1, j)));
  }
  return s;
}

}  // namespace ridgeline::testing

#endif  // RIDGELINE_TESTS_CORE_FLAT_GRID_H_
