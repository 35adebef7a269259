#include "core/curve_breaking.h"

#include "core/straight_lines.h"
#include "core/vertex_strength.h"

namespace ridgeline {

std::vector<Subcurve> BreakAtStrongVertices(
    const TriMesh& mesh, const GrownCurve& curve,
    const UrlThresholds& edge_angle, int neighbourhood,
    const std::vector<double>* line_angle) {
  const size_t n_edges = curve.edges.size();
  // The chain without a closed curve's repeated last vertex: position i is
  // the vertex where edges[i-1] and edges[i] meet.
  std::vector<int> chain(
      curve.vertices.begin(),
      curve.vertices.begin() + (curve.closed ? n_edges : n_edges + 1));
  const std::vector<double> angles = ChainEdgeAngles(mesh, chain, curve.closed);
  // Positions read for strength: all, or with line_angle all but the
  // inner line points along the chain (their angle is 0 and they are never
  // cuts), so that the neighbourhood is the unsplit mesh's.
  std::vector<size_t> at;
  for (size_t i = 0; i < chain.size(); ++i) {
    const bool end = !curve.closed && (i == 0 || i + 1 == chain.size());
    if (line_angle != nullptr && !end && n_edges > 1) {
      const int before = curve.edges[(i + n_edges - 1) % n_edges];
      const int after = curve.edges[i % n_edges];
      const std::array<int, 2> line = LineEdgesAt(mesh, *line_angle, chain[i]);
      if ((line[0] == before && line[1] == after) ||
          (line[0] == after && line[1] == before)) {
        continue;
      }
    }
    at.push_back(i);
  }
  std::vector<double> read(at.size());
  for (size_t k = 0; k < at.size(); ++k) read[k] = angles[at[k]];
  std::vector<size_t> cuts;
  for (size_t k = 0; k < at.size(); ++k) {
    const size_t i = at[k];
    if (!curve.closed && (i == 0 || i + 1 == chain.size())) continue;
    if (IsStrongInCurve(read, k, curve.closed, edge_angle, neighbourhood)) {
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
