#include "core/curve_breaking.h"

#include "core/vertex_strength.h"

namespace ridgeline {

std::vector<Subcurve> BreakAtStrongVertices(const TriMesh& mesh,
                                            const GrownCurve& curve,
                                            const UrlThresholds& edge_angle,
                                            int neighbourhood) {
  const size_t n_edges = curve.edges.size();
  // The chain without a closed curve's repeated last vertex: position i is
  // the vertex where edges[i-1] and edges[i] meet.
  std::vector<int> chain(
      curve.vertices.begin(),
      curve.vertices.begin() + (curve.closed ? n_edges : n_edges + 1));
  const std::vector<double> angles = ChainEdgeAngles(mesh, chain, curve.closed);
  std::vector<size_t> cuts;
  for (size_t i = 0; i < chain.size(); ++i) {
    if (!curve.closed && (i == 0 || i + 1 == chain.size())) continue;
    if (IsStrongInCurve(angles, i, curve.closed, edge_angle, neighbourhood)) {
      cuts.push_back(i);
    }
  }
  auto sharp = [&](size_t i) {
    const size_t at = i % chain.size();
    if (!curve.closed && (at == 0 || i == chain.size() - 1)) return false;
    return angles[at] >= edge_angle.upper_rad;
  };

  std::vector<Subcurve> out;
  // Emits the piece from chain position `from` along `count` edges,
  // wrapping round a closed chain.
  auto emit = [&](size_t from, size_t count, bool closed) {
    Subcurve s;
    s.closed = closed;
    for (size_t k = 0; k < count; ++k) {
      s.vertices.push_back(chain[(from + k) % chain.size()]);
      s.edges.push_back(curve.edges[(from + k) % n_edges]);
    }
    s.vertices.push_back(chain[(from + count) % chain.size()]);
    s.corner_front = !closed && sharp(from);
    s.corner_back = !closed && sharp(from + count);
    out.push_back(std::move(s));
  };
  if (!curve.closed) {
    size_t from = 0;
    for (size_t cut : cuts) {
      emit(from, cut - from, false);
      from = cut;
    }
    emit(from, n_edges - from, false);
  } else if (cuts.empty()) {
    emit(0, n_edges, true);
  } else {
    for (size_t k = 0; k < cuts.size(); ++k) {
      const size_t from = cuts[k];
      const size_t to = k + 1 < cuts.size() ? cuts[k + 1] : cuts[0] + n_edges;
      emit(from, to - from, false);
    }
  }
  return out;
}

}  // namespace ridgeline
