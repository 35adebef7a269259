# A fifth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports and ../cad_holdout, 3 and 4), each meshed by
# FreeCAD's standard mesher (BRepMesh) with a relative linear deflection
# (no earlier set used one) and by gmsh's Delaunay algorithm (set 3 used
# Frontal-Delaunay, set 4 MeshAdapt), each mesh with its exact B-rep truth
# (../kernel_exports/brep_truth.py says how it is made and its format;
# every truth header gives the largest fold at an edge that is not a
# feature). The detector is not to be tuned on these files: they measure
# it.
#
# Run (Debian 12, `apt-get install -y freecad gmsh`), from this folder:
#   freecadcmd make_cad_holdout5.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import Run  # noqa: E402
from parts import PARTS  # noqa: E402

# BRepMesh: (name, linear deflection, angular deflection in radians,
# "relative"): the linear deflection is 0.005 of each edge's and face's own
# size (a small fillet gets as many facets as a large one), under a 0.4 rad
# angular bound. (Tried and not kept: an absolute 0.0015 of the diagonal
# at 0.5 rad folded a shaft's r1 shoulder fillet and a handwheel's rim by
# 46-47 deg; an absolute 0.0025 at 0.4 rad gave meshes with the same facet
# counts as these on five parts and took the set over 4 MB.)
SETTINGS = [("relative", 0.005, 0.4, "relative")]
# gmsh: (name, largest element as a fraction of the diagonal, elements per
# 2 pi of curvature, gmsh algorithm 5 = Delaunay).
GMSH_SETTINGS = [("delaunay", 0.15, 12, 5)]

Run(HERE, PARTS, GMSH_SETTINGS, SETTINGS, report_fold=True)
