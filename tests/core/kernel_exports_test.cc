// Ridgeline on meshes tessellated by a real CAD kernel: the parts of
// tests/data/kernel_exports, built with FreeCAD (OpenCASCADE) and exported
// as STL by its standard mesher (BRepMesh) at three settings, each with the
// exact B-rep truth (tests/data/kernel_exports/make_kernel_exports.py says
// how). Unlike the CAD-export fixtures, no code of ours made these meshes.
// The test needs no FreeCAD: it reads the committed files.

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/fixtures/kernel_meshes.h"

namespace ridgeline {
namespace {

const std::string kDir =
    std::string(RIDGELINE_TEST_DATA_DIR) + "/kernel_exports";

const std::vector<std::string> kParts = {
    "chamfer45_block", "chamfer30_60_block",
    "fillet_block",    "rounded_chamfer_block",
    "plate_holes",     "countersunk_plate",
    "boss_plate",      "keyed_shaft",
    "hex_nut",         "flange",
    "bracket",         "stepped_shaft",
    "pocket_block"};
const std::vector<std::string> kSettings = {"fine", "typical", "coarse"};

TEST(KernelExportsTest, PooledEdgeF1HoldsItsRatchet) {
  const auto figures = ScoreKernelMeshes(kDir, kParts, kSettings);
  ASSERT_TRUE(figures.ok()) << figures.status();
  ASSERT_EQ(figures->size(), kParts.size() * kSettings.size());
  EdgeScore pooled, pooled_40;
  double worst_f1 = 1;
  for (const KernelMeshFigures& m : *figures) {
    EXPECT_GT(m.truth_edges, 0) << m.name;
    std::printf("%-30s P %.3f R %.3f F1 %.3f   40 deg: F1 %.3f\n",
                m.name.c_str(), m.score.Precision(), m.score.Recall(),
                m.score.F1(), m.threshold_40.F1());
    pooled += m.score;
    pooled_40 += m.threshold_40;
    worst_f1 = std::min(worst_f1, m.score.F1());
  }
  std::printf(
      "pooled P %.4f R %.4f F1 %.4f, worst mesh F1 %.3f; 40 deg: F1 %.4f\n",
      pooled.Precision(), pooled.Recall(), pooled.F1(), worst_f1,
      pooled_40.F1());
  // The 40-degree threshold scores the same meshes, so this fails if the
  // files or their reading change.
  EXPECT_NEAR(pooled_40.F1(), 0.9863, 5e-5);
  // Ratchets: what the detector reaches today (0.9997; worst mesh
  // hex_nut_coarse, 0.981), above the 40-degree threshold's 0.9863.
  // Curve continuation found the last lost edges (hex_nut_coarse's two
  // 30-degree chamfer circles, 19-27 degrees in the mesh, and a 45-degree
  // chamfer circle of flange_typical read 39-40, both stopped by the
  // growing's ratio test); hex_nut_coarse keeps 4 false edges, 12.5-degree
  // cone diagonals between its circles and chamfer arcs.
  EXPECT_GE(pooled.F1(), 0.9996);
  EXPECT_GE(worst_f1, 0.980);
}

}  // namespace
}  // namespace ridgeline
