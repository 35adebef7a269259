#include "core/revolved_folds.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angles.h"
#include "core/axis_frame.h"

namespace ridgeline {
namespace {

using Vec3 = OpenMesh::Vec3d;

// A best candidate this far off (of the band's size) is not refined.
constexpr double kRefineMaxResidual = 0.05;
// Rim chords kept as axis candidates, and how far off parallel two must be
// (the sine of their angle) for their cross product to count.
constexpr size_t kRimCandidates = 8;
constexpr double kRimMinSine = 0.2;

struct Profile {
  double cx = 0, cy = 0;       // The axis, in the frame normal to it.
  double residual = INFINITY;  // Largest profile miss / the band's size.
};

// Least squares of sum_k c_k col_k = rhs over the first `n` columns (normal
// equations, partial pivoting); false when they are singular.
bool Solve(std::array<std::array<double, 6>, 5> s, int n,
           std::array<double, 5>& x) {
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < n; ++r) {
      if (std::fabs(s[r][c]) > std::fabs(s[pivot][c])) pivot = r;
    }
    if (!(std::fabs(s[pivot][c]) > 1e-12 * (1 + std::fabs(s[0][0])))) {
      return false;
    }
    std::swap(s[c], s[pivot]);
    for (int r = c + 1; r < n; ++r) {
      const double f = s[r][c] / s[c][c];
      for (int k = c; k < n; ++k) s[r][k] -= f * s[c][k];
      s[r][5] -= f * s[c][5];
    }
  }
  for (int c = n - 1; c >= 0; --c) {
    double v = s[c][5];
    for (int k = c + 1; k < n; ++k) v -= s[c][k] * x[k];
    x[c] = v / s[c][c];
  }
  return true;
}

// The axis's position for direction `axis`: the algebraic fit of
// x^2 + y^2 + D x + E y + F + G h + H h^2 = 0 (a cone's section radius is
// linear in the height h; a circle alone when the heights are all one),
// then the radius fitted as a line in h and its largest miss; the points
// in units of the band's size (Revolved).
Profile FitProfile(const std::vector<Vec3>& points, const Vec3& axis) {
  const std::array<Vec3, 2> f = AxisFrame(axis);
  std::array<std::array<double, 6>, 5> s{};
  for (const Vec3& p : points) {
    const double x = OpenMesh::dot(p, f[0]), y = OpenMesh::dot(p, f[1]);
    const double h = OpenMesh::dot(p, axis);
    const double row[5] = {x, y, 1, h, h * h};
    const double z = -(x * x + y * y);
    for (int i = 0; i < 5; ++i) {
      s[i][5] += row[i] * z;
      for (int j = 0; j < 5; ++j) s[i][j] += row[i] * row[j];
    }
  }
  std::array<double, 5> sol{};
  Profile out;
  if (!Solve(s, 5, sol) && !Solve(s, 3, sol)) return out;
  out.cx = -sol[0] / 2, out.cy = -sol[1] / 2;
  std::vector<double> h, rho;
  double mh = 0, mr = 0;
  for (const Vec3& p : points) {
    h.push_back(OpenMesh::dot(p, axis));
    rho.push_back(std::hypot(OpenMesh::dot(p, f[0]) - out.cx,
                             OpenMesh::dot(p, f[1]) - out.cy));
    mh += h.back(), mr += rho.back();
  }
  mh /= points.size(), mr /= points.size();
  double shh = 0, shr = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    shh += (h[i] - mh) * (h[i] - mh), shr += (h[i] - mh) * (rho[i] - mr);
  }
  const double k = shh > 1e-18 ? shr / shh : 0;
  double worst = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    worst = std::max(worst, std::fabs(rho[i] - mr - k * (h[i] - mh)));
  }
  out.residual = worst;
  return out;
}

// The unit direction least along the normals (centred about their mean:
// a cone's normals lie in one plane normal to its axis; not centred: a
// cylinder's pass through the origin too): the smallest eigenvector of
// their scatter, by power iteration on trace - scatter.
Vec3 LeastScatter(const std::vector<Vec3>& normals, bool centred) {
  Vec3 mean(0, 0, 0);
  if (centred) {
    for (const Vec3& n : normals) mean += n;
    mean /= normals.size();
  }
  double s[3][3] = {};
  for (const Vec3& n : normals) {
    const Vec3 d = n - mean;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) s[i][j] -= d[i] * d[j];
    }
  }
  return LeastScatterDirection(s);
}

// Where the axis may lie: least along the normals (centred or not), or
// normal to two rim chords (the band's edges at theta_u or more: chords of
// circles round the axis where the band is a cone's or a cylinder's).
std::vector<Vec3> AxisCandidates(const std::vector<Vec3>& normals,
                                 const std::vector<Vec3>& rims) {
  std::vector<Vec3> out = {LeastScatter(normals, true),
                           LeastScatter(normals, false)};
  for (size_t i = 0; i < rims.size(); ++i) {
    for (size_t k = i + 1; k < rims.size(); ++k) {
      const Vec3 c = OpenMesh::cross(rims[i], rims[k]);
      if (c.norm() >= kRimMinSine) out.push_back(c.normalized());
    }
  }
  return out;
}

