// Ridgeline on an eleventh, independent set of CAD-kernel meshes: the parts
// of tests/data/cad_holdout11 (a piston whose 20-degree crown cone two valve
// reliefs cut open, a 37-degree flare adapter whose hex is turned to a
// diameter, a shaft with a Woodruff keyseat and a square drive, a heat sink
// of thin fins, a sheet-metal hat channel with rounded bends, a cast mount
// with six radial ribs, a lid whose 30-degree chamfer runs round rounded
// corners into countersinks over a filleted pocket, a pedestal drafted at 8
// degrees, a tube with weld bevels and two bosses on its curved face, a
// slotted lock nut whose 30-degree chamfers the slots cut into arcs, a
// thin-walled sleeve with a 15-degree taper), built with FreeCAD
// (OpenCASCADE), each meshed by its standard mesher at an absolute chord
// height of 0.007 mm, the four parts whose features are all 37.5 degrees or
// steeper also at a coarse STL dialog's 0.2 mm / 0.8 rad, nine parts at a
// middle dialog pair (0.1 mm, 30 degrees), and two parts by gmsh's
// Frontal-Delaunay with sizes from curvature alone (40 per 2 pi); every mesh
// folds its smooth faces by at most 0.8 of its smallest feature angle
// (tests/data/cad_holdout11/make_cad_holdout11.py says how). The detector
// was not tuned on these: the figures are the first ones measured. The test
// needs neither FreeCAD nor gmsh.

#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/core/kernel_set_ratchets.h"
#include "tests/fixtures/kernel_meshes.h"

namespace ridgeline {
namespace {

const std::string kDir =
    std::string(RIDGELINE_TEST_DATA_DIR) + "/cad_holdout11";
// The parts whose every feature is 37.5 degrees or steeper: only these have
// a coarse mesh (parts.py's STEEP).
const std::vector<std::string> kCoarse = {"heat_sink", "hat_channel",
                                          "cast_pedestal", "bung_tube"};
// The parts whose dialog-style folds stay under 0.8 of their smallest
// feature angle (make_cad_holdout11.py's DIALOG_PARTS).
const std::vector<std::string> kDialog = {
    "piston",        "jic_adapter", "woodruff_shaft",
    "heat_sink",     "hat_channel", "instrument_lid",
    "cast_pedestal", "bung_tube",   "slotted_locknut"};
// gmsh meshes the other nine parts in more than 9000 facets at 40 per 2 pi,
// so only these have a gmsh mesh (make_cad_holdout11.py).
const std::vector<std::string> kWithGmsh = {"piston", "slotted_locknut"};

// Per part, pooled over its meshes: the edge F1 (floored to 4 digits) and
// the false edges of main 344314c when the set was made, before anyone
// looked at it (ratchets: raise F1, lower false edges when the detector
// improves). For comparison, a 40-degree threshold: piston 0.956,
// jic_adapter 0.893, woodruff_shaft 0.917, heat_sink 1.0, hat_channel 1.0,
// radial_rib_mount 0.999, instrument_lid 0.997, cast_pedestal 0.999,
// bung_tube 0.915, slotted_locknut 0.890, sensor_sleeve 0.933.
const std::vector<PartRatchet> kRatchets = {
    {"piston", 1.0, 0},         {"jic_adapter", 0.9970, 0},
    {"woodruff_shaft", 1.0, 0}, {"heat_sink", 1.0, 0},
    {"hat_channel", 1.0, 0},    {"radial_rib_mount", 1.0, 0},
    {"instrument_lid", 1.0, 0}, {"cast_pedestal", 1.0, 0},
    {"bung_tube", 0.9997, 1},   {"slotted_locknut", 1.0, 0},
    {"sensor_sleeve", 1.0, 0},
};

TEST(CadHoldout11Test, EdgeF1HoldsItsRatchets) {
  std::vector<KernelMeshFigures> figures;
  const StyleFigures chordal =
      ScoreStyle(kDir, RatchetedParts(kRatchets), "chordal", &figures);
  const StyleFigures coarse = ScoreStyle(kDir, kCoarse, "coarse", &figures);
  const StyleFigures dialog = ScoreStyle(kDir, kDialog, "dialog", &figures);
  const StyleFigures curvature =
      ScoreStyle(kDir, kWithGmsh, "curvature", &figures);
  ASSERT_EQ(figures.size(), kRatchets.size() + kCoarse.size() + kDialog.size() +
                                kWithGmsh.size());
  const KernelSetFigures f = PoolAndCheckParts(figures, kRatchets, "");
  std::printf("pooled 40 deg: F1 %.5f\n", f.pooled_40.F1());
  // The 40-degree threshold scores the same meshes, so these fail if the
  // files or their reading change.
  EXPECT_NEAR(f.pooled_40.F1(), 0.95988, 5e-5);
  EXPECT_NEAR(chordal.score_40.F1(), 0.95895, 5e-5);
  EXPECT_NEAR(coarse.score_40.F1(), 0.98025, 5e-5);
  EXPECT_NEAR(dialog.score_40.F1(), 0.96318, 5e-5);
  EXPECT_NEAR(curvature.score_40.F1(), 0.93809, 5e-5);
  // Ratchets at the first figures (main 344314c, untuned), floored: pooled
  // 0.9800 (BRepMesh chordal 0.9786, coarse 0.9996, dialog 0.9763, gmsh
  // curvature 0.9884), one false edge; below the best threshold chosen per
  // mesh (0.9906; score_kernel_exports.py --data=tests/data/cad_holdout11),
  // exact topology on 19 of 26 meshes. Lost today
  // (tests/data/cad_holdout11/README.md lists them): the lock nut's 30-degree
  // rim chamfers that the slots cut into arcs, the adapter's twelve 28-degree
  // lines where its turned hex corners meet the flats and the narrow
  // 30-degree entry chamfer and bore chamfer at its thread end, two arcs of
  // the piston's 20-degree crown circle on the dialog mesh, one false line
  // along the coarse tube.
  // Session 15's merges: first the rules built without this set (sheet
  // bends, flanked edges, far connectors, chord flats, the decoder
  // sandbox): pooled 0.9804, 19 of 26 exact, still blind. Then
  // trough_middles (core/trough_middles.h), built on replica parts after
  // this set showed smooth_turning flattening the lock nut's and the
  // adapter's chamfers, so no longer blind: pooled 0.99943 (chordal
  // 0.99988, coarse 0.99965, dialog 0.99746, curvature 1.0), 22 of 26
  // exact; the lock nut whole, the adapter 0.9970. Session 17's
  // profile_arcs (core/profile_circles.h, ProfileArcs): the dialog
  // piston's 20-degree crown circle, two 9-chord arcs between the valve
  // pockets, whole (piston 0.9981 -> 1.0, exact): pooled 0.99981 (dialog
  // 0.99954), 23 of 26 exact.
  EXPECT_GE(f.pooled.F1(), 0.9998);
  EXPECT_GE(chordal.score.F1(), 0.9998);
  EXPECT_GE(coarse.score.F1(), 0.9996);
  EXPECT_GE(dialog.score.F1(), 0.9995);
  EXPECT_GE(curvature.score.F1(), 1.0);
}

}  // namespace
}  // namespace ridgeline
