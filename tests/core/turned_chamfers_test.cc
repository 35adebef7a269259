// Ridgeline on turned parts with chamfered rims (tests/data/turned_chamfers:
// slotted round nuts whose 30- and 45-degree rim chamfers are cut into arcs
// by 2-8 radial slots, a chamfered ring without slots, a tube's thread end
// with a 30-degree entry chamfer and a 45-degree bore chamfer), built with
// FreeCAD (OpenCASCADE) and meshed by its standard mesher at a chord height
// of 0.007 mm (0.55 rad) and in a coarse export dialog's 0.1 mm (30
// degrees), make_turned_chamfers.py says how. Where the end face between a
// 30-degree rim chamfer and the bore chamfer is about as wide as the
// chamfer, the rim's 30-degree line has like lines across both its faces
// (the chamfer's 60-degree line, the bore chamfer's line) and read as a
// coarse cylinder's facet line; the whole profile was flattened (the thin
// slotted nuts 0.551 and 0.789 on their chordal meshes, the tube end
// 0.785; pooled 0.8909, 5 of 12 exact). Trough middles
// (core/trough_middles.h) keep them; corner stops (core/corner_stops.h)
// end the slots' wall lines at the slot floor's corners. The test needs no
// FreeCAD.

#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/core/kernel_set_ratchets.h"
#include "tests/fixtures/kernel_meshes.h"

namespace ridgeline {
namespace {

const std::string kDir =
    std::string(RIDGELINE_TEST_DATA_DIR) + "/turned_chamfers";

const std::vector<PartRatchet> kRatchets = {
    {"slotted_nut_30x4", 1.0, 0}, {"slotted_nut_45x6", 1.0, 0},
    {"slotted_nut_30x8", 1.0, 0}, {"slotted_nut_30x2", 1.0, 0},
    {"chamfered_ring", 1.0, 0},   {"tube_end", 1.0, 0},
};

TEST(TurnedChamfersTest, RimAndBoreChamfersAreFound) {
  const auto figures =
      ScoreKernelMeshes(kDir, RatchetedParts(kRatchets), {"chordal", "dialog"});
  ASSERT_TRUE(figures.ok()) << figures.status();
  ASSERT_EQ(figures->size(), 2 * kRatchets.size());
  const KernelSetFigures f = PoolAndCheckParts(*figures, kRatchets, "dialog");
  // A 40-degree threshold misses every 30-degree line: these fail if the
  // files or their reading change.
  EXPECT_NEAR(f.pooled_40.F1(), 0.87340, 5e-5);
  EXPECT_NEAR(f.style_40.F1(), 0.88877, 5e-5);
  // The dialog meshes' 17 false edges, a facet line of the bore or the
  // outer cylinder from each slot's corner (6-9 degrees), with and without
  // trough middles, went with corner stops (core/corner_stops.h): pooled
  // 0.9990 -> 1.0 (dialog 0.9958 -> 1.0), all 12 exact.
  EXPECT_GE(f.pooled.F1(), 1.0);
  EXPECT_GE(f.style.F1(), 1.0);
}

}  // namespace
}  // namespace ridgeline
