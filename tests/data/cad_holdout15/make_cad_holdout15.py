# A fifteenth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports, ../cad_holdout, ../cad_holdout3 .. 14,
# ../chamfered_blocks and ../turned_chamfers), meshed by FreeCAD's standard
# mesher (BRepMesh) in five STL-export styles, each mesh with its exact B-rep
# truth (../kernel_exports/brep_truth.py says how it is made and its format;
# every truth header gives the largest fold at an edge that is not a
# feature). The styles and the parts of each were fixed before any detector
# ran (README: fairness and size); the detector is not to be tuned on these
# files: they measure it.
#
# Run (Debian 12, `apt-get install -y freecad`), from this folder:
#   freecadcmd make_cad_holdout15.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import Run  # noqa: E402
from parts import PARTS  # noqa: E402

# BRepMesh: (name, linear (chord) deflection in mm, angular deflection in
# radians, "mm"). A mesh is kept only where its smooth folds stay at most
# 0.8 of the part's smallest feature angle (README: fairness) and it has at
# most 5 000 facets.
# chordal: 0.007 mm under a loose 0.55 rad, as cad_holdout9 .. 14's: the
# chord bound rules. Not the sprue bushing (11 490 facets) nor the valve
# ball (6 350), for size.
# coarse: 0.2 mm / 0.8 rad, cad_holdout10 .. 14's coarse dialog: only the
# circlip, the P-clip and the valve ball are fair (the battery door folds
# 0.83 of its smallest feature, the diamond pin 1.12, the grease nipple
# 0.80 (24.0 against 30.0, at the limit: dropped, as cad_holdout14 dropped
# its gear rack at 0.80), the sprue bushing 1.50, the tool bit 1.33, the
# turning insert 1.99, the vise jaw 1.12).
# angle20: 0.3 mm and 20 deg (0.35 rad), cad_holdout12 .. 14's "angle"
# preset: every part but the turning insert (0.99: its r0.8 corners fold
# 19.9 against the 20-deg T-land).
# mid15: 0.1 mm and 15 deg (0.2618 rad), cad_holdout14's medium preset:
# every part.
# medium22 (new): 0.04 mm and 22.5 deg (0.3927 rad), a "medium" refinement
# as some CAD packages' STL dialogs offer it (a fine chord under a loose
# normal-deviation bound): no earlier set used this pair (their chords were
# 0.007, 0.02, 0.05, 0.1, 0.2 and 0.3 mm; their angles 0.1745 .. 1.0 rad,
# the nearest 0.35 and 0.4): every part but the turning insert (0.99).
CHORDAL = [("chordal", 0.007, 0.55, "mm")]
COARSE = [("coarse", 0.2, 0.8, "mm")]
ANGLE20 = [("angle20", 0.3, 0.35, "mm")]
MID15 = [("mid15", 0.1, 0.2618, "mm")]
MEDIUM22 = [("medium22", 0.04, 0.3927, "mm")]
NOT_CHORDAL = ("sprue_bushing", "valve_ball")
COARSE_PARTS = ("circlip", "p_clip", "valve_ball")
NOT_ANGLE20 = ("turning_insert",)
NOT_MEDIUM22 = ("turning_insert",)

Run(HERE, [p for p in PARTS if p[0] not in NOT_CHORDAL], (), CHORDAL, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in COARSE_PARTS], (), COARSE, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] not in NOT_ANGLE20], (), ANGLE20, report_fold=True)
Run(HERE, PARTS, (), MID15, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] not in NOT_MEDIUM22], (), MEDIUM22, report_fold=True)
