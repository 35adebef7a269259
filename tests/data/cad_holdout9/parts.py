# The parts of the ninth CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout9.py meshes
# them. None is like a part of ../kernel_exports, ../cad_holdout or
# ../cad_holdout3 .. ../cad_holdout8. They aim at what detectors find hard:
# shallow chamfer and taper circles, short crease lines of one or two mesh
# edges, concave corner lines running into holes, short curves where holes
# cross slots, rounds of several radii beside shallow creases.
import math

import FreeCAD as App
import Part
from brep_truth import Box, Cyl, EdgesWhere, IsCircle, IsLine

V = App.Vector


def Near(a, b):
    return abs(a - b) < 1e-6


def AtZ(e, z):
    return Near(e.BoundBox.ZMin, z) and Near(e.BoundBox.ZMax, z)


def Tan(deg):
    return math.tan(math.radians(deg))


def RevolveZ(pts):
    """A solid revolved about z from a closed (r, z) polygon in y = 0."""
    wire = Part.makePolygon([V(r, 0, z) for r, z in pts] + [V(pts[0][0], 0, pts[0][1])])
    return Part.Face(wire).revolve(V(0, 0, 0), V(0, 0, 1), 360)


def Prism(yz, x0, length):
    """A prism along x from x0, length long, over a closed (y, z) polygon."""
    wire = Part.makePolygon([V(x0, y, z) for y, z in yz] + [V(x0, yz[0][0], yz[0][1])])
    return Part.Face(wire).extrude(V(length, 0, 0))


def Hexagon(across_flats, z0, h):
    """A hexagonal prism about z, across_flats wide, from z0, h tall."""
    r = across_flats / 2 / math.cos(math.radians(30))
    wire = Part.makePolygon([V(r * math.cos(math.radians(60 * k)),
                               r * math.sin(math.radians(60 * k)), z0) for k in range(7)])
    return Part.Face(wire).extrude(V(0, 0, h))


def DriveCoupling():
    # A drive coupling: a sleeve r12 whose ends fall at 12 deg from the end
    # faces (12-deg lead chamfers, two 12-deg circles and their 78-deg
    # partners), a hex socket 5 deep in one end (six 60-deg concave corner
    # lines of 5 mm) over a round bore r3, a cross pin hole r1.2 through the
    # sleeve and the bore, a short 1.5 mm drive notch across the other end.
    c = RevolveZ([(3, 0), (12 - 3, 0), (12, 3 * Tan(12)), (12, 30 - 3 * Tan(12)),
                  (12 - 3, 30), (3, 30)])
    c = c.cut(Hexagon(8, 25, 6))
    c = c.cut(Cyl(1.2, 30, (0, -15, 12), (0, 1, 0)))
    c = c.cut(Box(1.5, 30, 1.5, (-0.75, -15, -1)))
    return c.removeSplitter()


def DeadCenter():
    # A lathe dead centre: a 60-deg point (a cone at 30 deg off the axis)
    # ground to a small flat, a body r10 with two short wrench flats 1 mm
    # deep (plane-cylinder creases of 26 deg), a neck groove, a shank r7
    # tapering at 14 deg to its end (a 14-deg circle on the shank).
    c = RevolveZ([(0, 0), (7 - 4 * Tan(14), 0), (7, 4), (7, 30), (6, 31), (6, 33), (10, 33),
                  (10, 55), (1.5, 55 + 8.5 / Tan(30)), (0, 55 + 8.5 / Tan(30))])
    for y0 in (9, -19):
        c = c.cut(Box(30, 10, 10, (-15, y0, 38)))
    return c.removeSplitter()


def BanjoFitting():
    # A banjo fitting: a ring r11 x 10 with a bore r5 along z, both ring
    # rims chamfered 0.6, a stem r4 along x joining the ring (saddle
    # curves), its bore r1.8 running into the ring bore (a hole meeting a
    # hole), the stem's end falling at 15 deg (a 15-deg chamfer circle), a
    # small r0.8 bleed hole down into the stem bore.
    b = Cyl(11, 10, (0, 0, 0))
    b = b.makeChamfer(0.6, EdgesWhere(b, lambda e: IsCircle(e, 11)))
    stem = RevolveZ([(0, 0), (4, 0), (4, 18 - 1.8 * Tan(15)), (2.2, 18), (0, 18)])
    stem = stem.rotate(V(0, 0, 0), V(0, 1, 0), 90).translate(V(6, 0, 5))
    b = b.fuse(stem).removeSplitter()
    b = b.cut(Cyl(5, 12, (0, 0, -1)))
    b = b.cut(Cyl(1.8, 20, (4, 0, 5), (1, 0, 0)))
    b = b.cut(Cyl(0.8, 6, (17, 0, 4)))
    return b.removeSplitter()


