#ifndef RIDGELINE_CORE_SPACE_CIRCLE_H_
#define RIDGELINE_CORE_SPACE_CIRCLE_H_

#include <array>
#include <cmath>

#include "core/tri_mesh.h"

namespace ridgeline {

// A circle in space: centre, unit normal, radius (0: none). Shared by the
// two rules that read a closed loop of mesh edges as a circle of the part:
// profile circles (profile_circles.h) and circle bands (circle_bands.h).
struct SpaceCircle {
  OpenMesh::Vec3d centre{0, 0, 0}, normal{0, 0, 0};
  double radius = 0;

  // The point's profile: its height along the normal and its distance from
  // the axis less the radius (the circle itself is at (0, 0)).
  std::array<double, 2> Profile(const OpenMesh::Vec3d& p) const {
    const OpenMesh::Vec3d d = p - centre;
    const double h = OpenMesh::dot(d, normal);
    return {h, (d - normal * h).norm() - radius};
  }
  // Within `share` of the radius of the circle.
  bool On(const OpenMesh::Vec3d& p, double share) const {
    const std::array<double, 2> q = Profile(p);
    return std::hypot(q[0], q[1]) <= share * radius;
  }
};

// The circle through a, b, c (none when they are nearly on one line).
inline SpaceCircle CircleThrough(const OpenMesh::Vec3d& a,
                                 const OpenMesh::Vec3d& b,
                                 const OpenMesh::Vec3d& c) {
  const OpenMesh::Vec3d u = a - c, v = b - c, w = OpenMesh::cross(u, v);
  const double w2 = w.sqrnorm();
  SpaceCircle out;
  if (!(w2 > 1e-12 * u.sqrnorm() * v.sqrnorm())) return out;
  out.centre =
      c + OpenMesh::cross(v * u.sqrnorm() - u * v.sqrnorm(), w) / (2 * w2);
  out.normal = w / std::sqrt(w2);
  out.radius = (a - out.centre).norm();
  return out;
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_SPACE_CIRCLE_H_
