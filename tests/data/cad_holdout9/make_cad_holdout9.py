# A ninth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports and ../cad_holdout, 3 .. 8), each meshed by
# FreeCAD's standard mesher (BRepMesh) at an absolute chord deflection in
# mm, whatever the part's size (as a CAD system's STL export dialog sets
# it), and, for three parts, by gmsh's Frontal-Delaunay with sizes from
# curvature alone (40 elements per 2 pi), each mesh with its exact B-rep truth
# (../kernel_exports/brep_truth.py says how it is made and its format;
# every truth header gives the largest fold at an edge that is not a
# feature). The detector is not to be tuned on these files: they measure
# it.
#
# Run (Debian 12, `apt-get install -y freecad gmsh`), from this folder:
#   freecadcmd make_cad_holdout9.py [PART]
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
# radians, "mm"). The chord bound rules: a circle of radius r gets steps of
# 2 acos(1 - 0.007 / r), about 13 deg at r 1, 7 deg at r 3.5, 2.5 deg at r 30.
SETTINGS = [("chordal", 0.007, 0.55, "mm")]
# gmsh: (name, largest element as a fraction of the diagonal, elements per
# 2 pi of curvature, algorithm 6 = Frontal-Delaunay, 0 = sizes not grown
# from the boundary).
GMSH_SETTINGS = [("curvature", 0.2, 40, 6, 0)]

# Fairness (README): a mesh is kept when its largest fold at an edge that is
# no feature is at most 0.8 of its smallest feature angle; every BRepMesh
# mesh is.
# Parts gmsh meshes in more than 8000 facets at 40 per 2 pi (their small
# holes, countersinks and chamfers seed small triangles): left out to keep
# the folder small. The step block's gmsh mesh (19 170 facets) is unfair
# too: two facets of a smooth face meet at 26.3 deg, above 0.8 of its 13-deg
# bevel.
TOO_LARGE_FOR_GMSH = ("banjo_fitting", "drive_coupling", "ramp_plate", "spline_stub",
                      "bearing_retainer", "poppet_valve", "step_block")

Run(HERE, PARTS, (), SETTINGS, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] not in TOO_LARGE_FOR_GMSH], GMSH_SETTINGS, ())
