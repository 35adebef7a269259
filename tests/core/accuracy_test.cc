// The accuracy suite (tests/fixtures/accuracy_suite.h) with DEFAULT options:
// the analytic CAD fixtures meshed finely and coarsely, with 5% noise, the
// CAD-export family (tests/fixtures/cad_export_fixtures.h), the ABC models
// and the smooth controls, each family beside a 40-degree threshold and the
// best of 20/30/40/50/60 degrees chosen per mesh. Labelled `accuracy` in
// CTest. The tables it prints are the ones ridgeline-accuracy prints.
//
// Where the detector is short of a target, the test holds what it reaches
// today (a ratchet, named as such, with the target beside it): it fails on
// any regression, and is raised as the detector improves.

#include <iostream>
#include <iterator>
#include <vector>

#include "core/detect_options.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/accuracy_suite.h"
#include "tests/fixtures/family_summary.h"
#include "tests/fixtures/noise_amplitudes.h"
#include "tests/fixtures/noise_seeds.h"

namespace ridgeline {
namespace {

class AccuracyTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto suite = BuildAccuracySuite(RIDGELINE_TEST_DATA_DIR);
    ASSERT_TRUE(suite.ok()) << suite.status();
    report_ = new SuiteReport(RunAccuracySuite(*suite, DetectOptions{}));
    families_ = new std::vector<FamilyFigures>(SummarizeFamilies(*report_));
    PrintAccuracyReport(*report_, std::cout);
  }
  static void TearDownTestSuite() {
    delete report_;
    delete families_;
    report_ = nullptr;
    families_ = nullptr;
  }
  // The family's figures; fails the calling test when the family has no
  // case, so no target below can hold over an empty group.
  static FamilyFigures Family(CaseFamily family) {
    const FamilyFigures figures = FamilyOf(*families_, family);
    EXPECT_GT(figures.cases, 0) << CaseFamilyName(family) << " has no case";
    return figures;
  }
  static SuiteReport* report_;
  static std::vector<FamilyFigures>* families_;
};

SuiteReport* AccuracyTest::report_ = nullptr;
std::vector<FamilyFigures>* AccuracyTest::families_ = nullptr;

TEST_F(AccuracyTest, EveryCaseRuns) {
  ASSERT_THAT(report_->cases, ::testing::Not(::testing::IsEmpty()));
  for (const CaseResult& r : report_->cases) {
    EXPECT_TRUE(r.status.ok()) << r.name << ": " << r.status;
  }
}

TEST_F(AccuracyTest, EveryFamilyIsPresent) {
  for (CaseFamily f :
       {CaseFamily::kFine, CaseFamily::kCoarse, CaseFamily::kExport,
        CaseFamily::kExportX4, CaseFamily::kNoisy, CaseFamily::kHalfNoisy,
        CaseFamily::kAbc, CaseFamily::kReal, CaseFamily::kSmooth}) {
    EXPECT_GE(Family(f).cases, 3) << CaseFamilyName(f);
  }
}

// The meshes the first targets were set for (fine, coarse, noisy, ABC):
// pooled and mean edge F1 >= 0.98, topology exact on >= 90% of them.
TEST_F(AccuracyTest, FirstSuiteTargets) {
  MethodFigures pooled;
  int cases = 0;
  for (CaseFamily f : {CaseFamily::kFine, CaseFamily::kCoarse,
                       CaseFamily::kNoisy, CaseFamily::kAbc}) {
    const FamilyFigures figures = Family(f);
    pooled.pooled += figures.detector.pooled;
    pooled.mean_f1 += figures.detector.mean_f1 * figures.cases;
    pooled.topology_exact += figures.detector.topology_exact;
    cases += figures.cases;
  }
  ASSERT_GT(cases, 0);
  EXPECT_GE(pooled.pooled.F1(), 0.98);
  EXPECT_GE(pooled.mean_f1 / cases, 0.98);
  // Ratchet 0.93 (target 0.9): 42 of 45; the noisy 10- and 18-degree
  // chamfers and abc_00007974_5 lose their exact topology.
  EXPECT_GE(pooled.topology_exact, 0.93 * cases)
      << pooled.topology_exact << " of " << cases;
}

