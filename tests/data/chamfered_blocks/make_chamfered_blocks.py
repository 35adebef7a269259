# Blocks chamfered at 45 degrees on every edge (parts.py), each meshed by
# FreeCAD's standard mesher (BRepMesh) in two styles a CAD system's STL
# export uses, a chord height of 0.007 mm at 0.55 rad and a coarse 0.2 mm
# at 0.8 rad (absolute, whatever the part's size), each mesh with its exact
# B-rep truth (../kernel_exports/brep_truth.py says how it is made and its
# format). Every chamfer line is one mesh edge between two corner
# triangles; tests/core/chamfered_blocks_test.cc and sector_corners_test.cc
# say why they matter.
#
# Run (Debian 12, `apt-get install -y freecad`), from this folder:
#   freecadcmd make_chamfered_blocks.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import Run  # noqa: E402
from parts import PARTS  # noqa: E402

SETTINGS = [("chordal", 0.007, 0.55, "mm"), ("coarse", 0.2, 0.8, "mm")]

Run(HERE, PARTS, (), SETTINGS, report_fold=True)
