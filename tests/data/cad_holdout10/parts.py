# The parts of the tenth CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout10.py
# meshes them. None is like a part of ../kernel_exports, ../cad_holdout or
# ../cad_holdout3 .. ../cad_holdout9. They aim at what detectors find hard
# (shallow straight creases of a few mesh edges, chamfer circles cut open by
# a slit or into arcs by holes, a hole meeting a keyway's walls, holes
# crossing bends, flats and concave corner lines) and at ordinary features;
# four parts have only steep features (35 deg and more), so that a coarse
# mesh of them is still fair (README).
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


def Cos(deg):
    return math.cos(math.radians(deg))


def RevolveZ(pts):
    """A solid revolved about z from a closed (r, z) polygon in y = 0."""
    wire = Part.makePolygon([V(r, 0, z) for r, z in pts] + [V(pts[0][0], 0, pts[0][1])])
    return Part.Face(wire).revolve(V(0, 0, 0), V(0, 0, 1), 360)


def PrismX(yz, x0, length):
    """A prism along x from x0, length long, over a closed (y, z) polygon."""
    wire = Part.makePolygon([V(x0, y, z) for y, z in yz] + [V(x0, yz[0][0], yz[0][1])])
    return Part.Face(wire).extrude(V(length, 0, 0))


def PrismY(xz, y0, length):
    """A prism along y from y0, length long, over a closed (x, z) polygon."""
    wire = Part.makePolygon([V(x, y0, z) for x, z in xz] + [V(xz[0][0], y0, xz[0][1])])
    return Part.Face(wire).extrude(V(0, length, 0))


def Countersink(x, y, top, r_hole, r_top, half_deg, depth):
    """A hole of radius r_hole down from z = top, depth deep, under a
    countersink cone opening to r_top at half-angle half_deg."""
    h = (r_top - r_hole) / Tan(half_deg)
    cone = Part.makeCone(r_hole, r_top, h, V(x, y, top - h))
    return cone.fuse(Cyl(r_hole, depth + 1, (x, y, top - depth))).fuse(
        Cyl(r_top, 1, (x, y, top))).removeSplitter()


def SlotZ(x, y0, y1, r, z0, h):
    """A straight slot along y from y0 to y1 (centres), radius r, through
    z0 .. z0 + h."""
    return Box(2 * r, y1 - y0, h, (x - r, y0, z0)).fuse(
        [Cyl(r, h, (x, y0, z0)), Cyl(r, h, (x, y1, z0))]).removeSplitter()


def SlitCollar():
    # A split shaft collar: a ring r15 x 12 on a bore r8 whose rims are
    # chamfered at 20 deg from the end faces (20-deg circles), outer rims
    # chamfered 0.8 at 45, a slit 1.5 wide through one side (it cuts every
    # circle into an open arc), a clamp screw hole r1.6 across the slit
    # (it leaves the outer cylinder at 29 deg and more).
    c = RevolveZ([(8, 2 * Tan(20)), (10, 0), (14.2, 0), (15, 0.8), (15, 11.2), (14.2, 12),
                  (10, 12), (8, 12 - 2 * Tan(20))])
    c = c.cut(Box(10, 1.5, 14, (6, -0.75, -1)))
    c = c.cut(Cyl(1.6, 40, (11.5, -20, 6), (0, 1, 0)))
    return c.removeSplitter()


def BevelFlange():
    # A flange disc r30 whose top falls at 18 deg outside r20 (an 18-deg
    # crease circle), six bolt holes r2.5 centred on that circle (they cut it
    # into six arcs and meet both the flat and the bevel), a hub r10 with a
    # 45-deg chamfer (a concave 90-deg circle at its root), a bore r5, the
    # bottom rim chamfered 0.8.
    f = RevolveZ([(5, 0), (29.2, 0), (30, 0.8), (30, 8 - 10 * Tan(18)), (20, 8), (10, 8),
                  (10, 13), (9, 14), (5, 14)])
    for k in range(6):
        a = math.radians(60 * k + 30)
        f = f.cut(Cyl(2.5, 20, (20 * math.cos(a), 20 * math.sin(a), -1)))
    return f.removeSplitter()


def Offset(pts, t):
    """The (y, z) polyline pts offset by t to its left, corners mitred."""
    def Normal(a, b):
        d = (b[0] - a[0], b[1] - a[1])
        n = math.hypot(*d)
        return (-d[1] / n, d[0] / n)

    out = []
    for k, p in enumerate(pts):
        ns = [Normal(pts[a], pts[a + 1]) for a in (k - 1, k) if 0 <= a < len(pts) - 1]
        na, nb = ns[0], ns[-1]
        m = t / (1 + na[0] * nb[0] + na[1] * nb[1])
        out.append((p[0] + m * (na[0] + nb[0]), p[1] + m * (na[1] + nb[1])))
    return out


