// GCC 12 reports OpenMesh's default-constructed VectorT (deliberately left
// uninitialized) as maybe-uninitialized once add_vertex is inlined here.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "core/mesh_intake.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/locality_order.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
// Long loops poll the stop token this often (a power of two: a mask test).
constexpr size_t kStopPollMask = (size_t{1} << 16) - 1;

absl::Status Poll(const StopToken* stop, size_t i) {
  if (stop == nullptr || (i & kStopPollMask) != 0) return absl::OkStatus();
  return stop->Check();
}

// Below this many elements a second thread costs more than it saves.
constexpr size_t kParallelMin = size_t{1} << 15;

// Runs body(begin, end, half) -> absl::Status on the two fixed halves of
// [0, n), the second on a helper thread when n is large. The split is by
// index, so what each half computes never depends on timing. The first
// half's error wins.
template <typename Body>
absl::Status InTwoHalves(size_t n, const Body& body) {
  const size_t mid = n / 2;
  if (n < kParallelMin) {
    RIDGELINE_RETURN_IF_ERROR(body(size_t{0}, mid, 0));
    return body(mid, n, 1);
  }
  absl::Status second;
  std::thread helper([&] { second = body(mid, n, 1); });
  const absl::Status first = body(size_t{0}, mid, 0);
  helper.join();
  RIDGELINE_RETURN_IF_ERROR(first);
  return second;
}

// Union-find (over face corners, or mesh vertices). The smaller root wins so
// that results do not depend on the order of unions; path halving keeps it
// near-linear.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), uint32_t{0});
  }
  uint32_t Find(uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void Union(uint32_t a, uint32_t b) {
    a = Find(a);
    b = Find(b);
    if (a < b) {
      parent_[b] = a;
    } else if (b < a) {
      parent_[a] = b;
    }
  }
  // Element -> its root, for every element; the sets are consumed.
  std::vector<uint32_t> Flatten() && {
    for (uint32_t x = 0; x < parent_.size(); ++x) parent_[x] = Find(x);
    return std::move(parent_);
  }

 private:
  std::vector<uint32_t> parent_;
};

// Offsets of a compressed bucket table: offsets[k]..offsets[k+1] are bucket
// k's slots, given each bucket's size in `counts`.
std::vector<uint32_t> PrefixOffsets(const std::vector<uint32_t>& counts) {
  std::vector<uint32_t> offsets(counts.size() + 1, 0);
  for (size_t k = 0; k < counts.size(); ++k) {
    offsets[k + 1] = offsets[k] + counts[k];
  }
  return offsets;
}

// Position (0..2) of vertex v in triangle t; t must contain v.
int CornerOf(const std::array<uint32_t, 3>& t, uint32_t v) {
  return t[0] == v ? 0 : (t[1] == v ? 1 : 2);
}

// On the corners' positions minus `origin`, as the mesh holds them.
bool IsZeroArea(const MeshArrays& arrays, const std::array<uint32_t, 3>& t,
                const std::array<double, 3>& origin) {
  std::array<double, 3> a, b, c;
  for (int k = 0; k < 3; ++k) {
    a[k] = arrays.positions[t[0]][k] - origin[k];
    b[k] = arrays.positions[t[1]][k] - origin[k];
    c[k] = arrays.positions[t[2]][k] - origin[k];
  }
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double x[3] = {c[0] - b[0], c[1] - b[1], c[2] - b[2]};
  const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                       u[0] * w[1] - u[1] * w[0]};
  const double area2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  const double longest2 = std::max({u[0] * u[0] + u[1] * u[1] + u[2] * u[2],
                                    w[0] * w[0] + w[1] * w[1] + w[2] * w[2],
                                    x[0] * x[0] + x[1] * x[1] + x[2] * x[2]});
  // |n| <= k * L^2, squared on both sides to avoid square roots.
  return area2 <= kZeroAreaRel * kZeroAreaRel * longest2 * longest2;
}

