# An eleventh holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports, ../cad_holdout and ../cad_holdout3 .. 10),
# each meshed by FreeCAD's standard mesher (BRepMesh) at an absolute chord
# deflection of 0.007 mm (as cad_holdout9's and 10's chordal meshes), the
# four parts whose features are all 37.5 deg or steeper also at a coarse STL
# dialog's 0.2 mm / 0.8 rad (as cad_holdout10's), nine parts at an STL
# dialog's middle pair, 0.1 mm and 30 deg (new here), and two parts by
# gmsh's Frontal-Delaunay with sizes from curvature alone, each mesh with its
# exact B-rep truth (../kernel_exports/brep_truth.py says how it is made and
# its format; every truth header gives the largest fold at an edge that is
# not a feature). The detector is not to be tuned on these files: they
# measure it.
#
# Run (Debian 12, `apt-get install -y freecad gmsh`), from this folder:
#   freecadcmd make_cad_holdout11.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import Run  # noqa: E402
from parts import PARTS, STEEP  # noqa: E402

# BRepMesh: (name, linear (chord) deflection in mm, angular deflection in
# radians, "mm"). chordal: the chord bound rules (a circle of radius r gets
# steps of 2 acos(1 - 0.007 / r)). coarse: 0.2 mm and 0.8 rad, only for the
# steep parts (parts.STEEP), where smooth folds of 20-30 deg stay under 0.8
# of the smallest feature angle (README, fairness). dialog: 0.1 mm and 30 deg
# (0.5236 rad), a middle STL-dialog pair: the angle rules radii under about
# 1.5 mm, the chord the others (a circle of radius 20 gets 11.5-deg steps,
# not chordal's 3); only for the nine parts where its folds (12-26 deg) stay
# under 0.8 of their smallest feature angle: the rib mount's r1.5 round
# folded 37 deg (its features start at 30) and the sleeve's faces 15 deg
# (its taper is 15), so neither has it.
SETTINGS = [("chordal", 0.007, 0.55, "mm")]
COARSE_SETTINGS = [("coarse", 0.2, 0.8, "mm")]
DIALOG_SETTINGS = [("dialog", 0.1, 0.5236, "mm")]
DIALOG_PARTS = ("piston", "jic_adapter", "woodruff_shaft", "heat_sink", "hat_channel",
                "instrument_lid", "cast_pedestal", "bung_tube", "slotted_locknut")
# gmsh: (name, largest element as a fraction of the diagonal, elements per
# 2 pi of curvature, algorithm 6 = Frontal-Delaunay, 0 = sizes not grown
# from the boundary). Only for the parts gmsh meshes in fewer than 8000
# facets this way: the others took 9 600 - 80 000 (small holes, rounds and
# thin fins seed small triangles), too many for the folder.
GMSH_SETTINGS = [("curvature", 0.2, 40, 6, 0)]
GMSH_PARTS = ("piston", "slotted_locknut")

Run(HERE, PARTS, (), SETTINGS, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in STEEP], (), COARSE_SETTINGS, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in DIALOG_PARTS], (), DIALOG_SETTINGS, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in GMSH_PARTS], GMSH_SETTINGS, ())
