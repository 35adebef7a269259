#include "core/local_noise.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/angles.h"
#include "core/regular_stars.h"
#include "core/run_in_halves.h"
#include "core/star_fit.h"
#include "core/status_macros.h"
#include "core/straight_lines.h"

namespace ridgeline {
namespace {

constexpr double kFlatRad = DegToRad(kNoiseFlatDeg);

// The end of `edge` that is not `v`.
int OtherEnd(const TriMesh& mesh, int edge, int v) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(edge), 0);
  const int a = mesh.from_vertex_handle(h).idx();
  return a == v ? mesh.to_vertex_handle(h).idx() : a;
}

// Per vertex: the summed face angles of its convex and concave edges
// below kNoiseMaxDeg, and how many edges are below it.
struct Sums {
  double convex = 0, concave = 0;
  int interior = 0;
  int bent = 0;  // Of those, edges at kFlatRad or more.
  // With crease sides: the vertex's sharp edges cut its star into sides
  // that each bend one way (OneWaySides); never summed.
  bool one_way_sides = false;
};

// Do the small bent edges at v bend one way on each side of its creases?
// The sharp edges (kNoiseMaxDeg or more, boundaries too) cut the star, in
// its rotational order, into sides; with two sharp edges or more, a side
// that holds bent edges both ways in balance (kNoiseBalance) is what
// noise makes, and a clean crease between a convex and a concave surface
// (a cone meeting a groove's cylinder) has none.
bool OneWaySides(const TriMesh& mesh, const MeshMeasures& m,
                 const std::vector<int8_t>& bent_sign, double upper_rad,
                 int v) {
  const double max_noise = DegToRad(kNoiseMaxDeg);
  double sum[2] = {0, 0}, first[2] = {0, 0};
  int sharp = 0;
  bool mixed = false;
  auto close = [&] {
    const double lo = std::min(sum[0], sum[1]), hi = std::max(sum[0], sum[1]);
    mixed |= lo > 0 && lo >= kNoiseBalance * hi;
  };
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(v))) {
    const int e = mesh.edge_handle(h).idx();
    if (m.face_angle[e] >= max_noise) {
      if (m.face_angle[e] >= upper_rad) return false;
      if (sharp++ == 0) {
        first[0] = sum[0], first[1] = sum[1];
      } else {
        close();
      }
      sum[0] = sum[1] = 0;
      continue;
    }
    if (bent_sign[e] > 0) sum[0] += m.face_angle[e];
    if (bent_sign[e] < 0) sum[1] += m.face_angle[e];
  }
  if (sharp < 2) return false;
  // The side before the first sharp edge goes on after the last.
  sum[0] += first[0], sum[1] += first[1];
  close();
  return !mixed;
}

// By edge: the sign each bent edge (kFlatRad up to kNoiseMaxDeg) bends by
// (EdgeConvexity), 0 for every other edge. Computed once per edge, though
// both ends' sums read it. The same scan lists the edges that are not flat
// into `out` (LocalNoise::not_flat), each half its own while few.
absl::StatusOr<std::vector<int8_t>> BentSigns(const TriMesh& mesh,
                                              const MeshMeasures& m,
                                              const StopToken* stop,
                                              LocalNoise& out) {
  const double max_noise = DegToRad(kNoiseMaxDeg);
  std::vector<int8_t> sign(mesh.n_edges(), 0);
  const size_t most = sign.size() / kNotFlatSparseShare;
  // A cache line each: the two halves' threads push at once.
  struct alignas(64) Listed {
    std::vector<int> edges;
    bool many = false;
  } listed[2];
  RIDGELINE_RETURN_IF_ERROR(
      RunInHalves(sign.size(), stop, [&](size_t begin, size_t end, int half) {
        Listed& list = listed[half];
        for (size_t e = begin; e < end; ++e) {
          const double a = m.face_angle[e];
          if (a < kFlatRad) continue;
          if (!list.many) {
            list.edges.push_back(static_cast<int>(e));
            list.many = list.edges.size() > most;
          }
          if (a < max_noise) {
            sign[e] = static_cast<int8_t>(
                EdgeConvexity(mesh, m, static_cast<int>(e)));
          }
        }
      }));
  if (!listed[0].many && !listed[1].many &&
      listed[0].edges.size() + listed[1].edges.size() <= most) {
    out.not_flat = std::move(listed[0].edges);
    out.not_flat.insert(out.not_flat.end(), listed[1].edges.begin(),
                        listed[1].edges.end());
    out.not_flat_known = true;
  }
  return sign;
}

