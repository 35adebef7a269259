#include "core/star_fit.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/bounded_valence.h"

namespace ridgeline {
namespace {

// f = z + c . (1, x, y, x^2, y^2, x y, z^2, x z, y z): every quadric
// surface whose normal at the vertex is not in its tangent plane.
constexpr int kTerms = 9;
// A fit of kTerms terms to fewer points says nothing of their scatter.
constexpr int kMinPoints = kTerms + 3;
// At most the vertex, kStarFitMaxValence neighbours and their neighbours.
constexpr int kMaxPoints = 1 + kStarFitMaxValence * (kStarFitMaxValence + 1);

struct StarPoints {
  TriMesh::Point p[kMaxPoints];
  double weight[kMaxPoints];
  int count = 0;
  int inner = 0;  // The first `inner` points: the vertex and its neighbours.
};

bool Has(const StarPoints& s, int from, const TriMesh::Point& q) {
  for (int i = from; i < s.count; ++i) {
    if (s.p[i] == q) return true;
  }
  return false;
}

// The neighbours of `v`, past line points when `lines` is given.
template <typename Visit>
void ForNeighbours(const TriMesh& mesh, const StraightLines* lines,
                   TriMesh::VertexHandle v, Visit visit) {
  for (auto h : mesh.voh_range(v)) {
    visit(TriMesh::VertexHandle(lines ? lines->NeighbourAcross(mesh, h)
                                      : mesh.to_vertex_handle(h).idx()));
  }
}

// The vertex, its neighbours (weight 1) and their other neighbours (weight
// `outer`); false at a boundary or past kStarFitMaxValence. A neighbour's
// valence is counted on the walk that takes its neighbours, so each star is
// walked once.
bool Collect(const TriMesh& mesh, const StraightLines* lines,
             TriMesh::VertexHandle v, double outer, StarPoints& s) {
  if (mesh.is_boundary(v) || ValenceAbove(mesh, v, kStarFitMaxValence)) {
    return false;
  }
  s.p[0] = mesh.point(v);
  s.weight[0] = 1;
  s.count = 1;
  ForNeighbours(mesh, lines, v, [&](TriMesh::VertexHandle w) {
    s.p[s.count] = mesh.point(w);
    s.weight[s.count++] = 1;
  });
  s.inner = s.count;
  bool ok = true;
  ForNeighbours(mesh, lines, v, [&](TriMesh::VertexHandle w) {
    if (!ok) return;
    if (outer <= 0) {
      ok = !ValenceAbove(mesh, w, kStarFitMaxValence);
      return;
    }
    int valence = 0;
    for (auto h : mesh.voh_range(w)) {
      if (++valence > kStarFitMaxValence) {
        ok = false;
        return;
      }
      const TriMesh::Point& q = mesh.point(
          TriMesh::VertexHandle(lines ? lines->NeighbourAcross(mesh, h)
                                      : mesh.to_vertex_handle(h).idx()));
      if (Has(s, 0, q)) continue;
      s.p[s.count] = q;
      s.weight[s.count++] = outer;
    }
  });
  return ok;
}

// Solves the kTerms x kTerms system a x = b in place (Gaussian elimination
// with partial pivoting); false when singular.
bool Solve(double a[kTerms][kTerms], double b[kTerms]) {
  for (int c = 0; c < kTerms; ++c) {
    int pivot = c;
    for (int r = c + 1; r < kTerms; ++r) {
      if (std::fabs(a[r][c]) > std::fabs(a[pivot][c])) pivot = r;
    }
    if (!(std::fabs(a[pivot][c]) > 1e-12)) return false;
    std::swap(a[c], a[pivot]);
    std::swap(b[c], b[pivot]);
    for (int r = c + 1; r < kTerms; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k < kTerms; ++k) a[r][k] -= f * a[c][k];
      b[r] -= f * b[c];
    }
  }
  for (int c = kTerms - 1; c >= 0; --c) {
    for (int k = c + 1; k < kTerms; ++k) b[c] -= a[c][k] * b[k];
    b[c] /= a[c][c];
  }
  return true;
}

void Terms(const double p[3], double t[kTerms]) {
  const double x = p[0], y = p[1], z = p[2];
  const double row[kTerms] = {1,     x,     y,     x * x, y * y,
                              x * y, z * z, x * z, y * z};
  std::copy(row, row + kTerms, t);
}

// How far p lies off the surface f = 0, to first order: |f| / |grad f|.
double Distance(const double c[kTerms], const double p[3]) {
  const double x = p[0], y = p[1], z = p[2];
  double t[kTerms];
  Terms(p, t);
  double f = z;
  for (int k = 0; k < kTerms; ++k) f += c[k] * t[k];
  const double gx = c[1] + 2 * c[3] * x + c[5] * y + c[7] * z;
  const double gy = c[2] + 2 * c[4] * y + c[5] * x + c[8] * z;
  const double gz = 1 + 2 * c[6] * z + c[7] * x + c[8] * y;
  const double g = std::sqrt(gx * gx + gy * gy + gz * gz);
  return g > 0 ? std::fabs(f) / g : std::fabs(f);
}

// The tangent frame at the vertex: its area-weighted normal and two axes
// across it; false for a star of no area.
bool Frame(const TriMesh& mesh, TriMesh::VertexHandle v, TriMesh::Point& t1,
           TriMesh::Point& t2, TriMesh::Point& n) {
  n = TriMesh::Point(0, 0, 0);
  for (auto f : mesh.vf_range(v)) {
    auto it = mesh.cfv_iter(f);
    const TriMesh::Point a = mesh.point(*it);
    const TriMesh::Point b = mesh.point(*++it);
    const TriMesh::Point c = mesh.point(*++it);
    n += OpenMesh::cross(b - a, c - a);
  }
  const double len = n.norm();
  if (!(len > 0)) return false;
  n /= len;
  t1 =
      std::fabs(n[0]) < 0.9 ? TriMesh::Point(1, 0, 0) : TriMesh::Point(0, 1, 0);
  t1 = (t1 - OpenMesh::dot(t1, n) * n).normalized();
  t2 = OpenMesh::cross(n, t1);
  return true;
}

// The quadric through `count` points by weighted least squares, its z
// terms damped by `curl_ridge`; false when singular.
bool FitQuadric(const double (*xyz)[3], const double* weight, int count,
                double curl_ridge, double c[kTerms]) {
  double a[kTerms][kTerms] = {};
  std::fill(c, c + kTerms, 0.0);
  double used = 0;
  for (int i = 0; i < count; ++i) {
    if (weight[i] <= 0) continue;
    used += 1;
    double t[kTerms], wt[kTerms];
    Terms(xyz[i], t);
    for (int r = 0; r < kTerms; ++r) wt[r] = weight[i] * t[r];
    // The upper triangle only, mirrored below: at the weight 1 every point
    // has, (1 t_r) t_k is t_k t_r exactly.
    for (int r = 0; r < kTerms; ++r) {
      for (int k = r; k < kTerms; ++k) a[r][k] += wt[r] * t[k];
      c[r] -= wt[r] * xyz[i][2];
    }
  }
  for (int r = 1; r < kTerms; ++r) {
    for (int k = 0; k < r; ++k) a[r][k] = a[k][r];
  }
  // The terms in z let the surface curl round a coarse cylinder or sphere;
  // left free, they fit two parallel planes through noise of one amplitude
  // either way, or two planes meeting at a crease.
  for (int k = 6; k < kTerms; ++k) a[k][k] += curl_ridge * used;
  return Solve(a, c);
}

}  // namespace

