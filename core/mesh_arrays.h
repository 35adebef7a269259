#ifndef RIDGELINE_CORE_MESH_ARRAYS_H_
#define RIDGELINE_CORE_MESH_ARRAYS_H_

#include <array>
#include <cstdint>
#include <vector>

namespace ridgeline {

// A triangle mesh as the caller numbers it: the one input type of the core.
//
// positions[i] is the position of input vertex i (any length unit; the
// detector is scale-invariant). triangles[f] holds three indices into
// positions; nothing is assumed about them (they may repeat, be out of range,
// be duplicated or disagree in orientation) until intake checks them. Every
// result of the core is keyed to these input vertex ids.
struct MeshArrays {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
};

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_MESH_ARRAYS_H_