absl::Status ValidateArrays(const MeshArrays& arrays) {
  const size_t nv = arrays.positions.size();
  const size_t nf = arrays.triangles.size();
  if (nf == 0) return absl::InvalidArgumentError("mesh has no faces");
  // Vertex ids must fit in uint32 with kNone spare, corner ids 3f+k in 31
  // bits (the fan numbering tags one bit).
  if (nv >= kNone || nf >= (uint32_t{1} << 31) / 3) {
    return absl::InvalidArgumentError(
        absl::StrCat("mesh too large: ", nv, " vertices, ", nf, " faces"));
  }
  for (size_t v = 0; v < nv; ++v) {
    const auto& p = arrays.positions[v];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) {
      return absl::InvalidArgumentError(
          absl::StrCat("vertex ", v, " has a non-finite coordinate (", p[0],
                       ", ", p[1], ", ", p[2], ")"));
    }
  }
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = arrays.triangles[f];
    for (int k = 0; k < 3; ++k) {
      if (t[k] >= nv) {
        return absl::InvalidArgumentError(
            absl::StrCat("face ", f, " has vertex index ", t[k],
                         " out of range (the mesh has ", nv, " vertices)"));
      }
    }
  }
  return absl::OkStatus();
}

// Marks faces with a repeated index and later copies of a vertex set as not
// represented (live[f] = false), counting both.
absl::Status DropDegenerateAndDuplicates(const MeshArrays& arrays,
                                         const StopToken* stop,
                                         std::vector<uint8_t>& live,
                                         IntakeReport& report) {
  const size_t nv = arrays.positions.size();
  const size_t nf = arrays.triangles.size();
  live.assign(nf, 1);
  // Bucket faces by their smallest vertex, then sort each small bucket by the
  // other two: O(n) plus tiny sorts, far cheaper than one global sort.
  std::vector<uint32_t> counts(nv, 0);
  for (size_t f = 0; f < nf; ++f) {
    const auto& t = arrays.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      if (report.repeated_index_faces++ == 0) {
        report.first_repeated_index_face = static_cast<int64_t>(f);
      }
      live[f] = 0;
      continue;
    }
    ++counts[std::min({t[0], t[1], t[2]})];
  }
  std::vector<uint32_t> offsets = PrefixOffsets(counts);
  struct Key {
    uint32_t mid, hi, face;
  };
  std::vector<Key> keys(offsets.back());
  std::vector<uint32_t> fill(offsets.begin(), offsets.end() - 1);
  for (size_t f = 0; f < nf; ++f) {
    if (!live[f]) continue;
    std::array<uint32_t, 3> s = arrays.triangles[f];
    std::sort(s.begin(), s.end());
    keys[fill[s[0]]++] = Key{s[1], s[2], static_cast<uint32_t>(f)};
  }
  // The buckets are independent: each half of the vertices sorts its own,
  // and the halves' duplicates are taken in vertex order.
  std::array<std::vector<uint32_t>, 2> found;
  RIDGELINE_RETURN_IF_ERROR(
      InTwoHalves(nv, [&](size_t first, size_t last, int half) -> absl::Status {
        for (size_t v = first; v < last; ++v) {
          RIDGELINE_RETURN_IF_ERROR(Poll(stop, v));
          const uint32_t begin = offsets[v], end = offsets[v + 1];
          if (end - begin < 2) continue;
          std::sort(keys.begin() + begin, keys.begin() + end,
                    [](const Key& a, const Key& b) {
                      return std::tie(a.mid, a.hi, a.face) <
                             std::tie(b.mid, b.hi, b.face);
                    });
          for (uint32_t i = begin + 1; i < end; ++i) {
            if (keys[i].mid == keys[i - 1].mid &&
                keys[i].hi == keys[i - 1].hi) {
              found[half].push_back(keys[i].face);
            }
          }
        }
        return absl::OkStatus();
      }));
  std::vector<uint32_t>& duplicates = found[0];
  duplicates.insert(duplicates.end(), found[1].begin(), found[1].end());
  for (uint32_t f : duplicates) live[f] = 0;
  report.duplicate_faces = static_cast<int64_t>(duplicates.size());
  if (!duplicates.empty()) {
    report.first_duplicate_face =
        *std::min_element(duplicates.begin(), duplicates.end());
  }
  return absl::OkStatus();
}

