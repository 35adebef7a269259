# A tenth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports, ../cad_holdout and ../cad_holdout3 .. 9), each
# meshed by FreeCAD's standard mesher (BRepMesh) at an absolute chord
# deflection of 0.007 mm (as cad_holdout9's chordal meshes), the four parts
# whose features are all 35 deg or steeper also at a coarse STL-dialog
# setting (0.2 mm, 0.8 rad), and four parts by gmsh's Frontal-Delaunay with
# sizes from curvature alone, each mesh with its exact B-rep truth
# (../kernel_exports/brep_truth.py says how it is made and its format; every
# truth header gives the largest fold at an edge that is not a feature). The
# detector is not to be tuned on these files: they measure it.
#
# Run (Debian 12, `apt-get install -y freecad gmsh`), from this folder:
#   freecadcmd make_cad_holdout10.py [PART]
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
# steps of 2 acos(1 - 0.007 / r)). coarse: a coarse STL dialog's pair, 0.2 mm
# and 0.8 rad: the angular bound rules small radii (smooth faces fold 22-27
# deg), the chord large ones; only for the parts whose features are all
# steep (parts.STEEP), where such folds stay under 0.8 of the smallest
# feature angle (README, fairness).
SETTINGS = [("chordal", 0.007, 0.55, "mm")]
COARSE_SETTINGS = [("coarse", 0.2, 0.8, "mm")]
# gmsh: (name, largest element as a fraction of the diagonal, elements per
# 2 pi of curvature, algorithm 6 = Frontal-Delaunay, 0 = sizes not grown
# from the boundary).
GMSH_SETTINGS = [("curvature", 0.2, 40, 6, 0)]
# Only for the parts gmsh meshes in fewer than 8000 facets this way: the
# others took 9 000 - 27 000 (their small holes seed small triangles).
GMSH_PARTS = ("bent_tab", "countersunk_strap", "cast_bracket", "tslot_nut")

Run(HERE, PARTS, (), SETTINGS, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in STEEP], (), COARSE_SETTINGS, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] in GMSH_PARTS], GMSH_SETTINGS, ())
