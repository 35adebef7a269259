// Ridgeline on a fourteenth, independent set of CAD-kernel meshes: the parts
// of tests/data/cad_holdout14 (a forged connecting rod whose I-beam pockets
// have 30-degree walls, an aluminium T-slot extrusion piece, a module-2 gear
// rack with a 30-degree bottom chamfer, an open impeller with cone-topped
// vanes, an open-end spanner whose outline is chamfered at 30 degrees, a
// turnbuckle body with 30-degree lead chamfers, a gear-pump cover with a
// 20-degree rim chamfer and countersinks, a bent hex key whose bend is the
// hexagon revolved, a cast wing nut with drafted wings and a U-bolt with
// thread chamfers and run-out grooves), built with FreeCAD (OpenCASCADE),
// each meshed by its standard mesher in five styles: an absolute chord
// height of 0.007 mm (eight parts), a coarse dialog's 0.2 mm / 0.8 rad (five
// parts), 0.3 mm / 20 degrees (all ten), 0.02 mm / 10 degrees (nine) and a
// medium 0.1 mm / 15 degrees (all ten); every mesh folds its smooth faces by
// at most 0.8 of its smallest feature angle
// (tests/data/cad_holdout14/make_cad_holdout14.py says which part has which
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
    std::string(RIDGELINE_TEST_DATA_DIR) + "/cad_holdout14";
// Not the U-bolt (18 172 facets) nor the pump cover (6 536): for size
// (make_cad_holdout14.py's NOT_CHORDAL).
const std::vector<std::string> kChordal = {
    "con_rod", "tslot_profile", "gear_rack", "impeller",
    "spanner", "turnbuckle",    "hex_key",   "wing_nut"};
// The parts whose coarse folds stay under 0.8 of their smallest feature
// angle (COARSE_PARTS).
const std::vector<std::string> kCoarse = {"con_rod", "tslot_profile",
                                          "impeller", "hex_key", "u_bolt"};
const std::vector<std::string> kAll = {
    "con_rod",    "tslot_profile", "gear_rack", "impeller", "spanner",
    "turnbuckle", "pump_cover",    "hex_key",   "wing_nut", "u_bolt"};
// Not the U-bolt (11 070 facets): for size (NOT_FINE10).
const std::vector<std::string> kFine10 = {
    "con_rod",    "tslot_profile", "gear_rack", "impeller", "spanner",
    "turnbuckle", "pump_cover",    "hex_key",   "wing_nut"};

// Per part, pooled over its meshes: the edge F1 (floored to 4 digits) and
// the false edges of main 8085f4e when the set was made, before anyone
// looked at it (ratchets: raise F1, lower false edges when the detector
// improves). For comparison, a 40-degree threshold: con_rod 0.990,
// tslot_profile 1.0, gear_rack 0.997, impeller 0.941, spanner 0.915,
// turnbuckle 0.907, pump_cover 0.961, hex_key 0.772, wing_nut 0.936,
// u_bolt 0.667.
const std::vector<PartRatchet> kRatchets = {
    {"con_rod", 1.0, 0},     {"tslot_profile", 1.0, 0},
    {"gear_rack", 1.0, 0},   {"impeller", 1.0, 0},
    {"spanner", 0.9985, 0},  {"turnbuckle", 0.9987, 8},
    {"pump_cover", 1.0, 0},  {"hex_key", 0.9732, 0},
    {"wing_nut", 0.9943, 0}, {"u_bolt", 1.0, 0},
};

TEST(CadHoldout14Test, EdgeF1HoldsItsRatchets) {
  std::vector<KernelMeshFigures> figures;
  const StyleFigures chordal = ScoreStyle(kDir, kChordal, "chordal", &figures);
  const StyleFigures coarse = ScoreStyle(kDir, kCoarse, "coarse", &figures);
  const StyleFigures angle20 = ScoreStyle(kDir, kAll, "angle20", &figures);
  const StyleFigures fine10 = ScoreStyle(kDir, kFine10, "fine10", &figures);
  const StyleFigures mid15 = ScoreStyle(kDir, kAll, "mid15", &figures);
  ASSERT_EQ(figures.size(), kChordal.size() + kCoarse.size() + 2 * kAll.size() +
                                kFine10.size());
  const KernelSetFigures f = PoolAndCheckParts(figures, kRatchets, "");
  std::printf("pooled F1 %.6f; 40 deg: F1 %.6f\n", f.pooled.F1(),
              f.pooled_40.F1());
  // The 40-degree threshold scores the same meshes, so these fail if the
  // files or their reading change.
  EXPECT_NEAR(f.pooled_40.F1(), 0.93381, 5e-5);
  EXPECT_NEAR(chordal.score_40.F1(), 0.93718, 5e-5);
  EXPECT_NEAR(coarse.score_40.F1(), 0.91103, 5e-5);
  EXPECT_NEAR(angle20.score_40.F1(), 0.92689, 5e-5);
  EXPECT_NEAR(fine10.score_40.F1(), 0.94397, 5e-5);
  EXPECT_NEAR(mid15.score_40.F1(), 0.92606, 5e-5);
  // Ratchets at the first figures (main 8085f4e, untuned), floored: pooled
  // 0.9914 (BRepMesh chordal 0.9980, coarse 0.9420, angle20 0.9965, fine10
  // 0.9904, mid15 0.9911), 8 false edges (one mesh); a hair under the best
  // threshold chosen per mesh (0.9922; score_kernel_exports.py
  // --data=tests/data/cad_holdout14), exact topology on 25 of 42 meshes.
  // Raised in session 19 (sheet corners, step floors, bent runs, groove
  // rims, planar connector ends, round rivals): every con_rod mesh,
  // and u_bolt_coarse exact; with all of them pooled 0.9975 (chordal 0.9995,
  // coarse 0.9765, angle20 0.9993, fine10 0.9991, mid15 0.9961), 34 of 42.
  // Lost at first (tests/data/cad_holdout14/README.md lists them): on every
  // connecting-rod mesh, the 30-degree rims and floor lines of both I-beam
  // pockets (long single mesh edges) and half of their 41-degree corner
  // lines (found since: sheet corners and step floors); on the hex key's
  // mid15 and coarse meshes, some 60-degree corner lines of the revolved
  // hexagon round the bend and along the legs (and at coarse, the
  // 30-40-degree end-chamfer curves); on the wing nut's four meshes, the
  // 31-39-degree creases across the wings' thin tops; on the spanner's fine10
  // mesh, the short 15-31-degree edges where the handle's chamfers run into
  // the end ring's (angle20 and mid15 keep them since planar_connector_ends
  // and round_rivals); and on the turnbuckle's mid15 mesh a false line along
  // a side bar's flat face (8 edges). The coarse U-bolt's 30-degree groove
  // rims, lost at first, are profile circles since session 19
  // (core/profile_circles.cc, groove rims) and step floors' too. Bent runs
  // (core/bent_runs.h) found the hex key's corners round the bend: fine10
  // exact, mid15 0.895 -> 0.952, coarse 0.549 -> 0.731.
  EXPECT_GE(f.pooled.F1(), 0.9975);
  EXPECT_GE(chordal.score.F1(), 0.9995);
  EXPECT_GE(coarse.score.F1(), 0.9765);
  EXPECT_GE(angle20.score.F1(), 0.9993);
  EXPECT_GE(fine10.score.F1(), 0.9991);
  EXPECT_GE(mid15.score.F1(), 0.9961);
}

}  // namespace
}  // namespace ridgeline
