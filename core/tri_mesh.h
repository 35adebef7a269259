#ifndef RIDGELINE_CORE_TRI_MESH_H_
#define RIDGELINE_CORE_TRI_MESH_H_

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace ridgeline {

// The half-edge mesh every detector stage reads. Double precision: CAD
// meshes span many orders of magnitude and angles near 0 and pi must stay
// exact enough for acos.
struct TriMeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<TriMeshTraits>;

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TRI_MESH_H_