def BentTab():
    # A 1.5 mm sheet tab bent sharp twice: 22 deg and then 35 deg more (two
    # 22-deg and two 35-deg straight crease lines, 20 mm long), an obround
    # slot 3 wide across the first bend (it cuts both 22-deg lines in two
    # and its ends meet the flat and the bent leg), a hole r1.5 in the flat
    # leg, its two free corners cut at 45.
    t = 1.5
    bottom = [(0, 0), (20, 0), (20 + 14 * Cos(22), 14 * math.sin(math.radians(22)))]
    bottom.append((bottom[2][0] + 12 * Cos(57), bottom[2][1] + 12 * math.sin(math.radians(57))))
    top = Offset(bottom, t)
    s = PrismX(bottom + top[::-1], 0, 20)
    s = s.cut(SlotZ(10, 16, 24, 1.5, -10, 30))
    s = s.cut(Cyl(1.5, 10, (10, 7, -2)))
    for x in (0, 20):
        s = s.cut(Box(5, 5, 10, (-2.5, -2.5, -2)).rotate(V(0, 0, 0), V(0, 0, 1), 45)
                  .translate(V(x, 0, 0)))
    return s.removeSplitter()


def DShaft():
    # A shaft r8 x 50: a D flat 20 long at one end (35-deg crease lines
    # with the cylinder, a step wall where it runs out) crossed by a hole
    # r1.5, two wrench flats 8 long at 30 deg near the other end (four short
    # 30-deg lines), a retaining-ring groove, 45-deg end chamfers.
    s = RevolveZ([(0, 0), (7, 0), (8, 1), (8, 43), (7.2, 43), (7.2, 44.2), (8, 44.2), (8, 49),
                  (7, 50), (0, 50)])
    s = s.cut(Box(5, 20, 21, (8 * Cos(35), -10, -1)))
    for y0 in (8 * Cos(30), -8 * Cos(30) - 5):
        s = s.cut(Box(20, 5, 8, (-10, y0, 30)))
    s = s.cut(Cyl(1.5, 20, (-10, 0, 10), (1, 0, 0)))
    return s.removeSplitter()


def VeePulley():
    # A V-belt pulley r20: a 40-deg groove (walls at 70 deg to the rim and to
    # its flat bottom), rims chamfered at 30 deg, a hub r10 on a r1.5 root
    # round, a bore r6 with a keyway 4 wide, a set-screw hole r2.5 through the
    # hub into the keyway (wider than it: 37-deg lines on the keyway walls).
    w = 2.6
    p = RevolveZ([(6, 0), (19, 0), (20, Tan(30)), (20, 6 - w / 2 - 6 * Tan(20)),
                  (14, 6 - w / 2), (14, 6 + w / 2), (20, 6 + w / 2 + 6 * Tan(20)),
                  (20, 12 - Tan(30)), (19, 12), (6, 12)])
    p = p.fuse(Cyl(10, 7, (0, 0, 11))).removeSplitter()
    p = p.makeFillet(1.5, EdgesWhere(p, lambda e: IsCircle(e, 10) and AtZ(e, 12)))
    p = p.cut(Cyl(6, 20, (0, 0, -1)))
    p = p.cut(Box(8, 4, 20, (0, -2, -1)))
    p = p.cut(Cyl(2.5, 20, (0, 0, 15), (1, 0, 0)))
    return p.removeSplitter()


def CountersunkStrap():
    # A flat strap 5 thick with full round ends r8, the top of one end
    # bevelled at 15 deg over 12 mm (a 15-deg straight crease across it),
    # three holes r2.5 with 100-deg countersinks (40-deg and 50-deg
    # circles), an obround slot 4 wide in the middle.
    s = Box(56, 16, 5, (8, 0, 0)).fuse([Cyl(8, 5, (8, 8, 0)), Cyl(8, 5, (64, 8, 0))])
    s = s.removeSplitter()
    s = s.cut(PrismY([(60, 5), (73, 5 - 13 * Tan(15)), (73, 6), (60, 6)], -1, 18))
    for x in (8, 26, 50):
        s = s.cut(Countersink(x, 8, 5, 2.5, 4.5, 50, 6))
    s = s.cut(SlotZ(38, 4, 12, 2, -1, 7))
    return s.removeSplitter()


