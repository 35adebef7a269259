#include "core/overfolded_runs.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/angles.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

const double kUpper = 40 * kRadPerDeg;

// Smooth-turning candidates and their folds by edge index.
struct Runs {
  std::vector<RunCandidate> lines;
  std::vector<double> angle = std::vector<double>(300, 0);

  // A run of `count` facet lines folding `deg` degrees between bands of
  // `width`, edges numbered from `first`; closed round (each line's sides
  // its neighbours) when `ring`.
  void Add(int first, int count, double deg, double width, bool ring = false) {
    for (int i = 0; i < count; ++i) {
      RunCandidate c{first + i, {-1, -1}, width, {width, width}, {-1, -1}};
      if (ring) {
        c.side[0] = first + (i + count - 1) % count;
        c.side[1] = first + (i + 1) % count;
      }
      lines.push_back(c);
      angle[first + i] = deg * kRadPerDeg;
    }
  }
  std::vector<int> Overfolded(const std::vector<uint8_t>* noisy = nullptr) {
    return OverfoldedEdges(lines, angle, noisy, kUpper);
  }
};

TEST(OverfoldedRunsTest, SagittaOfAFacetLine) {
  // A hexagon's side of 4.62 between 60-degree corners stands 0.62 off its
  // circumscribed circle's arc: 2.31 tan(15 deg).
  EXPECT_NEAR(FacetSagitta(60 * kRadPerDeg, 4.62), 2.31 * std::tan(M_PI / 12),
              1e-12);
  EXPECT_EQ(FacetSagitta(0, 4.62), 0);
}

TEST(OverfoldedRunsTest, HexSocketBesideAFinerShankIsTaken) {
  // The socket screw: its shank (r 5) cut at 25 degrees, chords 2.16; its
  // hex socket's six corner lines at 60 degrees between 4.62 flats.
  Runs r;
  r.Add(100, 60, 25, 2.16);
  r.Add(10, 6, 60, 4.62, true);
  EXPECT_EQ(r.Overfolded(), (std::vector<int>{10, 11, 12, 13, 14, 15}));
  // Dropped from the smooth-turning edges (candidates ascending by edge),
  // the shank's stay.
  std::sort(r.lines.begin(), r.lines.end(),
            [](const RunCandidate& a, const RunCandidate& b) {
              return a.edge < b.edge;
            });
  std::vector<int> smooth;
  for (const RunCandidate& c : r.lines) smooth.push_back(c.edge);
  DropOverfolded(r.lines, r.angle, nullptr, kUpper, smooth);
  ASSERT_EQ(smooth.size(), 60u);
  EXPECT_EQ(smooth.front(), 100);
}

TEST(OverfoldedRunsTest, RunsAreTakenWhole) {
  // A lone overfolded edge whose like line across is a fine facet line.
  Runs r;
  r.Add(100, 60, 25, 2.16);
  r.Add(10, 6, 60, 4.62, true);
  r.lines.push_back({50, {100, -1}, 6, {6, 6}, {-1, -1}});
  r.angle[50] = 48 * kRadPerDeg;
  EXPECT_EQ(r.Overfolded(), (std::vector<int>{10, 11, 12, 13, 14, 15}));
  // One hex line folding as the shank does takes its neighbours and, run
  // by run, the whole ring with it.
  r.angle[12] = 25 * kRadPerDeg;
  EXPECT_TRUE(r.Overfolded().empty());
}

TEST(OverfoldedRunsTest, SmallPinUnderAChordToleranceIsNotTaken) {
  // A chord tolerance alone: a large cylinder cut at 10 degrees (chords
  // 3.5 of r 20, 0.076 off) and a pin of r 0.5 cut in six facets (60
  // degrees, 0.067 off): the pin folds far more, but stands off no farther.
  Runs r;
  r.Add(100, 60, 10, 3.49);
  r.Add(10, 6, 60, 0.5, true);
  EXPECT_TRUE(r.Overfolded().empty());
}

TEST(OverfoldedRunsTest, CoarseAngleSettingFoldsEveryCylinderAlike) {
  // An angle setting of 1 rad: every cylinder in seven facets (51 degrees),
  // a large one's facets far wider: it stands off far more, folds alike.
  Runs r;
  r.Add(100, 40, 51.4, 2);
  r.Add(10, 7, 51.4, 20, true);
  EXPECT_TRUE(r.Overfolded().empty());
}

TEST(OverfoldedRunsTest, ShallowNoisyOrThinlySampledMeshesGiveNothing) {
  // Overfolded but under theta_u: left to the run rules.
  Runs shallow;
  shallow.Add(100, 60, 10, 2);
  shallow.Add(10, 6, 30, 6, true);
  EXPECT_TRUE(shallow.Overfolded().empty());
  // Noisy lines are not judged.
  Runs r;
  r.Add(100, 60, 25, 2.16);
  r.Add(10, 6, 60, 4.62, true);
  std::vector<uint8_t> noisy(300, 0);
  noisy[13] = 1;
  EXPECT_TRUE(r.Overfolded(&noisy).empty());
  // Too few facet lines to say what the tessellator allowed.
  Runs few;
  few.Add(100, kMinOverfoldSample - 7, 25, 2.16);
  few.Add(10, 6, 60, 4.62, true);
  EXPECT_TRUE(few.Overfolded().empty());
  few.Add(200, 1, 25, 2.16);
  EXPECT_EQ(few.Overfolded().size(), 6u);
}

}  // namespace
}  // namespace ridgeline
