# A sixth holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports and ../cad_holdout, 3, 4 and 5), each meshed by
# FreeCAD's standard mesher (BRepMesh) bound by its angular deflection
# alone (a fine 0.2 rad under a coarse linear deflection: no earlier set
# let the angle decide) and by gmsh's "packing of parallelograms"
# algorithm (9; earlier sets used Frontal-Delaunay, MeshAdapt and
# Delaunay), each mesh with its exact B-rep truth
# (../kernel_exports/brep_truth.py says how it is made and its format;
# every truth header gives the largest fold at an edge that is not a
# feature). The detector is not to be tuned on these files: they measure
# it.
#
# Run (Debian 12, `apt-get install -y freecad gmsh`), from this folder:
#   freecadcmd make_cad_holdout6.py [PART]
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
# deflection in radians): 0.05 of the diagonal is ten times the earlier
# sets' "typical", so the 0.2 rad (11.5 deg) angle alone sets the facets of
# curved faces; plane faces get long thin triangles.
SETTINGS = [("angular", 0.05, 0.2)]
# gmsh: (name, largest element as a fraction of the diagonal, elements per
# 2 pi of curvature, gmsh algorithm 9 = packing of parallelograms: right
# triangles in rows, unlike the isotropic triangles of algorithms 1, 5, 6).
GMSH_SETTINGS = [("parallel", 0.1, 16, 9)]
# Parts gmsh's algorithm 9 meshes unfairly: it ignores curvature on their
# small round faces, whose facets then fold by 64-91 deg at edges that are
# no feature (the sprocket's r0.8 tip rounds, the pin's r0.8 relief groove,
# the nozzle's r0.8 throat), so they have the BRepMesh mesh only.
UNFAIR_FOR_GMSH = ("sprocket", "relief_pin", "nozzle")

Run(HERE, PARTS, (), SETTINGS, report_fold=True)
Run(HERE, [p for p in PARTS if p[0] not in UNFAIR_FOR_GMSH], GMSH_SETTINGS, ())
