# A seventh holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports and ../cad_holdout, 3, 4, 5 and 6), each meshed
# by FreeCAD's standard mesher (BRepMesh) at a loose deflection pair (a
# coarse linear deflection under a 0.6 rad angle: no earlier set let facets
# of curved faces turn by more than 0.5 rad at a fair setting) and by gmsh's
# Frontal-Delaunay with element sizes grown inward from the boundary curves
# (every earlier gmsh mesh kept them apart), each mesh with its exact B-rep
# truth (../kernel_exports/brep_truth.py says how it is made and its format;
# every truth header gives the largest fold at an edge that is not a
# feature). The detector is not to be tuned on these files: they measure
# it.
#
# Run (Debian 12, `apt-get install -y freecad gmsh`), from this folder:
#   freecadcmd make_cad_holdout7.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import Run  # noqa: E402
from parts import PARTS  # noqa: E402

# BRepMesh: (name, linear deflection as a fraction of the diagonal, angular
# deflection in radians).
SETTINGS = [("loose", 0.03, 0.6)]
# gmsh: (name, largest element as a fraction of the diagonal, elements per
# 2 pi of curvature, algorithm 6 = Frontal-Delaunay, 1 = sizes grown from
# the boundary curves).
GMSH_SETTINGS = [("graded", 0.12, 14, 6, 1)]

# Parts the loose setting meshes unfairly: two facets of the cover's r1 rim
# round met at 41.9 deg (fold rule: at most ~40 deg at an edge that is no
# feature), so it has the gmsh mesh only.
UNFAIR_FOR_LOOSE = ("cover_plate",)

Run(HERE, [p for p in PARTS if p[0] not in UNFAIR_FOR_LOOSE], (), SETTINGS, report_fold=True)
Run(HERE, PARTS, GMSH_SETTINGS, ())
