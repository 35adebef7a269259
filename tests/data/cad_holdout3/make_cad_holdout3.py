# A third holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports and ../cad_holdout), each meshed by FreeCAD's
# standard mesher at the three settings of ../kernel_exports/brep_truth.py
# and by gmsh (a second tessellation style: isotropic triangles, vertices
# inside flat faces), each mesh with its exact B-rep truth (brep_truth.py
# says how it is made and its format). The detector is not to be tuned on
# these files: they measure it.
#
# Run (Debian 12, `apt-get install -y freecad gmsh`), from this folder:
#   freecadcmd make_cad_holdout3.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import GMSH_SETTINGS, Run  # noqa: E402
from parts import PARTS  # noqa: E402

Run(HERE, PARTS, GMSH_SETTINGS)