double StarFitResidual(const TriMesh& mesh, int vertex,
                       const StraightLines* lines, double outer_weight,
                       double curl_ridge) {
  const TriMesh::VertexHandle v(vertex);
  StarPoints s;
  TriMesh::Point t1, t2, n;
  if (!Collect(mesh, lines, v, outer_weight, s) || s.count < kMinPoints ||
      !Frame(mesh, v, t1, t2, n)) {
    return kNoFit;
  }
  double scale = 0;
  for (int i = 1; i < s.inner; ++i) scale += (s.p[i] - s.p[0]).norm();
  scale /= s.inner - 1;
  if (!(scale > 0)) return kNoFit;
  // Coordinates in edge lengths, so that the system is as well conditioned
  // on a 1e-3 mm part as on a 1e3 mm one.
  double xyz[kMaxPoints][3];
  for (int i = 0; i < s.count; ++i) {
    const TriMesh::Point d = (s.p[i] - s.p[0]) / scale;
    xyz[i][0] = OpenMesh::dot(d, t1);
    xyz[i][1] = OpenMesh::dot(d, t2);
    xyz[i][2] = OpenMesh::dot(d, n);
  }
  double c[kTerms];
  if (!FitQuadric(xyz, s.weight, s.count, curl_ridge, c)) return kNoFit;
  // Points of another surface (across a crease near the vertex) miss the
  // fit by far more than the rest: fitted again without them.
  double d[kMaxPoints], sorted[kMaxPoints];
  for (int i = 0; i < s.count; ++i) sorted[i] = d[i] = Distance(c, xyz[i]);
  std::nth_element(sorted, sorted + s.count / 2, sorted + s.count);
  const double cut = kStarFitTrim * sorted[s.count / 2];
  int kept = 0;
  for (int i = 0; i < s.count; ++i) {
    if (i > 0 && d[i] > cut) s.weight[i] = 0;
    kept += s.weight[i] > 0;
  }
  const bool refit = kept < s.count;
  if (refit) {
    if (kept < kMinPoints) return kNoFit;
    if (!FitQuadric(xyz, s.weight, s.count, curl_ridge, c)) return kNoFit;
  }
  double sum = 0;
  int inner = 0;
  for (int i = 0; i < s.inner; ++i) {
    if (s.weight[i] <= 0) continue;
    const double e = refit ? Distance(c, xyz[i]) : d[i];
    sum += e * e;
    ++inner;
  }
  return std::sqrt(sum / inner);
}

}  // namespace ridgeline
