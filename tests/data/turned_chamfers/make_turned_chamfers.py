# Turned parts with chamfered rims (parts.py): slotted round nuts whose 30-
# and 45-degree rim chamfers are cut into arcs by 2-8 radial slots, a
# chamfered ring without slots, a tube's thread end with an entry and a bore
# chamfer. Each is meshed by FreeCAD's standard mesher (BRepMesh) in two
# styles a CAD system's STL export uses: a chord height of 0.007 mm at 0.55
# rad, and a coarse export dialog's 0.1 mm at 30 degrees (absolute,
# whatever the part's size), each mesh with its exact B-rep truth
# (../kernel_exports/brep_truth.py says how it is made and its format).
# tests/core/turned_chamfers_test.cc says why they matter.
#
# Run (Debian 12, `apt-get install -y freecad`), from this folder:
#   freecadcmd make_turned_chamfers.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import math
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import Run  # noqa: E402
from parts import PARTS  # noqa: E402

SETTINGS = [("chordal", 0.007, 0.55, "mm"), ("dialog", 0.1, math.radians(30), "mm")]

Run(HERE, PARTS, (), SETTINGS, report_fold=True)