def CastBracket():
    # An angle bracket: a base 50 x 40 x 6 with its outer corners rounded
    # r5, an upright 6 thick with its top edges chamfered 2 at 45, a gusset
    # whose slope meets base and upright at 45 deg (it breaks the concave
    # corner line in two), two holes r3 with 90-deg countersinks in the base,
    # an obround slot and a hole r3 in the upright.
    b = Box(50, 40, 6).fuse(Box(6, 40, 36)).removeSplitter()
    b = b.makeFillet(5.0, EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1)) and
                                     Near(e.BoundBox.XMin, 50)))
    b = b.makeChamfer(2.0, EdgesWhere(b, lambda e: IsLine(e, (0, 1, 0)) and AtZ(e, 36)))
    b = b.fuse(PrismY([(6, 6), (30, 6), (6, 30)], 17, 6)).removeSplitter()
    for y in (8, 32):
        b = b.cut(Countersink(38, y, 6, 3, 5, 45, 8))
    b = b.cut(Box(10, 5, 10, (-2, 7.5, 18)).fuse([Cyl(2.5, 10, (-2, 10, 18), (1, 0, 0)),
                                                  Cyl(2.5, 10, (-2, 10, 28), (1, 0, 0))]))
    b = b.cut(Cyl(3, 10, (-2, 30, 24), (1, 0, 0)))
    return b.removeSplitter()


def TSlotNut():
    # A T-slot nut 24 long: a flange 18 x 5 under a tenon 10 x 7 (two
    # concave corner lines along x), the tenon's top edges chamfered
    # 1 at 45, a tapped hole r3 with a 90-deg countersink, the flange's
    # bottom edges chamfered 0.8, a hole r2 drilled down through the
    # tenon's side on one concave corner line.
    n = PrismX([(-9, 0), (9, 0), (9, 5), (5, 5), (5, 12), (-5, 12), (-5, 5), (-9, 5)], 0, 24)
    n = n.makeChamfer(1.0, EdgesWhere(n, lambda e: IsLine(e, (1, 0, 0)) and AtZ(e, 12)))
    n = n.makeChamfer(0.8, EdgesWhere(n, lambda e: IsLine(e, (1, 0, 0)) and AtZ(e, 0)))
    n = n.cut(Countersink(12, 0, 12, 3, 4.5, 45, 14))
    n = n.cut(Cyl(2, 20, (20, 5, -2)))
    return n.removeSplitter()


def ClevisPin():
    # A clevis pin: a head r8 x 4 with its top rim chamfered 1 at 45 and two
    # wrench flats at 50 deg, a shank r5 (a concave circle under the head),
    # an e-clip groove, a cross hole r1.25 for a split pin, a 45-deg tip
    # chamfer.
    p = RevolveZ([(0, 0), (7, 0), (8, 1), (8, 4), (5, 4), (5, 33), (4.2, 33), (4.2, 34),
                  (5, 34), (5, 39), (4, 40), (0, 40)])
    for y0 in (8 * Cos(50), -8 * Cos(50) - 5):
        p = p.cut(Box(20, 5, 6, (-10, y0, -1)))
    p = p.cut(Cyl(1.25, 20, (-10, 0, 36.5), (1, 0, 0)))
    return p.removeSplitter()


def ManifoldBlock():
    # A hydraulic manifold block 40 x 30 x 25, edges chamfered 1 at 45: a
    # passage r3 along x, a side port r2 and a top port r2 drilled into it
    # (holes meeting a hole at 48 deg and more), a counterbore r4 at the
    # side port's mouth, two mounting holes r2.5.
    m = Box(40, 30, 25)
    m = m.makeChamfer(1.0, m.Edges)
    m = m.cut(Cyl(3, 50, (-5, 15, 12.5), (1, 0, 0)))
    m = m.cut(Cyl(2, 16, (20, -1, 12.5), (0, 1, 0)))
    m = m.cut(Cyl(4, 3, (20, -1, 12.5), (0, 1, 0)))
    m = m.cut(Cyl(2, 14, (30, 15, 12.5)))
    for x, y in ((5, 5), (35, 25)):
        m = m.cut(Cyl(2.5, 30, (x, y, -1)))
    return m.removeSplitter()


PARTS = [
    ("slit_collar", SlitCollar),
    ("bevel_flange", BevelFlange),
    ("bent_tab", BentTab),
    ("d_shaft", DShaft),
    ("vee_pulley", VeePulley),
    ("countersunk_strap", CountersunkStrap),
    ("cast_bracket", CastBracket),
    ("tslot_nut", TSlotNut),
    ("clevis_pin", ClevisPin),
    ("manifold_block", ManifoldBlock),
]
# Parts whose every feature is 35 deg or steeper (the manifold block's
# chamfer corners meet at 35.3, the others' features are 45 and more): the
# only ones meshed coarse.
STEEP = ("cast_bracket", "tslot_nut", "clevis_pin", "manifold_block")
