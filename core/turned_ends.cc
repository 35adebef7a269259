#include "core/turned_ends.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;

// The unit direction of `s`'s first edge from its end `back` (or front).
Vec3 Leaving(const TriMesh& mesh, const Subcurve& s, bool back) {
  const size_t n = s.vertices.size();
  const int v = back ? s.vertices[n - 1] : s.vertices[0];
  const int w = back ? s.vertices[n - 2] : s.vertices[1];
  const Vec3 d = mesh.point(TriMesh::VertexHandle(w)) -
                 mesh.point(TriMesh::VertexHandle(v));
  const double len = d.norm();
  return len > 0 ? d / len : Vec3(0, 0, 0);
}

bool ShareOtherVertex(const Subcurve& a, const Subcurve& b, int v) {
  for (int u : a.vertices) {
    if (u != v && std::find(b.vertices.begin(), b.vertices.end(), u) !=
                      b.vertices.end()) {
      return true;
    }
  }
  return false;
}

bool HasCrisp(const Subcurve& s, const std::vector<uint8_t>& crisp) {
  return std::any_of(s.edges.begin(), s.edges.end(),
                     [&](int e) { return crisp[e] != 0; });
}

// One end of a long open piece (on noisy ground, unless clean ground is
// asked too).
struct End {
  int vertex, piece;
  bool back;
};

// The ends of `dropped` that may be turned ends, sorted by vertex.
std::vector<End> LongEnds(const std::vector<Subcurve>& dropped,
                          const std::vector<uint8_t>& curve_ends,
                          const GrowingThresholds& growing,
                          int short_length_edges,
                          const std::vector<uint8_t>& crisp, bool clean) {
  std::vector<End> ends;
  for (size_t i = 0; i < dropped.size(); ++i) {
    const Subcurve& s = dropped[i];
    if (s.closed || s.vertices.size() < 2 ||
        static_cast<int>(s.edges.size()) < short_length_edges ||
        !HasCrisp(s, crisp)) {
      continue;
    }
    for (bool back : {false, true}) {
      const int v = back ? s.vertices.back() : s.vertices.front();
      if (curve_ends[v] >= 2 && (clean || growing.Noisy(v))) {
        ends.push_back({v, static_cast<int>(i), back});
      }
    }
  }
  std::sort(ends.begin(), ends.end(), [](const End& a, const End& b) {
    return a.vertex != b.vertex ? a.vertex < b.vertex : a.piece < b.piece;
  });
  return ends;
}

}  // namespace

std::vector<uint8_t> FindTurnedEnds(
    const TriMesh& mesh, const std::vector<Subcurve>& dropped,
    const std::vector<uint8_t>& curve_ends, const GrowingThresholds& growing,
    int short_length_edges, const std::vector<uint8_t>& crisp, bool clean) {
  // Without crisp edges (crisp_seeds off) no piece can be a turned end's.
  if (crisp.empty()) return {};
  const std::vector<End> ends =
      LongEnds(dropped, curve_ends, growing, short_length_edges, crisp, clean);
  const double cos_open = std::cos(DegToRad(kTurnedEndMaxOpenDeg));
  std::vector<uint8_t> turned;
  for (size_t i = 0; i < ends.size();) {
    size_t j = i;
    while (j < ends.size() && ends[j].vertex == ends[i].vertex) ++j;
    if (j - i == 2 && ends[i].piece != ends[i + 1].piece) {
      const Subcurve& a = dropped[ends[i].piece];
      const Subcurve& b = dropped[ends[i + 1].piece];
      const double c = OpenMesh::dot(Leaving(mesh, a, ends[i].back),
                                     Leaving(mesh, b, ends[i + 1].back));
      if (c >= cos_open && !ShareOtherVertex(a, b, ends[i].vertex)) {
        if (turned.empty()) turned.assign(mesh.n_vertices(), 0);
        turned[ends[i].vertex] = 1;
      }
    }
    i = j;
  }
  return turned;
}

}  // namespace ridgeline