// Does some vertex have both a convex and a concave bent edge? None can
// balance (Balanced) without: both sums must be above 0. On a clean mesh
// (flat fans, strips bending one way) this answers for the whole stage
// from the few bent edges, without a pass round every vertex: only the
// edges not flat (`noise.not_flat`) are looked at where they are known.
bool MayBalance(const TriMesh& mesh, const std::vector<int8_t>& bent_sign,
                const LocalNoise& noise) {
  std::vector<uint8_t> ways(mesh.n_vertices(), 0);  // Bit 1 convex, 2 concave.
  const size_t n =
      noise.not_flat_known ? noise.not_flat.size() : bent_sign.size();
  for (size_t i = 0; i < n; ++i) {
    const size_t e =
        noise.not_flat_known ? static_cast<size_t>(noise.not_flat[i]) : i;
    if (bent_sign[e] == 0) continue;
    const uint8_t way = bent_sign[e] > 0 ? 1 : 2;
    const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(e), 0);
    for (auto v : {mesh.from_vertex_handle(h), mesh.to_vertex_handle(h)}) {
      if ((ways[v.idx()] |= way) == 3) return true;
    }
  }
  return false;
}

absl::StatusOr<std::vector<Sums>> OwnSums(const TriMesh& mesh,
                                          const MeshMeasures& m,
                                          const std::vector<int8_t>& bent_sign,
                                          double crease_sides,
                                          const StopToken* stop) {
  const double max_noise = DegToRad(kNoiseMaxDeg);
  std::vector<Sums> own(mesh.n_vertices());
  RIDGELINE_RETURN_IF_ERROR(
      RunInHalves(own.size(), stop, [&](size_t begin, size_t end, int) {
        for (size_t v = begin; v < end; ++v) {
          Sums& sums = own[v];
          for (auto h : mesh.voh_range(TriMesh::VertexHandle(v))) {
            const int e = mesh.edge_handle(h).idx();
            const double a = m.face_angle[e];
            // Sharp edges are what the noise is judged beside, not noise.
            if (a >= max_noise) continue;
            ++sums.interior;
            if (a < kFlatRad) continue;
            ++sums.bent;
            if (bent_sign[e] > 0) sums.convex += a;
            if (bent_sign[e] < 0) sums.concave += a;
          }
          sums.one_way_sides = crease_sides > 0 && sums.convex > 0 &&
                               sums.concave > 0 &&
                               OneWaySides(mesh, m, bent_sign, crease_sides,
                                           static_cast<int>(v));
        }
      }));
  return own;
}

// Do these sums balance: both ways, bent enough, and mostly bent?
bool Balanced(const Sums& s) {
  constexpr double kMinAlternation = DegToRad(kNoiseAlternationDeg);
  return s.interior > 0 &&
         std::min(s.convex, s.concave) >=
             kNoiseBalance * std::max(s.convex, s.concave) &&
         s.convex + s.concave >= kMinAlternation * s.interior &&
         s.bent >= kNoiseBentFraction * s.interior;
}

// Whether a vertex balances on its own edges (Balanced) and, with `fitted`,
// its star lies off every smooth surface (StarFitResidual above
// kNoiseFitMinResidual): a clean unstructured mesh's diagonals balance too,
// but its vertices lie on the surface. With `regular`, a star that repeats
// at its neighbours (IsRegularStar: a ring of a revolved or swept surface)
// does not balance as noise either. Each vertex is judged when first
// asked and remembered: a neighbourhood is decided once a quarter of it is
// known to be noisy, so most fits are never made. The answers do not depend
// on who asks first; two threads asking at once may both fit, and store the
// same answer.
class OwnNoise {
 public:
  OwnNoise(const TriMesh& mesh, const MeshMeasures& m,
           const StraightLines& lines, const std::vector<Sums>& own,
           bool fitted, bool regular)
      : mesh_(mesh),
        m_(m),
        lines_(lines),
        own_(own),
        fitted_(fitted),
        regular_(regular),
        answer_(own.size()) {}

  // The answer when known, else -1.
  int Known(int v) const {
    const uint8_t a = answer_[v].load(std::memory_order_relaxed);
    return a == kUnknown ? -1 : a == kYes;
  }
  int Ask(int v) {
    const int known = Known(v);
    if (known >= 0) return known;
    const bool noisy = Balanced(own_[v]) && !own_[v].one_way_sides &&
                       (lines_.line_point[v] ||
                        ((!regular_ || !Regular(v)) &&
                         (!fitted_ || StarFitResidual(mesh_, v, &lines_) >
                                          kNoiseFitMinResidual)));
    answer_[v].store(noisy ? kYes : kNo, std::memory_order_relaxed);
    return noisy;
  }

 private:
  static constexpr uint8_t kUnknown = 0, kNo = 1, kYes = 2;

