#include "core/piece_spans.h"

#include <algorithm>
#include <array>

#include "core/straight_lines.h"

namespace ridgeline {
namespace {

bool JoinsAlong(const std::array<int, 2>& line, int a, int b) {
  return (line[0] == a && line[1] == b) || (line[0] == b && line[1] == a);
}

}  // namespace

int PieceSpans(const TriMesh& mesh, const std::vector<double>& face_angle,
               const Subcurve& s) {
  const int n = static_cast<int>(s.edges.size());
  int spans = n;
  for (int i = 1; i < n; ++i) {
    const std::array<int, 2> line =
        LineEdgesAt(mesh, face_angle, s.vertices[i]);
    if (JoinsAlong(line, s.edges[i - 1], s.edges[i])) --spans;
  }
  if (s.closed && n > 1) {
    const std::array<int, 2> line =
        LineEdgesAt(mesh, face_angle, s.vertices.front());
    if (JoinsAlong(line, s.edges.back(), s.edges.front())) --spans;
  }
  return std::max(spans, n > 0 ? 1 : 0);
}

}  // namespace ridgeline
