// Ridgeline on blocks chamfered at 45 degrees on every edge
// (tests/data/chamfered_blocks: a plain box, a cube, a block with holes and
// ports drilled into its faces, a plate with holes), built with FreeCAD
// (OpenCASCADE) and meshed by its standard mesher at a chord height of
// 0.007 mm (0.55 rad) and a coarse 0.2 mm (0.8 rad),
// make_chamfered_blocks.py says how. Each chamfer line is one mesh edge
// between two corner triangles; every corner vertex meets two 45-degree
// chamfer lines and two 35.3-degree triangle edges with 30 degrees of
// defect. Before sector corners (core/sector_corners.h) every chamfer line
// was short-false and the whole chamfer network was lost on every mesh
// (the boxes and the cube 0.0, the block 0.963 and the plate 0.950, only
// the holes and ports found: pooled 0.9181, no exact topology); a plain
// 30-degree threshold finds everything. The test needs no FreeCAD.

#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/core/kernel_set_ratchets.h"
#include "tests/fixtures/kernel_meshes.h"

namespace ridgeline {
namespace {

const std::string kDir =
    std::string(RIDGELINE_TEST_DATA_DIR) + "/chamfered_blocks";

const std::vector<PartRatchet> kRatchets = {
    {"chamfer_box", 1.0, 0},
    {"chamfer_block_holes", 1.0, 0},
    {"chamfer_plate", 1.0, 0},
    {"chamfer_cube", 1.0, 0},
};

TEST(ChamferedBlocksTest, EveryChamferLineIsFound) {
  const auto figures =
      ScoreKernelMeshes(kDir, RatchetedParts(kRatchets), {"chordal", "coarse"});
  ASSERT_TRUE(figures.ok()) << figures.status();
  ASSERT_EQ(figures->size(), 2 * kRatchets.size());
  const KernelSetFigures f = PoolAndCheckParts(*figures, kRatchets, "coarse");
  // The 40-degree threshold misses the corner triangles' 35.3-degree edges
  // (and finds the chamfer lines): these fail if the files or their
  // reading change.
  EXPECT_NEAR(f.pooled_40.F1(), 0.96064, 5e-5);
  EXPECT_NEAR(f.style_40.F1(), 0.91240, 5e-5);
  EXPECT_GE(f.pooled.F1(), 1.0);
}

}  // namespace
}  // namespace ridgeline