  // IsRegularStar, asked only when kRegularStarMatches neighbours have v's
  // sums (Sums: what the star's folds below kNoiseMaxDeg add up to), which
  // a repeating star's neighbours have and noise's almost never: on noisy
  // ground the stars are not compared.
  bool Regular(int v) const {
    constexpr double kTol = DegToRad(kRegularStarTolDeg);
    const Sums& a = own_[v];
    const double tol = kTol * std::max(a.bent, 1);
    int alike = 0;
    for (auto h : mesh_.voh_range(TriMesh::VertexHandle(v))) {
      const Sums& b = own_[lines_.NeighbourAcross(mesh_, h)];
      alike += a.bent == b.bent && a.interior == b.interior &&
               std::fabs(a.convex - b.convex) <= tol &&
               std::fabs(a.concave - b.concave) <= tol;
    }
    return alike >= kRegularStarMatches && IsRegularStar(mesh_, m_, lines_, v);
  }
  const TriMesh& mesh_;
  const MeshMeasures& m_;
  const StraightLines& lines_;
  const std::vector<Sums>& own_;
  const bool fitted_, regular_;
  std::vector<std::atomic<uint8_t>> answer_;  // Value-initialised: kUnknown.
};

// Whether v's neighbourhood alternates: the sums over the vertex and its
// neighbours balance, and a quarter of those vertices balance on their own
// edges too (OwnNoise, asked only until the quarter is reached). Neighbours
// are taken past line points (straight_lines.h), which never alternate
// themselves: split edges leave the verdicts as they were.
bool Alternates(const TriMesh& mesh, const StraightLines& lines,
                const std::vector<Sums>& own, OwnNoise& own_noise, int v) {
  if (lines.line_point[v]) return false;
  Sums s = own[v];
  int count = 1, known = own_noise.Known(v) == 1;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(v))) {
    const int w = lines.NeighbourAcross(mesh, h);
    const Sums& o = own[w];
    s.convex += o.convex;
    s.concave += o.concave;
    s.interior += o.interior;
    s.bent += o.bent;
    ++count;
    known += own_noise.Known(w) == 1;
  }
  // Over the vertex and its neighbours: some 40 edges on a regular mesh,
  // so that six edges' chance balance decides nothing.
  if (!Balanced(s)) return false;
  if (4 * known >= count) return true;
  int noisy = own_noise.Ask(v);
  if (4 * noisy >= count) return true;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(v))) {
    noisy += own_noise.Ask(lines.NeighbourAcross(mesh, h));
    if (4 * noisy >= count) return true;
  }
  return false;
}

// By vertex: 1 where the neighbourhood alternates (Alternates).
absl::StatusOr<std::vector<uint8_t>> Alternating(const TriMesh& mesh,
                                                 const MeshMeasures& m,
                                                 const StraightLines& lines,
                                                 const std::vector<Sums>& own,
                                                 bool fitted, bool regular,
                                                 const StopToken* stop) {
  OwnNoise own_noise(mesh, m, lines, own, fitted, regular);
  std::vector<uint8_t> alternating(own.size(), 0);
  RIDGELINE_RETURN_IF_ERROR(
      RunInHalves(own.size(), stop, [&](size_t begin, size_t end, int) {
        for (size_t v = begin; v < end; ++v) {
          alternating[v] =
              Alternates(mesh, lines, own, own_noise, static_cast<int>(v));
        }
      }));
  return alternating;
}

}  // namespace