// Per-corner edge adjacency: corner c = 3f+k stands for the edge from
// triangle[f][k] to triangle[f][(k+1)%3].
struct EdgeTable {
  // The other face's corner on the same undirected edge when exactly two
  // live faces share it; kNone on boundary and non-manifold edges.
  std::vector<uint32_t> partner;
  // True where three or more live faces share the corner's edge.
  std::vector<uint8_t> non_manifold;
  int64_t non_manifold_edges = 0;
};

absl::Status BuildEdgeTable(const MeshArrays& arrays,
                            const std::vector<uint8_t>& live,
                            const StopToken* stop, EdgeTable& table) {
  const size_t nv = arrays.positions.size();
  const size_t nf = arrays.triangles.size();
  table.partner.assign(3 * nf, kNone);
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
      InTwoHalves(nv, [&](size_t first, size_t last, int half) -> absl::Status {
        for (size_t v = first; v < last; ++v) {
          RIDGELINE_RETURN_IF_ERROR(Poll(stop, v));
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
        return absl::OkStatus();
      }));
  table.non_manifold_edges = non_manifold_edges[0] + non_manifold_edges[1];
  return absl::OkStatus();
}

// Orientation: flip[f] says whether face f is reversed in the mesh. cut[c]
// marks two-face edges whose faces still disagree (not joined).
struct Orientation {
  std::vector<uint8_t> flip;
  std::vector<uint8_t> cut;
  int64_t components = 0;
};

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
      RIDGELINE_RETURN_IF_ERROR(Poll(stop, ++polled));
      const uint32_t f = order[head];
      const auto& tf = arrays.triangles[f];
      for (int k = 0; k < 3; ++k) {
        const uint32_t c = 3 * f + k;
        const uint32_t p = edges.partner[c];
        if (p == kNone) continue;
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

// Every face whose normal is needed gets one: see IntakeMesh.
void AssignNormalSources(IntakeMesh& out) {
  TriMesh& mesh = out.mesh;
  const size_t nf = mesh.n_faces();
  out.normal_source_face.assign(nf, kNone);
  std::vector<uint32_t> queue;
  queue.reserve(nf);
  bool any_zero = false;
  for (size_t f = 0; f < nf; ++f) {
    if (out.zero_area_face[f]) {
      any_zero = true;
    } else {
      out.normal_source_face[f] = static_cast<uint32_t>(f);
      queue.push_back(static_cast<uint32_t>(f));
    }
  }
  if (any_zero) {
    for (size_t head = 0; head < queue.size(); ++head) {
      const OpenMesh::FaceHandle fh(static_cast<int>(queue[head]));
      for (auto g : mesh.ff_range(fh)) {
        const size_t gi = static_cast<size_t>(g.idx());
        if (out.normal_source_face[gi] != kNone) continue;
        out.normal_source_face[gi] = out.normal_source_face[queue[head]];
        queue.push_back(static_cast<uint32_t>(gi));
      }
    }
  }
  for (size_t f = 0; f < nf; ++f) {
    if (out.normal_source_face[f] == kNone) {
      out.normal_source_face[f] = static_cast<uint32_t>(f);
    }
  }
}

// Builds the half-edge connectivity straight from intake's own adjacency,
// with no search: every joined corner pair becomes one edge, every other
// corner an edge with a boundary twin. Valid only without non-manifold
// edges: then no two unjoined corners span the same pair of mesh vertices
// (distinct input edges have distinct vertex pairs, and an orientation cut
// always separates its endpoints' fans), and every mesh vertex has at most
// one outgoing boundary halfedge (one fan). add_face instead searches each
// vertex's fan for every face: 1M triangles take 165 instead of 265 ms of
// CPU here with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (huge pages: without
// them page faults dominate, 650 instead of 750 ms).
//
// Consumes `partner`: once corner p has made the edge it shares with a
// later corner c, partner[p] holds that halfedge's index for c to find (no
// extra per-corner array: on this kind of machine each fresh page of
// memory costs more than the work done in it).
//
// `n_edges` is the exact edge count: the mesh is sized once, and the edges
// and faces are then written in place (new_edge / new_face resize every
// property container per call, a third of this function's time).
absl::Status ConnectDirectly(const std::vector<uint32_t>& faces,
                             const std::vector<uint32_t>& corner_vertex,
                             std::vector<uint32_t>& partner,
                             const Orientation& orientation, size_t n_edges,
                             const StopToken* stop, TriMesh& mesh) {
  using OpenMesh::HalfedgeHandle;
  using OpenMesh::VertexHandle;
  mesh.resize(mesh.n_vertices(), n_edges, faces.size());
  size_t next_edge = 0;
  // new_edge(from, to), on the next edge of the sized mesh.
  auto make_edge = [&](VertexHandle from, VertexHandle to) {
    const HalfedgeHandle h(static_cast<int>(2 * next_edge++));
    mesh.set_vertex_handle(h, to);
    mesh.set_vertex_handle(mesh.opposite_halfedge_handle(h), from);
    return h;
  };
  for (size_t i = 0; i < faces.size(); ++i) {
    RIDGELINE_RETURN_IF_ERROR(Poll(stop, i));
    const uint32_t f = faces[i];
    const bool flip = orientation.flip[f];
    const OpenMesh::FaceHandle fh(static_cast<int>(i));
    std::array<HalfedgeHandle, 3> h;
    for (int k = 0; k < 3; ++k) {
      const uint32_t c = 3 * f + k;
      // Corner c is the edge from vertex k to k+1, reversed on a flipped face.
      VertexHandle from(static_cast<int>(corner_vertex[c]));
      VertexHandle to(static_cast<int>(corner_vertex[3 * f + (k + 1) % 3]));
      if (flip) std::swap(from, to);
      const uint32_t p = partner[c];
      const bool joined = p != kNone && !orientation.cut[c];
      if (joined && p < c) {
        h[k] = mesh.opposite_halfedge_handle(
            HalfedgeHandle(static_cast<int>(partner[p])));
      } else {
        if (next_edge == n_edges) {
          return absl::InternalError(
              "intake: edge count disagrees with the mesh");
        }
        h[k] = make_edge(from, to);
        if (joined) partner[c] = static_cast<uint32_t>(h[k].idx());
      }
      mesh.set_face_handle(h[k], fh);
      mesh.set_halfedge_handle(from, h[k]);
    }
    if (flip) {
      mesh.set_next_halfedge_handle(h[2], h[1]);
      mesh.set_next_halfedge_handle(h[1], h[0]);
      mesh.set_next_halfedge_handle(h[0], h[2]);
    } else {
      mesh.set_next_halfedge_handle(h[0], h[1]);
      mesh.set_next_halfedge_handle(h[1], h[2]);
      mesh.set_next_halfedge_handle(h[2], h[0]);
    }
    mesh.set_halfedge_handle(fh, h[0]);
  }
  if (next_edge != n_edges) {
    return absl::InternalError("intake: edge count disagrees with the mesh");
  }
  // Boundary loops: a boundary halfedge continues with the one boundary
  // halfedge leaving its end vertex, which is also that vertex's halfedge
  // (OpenMesh's convention for boundary vertices).
  std::vector<HalfedgeHandle> boundary_out(mesh.n_vertices());
  const int halfedges = static_cast<int>(mesh.n_halfedges());
  for (int i = 0; i < halfedges; ++i) {
    const HalfedgeHandle h(i);
    if (mesh.face_handle(h).is_valid()) continue;
    const VertexHandle from =
        mesh.to_vertex_handle(mesh.opposite_halfedge_handle(h));
    boundary_out[from.idx()] = h;
    mesh.set_halfedge_handle(from, h);
  }
  for (int i = 0; i < halfedges; ++i) {
    const HalfedgeHandle h(i);
    if (mesh.face_handle(h).is_valid()) continue;
    mesh.set_next_halfedge_handle(h,
                                  boundary_out[mesh.to_vertex_handle(h).idx()]);
  }
  return absl::OkStatus();
}

// The general path, for meshes with non-manifold edges: OpenMesh's add_face
// (which also joins two faces left on a split non-manifold edge where they
// share both its mesh vertices). A face it refuses (not expected, see the
// header) is added on fresh vertex copies rather than lost.
absl::Status AddFaces(const std::vector<uint32_t>& corner_vertex,
                      const Orientation& orientation, const StopToken* stop,
                      IntakeMesh& out) {
  TriMesh& mesh = out.mesh;
  for (size_t i = 0; i < out.input_face.size(); ++i) {
    RIDGELINE_RETURN_IF_ERROR(Poll(stop, i));
    const uint32_t f = out.input_face[i];
    std::array<OpenMesh::VertexHandle, 3> vh;
    for (int k = 0; k < 3; ++k) {
      vh[k] =
          OpenMesh::VertexHandle(static_cast<int>(corner_vertex[3 * f + k]));
    }
    if (orientation.flip[f]) std::swap(vh[1], vh[2]);
    OpenMesh::FaceHandle fh = mesh.add_face(vh[0], vh[1], vh[2]);
    if (!fh.is_valid()) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t iv = out.input_vertex[static_cast<size_t>(vh[k].idx())];
        vh[k] = mesh.add_vertex(mesh.point(vh[k]));
        out.input_vertex.push_back(iv);
      }
      mesh.add_face(vh[0], vh[1], vh[2]);
      ++out.report.detached_faces;
      out.report.split_vertex_copies += 3;
    }
  }
  return absl::OkStatus();
}