// Target: fine and coarse CAD meshes edge F1 >= 0.985, exact topology
// >= 0.80. Met today on these fixtures (1.000 and 1.00 both).
TEST_F(AccuracyTest, FineAndCoarseFamilies) {
  for (CaseFamily f : {CaseFamily::kFine, CaseFamily::kCoarse}) {
    SCOPED_TRACE(CaseFamilyName(f));
    const FamilyFigures figures = Family(f);
    EXPECT_GE(figures.detector.pooled.F1(), 0.985);
    EXPECT_GE(figures.TopologyFraction(figures.detector), 0.80);
  }
}

// Target: noisy CAD meshes edge F1 >= 0.985, exact topology >= 0.80.
// Ratchet: F1 0.9837 pooled, topology 19 of 21, with a crease's vertices
// in noise growing by the noisy rules (local_noise.h), the edges of a
// sharp line keeping their face angle (line_smoothing.h) and the second
// look's gap steps (second_look.h); the noisy 10-degree chamfer on 8 x 8
// faces is lost (its line averages overlap flat noise's) and the 18-degree
// one in part. Other noise seeds read less: NoiseSeedsTest below.
// F1 0.9837 -> 0.9855 with ring_folds (core/ring_folds.h): the 18-degree
// chamfer's back side, whose crease vertices the noise sank as a row.
// F1 0.9855 -> 0.9882 with strip_lines (core/strip_lines.h): one side of
// the 10-degree ring found as a line, and three more edges of the 18.
TEST_F(AccuracyTest, NoisyFamily) {
  const FamilyFigures f = Family(CaseFamily::kNoisy);
  EXPECT_GE(f.detector.pooled.F1(), 0.9881);  // Ratchet; target 0.985.
  EXPECT_GE(f.TopologyFraction(f.detector), 0.80);
  EXPECT_GE(f.detector.topology_exact, 19);  // Ratchet.
}

// Noise on one half of a part only (x < 0): decisions must come from each
// edge's surroundings, so the clean half reads as clean and the noisy half
// as noisy. Target: as the noisy family (F1 >= 0.985, topology >= 0.80).
// Met on the default seed: F1 0.9885, topology 5 of 6 (the noisy half of
// the 18-degree chamfer on 16 x 16 faces loses a line's end near a corner,
// where noise takes its face angles to 2-5 degrees).
TEST_F(AccuracyTest, HalfNoisyFamily) {
  const FamilyFigures f = Family(CaseFamily::kHalfNoisy);
  EXPECT_GE(f.detector.pooled.F1(), 0.988);  // Target 0.985.
  EXPECT_GE(f.TopologyFraction(f.detector), 0.80);
}

