# Builds mechanical parts with FreeCAD's OpenCASCADE kernel, exports each as
# binary STL through FreeCAD's standard mesher (MeshPart.meshFromShape, i.e.
# BRepMesh, what CAD STL export uses) and writes the exact feature truth.
#
# Run (Debian 12, `apt-get install -y freecad`), from this folder:
#   freecadcmd make_kernel_exports.py
# It rewrites NAME_SETTING.stl and NAME_SETTING.truth here.
# The truth and its format: brep_truth.py.
import math
import os
import sys

import FreeCAD as App
import Part

# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()
sys.path.insert(0, HERE)
from brep_truth import Box, Cyl, EdgesWhere, IsLine, Run  # noqa: E402

V = App.Vector


def AtZ(e, z):
    return abs(e.BoundBox.ZMin - z) < 1e-6 and abs(e.BoundBox.ZMax - z) < 1e-6


def Chamfer45Block():
    b = Box(40, 30, 20)
    return b.makeChamfer(4.0, EdgesWhere(b, lambda e: AtZ(e, 20)))


def Chamfer30And60Block():
    # An asymmetric chamfer 2 x 2*tan(30): the chamfer face meets the top at
    # 30 degrees and the side at 60.
    b = Box(40, 30, 20)
    top = EdgesWhere(b, lambda e: AtZ(e, 20))
    return b.makeChamfer(5.0, 5.0 * math.tan(math.radians(30)), top)


def FilletBlock():
    b = Box(40, 30, 20)
    vertical = EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1)))
    b = b.makeFillet(5.0, vertical)
    return b.makeFillet(3.0, EdgesWhere(b, lambda e: AtZ(e, 20)))


def RoundedChamferBlock():
    # Rounded vertical corners, then a 45-degree chamfer around the top: the
    # chamfer runs straight along the sides and conical round the corners.
    b = Box(50, 30, 15)
    b = b.makeFillet(6.0, EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1))))
    return b.makeChamfer(2.0, EdgesWhere(b, lambda e: AtZ(e, 15)))


def PlateWithHoles():
    p = Box(80, 50, 6)
    for x, y, r in [(10, 10, 3), (70, 10, 3), (10, 40, 3), (70, 40, 3),
                    (40, 25, 8)]:
        p = p.cut(Cyl(r, 6, (x, y, 0)))
    return p


def CountersunkPlate():
    # 90-degree countersinks (45 to the top and to the bore) and 45-degree
    # chamfered holes.
    p = Box(70, 40, 8)
    for x in (12, 35):
        p = p.cut(Cyl(3, 8, (x, 20, 0)))
        p = p.cut(Part.makeCone(0, 6, 6, V(x, 20, 2), V(0, 0, 1)))
    p = p.cut(Cyl(4, 8, (58, 20, 0)))
    holes = EdgesWhere(p, lambda e: isinstance(e.Curve, Part.Circle) and
                       abs(e.Curve.Radius - 4) < 1e-6)
    return p.makeChamfer(1.0, holes)


def BossPlate():
    p = Box(60, 60, 8).fuse(Cyl(12, 20, (30, 30, 8))).removeSplitter()
    base = EdgesWhere(p, lambda e: isinstance(e.Curve, Part.Circle) and
                      AtZ(e, 8))
    p = p.makeFillet(3.0, base)
    return p.cut(Cyl(6, 28, (30, 30, 0)))


def KeyedShaft():
    s = Cyl(10, 60, axis=(1, 0, 0)).cut(Box(30, 6, 4, (15, -3, 7)))
    ends = EdgesWhere(s, lambda e: isinstance(e.Curve, Part.Circle) and
                      abs(e.Curve.Radius - 10) < 1e-6)
    return s.makeChamfer(1.0, ends)


