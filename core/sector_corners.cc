#include "core/sector_corners.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"
#include "core/measures.h"
#include "core/trihedral_corners.h"

namespace ridgeline {

double SphericalPolygonArea(const std::vector<OpenMesh::Vec3d>& n) {
  double area = 0;
  for (size_t i = 1; i + 1 < n.size(); ++i) {
    // Van Oosterom and Strackee's solid angle of the triangle n0, ni, nj.
    const OpenMesh::Vec3d& a = n[0];
    const OpenMesh::Vec3d& b = n[i];
    const OpenMesh::Vec3d& c = n[i + 1];
    const double num = OpenMesh::dot(a, OpenMesh::cross(b, c));
    const double den =
        1.0 + OpenMesh::dot(a, b) + OpenMesh::dot(b, c) + OpenMesh::dot(c, a);
    area += 2.0 * std::atan2(num, den);
  }
  return area;
}

namespace {

// v's creases and sectors, read once round its star.
struct Star {
  std::vector<TriMesh::VertexHandle> far;  // Each crease's far end, in order.
  std::vector<double> angle;               // Each crease's face angle.
  std::vector<OpenMesh::Vec3d> normal;     // Each sector's, after its crease.
  double other_turning = 0;                // Face angles of the other edges.
  int others = 0;
};

// False when v is on the boundary, has more than kSectorMaxCreases creases
// or a crease folding back by kSectorFoldMaxDeg or more (the rest of
// `star` is then unfinished). The star is walked from
// h to the halfedge after it in h's face, so that face lies between the two.
bool ReadStar(const TriMesh& mesh, const std::vector<double>& crease_angle,
              const std::vector<double>& face_angle,
              const std::vector<OpenMesh::Vec3d>& face_normal,
              TriMesh::VertexHandle vh, double floor, Star& star) {
  if (mesh.is_boundary(vh)) return false;
  OpenMesh::Vec3d before(0, 0, 0);  // The faces before the first crease.
  const TriMesh::HalfedgeHandle first = mesh.halfedge_handle(vh);
  TriMesh::HalfedgeHandle h = first;
  do {
    const int e = mesh.edge_handle(h).idx();
    if (crease_angle[e] >= floor) {
      if (static_cast<int>(star.far.size()) == kSectorMaxCreases ||
          face_angle[e] >= kSectorFoldMaxDeg * kRadPerDeg) {
        return false;
      }
      star.far.push_back(mesh.to_vertex_handle(h));
      star.angle.push_back(face_angle[e]);
      star.normal.emplace_back(0, 0, 0);
    } else {
      star.other_turning += face_angle[e];
      ++star.others;
    }
    const OpenMesh::Vec3d& n = face_normal[mesh.face_handle(h).idx()];
    (star.normal.empty() ? before : star.normal.back()) += n;
    h = mesh.opposite_halfedge_handle(mesh.prev_halfedge_handle(h));
  } while (h != first);
  // The faces before the first crease close the last sector.
  if (!star.normal.empty()) star.normal.back() += before;
  for (OpenMesh::Vec3d& n : star.normal) {
    const double length = n.norm();
    if (length > 0) n /= length;
  }
  return true;
}

// With no other edge at v every sector is one triangle, which is flat
// whatever the surface: the evidence is then one ring out, each sector
// triangle's far edge (opposite v), added to `star.other_turning`; one far
// edge may be a crease itself (a corner facet, bounded by creases on all
// three sides, as a chamfered block's corner triangle is). False when a far
// edge is on the boundary or a second one is a crease. O(valence).
bool FarSectorsTurning(const TriMesh& mesh,
                       const std::vector<double>& crease_angle,
                       const std::vector<double>& face_angle,
                       TriMesh::VertexHandle vh, double floor, Star& star) {
  int facets = 0;
  for (auto h : mesh.voh_range(vh)) {
    const auto far = mesh.edge_handle(mesh.next_halfedge_handle(h));
    if (mesh.is_boundary(far)) return false;
    if (crease_angle[far.idx()] >= floor) {
      if (++facets > 1) return false;
      continue;
    }
    star.other_turning += face_angle[far.idx()];
  }
  return true;
}

}  // namespace

bool IsSectorCorner(const TriMesh& mesh,
                    const std::vector<double>& crease_angle,
                    const std::vector<double>& face_angle,
                    const std::vector<OpenMesh::Vec3d>& face_normal,
                    const std::vector<double>& angle_defect,
                    double angle_defect_lower_rad, int v,
                    double crease_min_rad) {
  const double defect = std::fabs(angle_defect[v]);
  if (defect < angle_defect_lower_rad) return false;
  const TriMesh::VertexHandle vh(v);
  Star star;
  if (!ReadStar(mesh, crease_angle, face_angle, face_normal, vh, crease_min_rad,
                star)) {
    return false;
  }
  const size_t k = star.far.size();
  if (k < 3) return false;
  if (star.others == 0 && !FarSectorsTurning(mesh, crease_angle, face_angle, vh,
                                             crease_min_rad, star)) {
    return false;
  }
  const double weakest =
      *std::min_element(star.angle.begin(), star.angle.end());
  if (star.other_turning * kTrihedralSectorRatio > weakest) return false;
  const double min_turn = kTrihedralMinTurnDeg * kRadPerDeg;
  for (size_t i = 0; i < k; ++i) {
    for (size_t j = i + 1; j < k; ++j) {
      if (TurningAngle(mesh.point(star.far[i]), mesh.point(vh),
                       mesh.point(star.far[j])) < min_turn) {
        return false;
      }
    }
  }
  const double area = std::fabs(SphericalPolygonArea(star.normal));
  return std::fabs(defect - area) <= kTrihedralDefectTolerance * defect;
}

void MarkSectorCorners(const TriMesh& mesh,
                       const std::vector<double>& crease_angle,
                       const std::vector<double>& face_angle,
                       const std::vector<OpenMesh::Vec3d>& face_normal,
                       double face_angle_upper_rad,
                       const std::vector<double>& angle_defect,
                       double angle_defect_lower_rad,
                       std::vector<Subcurve>& pieces) {
  auto corner = [&](int v) {
    return IsSectorCorner(mesh, crease_angle, face_angle, face_normal,
                          angle_defect, angle_defect_lower_rad, v);
  };
  MarkCrispPieceCorners(crease_angle, face_angle_upper_rad, pieces, corner);
}

}  // namespace ridgeline
