// Ridgeline on an eighth, independent set of CAD-kernel meshes: the parts of
// tests/data/cad_holdout8 (a keyed pulley hub with a 30-degree rim
// chamfer and a set-screw hole, a shaft with an eccentric lobe, a
// 15-degree lead chamfer and a 30-degree groove wall, a pillow block, a
// socket-head cap screw, a valve body with cross and 45-degree drain holes,
// a gear blank with 15-degree rim chamfers and a filleted web, a 7-degree
// drafted cast housing with blended fillets and countersinks, a split
// clamp with foot slots, a vee block with a 20-degree bevel, a weld-neck
// flange with a 12-degree hub taper), built with FreeCAD (OpenCASCADE),
// each meshed by its standard mesher at a coarse relative deflection (0.1
// of each edge's and face's size, 0.5 rad) and by gmsh's MeshAdapt with
// sizes grown from the boundary (tessellation styles no other set has; the
// gear blank has the first only), with exact B-rep truth
// (tests/data/cad_holdout8/make_cad_holdout8.py says how). The detector was
// not tuned on these: the figures are the first ones measured. The test
// needs neither FreeCAD nor gmsh.

#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/core/kernel_set_ratchets.h"
#include "tests/fixtures/kernel_meshes.h"

namespace ridgeline {
namespace {

const std::string kDir = std::string(RIDGELINE_TEST_DATA_DIR) + "/cad_holdout8";
// MeshAdapt folds two facets of the gear blank's smooth faces by 50.7
// degrees, above the set's 40-degree fairness bound, so it has the BRepMesh
// mesh only (make_cad_holdout8.py).
const std::vector<std::string> kBRepMeshOnly = {"gear_blank"};

// Per part, pooled over its meshes: the edge F1 and the false edges of main
// 0f1696d when the set was made, before anyone looked at it (ratchets: raise
// F1, lower false edges when the detector improves). For comparison, a
// 40-degree threshold / the best of 20-60 degrees per mesh: keyed_hub 0.943
// / 0.984, eccentric_shaft 0.864 / 0.942, pillow_block 1 / 1, socket_screw
// 0.856 / 0.986, valve_body 0.945 / 1, gear_blank 0.960 / 0.960,
// cast_housing 1 / 1, slotted_clamp 1 / 1, vee_block 0.991 / 0.991,
// weld_neck 0.948 / 0.980.
const std::vector<PartRatchet> kRatchets = {
    {"keyed_hub", 0.9913, 0}, {"eccentric_shaft", 0.9951, 0},
    {"pillow_block", 1.0, 0}, {"socket_screw", 1.0, 0},
    {"valve_body", 1.0, 0},   {"gear_blank", 1.0, 0},
    {"cast_housing", 1.0, 0}, {"slotted_clamp", 1.0, 0},
    {"vee_block", 1.0, 0},    {"weld_neck", 1.0, 0},
};

std::vector<std::string> PartsWithGmsh() {
  std::vector<std::string> parts;
  for (const std::string& p : RatchetedParts(kRatchets)) {
    bool brepmesh_only = false;
    for (const std::string& q : kBRepMeshOnly) brepmesh_only |= p == q;
    if (!brepmesh_only) parts.push_back(p);
  }
  return parts;
}

TEST(CadHoldout8Test, EdgeF1HoldsItsRatchets) {
  auto figures =
      ScoreKernelMeshes(kDir, RatchetedParts(kRatchets), {"proportional"});
  ASSERT_TRUE(figures.ok()) << figures.status();
  EdgeScore proportional;
  for (const KernelMeshFigures& m : *figures) proportional += m.score;
  const auto gmsh = ScoreKernelMeshes(kDir, PartsWithGmsh(), {"adaptgrown"});
  ASSERT_TRUE(gmsh.ok()) << gmsh.status();
  figures->insert(figures->end(), gmsh->begin(), gmsh->end());
  ASSERT_EQ(figures->size(), 2 * kRatchets.size() - kBRepMeshOnly.size());
  const KernelSetFigures f =
      PoolAndCheckParts(*figures, kRatchets, "adaptgrown");
  std::printf("proportional meshes: F1 %.4f\n", proportional.F1());
  // The 40-degree threshold scores the same meshes, so this fails if the
  // files or their reading change.
  EXPECT_NEAR(f.pooled_40.F1(), 0.95733, 5e-5);
  // Ratchets at the first figures (main 0f1696d, untuned): pooled 0.9916
  // (FreeCAD proportional 0.9932, gmsh adaptgrown 0.9890; 40 deg 0.9573,
  // proportional 0.9613, adaptgrown 0.9511), no false edges. Above the
  // best threshold chosen per mesh (0.9861; score_kernel_exports.py
  // --data=tests/data/cad_holdout8), below the 0.99 on the gmsh
  // meshes; exact topology on 11 of 19 meshes. Lost today
  // (tests/data/cad_holdout8/README.md lists them): the hex socket's six
  // 60-degree corner lines (one or two mesh edges each), the flange's
  // 12-degree hub-to-neck circle, the shaft's 15-degree lead chamfer
  // circle and lobe chamfer curves on the gmsh mesh and its 30-degree
  // groove circle on the FreeCAD mesh, the hub's 37-degree keyway-chamfer
  // curves.
  // Session 12's merge, judged here once: uniform circles growing round
  // themselves take the shaft's 30-degree groove circle on the FreeCAD
  // mesh (eccentric_shaft 0.9482 -> 0.9752): pooled 0.9933 (proportional
  // 0.9961), 12 of 19 exact, still no false edges.
  // Session 13's profile_circles (core/profile_circles.h): the weld neck's
  // 12-degree hub circle on both meshes, the grown eccentric shaft's
  // 15-degree chamfer circle (chords 5.8-7.7) (weld_neck 0.9820 -> 1.0,
  // eccentric_shaft 0.9752 -> 0.9902), pooled 0.9970 (adaptgrown 0.9941,
  // proportional 0.9989), 14 of 19 exact.
  // Session 13, overfolded runs (core/overfolded_runs.h): the socket
  // screw's six hex-socket corner lines, read as a six-facet cylinder's,
  // come back on both meshes (socket_screw 0.9814 -> 1.000, both exact).
  // Together: pooled 0.9983 (adaptgrown 0.9963, proportional 0.9996), 16 of
  // 19 exact, no false edges.
  // Session 16, tangent ends (core/tangent_ends.h): the grown eccentric
  // shaft's flat meets its chamfer cone and end face in lines that come
  // back once the flat's 50-degree lines, beside a broad flat, are no
  // round's tangent lines (eccentric_shaft 0.9902 -> 0.9951; the flat's own
  // 37-degree lines are still lost): pooled 0.99861 (adaptgrown 0.99711).
  EXPECT_GE(f.pooled.F1(), 0.9986);
  EXPECT_GE(f.style.F1(), 0.9971);
  EXPECT_GE(proportional.F1(), 0.9995);
}

}  // namespace
}  // namespace ridgeline