// The noisy families over the eight seeds of kNoiseSeeds (noise_seeds.h),
// so that one lucky seed does not decide: `ridgeline-accuracy
// --noise_seeds` prints the table. Ratchets (the targets are those of the
// families above): noisy mean F1 0.9758 (worst 0.9674), half-noisy mean
// F1 0.9918, mean topology 0.771; the noisy smooth controls' false edges
// (not a target: sphere_64's pole, seeds 6 and default) 16 in all.
// Half-noisy mean F1 0.9918 -> 0.9886 with piece_spans (core/piece_spans.h):
// on seeds 3, 4, 5 and 7 the straight, line-point chamfer lines of
// chamfer18_n16 and chamfer25_n12 that reach the noisy half count as one
// span in the second look and at a noisy end, and are dropped short.
// Half-noisy mean topology 0.771 -> 0.750 and the noisy smooth controls'
// false edges 15 -> 21 with round_lines (core/line_smoothing.h): on seed 2
// one half-noisy false edge, on seed 4 six on sphere_64 at 5% noise, whose
// noise bends them by 28 degrees and more (kLineRoundMinDeg 20 to 28 reads
// the same), traded for whole chamfer circles on unstructured CAD meshes.
// Noisy mean F1 0.9759 -> 0.9762 (topology 0.821 -> 0.827) with
// corner_lines (core/line_corners.h). Noisy mean F1 0.9762 -> 0.9780
// (worst 0.9679 -> 0.9714), half-noisy mean 0.9884 -> 0.9893 with
// ring_folds (core/ring_folds.h); seed 5 0.9722 -> 0.9719. Noisy mean F1
// 0.9780 -> 0.9815 (worst 0.9714 -> 0.9761) with turned_ends
// (core/turned_ends.h): chamfer18_n8's ring, whose mitres noise lost, on
// seeds 1-5 (the held-out seeds 100-115, `--noise_seeds=100-115`: 0.9748
// -> 0.9785); half-noisy, topology and false edges unchanged. Noisy mean
// F1 0.9819 -> 0.9856 (worst 0.9761 -> 0.9822) with strip_lines
// (core/strip_lines.h): sides of the 10-degree chamfer ring found as lines
// (held out, 100-115: 0.9789 -> 0.9850); half-noisy and the noisy smooth
// controls' false edges unchanged.
TEST(NoiseSeedsTest, NoisyFamiliesOverEightSeeds) {
  auto seeds = RunNoiseSeeds(RIDGELINE_TEST_DATA_DIR, DetectOptions{});
  ASSERT_TRUE(seeds.ok()) << seeds.status();
  PrintNoiseSeedTable(*seeds, std::cout);
  ASSERT_EQ(seeds->seeds.size(), std::size(kNoiseSeeds));
  EXPECT_GE(seeds->noisy_mean_f1, 0.9855);  // Ratchet; target 0.985.
  EXPECT_GE(seeds->noisy_worst_f1, 0.9821);
  EXPECT_GE(seeds->half_mean_f1, 0.9892);
  EXPECT_GE(seeds->half_mean_topology, 0.75);  // Ratchet; target 0.80.
  EXPECT_LE(seeds->noisy_smooth_false_edges, 21);
}