def PrismY(xz, y0, length):
    """A prism along y from y0, length long, over a closed (x, z) polygon."""
    wire = Part.makePolygon([V(x, y0, z) for x, z in xz] + [V(xz[0][0], y0, xz[0][1])])
    return Part.Face(wire).extrude(V(0, length, 0))


def RampPlate():
    # A fixture plate: its top falls at 14 deg over the last 20 mm (a
    # 14-deg crease across it), the ramp's end edge rounded r3 and the far
    # end's vertical edges r1 (rounds of two radii), three small holes r1
    # through the ramp, a pocket with r2 corners and a 0.5 rim chamfer in
    # the flat part, a hole r1.5 drilled down the pocket's end wall (the
    # wall-floor concave corner line runs into it).
    p = Box(60, 40, 12)
    p = p.cut(PrismY([(40, 12), (61, 12 - 21 * Tan(14)), (61, 13), (40, 13)], -1, 42))
    p = p.makeFillet(3.0, EdgesWhere(p, lambda e: IsLine(e, (0, 1, 0)) and
                                     Near(e.BoundBox.XMin, 60) and e.BoundBox.ZMin > 5))
    p = p.makeFillet(1.0, EdgesWhere(p, lambda e: IsLine(e, (0, 0, 1)) and
                                     Near(e.BoundBox.XMin, 0)))
    pocket = Box(22, 20, 5, (8, 10, 8))
    pocket = pocket.makeFillet(2.0, EdgesWhere(pocket, lambda e: IsLine(e, (0, 0, 1))))
    p = p.cut(pocket).removeSplitter()
    p = p.makeChamfer(0.5, EdgesWhere(p, lambda e: AtZ(e, 12) and e.BoundBox.XMin > 7 and
                                      e.BoundBox.XMax < 31 and e.BoundBox.YMin > 9 and
                                      e.BoundBox.YMax < 31))
    p = p.cut(Cyl(1.5, 14, (8, 20, -1)))
    for y in (10, 20, 30):
        p = p.cut(Cyl(1.0, 14, (52, y, -1)))
    return p.removeSplitter()


def SplineStub():
    # A splined shaft end: a shaft r10 tapering at 15 deg to its end (a
    # 15-deg circle), six straight spline grooves 2 wide and 1 deep running
    # out at 12 mm (short concave steps), a cross hole r1.5 through two
    # grooves' floors (short curves where a hole crosses a groove), a
    # shoulder r14 chamfered at 30 deg, a centre hole.
    s = RevolveZ([(0, 0), (10 - 3 * Tan(15), 0), (10, 3), (10, 30), (14, 30),
                  (14, 40 - 2 * Tan(30)), (12, 40), (0, 40)])
    for k in range(6):
        s = s.cut(Box(4, 2, 13, (9, -1, -1)).rotate(V(0, 0, 0), V(0, 0, 1), 60 * k))
    s = s.cut(Cyl(1.5, 30, (-15, 0, 7), (1, 0, 0)))
    s = s.cut(Cyl(1.6, 4, (0, 0, -1)))
    return s.removeSplitter()


def JoggleStrap():
    # A 2 mm sheet strap pressed into a joggle: two sharp 15-deg bends (four
    # 15-deg crease lines, two each side of the sheet), its corners cut at
    # 45, two small holes r1.2, a short 2 mm notch in each long edge.
    t, rise = 2.0, 3.0
    run = rise / Tan(15)
    yz = [(0, 0), (20, 0), (20 + run, rise), (44 + run, rise), (44 + run, rise + t),
          (20 + run - t * Tan(7.5), rise + t), (20 - t * Tan(7.5), t), (0, t)]
    s = Part.Face(Part.makePolygon([V(y, 0, z) for y, z in yz] + [V(0, 0, 0)])).extrude(
        V(0, 24, 0))
    end = 44 + run
    for x, y in ((0, 0), (0, 24), (end, 0), (end, 24)):
        cut = Box(6, 6, 20, (-3, -3, -5)).rotate(V(0, 0, 0), V(0, 0, 1), 45)
        s = s.cut(cut.translate(V(x, y, 0)))
    s = s.cut(Cyl(1.2, 10, (8, 12, -2))).cut(Cyl(1.2, 10, (end - 8, 12, -2)))
    for y in (-1, 23):
        s = s.cut(Box(2, 2, 20, (26 + run, y, -5)))
    return s.removeSplitter()


