# An eighth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports and ../cad_holdout, 3 .. 7), each meshed by
# FreeCAD's standard mesher (BRepMesh) at a coarse relative deflection (a
# fraction of each edge's and face's own size, so small holes and chamfers
# get few facets in proportion, as large faces do) and by gmsh's MeshAdapt
# with element sizes grown inward from the boundary curves (every earlier
# MeshAdapt mesh kept them apart), each mesh with its exact B-rep truth
# (../kernel_exports/brep_truth.py says how it is made and its format;
# every truth header gives the largest fold at an edge that is not a
# feature). The detector is not to be tuned on these files: they measure
# it.
#
# Run (Debian 12, `apt-get install -y freecad gmsh`), from this folder:
#   freecadcmd make_cad_holdout8.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import Run  # noqa: E402
from parts import PARTS  # noqa: E402

# BRepMesh: (name, relative linear deflection (of each edge's and face's
# size), angular deflection in radians, "relative").
SETTINGS = [("proportional", 0.1, 0.5, "relative")]
# gmsh: (name, largest element as a fraction of the diagonal, elements per
# 2 pi of curvature, algorithm 1 = MeshAdapt, 1 = sizes grown from the
# boundary curves).
GMSH_SETTINGS = [("adaptgrown", 0.12, 15, 1, 1)]

# Parts MeshAdapt meshes unfairly: two facets of the gear blank's smooth
# faces met at 50.7 deg (fold rule: at most ~40 deg at an edge that is no
# feature), so it has the BRepMesh mesh only.
UNFAIR_FOR_GMSH = ("gear_blank",)

Run(HERE, PARTS, (), SETTINGS, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] not in UNFAIR_FOR_GMSH], GMSH_SETTINGS, ())
