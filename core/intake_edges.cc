#include "core/intake_edges.h"

#include <algorithm>
#include <array>

#include "core/intake_tables.h"
#include "core/run_in_halves.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace intake {

absl::Status BuildEdgeTable(const MeshArrays& arrays,
                            const std::vector<uint8_t>& live,
                            const StopToken* stop, EdgeTable& table) {
  const size_t nv = arrays.positions.size();
  const size_t nf = arrays.triangles.size();
  table.partner.assign(3 * nf, kNoIndex);
  table.non_manifold.assign(3 * nf, 0);
  std::vector<uint32_t> counts(nv, 0);
  for (size_t f = 0; f < nf; ++f) {
    if (!live[f]) continue;
    const auto& t = arrays.triangles[f];
    for (int k = 0; k < 3; ++k) ++counts[std::min(t[k], t[(k + 1) % 3])];
  }
  std::vector<uint32_t> offsets = PrefixOffsets(counts);
  struct Entry {
    uint32_t hi, corner;
  };
  std::vector<Entry> entries(offsets.back());
  std::vector<uint32_t> fill(offsets.begin(), offsets.end() - 1);
  for (size_t f = 0; f < nf; ++f) {
    if (!live[f]) continue;
    const auto& t = arrays.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = t[k], b = t[(k + 1) % 3];
      entries[fill[std::min(a, b)]++] =
          Entry{std::max(a, b), static_cast<uint32_t>(3 * f + k)};
    }
  }
  // Each corner is in exactly one bucket, so the two halves of the vertices
  // write disjoint entries of partner and non_manifold.
  std::array<int64_t, 2> non_manifold_edges = {0, 0};
  RIDGELINE_RETURN_IF_ERROR(
      RunInHalves(nv, stop, [&](size_t first, size_t last, int half) {
        for (size_t v = first; v < last; ++v) {
          const uint32_t begin = offsets[v], end = offsets[v + 1];
          std::sort(entries.begin() + begin, entries.begin() + end,
                    [](const Entry& a, const Entry& b) {
                      return a.hi != b.hi ? a.hi < b.hi : a.corner < b.corner;
                    });
          for (uint32_t i = begin; i < end;) {
            uint32_t j = i + 1;
            while (j < end && entries[j].hi == entries[i].hi) ++j;
            if (j - i == 2) {
              table.partner[entries[i].corner] = entries[i + 1].corner;
              table.partner[entries[i + 1].corner] = entries[i].corner;
            } else if (j - i > 2) {
              ++non_manifold_edges[half];
              for (uint32_t k = i; k < j; ++k) {
                table.non_manifold[entries[k].corner] = 1;
              }
            }
            i = j;
          }
        }
      }));
  table.non_manifold_edges = non_manifold_edges[0] + non_manifold_edges[1];
  return absl::OkStatus();
}

void MarkNonManifoldEdges(const MeshArrays& arrays, const EdgeTable& edges,
                          IntakeMesh& out) {
  const TriMesh& mesh = out.mesh;
  out.non_manifold_edge.assign(mesh.n_edges(), false);
  if (edges.non_manifold_edges > 0) {
    for (size_t mf = 0; mf < out.input_face.size(); ++mf) {
      const uint32_t f = out.input_face[mf];
      for (int k = 0; k < 3; ++k) {
        if (!edges.non_manifold[3 * f + k]) continue;
        // The face's own vertices (detached copies included) hold the edge.
        OpenMesh::FaceHandle fh(static_cast<int>(mf));
        const uint32_t a = arrays.triangles[f][k];
        const uint32_t b = arrays.triangles[f][(k + 1) % 3];
        for (auto heh : mesh.fh_range(fh)) {
          const uint32_t from = out.input_vertex[static_cast<size_t>(
              mesh.from_vertex_handle(heh).idx())];
          const uint32_t to = out.input_vertex[static_cast<size_t>(
              mesh.to_vertex_handle(heh).idx())];
          if ((from == a && to == b) || (from == b && to == a)) {
            out.non_manifold_edge[static_cast<size_t>(
                mesh.edge_handle(heh).idx())] = true;
          }
        }
      }
    }
  }
}

}  // namespace intake
}  // namespace ridgeline
