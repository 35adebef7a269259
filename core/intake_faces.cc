#include "core/intake_faces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>

#include "absl/strings/str_cat.h"
#include "core/intake_tables.h"
#include "core/run_in_halves.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace intake {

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
  // Vertex ids must fit in uint32 with kNoIndex spare, corner ids 3f+k in 31
  // bits (the fan numbering tags one bit).
  if (nv >= kNoIndex || nf >= (uint32_t{1} << 31) / 3) {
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
      RunInHalves(nv, stop, [&](size_t first, size_t last, int half) {
        for (size_t v = first; v < last; ++v) {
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

void CountUnreferencedVertices(const MeshArrays& arrays, IntakeReport& report) {
  // A vertex only in unrepresented faces is still referenced by the input.
  std::vector<uint8_t> referenced(arrays.positions.size(), 0);
  for (const auto& t : arrays.triangles) {
    for (uint32_t v : t) referenced[v] = 1;
  }
  for (size_t v = 0; v < referenced.size(); ++v) {
    report.unreferenced_vertices += !referenced[v];
  }
}

void AssignNormalSources(IntakeMesh& out) {
  TriMesh& mesh = out.mesh;
  const size_t nf = mesh.n_faces();
  out.normal_source_face.assign(nf, kNoIndex);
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
        if (out.normal_source_face[gi] != kNoIndex) continue;
        out.normal_source_face[gi] = out.normal_source_face[queue[head]];
        queue.push_back(static_cast<uint32_t>(gi));
      }
    }
  }
  for (size_t f = 0; f < nf; ++f) {
    if (out.normal_source_face[f] == kNoIndex) {
      out.normal_source_face[f] = static_cast<uint32_t>(f);
    }
  }
}

}  // namespace intake
}  // namespace ridgeline