// The analytic fixtures under 1-5% noise (noise_amplitudes.h;
// `ridgeline-accuracy --noise_amplitudes`), over the eight seeds. Two
// facts the suite's 5% alone cannot show:
// - Fairness of the 10-degree chamfer (chamfer10_n8, 320 ring edges over
//   the seeds): the best threshold per mesh finds it at 1% (4 lost) and
//   loses most of it at 5% (244): edge by edge it is below 5% noise, and
//   the suite's 40 lost edges per seed are not asked of any threshold.
// - The detector loses shallow chamfers at less noise than the suite's:
//   at 1% chamfer10_n8 320 and chamfer18_n8 266 of 320 (a plain threshold
//   4 and 0); with noise_scaled_floor (core/noise_amplitude.h) 302 and 34,
//   CAD F1 at 1% 0.9782 -> 0.9876, 2% 0.9773 -> 0.9779; with corner_lines
//   (core/line_corners.h: a chamfer's two-edge mitres on noisy ground)
//   1-5% 0.9876/0.9779/0.9773/0.9791/0.9759 -> 0.9885/0.9856/0.9826/0.9811/
//   0.9762, chamfer18_n8 at 2% 266 -> 62 lost; with ring_folds
//   (core/ring_folds.h) 3-5% 0.9832/0.9819/0.9780, chamfer18_n8 at 3-5%
//   144/182/221 -> 128/162/188 lost; with turned_ends (core/turned_ends.h)
//   1-5% 0.9921/0.9868/0.9859/0.9849/0.9815, chamfer18_n8 at 2-5%
//   62/128/162/188 -> 30/56/82/97 lost and chamfer10_n8 at 1% 302 -> 206,
//   above the best threshold per mesh from 4% on; with strip_lines
//   (core/strip_lines.h) 1-5% 0.9962/0.9946/0.9934/0.9914/0.9856,
//   chamfer10_n8 at 1-5% 101/112/118/164/238 lost, at the best threshold
//   per mesh from 2% on. Ratchets at those figures less their rounding;
//   the targets are the threshold's.
TEST(NoiseAmplitudesTest, ShallowChamfersUnderOneToFivePercentNoise) {
  auto figures = RunNoiseAmplitudes(DetectOptions{});
  ASSERT_TRUE(figures.ok()) << figures.status();
  PrintNoiseAmplitudeTable(*figures, std::cout);
  ASSERT_EQ(figures->size(), std::size(kNoiseAmplitudes));
  auto threshold_fn = [](const AmplitudeFigures& a, const char* name) {
    auto it = a.threshold_losses.find(name);
    return it == a.threshold_losses.end() ? int64_t{0} : it->second.first;
  };
  EXPECT_LE(threshold_fn(figures->front(), "chamfer10_n8"), 16);
  EXPECT_GE(threshold_fn(figures->back(), "chamfer10_n8"), 160);
  // Ratchets: detector CAD F1 and smooth false edges per amplitude.
  const double min_f1[] = {0.9961, 0.9944, 0.9932, 0.9913, 0.9855};
  const int64_t max_smooth_fp[] = {0, 0, 6, 6, 21};
  for (size_t k = 0; k < figures->size(); ++k) {
    const AmplitudeFigures& a = (*figures)[k];
    EXPECT_GE(a.detector.F1(), min_f1[k]) << a.fraction;
    EXPECT_LE(a.smooth_false_edges, max_smooth_fp[k]) << a.fraction;
  }
}

// Target: CAD-export meshes edge F1 >= 0.99 and exact topology >= 0.80,
// above the best threshold chosen per mesh (0.989 here).
// Ratchet: main reads F1 0.733 pooled (recall 0.58: every chamfer of the
// ring, most 45-degree chamfers lost), topology 8 of 21.
TEST_F(AccuracyTest, ExportFamily) {
  const FamilyFigures f = Family(CaseFamily::kExport);
  EXPECT_GE(f.detector.pooled.Precision(), 0.99);
  // Target met: F1 0.998, topology 23 of 24, as split 1-to-4 (0.991, 22
  // before far_rims found boss_48_k4_c60's 30-degree chamfer circle, whose
  // far rim across the boss's top read as a rival). Lost: the 30-degree
  // lines of block_round_c60_k3 (seeded, not kept).
  EXPECT_GE(f.detector.pooled.F1(), 0.998);
  EXPECT_GE(f.detector.topology_exact, 23);
}

// The export family split 1-to-4 at edge midpoints: the same surfaces, so
// the same targets (F1 >= 0.99, topology >= 0.80), and the same answers as
// unsplit: recall follows the export family's (the same chamfer loops are
// lost split or not). Ratchet: F1 0.992, topology 19 of 21 (main turned the
// facet lines of cylinders and fillets into features: F1 0.806, 7 of 21;
// 22 of 24 with the hex nut and the pin plates).
TEST_F(AccuracyTest, SubdividedExportFamily) {
  const FamilyFigures f = Family(CaseFamily::kExportX4);
  EXPECT_GE(f.detector.pooled.Precision(), 0.99);
  EXPECT_GE(f.detector.pooled.F1(), 0.998);  // Ratchet; target 0.99.
  EXPECT_GE(f.detector.topology_exact, 23);  // Ratchet; target 0.80 x 24.
}

