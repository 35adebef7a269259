#ifndef RIDGELINE_CORE_VEC3_H_
#define RIDGELINE_CORE_VEC3_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ridgeline {

// Vector arithmetic on input positions (MeshArrays::positions), for code
// that works in the caller's ids rather than on the OpenMesh mesh (whose
// own vector type does this). All inline and O(1).

using Vec3 = std::array<double, 3>;

// The distance to nothing: where no point was found yet, or none exists.
inline constexpr double kInfiniteDistance =
    std::numeric_limits<double>::infinity();

inline Vec3 Sub(const Vec3& a, const Vec3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline double Dot(const Vec3& a, const Vec3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline double Norm(const Vec3& a) { return std::sqrt(Dot(a, a)); }
inline double InfNorm(const Vec3& a) {
  return std::max({std::fabs(a[0]), std::fabs(a[1]), std::fabs(a[2])});
}
// |a - b|, Euclidean.
inline double Distance(const Vec3& a, const Vec3& b) { return Norm(Sub(a, b)); }
// |a - b|_inf.
inline double InfDistance(const Vec3& a, const Vec3& b) {
  return InfNorm(Sub(a, b));
}
// a + t (b - a).
inline Vec3 Lerp(const Vec3& a, const Vec3& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
          a[2] + t * (b[2] - a[2])};
}

// The parameter in [0, 1] of the point of segment a-b nearest to p (0 for a
// degenerate segment).
inline double ClosestSegmentParameter(const Vec3& p, const Vec3& a,
                                      const Vec3& b) {
  const Vec3 d = Sub(b, a);
  const double dd = Dot(d, d);
  if (!(dd > 0)) return 0;
  return std::clamp(Dot(Sub(p, a), d) / dd, 0.0, 1.0);
}

// The point of segment a-b nearest to p.
inline Vec3 ClosestSegmentPoint(const Vec3& p, const Vec3& a, const Vec3& b) {
  return Lerp(a, b, ClosestSegmentParameter(p, a, b));
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_VEC3_H_