// The whole construction on validated arrays, into `out` (OpenMesh meshes
// cannot be moved, only copied, so the result is built where it will be
// returned). Mesh points are the positions minus `origin`.
absl::Status BuildInto(const MeshArrays& arrays,
                       const std::array<double, 3>& origin,
                       const StopToken* stop, IntakeMesh& out) {
  if (stop != nullptr) RIDGELINE_RETURN_IF_ERROR(stop->Check());
  const size_t nv = arrays.positions.size();
  const size_t nf = arrays.triangles.size();

  IntakeReport& report = out.report;
  report.input_vertices = static_cast<int64_t>(nv);
  report.input_faces = static_cast<int64_t>(nf);

  std::vector<uint8_t> live;
  RIDGELINE_RETURN_IF_ERROR(
      DropDegenerateAndDuplicates(arrays, stop, live, report));

  EdgeTable edges;
  RIDGELINE_RETURN_IF_ERROR(BuildEdgeTable(arrays, live, stop, edges));
  report.non_manifold_edges = edges.non_manifold_edges;

  Orientation orientation;
  RIDGELINE_RETURN_IF_ERROR(
      Orient(arrays, live, edges, stop, orientation, report));
  report.components = orientation.components;

  // Fans: corners (3f+k = vertex k of face f) of one input vertex linked
  // across joined edges. Joining edge c (a->b in face f) with partner p
  // links f's corners at a and at b with g's corners at a and at b.
  DisjointSets fans(3 * nf);
  auto join_across = [&](uint32_t c, uint32_t p) {
    const uint32_t f = c / 3, g = p / 3;
    const auto& tf = arrays.triangles[f];
    const auto& tg = arrays.triangles[g];
    const uint32_t a = tf[c % 3], b = tf[(c % 3 + 1) % 3];
    fans.Union(3 * f + c % 3, 3 * g + CornerOf(tg, a));
    fans.Union(3 * f + (c % 3 + 1) % 3, 3 * g + CornerOf(tg, b));
  };
  bool any_cut = false;
  for (uint32_t c = 0; c < 3 * nf; ++c) {
    RIDGELINE_RETURN_IF_ERROR(Poll(stop, c));
    const uint32_t p = edges.partner[c];
    if (p == kNone || p < c) continue;
    if (orientation.cut[c]) {
      any_cut = true;
      continue;
    }
    join_across(c, p);
  }

  // A vertex only in unrepresented faces is still referenced by the input.
  std::vector<uint8_t> referenced(nv, 0);
  for (const auto& t : arrays.triangles) {
    for (uint32_t v : t) referenced[v] = 1;
  }
  for (size_t v = 0; v < nv; ++v)
    report.unreferenced_vertices += !referenced[v];

  // One mesh vertex per fan, numbered in input vertex order and, within a
  // vertex, in order of the fans' first faces. The union-find's own array
  // becomes corner -> mesh vertex in place (no per-corner tables: fresh
  // memory is what costs most here). While numbering, a fan's root slot
  // holds its number tagged with kNumbered.
  std::vector<uint32_t> corner_vertex = std::move(fans).Flatten();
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
  const std::vector<uint32_t> first_copy = PrefixOffsets(fans_of);
  for (size_t v = 0; v < nv; ++v) {
    if (fans_of[v] > 1) report.split_vertex_copies += fans_of[v] - 1;
    if (!any_cut && fans_of[v] > 1) ++report.non_manifold_vertices;
  }
  out.input_vertex.assign(first_copy.back(), 0);
  constexpr uint32_t kNumbered = uint32_t{1} << 31;
  std::vector<uint32_t>& numbered = fans_of;  // Now: copies numbered so far.
  std::fill(numbered.begin(), numbered.end(), 0);
  for (size_t f = 0; f < nf; ++f) {
    RIDGELINE_RETURN_IF_ERROR(Poll(stop, f));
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
        out.input_vertex[id] = v;
        corner_vertex[root] = id | kNumbered;
      }
      if (root != c) corner_vertex[c] = id;
    }
  }
  for (size_t f = 0; f < nf; ++f) {
    if (!live[f]) continue;
    for (int k = 0; k < 3; ++k) corner_vertex[3 * f + k] &= ~kNumbered;
  }

  // Non-manifold vertices are judged on the input's own adjacency: join the
  // copies that only an orientation cut separated, then count the vertices
  // still in several pieces.
  if (any_cut) {
    DisjointSets copies(out.input_vertex.size());
    for (uint32_t c = 0; c < 3 * nf; ++c) {
      const uint32_t p = edges.partner[c];
      if (p == kNone || p < c || !orientation.cut[c]) continue;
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

  // The half-edge mesh.
  TriMesh& mesh = out.mesh;
  const size_t live_faces =
      static_cast<size_t>(std::count(live.begin(), live.end(), uint8_t{1}));
  // Exact but for non-manifold pairs OpenMesh joins: one edge per joined
  // corner pair, one per corner left alone.
  size_t edge_bound = 0;
  for (size_t f = 0; f < nf; ++f) {
    if (!live[f]) continue;
    for (uint32_t c = 3 * f; c < 3 * f + 3; ++c) {
      const uint32_t p = edges.partner[c];
      edge_bound += (p == kNone || orientation.cut[c] || c < p) ? 1 : 0;
    }
  }
  mesh.reserve(out.input_vertex.size(), edge_bound, live_faces);
  // add_vertex, without its per-call resizing of every vertex property.
  mesh.resize(out.input_vertex.size(), 0, 0);
  for (size_t v = 0; v < out.input_vertex.size(); ++v) {
    const auto& p = arrays.positions[out.input_vertex[v]];
    mesh.set_point(
        OpenMesh::VertexHandle(static_cast<int>(v)),
        TriMesh::Point(p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]));
  }
  out.input_face.reserve(live_faces);
  out.zero_area_face.reserve(live_faces);
  for (size_t f = 0; f < nf; ++f) {
    RIDGELINE_RETURN_IF_ERROR(Poll(stop, f));
    if (!live[f]) continue;
    out.input_face.push_back(static_cast<uint32_t>(f));
    const bool zero_area = IsZeroArea(arrays, arrays.triangles[f], origin);
    out.zero_area_face.push_back(zero_area);
    if (zero_area && report.zero_area_faces++ == 0) {
      report.first_zero_area_face = static_cast<int64_t>(f);
    }
  }
  if (edges.non_manifold_edges == 0) {
    RIDGELINE_RETURN_IF_ERROR(ConnectDirectly(out.input_face, corner_vertex,
                                              edges.partner, orientation,
                                              edge_bound, stop, mesh));
  } else {
    RIDGELINE_RETURN_IF_ERROR(AddFaces(corner_vertex, orientation, stop, out));
  }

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

  AssignNormalSources(out);

  for (auto eh : mesh.edges()) report.boundary_edges += mesh.is_boundary(eh);
  report.mesh_vertices = static_cast<int64_t>(mesh.n_vertices());
  report.mesh_faces = static_cast<int64_t>(mesh.n_faces());
  return absl::OkStatus();
}