// Real CAD exports (trimesh's models, truth: their creases, see
// RealExportTruth). Target: pooled edge F1 >= 0.98 as on every CAD family,
// and idler_riser with every chamfer. Ratchet: main reads F1 0.905, and
// finds 28% of idler_riser's creases (its 570 chamfer edges are lost).
TEST_F(AccuracyTest, RealExportFamily) {
  const FamilyFigures f = Family(CaseFamily::kReal);
  EXPECT_EQ(f.cases, 5);
  EXPECT_GE(f.detector.pooled.Precision(), 0.99);
  EXPECT_GE(f.detector.pooled.F1(), 0.98);
  // Ratchet: exact topology on all five since junction_connectors found
  // octagonal_pocket's one 30-degree vertical between two outline turns at
  // fan centres (4 of 5 before).
  EXPECT_GE(f.TopologyFraction(f.detector), 1.0);
  int idler_risers = 0;
  for (const CaseResult& r : report_->cases) {
    if (r.name != "idler_riser.stl") continue;
    ++idler_risers;
    EXPECT_EQ(r.score.edges.Recall(), 1.0);  // Every chamfer.
  }
  EXPECT_EQ(idler_risers, 1);
}

// Target: pooled edge F1 >= 0.98 on every CAD family, topology >= 0.80.
// F1 0.9879 (was 0.975: abc_00007974_5's irregular pins, 66 false edges,
// are inscribed cylinders now). Ratchet: topology 2 of 3; that model's
// two-facet bore (62 edges of 142 degrees) is read as the triangular hole
// its geometry is (docs/DETECTOR.md, "Edge contrast").
TEST_F(AccuracyTest, AbcFamily) {
  const FamilyFigures f = Family(CaseFamily::kAbc);
  EXPECT_GE(f.detector.pooled.F1(), 0.987);
  EXPECT_GE(f.detector.topology_exact, 2);  // Ratchet; target 0.80 x 3.
  // abc_00007974_5 (39 curves in truth): its keyed bore's line, two window
  // fillets of two chords and, before cylinder_rims, its pins' 4-point
  // rims (56) cost its topology. Ratchet 44.
  int found = 0;
  for (const CaseResult& r : report_->cases) {
    if (r.name != "abc_00007974_5") continue;
    ++found;
    EXPECT_LE(r.score.topology.curves_got, 44);
  }
  EXPECT_EQ(found, 1);
}

// Target: no mesh-wide statistic switches a clean CAD export into the
// noisy-mesh path (judged locally, a clean export has no noisy region).
// Ratchet: on main that path runs on 20 of the 21 export fixtures and on 3
// of the 5 real exports.
TEST_F(AccuracyTest, NoisyPathOnCleanExports) {
  const int cases = Family(CaseFamily::kExport).noise_path_cases +
                    Family(CaseFamily::kReal).noise_path_cases;
  EXPECT_LE(cases, 1);  // Ratchet; target 0.
}

TEST_F(AccuracyTest, NoFalseEdgesOnSmoothControls) {
  int smooth_controls = 0;
  for (const CaseResult& r : report_->cases) {
    if (r.group != CaseGroup::kSmooth) continue;
    ++smooth_controls;
    EXPECT_EQ(r.score.edges.false_positives, 0) << r.name;
    EXPECT_EQ(r.score.edges.false_negatives, 0) << r.name << " (boundary)";
  }
  EXPECT_GE(smooth_controls, 3);
}

// Better than what a user gets from CGAL's detect_sharp_edges at 40
// degrees on every family but the exports, where the target is to beat
// even the best angle per mesh (ExportFamily).
TEST_F(AccuracyTest, BetterThanAFortyDegreeThreshold) {
  for (CaseFamily f :
       {CaseFamily::kFine, CaseFamily::kCoarse, CaseFamily::kNoisy,
        CaseFamily::kHalfNoisy, CaseFamily::kAbc}) {
    SCOPED_TRACE(CaseFamilyName(f));
    const FamilyFigures figures = Family(f);
    EXPECT_GT(figures.detector.pooled.F1(),
              figures.fixed_threshold.pooled.F1());
    EXPECT_GE(figures.detector.topology_exact,
              figures.fixed_threshold.topology_exact);
  }
}

}  // namespace
}  // namespace ridgeline