def HexNut():
    # A hexagonal prism 24 across flats, bore 12, both faces chamfered 30
    # degrees by a double cone, as real nuts are.
    r = 12.0 / math.cos(math.radians(30))
    pts = [V(r * math.cos(math.radians(60 * i)), r * math.sin(math.radians(60 * i)), 0)
           for i in range(7)]
    prism = Part.Face(Part.makePolygon(pts)).extrude(V(0, 0, 10))
    slope = math.tan(math.radians(30))
    # Cones whose surface makes 30 degrees with the end faces.
    h = (r + 1 - 11.5) * slope
    c0 = Part.makeCone(11.5, r + 1, h, V(0, 0, 0))
    c1 = Part.makeCone(r + 1, 11.5, h, V(0, 0, 10 - h))
    keep = c0.fuse(Cyl(r + 1, 10 - 2 * h, (0, 0, h))).fuse(c1)
    return prism.common(keep).cut(Cyl(6, 10)).removeSplitter()


def Flange():
    f = Cyl(40, 8).fuse(Cyl(18, 20, (0, 0, 8))).removeSplitter()
    neck = EdgesWhere(f, lambda e: isinstance(e.Curve, Part.Circle) and AtZ(e, 8)
                      and abs(e.Curve.Radius - 18) < 1e-6)
    f = f.makeFillet(4.0, neck)
    f = f.cut(Cyl(10, 28))
    for i in range(6):
        a = math.radians(60 * i + 30)
        f = f.cut(Cyl(3.5, 8, (30 * math.cos(a), 30 * math.sin(a), 0)))
    rim = EdgesWhere(f, lambda e: isinstance(e.Curve, Part.Circle) and AtZ(e, 8)
                     and abs(e.Curve.Radius - 40) < 1e-6)
    return f.makeChamfer(1.5, rim)


def Bracket():
    # An L bracket: inner bend filleted, outer corners rounded, two holes in
    # each leg and a triangular gusset.
    b = Box(50, 40, 5).fuse(Box(5, 40, 40)).removeSplitter()
    inner = EdgesWhere(b, lambda e: IsLine(e, (0, 1, 0)) and
                       abs(e.BoundBox.XMin - 5) < 1e-6 and AtZ(e, 5))
    b = b.makeFillet(4.0, inner)
    gusset = Part.Face(Part.makePolygon([V(5, 18, 5), V(35, 18, 5), V(5, 18, 35),
                                         V(5, 18, 5)])).extrude(V(0, 4, 0))
    b = b.fuse(gusset).removeSplitter()
    for y in (8, 32):
        b = b.cut(Cyl(3, 5, (35, y, 0)))
        b = b.cut(Cyl(3, 5, (0, y, 28), (1, 0, 0)))
    outer = EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1)) and
                       abs(e.BoundBox.XMin - 50) < 1e-6)
    return b.makeFillet(5.0, outer)


def SteppedShaft():
    # Revolved: steps with a 45-degree chamfer, a 60-degree cone and a groove.
    pts = [(0, 0), (0, 12), (20, 12), (21, 13), (45, 13), (45, 9), (50, 9),
           (50, 13), (70, 13), (70 + 8 / math.tan(math.radians(60)), 5),
           (90, 5), (90, 0), (0, 0)]
    wire = Part.makePolygon([V(x, y, 0) for x, y in pts])
    return Part.Face(wire).revolve(V(0, 0, 0), V(1, 0, 0), 360)


def PocketBlock():
    b = Box(60, 40, 20)
    pocket = Box(36, 20, 8, (12, 10, 12))
    pocket = pocket.makeFillet(4.0, EdgesWhere(pocket, lambda e: IsLine(e, (0, 0, 1))))
    return b.cut(pocket).removeSplitter()


PARTS = [
    ("chamfer45_block", Chamfer45Block),
    ("chamfer30_60_block", Chamfer30And60Block),
    ("fillet_block", FilletBlock),
    ("rounded_chamfer_block", RoundedChamferBlock),
    ("plate_holes", PlateWithHoles),
    ("countersunk_plate", CountersunkPlate),
    ("boss_plate", BossPlate),
    ("keyed_shaft", KeyedShaft),
    ("hex_nut", HexNut),
    ("flange", Flange),
    ("bracket", Bracket),
    ("stepped_shaft", SteppedShaft),
    ("pocket_block", PocketBlock),
]

Run(HERE, PARTS)
