#include "core/intake_fans.h"

#include <algorithm>
#include <utility>

#include "core/intake_tables.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace intake {

absl::Status JoinFans(const MeshArrays& arrays, const EdgeTable& edges,
                      const Orientation& orientation, const StopToken* stop,
                      DisjointSets& fans, bool& any_cut) {
  const size_t nf = arrays.triangles.size();
  // Fans: corners (3f+k = vertex k of face f) of one input vertex linked
  // across joined edges. Joining edge c (a->b in face f) with partner p
  // links f's corners at a and at b with g's corners at a and at b.
  auto join_across = [&](uint32_t c, uint32_t p) {
    const uint32_t f = c / 3, g = p / 3;
    const auto& tf = arrays.triangles[f];
    const auto& tg = arrays.triangles[g];
    const uint32_t a = tf[c % 3], b = tf[(c % 3 + 1) % 3];
    fans.Union(3 * f + c % 3, 3 * g + CornerOf(tg, a));
    fans.Union(3 * f + (c % 3 + 1) % 3, 3 * g + CornerOf(tg, b));
  };
  any_cut = false;
  for (uint32_t c = 0; c < 3 * nf; ++c) {
    RIDGELINE_RETURN_IF_ERROR(PollStop(stop, c));
    const uint32_t p = edges.partner[c];
    if (p == kNoIndex || p < c) continue;
    if (orientation.cut[c]) {
      any_cut = true;
      continue;
    }
    join_across(c, p);
  }
  return absl::OkStatus();
}

absl::Status NumberFanVertices(const MeshArrays& arrays,
                               const std::vector<uint8_t>& live,
                               DisjointSets fans, const StopToken* stop,
                               FanVertices& vertices,
                               std::vector<uint32_t>& input_vertex,
                               IntakeReport& report) {
  const size_t nv = arrays.positions.size();
  const size_t nf = arrays.triangles.size();
  // One mesh vertex per fan, numbered in input vertex order and, within a
  // vertex, in order of the fans' first faces. The union-find's own array
  // becomes corner -> mesh vertex in place (no per-corner tables: fresh
  // memory is what costs most here). While numbering, a fan's root slot
  // holds its number tagged with kNumbered.
  std::vector<uint32_t>& corner_vertex = vertices.corner_vertex;
  corner_vertex = std::move(fans).Flatten();
  std::vector<uint32_t> fans_of(nv, 0);
  {
    std::vector<bool> counted(3 * nf, false);
    for (size_t f = 0; f < nf; ++f) {
      if (!live[f]) continue;
      for (int k = 0; k < 3; ++k) {
        const uint32_t root = corner_vertex[3 * f + k];
        if (counted[root]) continue;
        counted[root] = true;
        ++fans_of[arrays.triangles[f][k]];
      }
    }
  }
  vertices.first_copy = PrefixOffsets(fans_of);
  const std::vector<uint32_t>& first_copy = vertices.first_copy;
  for (size_t v = 0; v < nv; ++v) {
    if (fans_of[v] > 1) report.split_vertex_copies += fans_of[v] - 1;
    if (!vertices.any_cut && fans_of[v] > 1) ++report.non_manifold_vertices;
  }
  input_vertex.assign(first_copy.back(), 0);
  constexpr uint32_t kNumbered = uint32_t{1} << 31;
  std::vector<uint32_t>& numbered = fans_of;  // Now: copies numbered so far.
  std::fill(numbered.begin(), numbered.end(), 0);
  for (size_t f = 0; f < nf; ++f) {
    RIDGELINE_RETURN_IF_ERROR(PollStop(stop, f));
    if (!live[f]) continue;
    for (int k = 0; k < 3; ++k) {
      const uint32_t c = static_cast<uint32_t>(3 * f + k);
      const uint32_t root = corner_vertex[c];
      if (root & kNumbered) continue;  // c is a root numbered earlier.
      uint32_t id = corner_vertex[root];
      if (id & kNumbered) {
        id &= ~kNumbered;
      } else {
        const uint32_t v = arrays.triangles[f][k];
        id = first_copy[v] + numbered[v]++;
        input_vertex[id] = v;
        corner_vertex[root] = id | kNumbered;
      }
      if (root != c) corner_vertex[c] = id;
    }
  }
  for (size_t f = 0; f < nf; ++f) {
    if (!live[f]) continue;
    for (int k = 0; k < 3; ++k) corner_vertex[3 * f + k] &= ~kNumbered;
  }
  return absl::OkStatus();
}

void CountCutNonManifoldVertices(const MeshArrays& arrays,
                                 const EdgeTable& edges,
                                 const Orientation& orientation,
                                 const FanVertices& vertices,
                                 size_t mesh_vertices, IntakeReport& report) {
  if (!vertices.any_cut) return;
  const size_t nv = arrays.positions.size();
  const size_t nf = arrays.triangles.size();
  const std::vector<uint32_t>& corner_vertex = vertices.corner_vertex;
  const std::vector<uint32_t>& first_copy = vertices.first_copy;
  // Join the copies that only an orientation cut separated, then count the
  // vertices still in several pieces.
  DisjointSets copies(mesh_vertices);
  for (uint32_t c = 0; c < 3 * nf; ++c) {
    const uint32_t p = edges.partner[c];
    if (p == kNoIndex || p < c || !orientation.cut[c]) continue;
    const uint32_t f = c / 3, g = p / 3;
    const auto& tg = arrays.triangles[g];
    for (uint32_t corner : {c, 3 * f + (c % 3 + 1) % 3}) {
      const uint32_t v = arrays.triangles[f][corner % 3];
      copies.Union(corner_vertex[corner],
                   corner_vertex[3 * g + CornerOf(tg, v)]);
    }
  }
  for (size_t v = 0; v < nv; ++v) {
    for (uint32_t id = first_copy[v] + 1; id < first_copy[v + 1]; ++id) {
      if (copies.Find(id) != copies.Find(first_copy[v])) {
        ++report.non_manifold_vertices;
        break;
      }
    }
  }
}

}  // namespace intake
}  // namespace ridgeline
