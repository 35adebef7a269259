#include "core/step_floors.h"

#include <algorithm>
#include <utility>

#include "core/angles.h"
#include "core/edge_contrast.h"

namespace ridgeline {
namespace {

using edge_across::Neighbour;

class StepJudge {
 public:
  StepJudge(const TriMesh& mesh, const MeshMeasures& m,
            const std::vector<double>& angle,
            const std::vector<int8_t>* convexity,
            const std::vector<uint8_t>* noisy, double upper_rad,
            const std::vector<StepContender>& contenders)
      : mesh_(mesh),
        m_(m),
        angle_(angle),
        convexity_(convexity),
        noisy_(noisy),
        upper_rad_(upper_rad),
        contenders_(contenders) {
    for (size_t i = 0; i < contenders.size(); ++i) {
      index_.emplace_back(contenders[i].edge, static_cast<int>(i));
    }
    std::sort(index_.begin(), index_.end());
  }

  bool Noisy(int e) const { return noisy_ != nullptr && (*noisy_)[e]; }

  int Bend(int e) const {
    return convexity_ != nullptr ? (*convexity_)[e]
                                 : EdgeConvexity(mesh_, m_, e);
  }

  // Is `n`, across from edge x, a flat up to a theta_u-strong crease apart
  // from x, or no neighbour (flat as far as the search saw)?
  bool FlatToCrease(int x, const Neighbour& n) const {
    return n.edge < 0 || (n.angle >= upper_rad_ &&
                          !SharesVertex(mesh_, m_.face_angle, x, n.edge));
  }

  // Is c a step's floor line: its side k the wall up to a rim that is a
  // sheet bend, its other side quiet (header)?
  bool IsFloor(const StepContender& c) const {
    const double a = angle_[c.edge];
    const int bend = Bend(c.edge);
    if (bend == 0 || !(a < upper_rad_)) return false;
    for (int k = 0; k < 2; ++k) {
      const Neighbour& rim = c.side[k];
      if (rim.edge < 0 || Noisy(rim.edge) || !(rim.angle < upper_rad_) ||
          !WithinFactor(rim.angle, a, kSimilarRatio) ||
          Bend(rim.edge) != -bend ||
          SharesVertex(mesh_, m_.face_angle, c.edge, rim.edge) ||
          !RimBeyond(c.edge, rim.edge)) {
        continue;
      }
      const Neighbour& far = c.side[1 - k];
      if (FlatToCrease(c.edge, far) ||
          (far.width > kBandWidthRatio * rim.width && Bend(far.edge) == bend)) {
        return true;
      }
    }
    return false;
  }

 private:
  // Is e one of `rim`'s across neighbours, the other a flat up to a crease
  // (rim a sheet bend beyond the wall)?
  bool RimBeyond(int e, int rim) const {
    const auto it =
        std::lower_bound(index_.begin(), index_.end(), std::make_pair(rim, -1));
    if (it == index_.end() || it->first != rim) return false;
    const StepContender& r = contenders_[it->second];
    for (int j = 0; j < 2; ++j) {
      if (r.side[j].edge == e && FlatToCrease(rim, r.side[1 - j])) return true;
    }
    return false;
  }

  const TriMesh& mesh_;
  const MeshMeasures& m_;
  const std::vector<double>& angle_;
  const std::vector<int8_t>* convexity_;
  const std::vector<uint8_t>* noisy_;
  const double upper_rad_;
  const std::vector<StepContender>& contenders_;
  std::vector<std::pair<int, int>> index_;  // (edge, place in contenders).
};

}  // namespace

std::vector<int> StepFloorEdges(const TriMesh& mesh, const MeshMeasures& m,
                                const std::vector<double>& angle,
                                const std::vector<int8_t>* convexity,
                                const std::vector<uint8_t>* noisy,
                                double upper_rad,
                                const std::vector<StepContender>& contenders,
                                const std::vector<int>& crisp) {
  std::vector<int> out;
  if (contenders.empty()) return out;
  const StepJudge judge(mesh, m, angle, convexity, noisy, upper_rad,
                        contenders);
  for (const StepContender& c : contenders) {
    if (judge.Noisy(c.edge) ||
        std::binary_search(crisp.begin(), crisp.end(), c.edge)) {
      continue;
    }
    if (judge.IsFloor(c)) out.push_back(c.edge);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ridgeline
