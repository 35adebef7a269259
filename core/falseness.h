#ifndef RIDGELINE_CORE_FALSENESS_H_
#define RIDGELINE_CORE_FALSENESS_H_

#include <cstdint>
#include <vector>

#include "core/curve_breaking.h"
#include "core/tri_mesh.h"
#include "core/vertex_strength.h"

namespace ridgeline {

// The filtration rules for false strong subcurves (ALGORITHM.md,
// "Filtration"; paper, "Filtration Rules"). `known` is by vertex index: 1
// for a vertex on an edge already asserted as a feature.

// Short-falseness: with b the number of the ends p, q not strong in angle
// defect and l = `short_length_edges`, s is false if p or q is not a known
// feature and s has fewer than b * l edges. A closed subcurve has no ends
// and is never short-false. O(1) plus two defect tests.
bool IsShortFalse(const Subcurve& s, const std::vector<uint8_t>& known,
                  AngleDefectStrength& defect_strength,
                  int short_length_edges);

// Long-falseness: s is false if neither end is strong in angle defect nor a
// known feature, and every vertex of s is a known feature or adjacent (by an
// edge) to one. A closed subcurve has no ends, so only the second condition
// applies. O(length * valence).
bool IsLongFalse(const TriMesh& mesh, const Subcurve& s,
                 const std::vector<uint8_t>& known,
                 AngleDefectStrength& defect_strength);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_FALSENESS_H_
