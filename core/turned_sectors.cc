#include "core/turned_sectors.h"

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/sector_corners.h"

namespace ridgeline {

void MarkTurnedSectorCorners(const TriMesh& mesh,
                             const std::vector<double>& crease_angle,
                             const std::vector<double>& face_angle,
                             const std::vector<OpenMesh::Vec3d>& face_normal,
                             double face_angle_upper_rad,
                             const std::vector<double>& angle_defect,
                             double angle_defect_lower_rad,
                             const std::vector<std::array<bool, 2>>& turned,
                             std::vector<Subcurve>& pieces) {
  const double floor = kCrispMinDeg * kRadPerDeg;
  auto corner = [&](int v) {
    return IsSectorCorner(mesh, crease_angle, face_angle, face_normal,
                          angle_defect, angle_defect_lower_rad, v, floor);
  };
  for (size_t i = 0; i < pieces.size() && i < turned.size(); ++i) {
    Subcurve& s = pieces[i];
    if (s.closed) continue;
    bool strong = true;
    for (int e : s.edges)
      strong = strong && crease_angle[e] >= face_angle_upper_rad;
    if (!strong) continue;
    if (turned[i][0] && !s.corner_front)
      s.corner_front = corner(s.vertices.front());
    if (turned[i][1] && !s.corner_back)
      s.corner_back = corner(s.vertices.back());
  }
}

std::vector<std::array<bool, 2>> CornerEnds(
    const std::vector<Subcurve>& pieces) {
  std::vector<std::array<bool, 2>> ends;
  ends.reserve(pieces.size());
  for (const Subcurve& s : pieces)
    ends.push_back({s.corner_front, s.corner_back});
  return ends;
}

}  // namespace ridgeline
