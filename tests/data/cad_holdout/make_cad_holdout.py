# A second holdout set of CAD-kernel meshes: the parts of parts.py (unlike
# those of ../kernel_exports), meshed by FreeCAD's standard mesher at the
# same three settings, each with its exact B-rep truth
# (../kernel_exports/brep_truth.py says how it is made and its format).
# The detector is not to be tuned on these files: they measure it.
#
# Run (Debian 12, `apt-get install -y freecad`), from this folder:
#   freecadcmd make_cad_holdout.py [PART]
# It rewrites PART_SETTING.stl and PART_SETTING.truth here.
import os
import sys

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "kernel_exports"))
from brep_truth import Run  # noqa: E402
from parts import PARTS  # noqa: E402

Run(HERE, PARTS)
