# A twelfth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports, ../cad_holdout, ../cad_holdout3 .. 11,
# ../chamfered_blocks and ../turned_chamfers), meshed by FreeCAD's standard
# mesher (BRepMesh) in four STL-export styles, each mesh with its exact B-rep
# truth (../kernel_exports/brep_truth.py says how it is made and its format;
# every truth header gives the largest fold at an edge that is not a
# feature). The styles and the parts of each were fixed before any detector
# ran (README: fairness and size); the detector is not to be tuned on these
# files: they measure it.
#
# Run (Debian 12, `apt-get install -y freecad`), from this folder:
#   freecadcmd make_cad_holdout12.py [PART]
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
# chordal: 0.007 mm under a loose 0.55 rad, as cad_holdout9 .. 11's: the
# chord bound rules (a circle of radius r gets steps of 2 acos(1 - 0.007 /
# r)). Not for the elbow (37 550 facets: its torus) nor the gear blank
# (10 674): for size, the limit is 9 000 facets.
# coarse: 0.2 mm / 0.8 rad, as cad_holdout10's and 11's coarse dialog; only
# where its smooth folds (22-48 deg) stay under 0.8 of the part's smallest
# feature angle: the screw, the nut and the bush.
# angle20 (new): 0.3 mm and 20 deg (0.35 rad), an STL dialog's "angle"
# preset: the angle bound rules every radius under about 20 mm; smooth faces
# fold 10-29 deg. Not for the reducer (its r3 bore mouths folded 18.8 deg
# against its 20-deg cone) nor the bracket (BRepMesh wrote one corner on the
# upright's face twice, at y 2.37e-30 and 2.44e-30: a reader welds them, so
# the scorer's vertex ids would not be the file's; dropped when the scorer
# refused it, before any figure of the part was seen).
# fine14 (new): 0.05 mm and 14.3 deg (0.25 rad), only for the parts that
# lack a chordal or an angle20 mesh (the elbow, the gear blank, the reducer),
# for size.
CHORDAL = [("chordal", 0.007, 0.55, "mm")]
COARSE = [("coarse", 0.2, 0.8, "mm")]
ANGLE20 = [("angle20", 0.3, 0.35, "mm")]
FINE14 = [("fine14", 0.05, 0.25, "mm")]
NOT_CHORDAL = ("flanged_elbow", "bevel_gear_blank")
COARSE_PARTS = ("button_head_screw", "hex_flange_nut", "taper_lock_bush")
NOT_ANGLE20 = ("flanged_reducer", "gusset_bracket")
FINE14_PARTS = ("flanged_elbow", "bevel_gear_blank", "flanged_reducer")

Run(HERE, [p for p in PARTS if p[0] not in NOT_CHORDAL], (), CHORDAL, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in COARSE_PARTS], (), COARSE, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] not in NOT_ANGLE20], (), ANGLE20, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in FINE14_PARTS], (), FINE14, report_fold=True)
