# A fourteenth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports, ../cad_holdout, ../cad_holdout3 .. 13,
# ../chamfered_blocks and ../turned_chamfers), meshed by FreeCAD's standard
# mesher (BRepMesh) in five STL-export styles, each mesh with its exact B-rep
# truth (../kernel_exports/brep_truth.py says how it is made and its format;
# every truth header gives the largest fold at an edge that is not a
# feature). The styles and the parts of each were fixed before any detector
# ran (README: fairness and size); the detector is not to be tuned on these
# files: they measure it.
#
# Run (Debian 12, `apt-get install -y freecad`), from this folder:
#   freecadcmd make_cad_holdout14.py [PART]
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
# radians, "mm").
# chordal: 0.007 mm under a loose 0.55 rad, as cad_holdout9 .. 13's: the
# chord bound rules. Only where it takes at most 5 000 facets (for size; the
# U-bolt took 18 172, the pump cover 6 536).
# coarse: 0.2 mm / 0.8 rad, as cad_holdout10 .. 13's coarse dialog; only
# where its smooth folds (20-23 deg) stay under 0.8 of the part's smallest
# feature angle: the connecting rod, the T-slot profile, the impeller, the
# hex key, the U-bolt (not the gear rack 0.80, the pump cover 1.12, the
# spanner 1.46, the turnbuckle 0.96, the wing nut 0.99).
# angle20: 0.3 mm and 20 deg (0.35 rad), cad_holdout12 .. 13's "angle"
# preset: every part.
# fine10: 0.02 mm and 10 deg (0.1745 rad), cad_holdout13's SolidWorks-like
# "fine" export: every part but the U-bolt (11 070 facets, for size).
# mid15 (new): 0.1 mm and 15 deg (0.2618 rad), a "medium" export preset
# (FreeCAD's default chord of 0.1 mm under a 15-deg angle bound): no
# earlier set used this pair (the nearest, cad_holdout12's fine14, is 0.05 mm
# and 0.25 rad): every part.
CHORDAL = [("chordal", 0.007, 0.55, "mm")]
COARSE = [("coarse", 0.2, 0.8, "mm")]
ANGLE20 = [("angle20", 0.3, 0.35, "mm")]
FINE10 = [("fine10", 0.02, 0.1745, "mm")]
MID15 = [("mid15", 0.1, 0.2618, "mm")]
NOT_CHORDAL = ("u_bolt", "pump_cover")
COARSE_PARTS = ("con_rod", "tslot_profile", "impeller", "hex_key", "u_bolt")
NOT_FINE10 = ("u_bolt",)

Run(HERE, [p for p in PARTS if p[0] not in NOT_CHORDAL], (), CHORDAL, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in COARSE_PARTS], (), COARSE, report_fold=True)
Run(HERE, PARTS, (), ANGLE20, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] not in NOT_FINE10], (), FINE10, report_fold=True)
Run(HERE, PARTS, (), MID15, report_fold=True)