// After building on renumbered arrays: ids back to the caller's, and the
// report's first_* faces recomputed in the caller's face order.
void MapBack(const MeshArrays& arrays, const LocalityOrder& order,
             IntakeMesh& out) {
  for (uint32_t& v : out.input_vertex) v = order.vertex_of[v];
  for (uint32_t& f : out.input_face) f = order.face_of[f];
  IntakeReport& report = out.report;
  const size_t nf = arrays.triangles.size();
  std::vector<uint8_t> represented(nf, 0);
  for (uint32_t f : out.input_face) represented[f] = 1;
  report.first_repeated_index_face = 0;
  report.first_duplicate_face = 0;
  bool repeated_found = false, duplicate_found = false;
  for (size_t f = 0; f < nf && !(repeated_found && duplicate_found); ++f) {
    if (represented[f]) continue;
    const auto& t = arrays.triangles[f];
    const bool repeated = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
    bool& found = repeated ? repeated_found : duplicate_found;
    if (found) continue;
    found = true;
    (repeated ? report.first_repeated_index_face
              : report.first_duplicate_face) = static_cast<int64_t>(f);
  }
  int64_t first_zero = std::numeric_limits<int64_t>::max();
  for (size_t mf = 0; mf < out.zero_area_face.size(); ++mf) {
    if (out.zero_area_face[mf])
      first_zero = std::min<int64_t>(first_zero, out.input_face[mf]);
  }
  report.first_zero_area_face = report.zero_area_faces > 0 ? first_zero : 0;
}

