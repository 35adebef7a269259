#ifndef RIDGELINE_CORE_AXIS_FRAME_H_
#define RIDGELINE_CORE_AXIS_FRAME_H_

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/tri_mesh.h"

namespace ridgeline {

// Geometry about an axis through space, shared by the two rules that fit a
// surface of revolution to a band of faces: inscribed cylinders
// (inscribed_cylinder.h) and revolved folds (revolved_folds.h). All inline
// and O(1) but AngleGapsRound, O(n log n) in the points, and RefinedAxis,
// at most 4 kAxisMaxSteps fits.

// Two unit vectors completing `axis` (unit) to an orthonormal frame.
inline std::array<OpenMesh::Vec3d, 2> AxisFrame(const OpenMesh::Vec3d& axis) {
  const OpenMesh::Vec3d t = std::fabs(axis[0]) < 0.9 ? OpenMesh::Vec3d(1, 0, 0)
                                                     : OpenMesh::Vec3d(0, 1, 0);
  const OpenMesh::Vec3d u = OpenMesh::cross(axis, t).normalized();
  return {u, OpenMesh::cross(axis, u)};
}

// `v` turned by `angle` about the unit `axis` (Rodrigues), unit length.
inline OpenMesh::Vec3d TurnedAbout(const OpenMesh::Vec3d& v,
                                   const OpenMesh::Vec3d& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return (v * c + OpenMesh::cross(axis, v) * s +
          axis * (OpenMesh::dot(axis, v) * (1 - c)))
      .normalized();
}

// The gaps, in degrees and in order round the circle (the last one closes
// it), between the angles of `points` about the axis through (cx, cy) of
// AxisFrame(axis): how far round the axis the points reach.
inline std::vector<double> AngleGapsRound(
    const std::vector<OpenMesh::Vec3d>& points, const OpenMesh::Vec3d& axis,
    double cx, double cy) {
  const std::array<OpenMesh::Vec3d, 2> f = AxisFrame(axis);
  std::vector<double> angle;
  for (const OpenMesh::Vec3d& p : points) {
    angle.push_back(
        std::atan2(OpenMesh::dot(p, f[1]) - cy, OpenMesh::dot(p, f[0]) - cx) /
        kRadPerDeg);
  }
  std::sort(angle.begin(), angle.end());
  std::vector<double> gap;
  for (size_t i = 1; i < angle.size(); ++i) {
    gap.push_back(angle[i] - angle[i - 1]);
  }
  gap.push_back(angle.front() + 360 - angle.back());
  return gap;
}

// The unit direction least along a set of directions d, given
// `minus_scatter` = -sum d d^T: the smallest eigenvector of the scatter, by
// 32 steps of power iteration on trace - scatter (whose largest eigenvector
// it is; a 3 x 3 case converges in far fewer).
inline OpenMesh::Vec3d LeastScatterDirection(double (&minus_scatter)[3][3]) {
  double(&s)[3][3] = minus_scatter;
  const double trace = -(s[0][0] + s[1][1] + s[2][2]);
  for (int i = 0; i < 3; ++i) s[i][i] += trace;
  OpenMesh::Vec3d a(0.577, 0.578, 0.579);
  for (int k = 0; k < 32; ++k) {
    OpenMesh::Vec3d b(0, 0, 0);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) b[i] += s[i][j] * a[j];
    }
    if (!(b.norm() > 0)) break;
    a = b.normalized();
  }
  return a;
}

// The axis refinement of both fits: turn the axis about each of its frame's
// directions by a step, both ways, keep any turn whose fit is better, and
// halve the step when none is, from kAxisFirstStepDeg down to
// kAxisLastStepDeg, at most kAxisMaxSteps times. `fit(axis)` returns a
// result with a `residual` (smaller is better); `best` is the fit of
// `axis` on entry and of the returned axis on exit.
inline constexpr double kAxisFirstStepDeg = 8;
inline constexpr double kAxisLastStepDeg = 0.01;
inline constexpr int kAxisMaxSteps = 64;

template <typename Fit, typename Result>
OpenMesh::Vec3d RefinedAxis(OpenMesh::Vec3d axis, Result& best, Fit fit) {
  double step = kAxisFirstStepDeg * kRadPerDeg;
  for (int i = 0; i < kAxisMaxSteps && step >= kAxisLastStepDeg * kRadPerDeg;
       ++i) {
    bool better = false;
    for (const OpenMesh::Vec3d& about : AxisFrame(axis)) {
      for (double sign : {1.0, -1.0}) {
        const OpenMesh::Vec3d a = TurnedAbout(axis, about, sign * step);
        const Result c = fit(a);
        if (c.residual < best.residual) best = c, axis = a, better = true;
      }
    }
    if (!better) step /= 2;
  }
  return axis;
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_AXIS_FRAME_H_
