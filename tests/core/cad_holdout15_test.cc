// Ridgeline on a fifteenth, independent set of CAD-kernel meshes: the parts
// of tests/data/cad_holdout15 (a ground lathe tool bit with a 15-degree
// back rake and a chip-breaker groove, a relieved locating pin whose flats
// meet it at 28 degrees behind a 20-degree lead chamfer, a ball-valve ball
// with a stem slot, an injection-mould sprue bushing with a spherical seat
// and an anti-rotation flat, a vise jaw with V-grooves, a 20-degree top
// chamfer and countersinks, a stamped circlip, a sheet-metal P-clip, a
// moulded battery door with a 30-degree chamfered top, grip grooves, a
// drafted rib and a snap hook, a carbide turning insert with a 20-degree
// T-land and a grease nipple), built with FreeCAD (OpenCASCADE), each
// meshed by its standard mesher in five styles: an absolute chord height of
// 0.007 mm (eight parts), a coarse dialog's 0.2 mm / 0.8 rad (three parts),
// 0.3 mm / 20 degrees (nine), 0.1 mm / 15 degrees (all ten) and a medium
// 0.04 mm / 22.5 degrees (nine); every mesh folds its smooth faces by at
// most 0.8 of its smallest feature angle
// (tests/data/cad_holdout15/make_cad_holdout15.py says which part has which
// style, and why). The detector was not tuned on these: the figures are the
// first ones measured. The test needs no FreeCAD.

#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/core/kernel_set_ratchets.h"
#include "tests/fixtures/kernel_meshes.h"

namespace ridgeline {
namespace {

const std::string kDir =
    std::string(RIDGELINE_TEST_DATA_DIR) + "/cad_holdout15";
// Not the sprue bushing (11 490 facets) nor the valve ball (6 350): for
// size (make_cad_holdout15.py's NOT_CHORDAL).
const std::vector<std::string> kChordal = {
    "tool_bit", "diamond_pin",  "vise_jaw",       "circlip",
    "p_clip",   "battery_door", "turning_insert", "grease_nipple"};
// The parts whose coarse folds stay under 0.8 of their smallest feature
// angle (COARSE_PARTS).
const std::vector<std::string> kCoarse = {"circlip", "p_clip", "valve_ball"};
const std::vector<std::string> kAll = {
    "tool_bit",       "diamond_pin",  "valve_ball", "sprue_bushing",
    "vise_jaw",       "circlip",      "p_clip",     "battery_door",
    "turning_insert", "grease_nipple"};
// Not the turning insert (its corners fold 0.99 of its 20-degree T-land):
// NOT_ANGLE20 and NOT_MEDIUM22.
const std::vector<std::string> kNotInsert = {
    "tool_bit", "diamond_pin", "valve_ball",   "sprue_bushing", "vise_jaw",
    "circlip",  "p_clip",      "battery_door", "grease_nipple"};

// Per part, pooled over its meshes: the edge F1 (floored to 4 digits) and
// the false edges of main 7f81927 when the set was made, before anyone
// looked at it (ratchets: raise F1, lower false edges when the detector
// improves). For comparison, a 40-degree threshold: tool_bit 0.957,
// diamond_pin 0.881, valve_ball 0.997, sprue_bushing 0.851, vise_jaw 0.991,
// circlip 1.0, p_clip 1.0, battery_door 0.924, turning_insert 0.857,
// grease_nipple 0.866.
const std::vector<PartRatchet> kRatchets = {
    {"tool_bit", 0.9974, 0},
    {"diamond_pin", 0.9924, 0},
    {"valve_ball", 1.0, 0},
    {"sprue_bushing", 0.9989, 0},
    {"vise_jaw", 0.9970, 0},
    {"circlip", 1.0, 0},
    {"p_clip", 1.0, 0},
    {"battery_door", 1.0, 0},
    {"turning_insert", 0.9666, 0},
    {"grease_nipple", 1.0, 0},
};

TEST(CadHoldout15Test, EdgeF1HoldsItsRatchets) {
  std::vector<KernelMeshFigures> figures;
  const StyleFigures chordal = ScoreStyle(kDir, kChordal, "chordal", &figures);
  const StyleFigures coarse = ScoreStyle(kDir, kCoarse, "coarse", &figures);
  const StyleFigures angle20 =
      ScoreStyle(kDir, kNotInsert, "angle20", &figures);
  const StyleFigures mid15 = ScoreStyle(kDir, kAll, "mid15", &figures);
  const StyleFigures medium22 =
      ScoreStyle(kDir, kNotInsert, "medium22", &figures);
  ASSERT_EQ(figures.size(), kChordal.size() + kCoarse.size() + kAll.size() +
                                2 * kNotInsert.size());
  const KernelSetFigures f = PoolAndCheckParts(figures, kRatchets, "");
  std::printf("pooled F1 %.6f; 40 deg: F1 %.6f\n", f.pooled.F1(),
              f.pooled_40.F1());
  // The 40-degree threshold scores the same meshes, so these fail if the
  // files or their reading change.
  EXPECT_NEAR(f.pooled_40.F1(), 0.93319, 5e-5);
  EXPECT_NEAR(chordal.score_40.F1(), 0.93310, 5e-5);
  EXPECT_NEAR(coarse.score_40.F1(), 1.0, 5e-5);
  EXPECT_NEAR(angle20.score_40.F1(), 0.93167, 5e-5);
  EXPECT_NEAR(mid15.score_40.F1(), 0.92214, 5e-5);
  EXPECT_NEAR(medium22.score_40.F1(), 0.93829, 5e-5);
  // Ratchets at the first figures (main 7f81927, untuned), floored: pooled
  // 0.9970 (BRepMesh chordal 0.9992, coarse 1.0, angle20 0.9953, mid15
  // 0.9941, medium22 0.9984), no false edge; above the best threshold
  // chosen per mesh (0.9928; score_kernel_exports.py
  // --data=tests/data/cad_holdout15), exact topology on 28 of 39 meshes.
  // Lost today (tests/data/cad_holdout15/README.md lists them): on every
  // diamond-pin mesh, the four 28-degree lines where its flats meet the
  // body (single mesh edges), and at angle20 part of the 20-degree lead
  // chamfer's circle and the flats' curves on it; on the turning insert's
  // mid15 mesh, most of the 20-degree T-land's inner outline; on every
  // vise-jaw mesh, the 20-degree line where the top chamfer meets the top
  // (two single mesh edges); on the sprue bushing's medium22 mesh, the
  // flat's two 34-degree lines; on the tool bit's chordal mesh, one
  // 30-degree line of the chip-breaker groove.
  EXPECT_GE(f.pooled.F1(), 0.9970);
  EXPECT_GE(chordal.score.F1(), 0.9992);
  EXPECT_GE(coarse.score.F1(), 1.0);
  EXPECT_GE(angle20.score.F1(), 0.9953);
  EXPECT_GE(mid15.score.F1(), 0.9941);
  EXPECT_GE(medium22.score.F1(), 0.9984);
}

}  // namespace
}  // namespace ridgeline
