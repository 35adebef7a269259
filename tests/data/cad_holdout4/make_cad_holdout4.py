# A fourth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports, ../cad_holdout and ../cad_holdout3), each
# meshed by FreeCAD's standard mesher (BRepMesh) at two settings within the
# issue's fairness bound (angular deflection 0.35 rad = 20 deg, a fine and
# a typical linear deflection) and by gmsh's MeshAdapt algorithm (a
# tessellation style no earlier set has: set 3 used Frontal-Delaunay), each
# mesh with its exact B-rep truth (../kernel_exports/brep_truth.py says how
# it is made and its format; every truth header gives the largest fold at
# an edge that is not a feature). The detector is not to be tuned on these
# files: they measure it.
#
# Run (Debian 12, `apt-get install -y freecad gmsh`), from this folder:
#   freecadcmd make_cad_holdout4.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import Run  # noqa: E402
from parts import PARTS  # noqa: E402

# (name, linear deflection as a fraction of the diagonal, angular
# deflection in radians): 17 and 20 degrees, unlike the older sets'
# typical (0.5 rad) and coarse (1 rad), which fold beyond the bound.
SETTINGS = [("fine", 0.002, 0.3), ("typical", 0.01, 0.35)]
# (name, largest element as a fraction of the diagonal, elements per 2 pi
# of curvature, gmsh algorithm 1 = MeshAdapt).
GMSH_SETTINGS = [("adapt", 0.12, 12, 1)]

Run(HERE, PARTS, GMSH_SETTINGS, SETTINGS, report_fold=True)
