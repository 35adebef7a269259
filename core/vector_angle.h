#ifndef RIDGELINE_CORE_VECTOR_ANGLE_H_
#define RIDGELINE_CORE_VECTOR_ANGLE_H_

#include <cmath>

#include "OpenMesh/Core/Geometry/VectorT.hh"

namespace ridgeline {

// The angle between two vectors, in [0, pi] radians. By atan2 of the
// cross product's length and the dot product rather than by acos of the
// normalized dot: acos loses all precision near 0 and pi, where the rules
// ask whether a line runs straight on or a band lies flat.
inline double VectorAngle(const OpenMesh::Vec3d& a, const OpenMesh::Vec3d& b) {
  return std::atan2(OpenMesh::cross(a, b).norm(), OpenMesh::dot(a, b));
}

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_VECTOR_ANGLE_H_
