#include "core/trihedral_corners.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angles.h"
#include "core/measures.h"

namespace ridgeline {

double SphericalExcess(double a, double b, double c) {
  const double s = 0.5 * (a + b + c);
  if (s >= M_PI || s - a <= 0 || s - b <= 0 || s - c <= 0) return -1.0;
  const double t = std::tan(0.5 * s) * std::tan(0.5 * (s - a)) *
                   std::tan(0.5 * (s - b)) * std::tan(0.5 * (s - c));
  return 4.0 * std::atan(std::sqrt(std::max(t, 0.0)));
}

namespace {

// The face angles of the edges opposite v in v's triangles, summed into
// `turning`; false when one of them is a boundary edge. O(valence).
bool FarEdgesTurning(const TriMesh& mesh, const std::vector<double>& face_angle,
                     TriMesh::VertexHandle vh, double& turning) {
  for (auto h : mesh.voh_range(vh)) {
    if (mesh.is_boundary(h)) return false;
    const auto far = mesh.next_halfedge_handle(h);
    if (mesh.is_boundary(mesh.edge_handle(far))) return false;
    turning += face_angle[mesh.edge_handle(far).idx()];
  }
  return true;
}

}  // namespace

bool IsTrihedralCorner(const TriMesh& mesh,
                       const std::vector<double>& crease_angle,
                       const std::vector<double>& face_angle,
                       double face_angle_upper_rad,
                       const std::vector<double>& angle_defect,
                       double angle_defect_lower_rad, int v, bool far_sectors) {
  const double defect = std::fabs(angle_defect[v]);
  if (defect < angle_defect_lower_rad) return false;
  const TriMesh::VertexHandle vh(v);
  std::array<TriMesh::VertexHandle, 3> far;
  std::array<double, 3> angle{};
  int creases = 0, others = 0;
  double sector_turning = 0;
  for (auto h : mesh.voh_range(vh)) {
    const int e = mesh.edge_handle(h).idx();
    if (crease_angle[e] < face_angle_upper_rad) {
      sector_turning += face_angle[e];
      ++others;
      continue;
    }
    if (creases == 3) return false;
    far[creases] = mesh.to_vertex_handle(h);
    angle[creases++] = face_angle[e];
  }
  if (creases != 3) return false;
  if (others == 0 &&
      !(far_sectors && FarEdgesTurning(mesh, face_angle, vh, sector_turning))) {
    return false;
  }
  const double weakest = std::min({angle[0], angle[1], angle[2]});
  if (sector_turning * kTrihedralSectorRatio > weakest) return false;
  const double min_turn = kTrihedralMinTurnDeg * kRadPerDeg;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (TurningAngle(mesh.point(far[i]), mesh.point(vh), mesh.point(far[j])) <
        min_turn) {
      return false;
    }
  }
  const double excess = SphericalExcess(angle[0], angle[1], angle[2]);
  return excess > 0 &&
         std::fabs(defect - excess) <= kTrihedralDefectTolerance * defect;
}

void MarkTrihedralCorners(const TriMesh& mesh,
                          const std::vector<double>& crease_angle,
                          const std::vector<double>& face_angle,
                          double face_angle_upper_rad,
                          const std::vector<double>& angle_defect,
                          double angle_defect_lower_rad,
                          std::vector<Subcurve>& pieces, bool far_sectors) {
  auto corner = [&](int v) {
    return IsTrihedralCorner(mesh, crease_angle, face_angle,
                             face_angle_upper_rad, angle_defect,
                             angle_defect_lower_rad, v, far_sectors);
  };
  MarkCrispPieceCorners(crease_angle, face_angle_upper_rad, pieces, corner);
}

}  // namespace ridgeline
