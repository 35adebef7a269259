# A thirteenth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports, ../cad_holdout, ../cad_holdout3 .. 12,
# ../chamfered_blocks and ../turned_chamfers), meshed by FreeCAD's standard
# mesher (BRepMesh) in four STL-export styles, each mesh with its exact B-rep
# truth (../kernel_exports/brep_truth.py says how it is made and its format;
# every truth header gives the largest fold at an edge that is not a
# feature). The styles and the parts of each were fixed before any detector
# ran (README: fairness and size); the detector is not to be tuned on these
# files: they measure it.
#
# Run (Debian 12, `apt-get install -y freecad`), from this folder:
#   freecadcmd make_cad_holdout13.py [PART]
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
# chordal: 0.007 mm under a loose 0.55 rad, as cad_holdout9 .. 12's: the
# chord bound rules. Only where it takes at most 5 000 facets (for size; the
# cam follower 8 616, the wheel spacer 7 420, the eye bolt 10 050 and the end
# bell 19 890 did not), and not for the saddle clamp: BRepMesh wrote one of
# its corners twice (x = -2.66e-15 and -1.78e-15), which a reader's weld
# merges, so the truth's corners would not be the welded file's.
# coarse: 0.2 mm / 0.8 rad, as cad_holdout10 .. 12's coarse dialog; only
# where its smooth folds (22-24 deg) stay under 0.8 of the part's smallest
# feature angle: the thrust washer, the rod end, the corner brace.
# angle20: 0.3 mm and 20 deg (0.35 rad), cad_holdout12's "angle" preset:
# every part.
# fine10 (new): 0.02 mm and 10 deg (0.1745 rad), a SolidWorks-like "fine"
# STL export: a tight chord and an angle bound no earlier set used; only
# where it takes at most 9 000 facets (not the end bell, 18 236, nor the eye
# bolt, 13 044).
CHORDAL = [("chordal", 0.007, 0.55, "mm")]
COARSE = [("coarse", 0.2, 0.8, "mm")]
ANGLE20 = [("angle20", 0.3, 0.35, "mm")]
FINE10 = [("fine10", 0.02, 0.1745, "mm")]
CHORDAL_PARTS = ("hex_standoff", "thrust_washer", "rod_end", "drill_bushing", "corner_brace")
COARSE_PARTS = ("thrust_washer", "rod_end", "corner_brace")
NOT_FINE10 = ("end_bell", "eye_bolt")

Run(HERE, [p for p in PARTS if p[0] in CHORDAL_PARTS], (), CHORDAL, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in COARSE_PARTS], (), COARSE, report_fold=True)
Run(HERE, PARTS, (), ANGLE20, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] not in NOT_FINE10], (), FINE10, report_fold=True)