// Do the points turn round the axis: kRevolvedMinSpanDeg covered, at
// kRevolvedMinPositions distinct angles?
bool TurnsRound(const std::vector<Vec3>& points, const Vec3& axis,
                const Profile& fit) {
  const std::vector<double> gap = AngleGapsRound(points, axis, fit.cx, fit.cy);
  const double widest = *std::max_element(gap.begin(), gap.end());
  const auto positions = std::count_if(
      gap.begin(), gap.end(), [](double g) { return g > kRevolvedSameDeg; });
  return 360 - widest >= kRevolvedMinSpanDeg &&
         positions >= kRevolvedMinPositions;
}

// The band of edge e: faces reached from its two faces across edges below
// `max_rad`, at most `rings` faces away and kRevolvedMaxFaces in all.
std::vector<TriMesh::FaceHandle> Band(const TriMesh& mesh,
                                      const std::vector<double>& crease,
                                      double max_rad, int e, int rings,
                                      std::vector<Vec3>& rims) {
  rims.clear();
  std::vector<TriMesh::FaceHandle> band;
  for (int side = 0; side < 2; ++side) {
    const auto f =
        mesh.face_handle(mesh.halfedge_handle(TriMesh::EdgeHandle(e), side));
    if (f.is_valid()) band.push_back(f);
  }
  size_t begin = 0;
  for (int ring = 0; ring < rings; ++ring) {
    const size_t end = band.size();
    for (size_t i = begin; i < end; ++i) {
      for (auto h : mesh.fh_range(band[i])) {
        const auto g = mesh.opposite_halfedge_handle(h);
        const auto next = mesh.face_handle(g);
        if (!next.is_valid()) continue;
        if (!(crease[mesh.edge_handle(h).idx()] < max_rad)) {
          const Vec3 d = mesh.calc_edge_vector(h);
          if (d.norm() > 0 && rims.size() < kRimCandidates) {
            rims.push_back(d.normalized());
          }
          continue;
        }
        if (std::find(band.begin(), band.end(), next) != band.end()) continue;
        if (static_cast<int>(band.size()) >= kRevolvedMaxFaces) return band;
        band.push_back(next);
      }
    }
    begin = end;
  }
  return band;
}

// What the fit over a band says: no surface of revolution, one that the
// band turns round (a fold), or one it turns round too little to tell.
enum class Fit { kNone, kFold, kNarrow };

// Edge e judged by the header's rules over its band of `rings` rings.
Fit Revolved(const TriMesh& mesh, const MeshMeasures& m,
             const std::vector<double>& crease, double max_rad, int e,
             int rings) {
  std::vector<Vec3> rims;
  const std::vector<TriMesh::FaceHandle> band =
      Band(mesh, crease, max_rad, e, rings, rims);
  const double same = std::cos(kRevolvedSameDeg * kRadPerDeg);
  std::vector<Vec3> normals, distinct;
  std::vector<int> ids;
  for (auto f : band) {
    const Vec3& n = m.face_normal[f.idx()];
    normals.push_back(n);
    if (std::none_of(distinct.begin(), distinct.end(), [&](const Vec3& k) {
          return OpenMesh::dot(k, n) >= same;
        })) {
      distinct.push_back(n);
    }
    for (auto v : mesh.fv_range(f)) ids.push_back(v.idx());
  }
  if (static_cast<int>(distinct.size()) < kRevolvedMinNormals) {
    return Fit::kNone;
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  const Vec3 origin = mesh.point(TriMesh::VertexHandle(ids.front()));
  std::vector<Vec3> points;
  Vec3 lo(INFINITY, INFINITY, INFINITY), hi = -lo;
  for (int v : ids) {
    points.push_back(mesh.point(TriMesh::VertexHandle(v)) - origin);
    lo.minimize(points.back()), hi.maximize(points.back());
  }
  const double size = (hi - lo).norm();
  if (!(size > 0)) return Fit::kNone;
  // In units of the band's size, so that the fit (its pivots, its
  // residual) reads a part at any scale alike.
  for (Vec3& p : points) p /= size;
  Profile fit;
  Vec3 axis(0, 0, 1);
  for (const Vec3& a : AxisCandidates(normals, rims)) {
    const Profile c = FitProfile(points, a);
    if (c.residual < fit.residual) fit = c, axis = a;
  }
  if (!(fit.residual <= kRefineMaxResidual)) return Fit::kNone;
  axis = RefinedAxis(axis, fit,
                     [&](const Vec3& a) { return FitProfile(points, a); });
  if (!(fit.residual <= kRevolvedResidual)) return Fit::kNone;
  return TurnsRound(points, axis, fit) ? Fit::kFold : Fit::kNarrow;
}

}  // namespace

std::vector<int> RevolvedFoldEdges(const TriMesh& mesh,
                                   const MeshMeasures& measures,
                                   const std::vector<double>& crease,
                                   double max_rad,
                                   const std::vector<int>& crisp,
                                   bool wide_bands) {
  std::vector<int> out;
  for (int e : crisp) {
    if (mesh.is_boundary(TriMesh::EdgeHandle(e)) || !(crease[e] < max_rad))
      continue;
    // A band on one surface that turns too little round the axis is
    // widened once (wide_bands): a cylinder's long, wide chord facets
    // reach 54 degrees round in kRevolvedRings rings.
    Fit fit = Revolved(mesh, measures, crease, max_rad, e, kRevolvedRings);
    if (fit == Fit::kNarrow && wide_bands) {
      fit = Revolved(mesh, measures, crease, max_rad, e, kRevolvedWideRings);
    }
    if (fit == Fit::kFold) out.push_back(e);
  }
  return out;
}

}  // namespace ridgeline