absl::StatusOr<LocalNoise> FindLocalNoise(const TriMesh& mesh,
                                          const MeshMeasures& m,
                                          const StopToken* stop, bool fitted,
                                          bool regular, double crease_sides) {
  const size_t n_vertices = mesh.n_vertices();
  LocalNoise out;
  out.noisy_vertex.assign(n_vertices, 0);
  out.noisy_edge.assign(mesh.n_edges(), 0);
  RIDGELINE_ASSIGN_OR_RETURN(const std::vector<int8_t> bent_sign,
                             BentSigns(mesh, m, stop, out));
  // No neighbourhood alternates unless a quarter of its vertices balance on
  // their own edges: where none does anywhere (a clean mesh), nothing is
  // noisy, and the passes over neighbourhoods would find nothing.
  if (!MayBalance(mesh, bent_sign, out)) return out;
  RIDGELINE_ASSIGN_OR_RETURN(const std::vector<Sums> own,
                             OwnSums(mesh, m, bent_sign, crease_sides, stop));
  if (std::none_of(own.begin(), own.end(), Balanced)) return out;
  const StraightLines lines = FindStraightLines(mesh, m.face_angle);
  RIDGELINE_ASSIGN_OR_RETURN(
      const std::vector<uint8_t> alternating,
      Alternating(mesh, m, lines, own, fitted, regular, stop));
  if (std::none_of(alternating.begin(), alternating.end(),
                   [](uint8_t x) { return x != 0; })) {
    return out;
  }
  RIDGELINE_RETURN_IF_ERROR(
      RunInHalves(n_vertices, stop, [&](size_t begin, size_t end, int) {
        for (size_t v = begin; v < end; ++v) {
          if (lines.line_point[v]) continue;
          // A crease through noise bends one way, so its own vertices and
          // those of a narrow chamfer beside it may not alternate; the
          // noise either side of them does, and it moved their
          // neighbours.
          uint8_t noisy = alternating[v];
          for (auto h : mesh.voh_range(TriMesh::VertexHandle(v))) {
            noisy |= alternating[lines.NeighbourAcross(mesh, h)];
          }
          out.noisy_vertex[v] = noisy;
        }
      }));
  // A line point is as noisy as its line: the edge it splits was noisy
  // when either end was.
  for (size_t v = 0; v < n_vertices; ++v) {
    if (!lines.line_point[v]) continue;
    const std::array<int, 2>& end = lines.ends[v];
    out.noisy_vertex[v] = out.noisy_vertex[end[0]] | out.noisy_vertex[end[1]];
  }
  for (size_t v = 0; v < n_vertices; ++v) {
    out.noisy_vertices += out.noisy_vertex[v];
  }
  if (out.noisy_vertices == 0) return out;
  for (auto e : mesh.edges()) {
    if (out.noisy_vertex[e.v0().idx()] || out.noisy_vertex[e.v1().idx()]) {
      out.noisy_edge[e.idx()] = 1;
      ++out.noisy_edges;
    }
  }
  return out;
}

double LocalMedianAngle(const TriMesh& mesh, const std::vector<double>& angle,
                        int vertex) {
  double values[64];
  std::vector<double> more;
  size_t n = 0;
  for (auto h : mesh.voh_range(TriMesh::VertexHandle(vertex))) {
    const double a = angle[mesh.edge_handle(h).idx()];
    if (a >= M_PI) continue;
    if (n < 64) {
      values[n] = a;
    } else {
      if (more.empty()) more.assign(values, values + 64);
      more.push_back(a);
    }
    ++n;
  }
  if (n == 0) return 0;
  double* data = more.empty() ? values : more.data();
  std::nth_element(data, data + (n - 1) / 2, data + n);
  return data[(n - 1) / 2];
}

double LocalNoiseLevel(const TriMesh& mesh, const std::vector<double>& angle,
                       int vertex) {
  return NoiseLevels(mesh, angle).Level(vertex);
}

const std::array<int, 2>& NoiseLevels::LineEdges(int vertex) {
  auto it = line_edges_.find(vertex);
  if (it == line_edges_.end()) {
    it = line_edges_.emplace(vertex, LineEdgesAt(mesh_, angle_, vertex)).first;
  }
  return it->second;
}

// AlongLine with the line edges kept.
int NoiseLevels::Along(int from, int edge) {
  int at = OtherEnd(mesh_, edge, from);
  for (int step = 0; step < kMaxLineSteps; ++step) {
    const std::array<int, 2> line = LineEdges(at);
    if (line[0] != edge && line[1] != edge) break;
    edge = line[0] == edge ? line[1] : line[0];
    at = OtherEnd(mesh_, edge, at);
  }
  return at;
}

double NoiseLevels::Median(int vertex) {
  auto it = median_.find(vertex);
  if (it == median_.end()) {
    it = median_.emplace(vertex, LocalMedianAngle(mesh_, angle_, vertex)).first;
  }
  return it->second;
}

// The level of a vertex that is no line point: its neighbours are taken
// past line points, so that split edges leave the level as it was.
double NoiseLevels::OffLines(int vertex) {
  if (auto it = off_lines_.find(vertex); it != off_lines_.end()) {
    return it->second;
  }
  double level = Median(vertex);
  int seen = 0;
  for (auto h : mesh_.voh_range(TriMesh::VertexHandle(vertex))) {
    if (seen++ == kLevelNeighbours) break;
    level = std::min(level, Median(Along(vertex, mesh_.edge_handle(h).idx())));
  }
  off_lines_.emplace(vertex, level);
  return level;
}

double NoiseLevels::Level(int vertex) {
  if (auto it = level_.find(vertex); it != level_.end()) return it->second;
  // A line point (straight_lines.h) is no vertex of the surface: it is as
  // noisy as the ends of its line, whose edge it splits.
  const std::array<int, 2> line = LineEdges(vertex);
  double level = 0;
  if (line[0] >= 0) {
    for (int edge : line) {
      const int end = Along(vertex, edge);
      if (LineEdges(end)[0] < 0) level = std::max(level, OffLines(end));
    }
  } else {
    level = OffLines(vertex);
  }
  level_.emplace(vertex, level);
  return level;
}

}  // namespace ridgeline