// Validates, then builds in the caller's order or, when that is scattered,
// in a locality order mapped back at the end (see the header).
absl::Status BuildValidated(const MeshArrays& arrays, const StopToken* stop,
                            IntakeMesh& out) {
  RIDGELINE_RETURN_IF_ERROR(ValidateArrays(arrays));
  const std::array<double, 3> origin = BoundingBoxCentre(arrays);
  if (!NeedsLocalityOrder(arrays)) return BuildInto(arrays, origin, stop, out);
  const LocalityOrder order = ComputeLocalityOrder(arrays);
  {
    const MeshArrays local = Renumber(arrays, order, origin);
    RIDGELINE_RETURN_IF_ERROR(BuildInto(local, {0, 0, 0}, stop, out));
  }
  out.report.input_vertices = static_cast<int64_t>(arrays.positions.size());
  out.report.input_faces = static_cast<int64_t>(arrays.triangles.size());
  MapBack(arrays, order, out);
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<IntakeMesh> BuildIntakeMesh(const MeshArrays& arrays,
                                           const StopToken* stop) {
  absl::StatusOr<IntakeMesh> result(absl::in_place);
  absl::Status status = BuildValidated(arrays, stop, *result);
  if (!status.ok()) result = std::move(status);
  return result;  // The one return: named return value optimization.
}

absl::StatusOr<std::unique_ptr<IntakeMesh>> BuildIntakeMeshOnHeap(
    const MeshArrays& arrays, const StopToken* stop) {
  auto mesh = std::make_unique<IntakeMesh>();
  RIDGELINE_RETURN_IF_ERROR(BuildValidated(arrays, stop, *mesh));
  return mesh;
}

}  // namespace ridgeline
