#include "core/intake_orientation.h"

#include "core/intake_tables.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace intake {

absl::Status Orient(const MeshArrays& arrays, const std::vector<uint8_t>& live,
                    const EdgeTable& edges, const StopToken* stop,
                    Orientation& orientation, IntakeReport& report) {
  const size_t nf = arrays.triangles.size();
  orientation.flip.assign(nf, 0);
  orientation.cut.assign(3 * nf, 0);
  std::vector<uint8_t> visited(nf, 0);
  std::vector<uint32_t> order;  // Faces in BFS order; components contiguous.
  order.reserve(nf);
  size_t polled = 0;
  for (size_t seed = 0; seed < nf; ++seed) {
    if (!live[seed] || visited[seed]) continue;
    ++orientation.components;
    const size_t component_begin = order.size();
    bool conflict = false;
    visited[seed] = 1;
    order.push_back(static_cast<uint32_t>(seed));
    for (size_t head = component_begin; head < order.size(); ++head) {
      RIDGELINE_RETURN_IF_ERROR(PollStop(stop, ++polled));
      const uint32_t f = order[head];
      const auto& tf = arrays.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const uint32_t c = 3 * f + k;
        const uint32_t p = edges.partner[c];
        if (p == kNoIndex) continue;
        const uint32_t g = p / 3;
        // Two faces agree when they run along their shared edge in opposite
        // directions; same_direction says they do not, as given.
        const uint8_t same_direction = arrays.triangles[g][p % 3] == tf[k];
        const uint8_t wanted = orientation.flip[f] ^ same_direction;
        if (!visited[g]) {
          visited[g] = 1;
          orientation.flip[g] = wanted;
          order.push_back(g);
        } else if (orientation.flip[g] != wanted && !orientation.cut[c]) {
          orientation.cut[c] = orientation.cut[p] = 1;
          ++report.orientation_cut_edges;
          conflict = true;
        }
      }
    }
    // Keep the majority's orientation so flipped_faces names the odd ones.
    size_t flipped = 0;
    for (size_t i = component_begin; i < order.size(); ++i) {
      flipped += orientation.flip[order[i]];
    }
    const size_t size = order.size() - component_begin;
    if (2 * flipped > size) {
      for (size_t i = component_begin; i < order.size(); ++i) {
        orientation.flip[order[i]] ^= 1;
      }
      flipped = size - flipped;
    }
    report.flipped_faces += static_cast<int64_t>(flipped);
    if (conflict) ++report.non_orientable_components;
  }
  return absl::OkStatus();
}

}  // namespace intake
}  // namespace ridgeline