def ColletNut():
    # A collet nut: a body r16 whose mouth is a 16-deg internal taper (a
    # cone meeting the bore r8 at 16 deg), four spanner slots 3 wide and 2
    # deep across the outer cylinder (short creases), the front rim
    # chamfered at 30 deg, a thread-relief bore r11 behind.
    n = RevolveZ([(8 + 8 * Tan(16), 0), (15, 0), (16, Tan(30)), (16, 16), (11, 16),
                  (11, 10), (8, 10), (8, 8)])
    for k in range(4):
        n = n.cut(Box(3, 6, 20, (-1.5, 14, 6)).rotate(V(0, 0, 0), V(0, 0, 1), 90 * k + 45))
    return n.removeSplitter()


def StepBlock():
    # A machined step block: an L section whose inner concave corner line
    # runs into a hole r2 drilled along it at one end, rounds r0.8 and r4
    # on two outer edges, the top's back edge bevelled at 13 deg (a 13-deg
    # crease), a keyway 4 wide across the top (through the bevel) crossed
    # by a hole r2.2 (short curves where the hole meets the keyway walls).
    b = Prism([(0, 0), (30, 0), (30, 10), (14, 10), (14, 24), (0, 24)], 0, 40)
    b = b.makeFillet(0.8, EdgesWhere(b, lambda e: IsLine(e, (1, 0, 0)) and
                                     Near(e.BoundBox.YMin, 30) and AtZ(e, 10)))
    b = b.makeFillet(4.0, EdgesWhere(b, lambda e: IsLine(e, (1, 0, 0)) and
                                     Near(e.BoundBox.YMin, 0) and AtZ(e, 0)))
    b = b.cut(Prism([(9, 24), (-1, 24 - 10 * Tan(13)), (-1, 25), (9, 25)], -1, 42))
    b = b.cut(Cyl(2, 12, (-1, 14, 10), (1, 0, 0)))
    b = b.cut(Box(4, 16, 3, (26, -1, 21)))
    b = b.cut(Cyl(2.2, 30, (28, 7, -2)))
    return b.removeSplitter()


def BearingRetainer():
    # A bearing retainer ring: a disc r30 with a bore r18, its inner lip
    # falling at 15 deg toward the bore (a cone meeting the top at 15 deg),
    # a pilot spigot r22 below with a 0.8 chamfer, six small bolt holes r2
    # with 90-deg countersinks, the outer top rim chamfered 1.
    r = RevolveZ([(18, -4), (22, -4), (22, 0), (30, 0), (30, 6), (21, 6),
                  (18, 6 - 3 * Tan(15))])
    r = r.makeChamfer(0.8, EdgesWhere(r, lambda e: IsCircle(e, 22) and AtZ(e, -4)))
    r = r.makeChamfer(1.0, EdgesWhere(r, lambda e: IsCircle(e, 30) and AtZ(e, 6)))
    for k in range(6):
        a = math.radians(60 * k)
        x, y = 25.5 * math.cos(a), 25.5 * math.sin(a)
        cone = Part.makeCone(2.0, 2.7, 0.7, V(x, y, 5.3))
        r = r.cut(cone.fuse(Cyl(2.0, 8, (x, y, -1))).fuse(Cyl(2.7, 1, (x, y, 6)))
                  .removeSplitter())
    return r.removeSplitter()


def PoppetValve():
    # A poppet valve: a head r14 whose face is dished at 9 deg (a cone
    # meeting a flat ring at 9 deg), a 1 mm margin, a 45-deg seat face, a
    # stem r3.5 rising from the head through a r4 neck round (tangent), a
    # keeper groove r2.8 with 30-deg walls near the tip, the tip falling at
    # 10 deg to its end (a 10-deg circle).
    v = RevolveZ([(0, 13 * Tan(9)), (13, 0), (14, 0), (14, 1), (10, 5), (3.5, 5), (3.5, 60),
                  (2.8, 60 + 0.7 * Tan(60)), (2.8, 63), (3.5, 63 + 0.7 * Tan(60)),
                  (3.5, 70 - 1.5 * Tan(10)), (2, 70), (0, 70)])
    v = v.makeFillet(4.0, EdgesWhere(v, lambda e: IsCircle(e, 3.5) and AtZ(e, 5)))
    return v.removeSplitter()


PARTS = [
    ("drive_coupling", DriveCoupling),
    ("dead_center", DeadCenter),
    ("banjo_fitting", BanjoFitting),
    ("ramp_plate", RampPlate),
    ("spline_stub", SplineStub),
    ("joggle_strap", JoggleStrap),
    ("collet_nut", ColletNut),
    ("step_block", StepBlock),
    ("bearing_retainer", BearingRetainer),
    ("poppet_valve", PoppetValve),
]
