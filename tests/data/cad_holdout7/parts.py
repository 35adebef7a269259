# The parts of the seventh CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout7.py meshes
# them. None is like a part of ../kernel_exports, ../cad_holdout or
# ../cad_holdout3 .. ../cad_holdout6.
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


def Countersink(x, y, top, r_hole, r_top, half_deg, depth):
    """A drilled hole of radius r_hole down from z = top, depth deep, under
    a countersink cone opening to r_top at half-angle half_deg."""
    h = (r_top - r_hole) / Tan(half_deg)
    cone = Part.makeCone(r_hole, r_top, h, V(x, y, top - h))
    return cone.fuse(Cyl(r_hole, depth + 1, (x, y, top - depth))).fuse(
        Cyl(r_top, 1, (x, y, top))).removeSplitter()


def Counterbore(x, y, top, r_hole, r_bore, bore_depth, depth):
    """A drilled hole of radius r_hole down from z = top under a flat
    counterbore r_bore, bore_depth deep."""
    return Cyl(r_hole, depth + 1, (x, y, top - depth)).fuse(
        Cyl(r_bore, bore_depth + 1, (x, y, top - bore_depth))).removeSplitter()


def HingeLeaf():
    # A hinge leaf: a 3 mm plate whose edge rolls into a knuckle (a r3.5
    # cylinder the plate runs into at 65 deg), the knuckle cut away in its
    # middle third for the mating leaf, a pin hole along it, three 90-deg
    # countersunk holes, the free corners rounded r4.
    p = Box(60, 30, 3)
    p = p.makeFillet(4.0, EdgesWhere(p, lambda e: IsLine(e, (0, 0, 1)) and
                                     Near(e.BoundBox.YMin, 30)))
    p = p.fuse(Cyl(3.5, 60, (0, 0, 1.5), (1, 0, 0))).removeSplitter()
    p = p.cut(Box(20.4, 8, 8, (19.8, -4, -3)))
    p = p.cut(Cyl(1.5, 62, (-1, 0, 1.5), (1, 0, 0)))
    for x in (10, 30, 50):
        p = p.cut(Countersink(x, 18, 3, 1.7, 3.4, 45, 4))
    return p.removeSplitter()


def BossPlate():
    # A cast base: a plate with r5 corners, two bosses drafted 10 deg with
    # r1.5 root fillets and 0.8 top chamfers, each counterbored through,
    # four corner holes chamfered 0.5 on top.
    p = Box(80, 50, 6)
    p = p.makeFillet(5.0, EdgesWhere(p, lambda e: IsLine(e, (0, 0, 1))))
    for x in (25, 55):
        p = p.fuse(Part.makeCone(9, 9 - 12 * Tan(10), 12, V(x, 25, 6))).removeSplitter()
    p = p.makeFillet(1.5, EdgesWhere(p, lambda e: IsCircle(e, 9) and AtZ(e, 6)))
    p = p.makeChamfer(0.8, EdgesWhere(p, lambda e: IsCircle(e) and AtZ(e, 18)))
    for x in (25, 55):
        p = p.cut(Counterbore(x, 25, 18, 3.3, 5.0, 4, 20))
    for x, y in ((7, 7), (73, 7), (7, 43), (73, 43)):
        p = p.cut(Cyl(2.5, 8, (x, y, -1)))
    p = p.makeChamfer(0.5, EdgesWhere(p, lambda e: IsCircle(e, 2.5) and AtZ(e, 6)))
    return p.removeSplitter()


def BearingCap():
    # A bearing cap: a base block under an arch (a r20 half-cylinder that
    # meets the block's top at 46 deg), a half bore below chamfered 1 at
    # both faces, two counterbored bolt holes, the base's end edges
    # chamfered 2.
    c = Box(70, 24, 14, (-35, -12, 0)).fuse(
        Cyl(20, 24, (0, -12, 0), (0, 1, 0)).common(Box(40, 24, 20, (-20, -12, 0))))
    c = c.removeSplitter()
    c = c.makeChamfer(2.0, EdgesWhere(c, lambda e: IsLine(e, (0, 1, 0)) and
                                      AtZ(e, 14) and abs(e.BoundBox.XMin) > 30))
    c = c.cut(Cyl(12, 26, (0, -13, 0), (0, 1, 0)))
    c = c.makeChamfer(1.0, EdgesWhere(c, lambda e: IsCircle(e, 12)))
    for x in (-27, 27):
        c = c.cut(Counterbore(x, 0, 14, 3.5, 6.0, 3, 16))
    return c.removeSplitter()


def ShaftCollar():
    # A split shaft collar: a ring whose outer top edge has a 15-deg lead
    # chamfer (a 15-deg circle), outer bottom edge a 45-deg chamfer, bore
    # chamfered 0.8 both ends, split by a 2 mm slot, a clamp screw hole
    # across the slot (through the outer cylinder twice) with a
    # counterbore into the outer face.
    c = RevolveZ([(10.8, 0), (17, 0), (18, 1), (18, 9), (18 - 3 * Tan(15), 12),
                  (10.8, 12), (10, 11.2), (10, 0.8)])
    c = c.cut(Box(10, 2, 14, (9, -1, -1)))
    c = c.cut(Cyl(1.6, 40, (14, -20, 6), (0, 1, 0)))
    return c.cut(Cyl(3.0, 12, (14, -22, 6), (0, 1, 0))).removeSplitter()


def FlangedBushing():
    # A flanged bushing: a body r9 with a 30-deg lead chamfer, a flange r16
    # whose top rim falls at 20 deg (a 20-deg circle), a r0.6 round under
    # the flange, a bore with a 45-deg lead, a radial oil hole through the
    # wall, three holes through the flange.
    b = RevolveZ([(6.8, 0), (9 - 1.2 * Tan(30), 0), (9, 1.2), (9, 20), (16, 20), (16, 22),
                  (12, 22 + 4 * Tan(20)), (6, 22 + 4 * Tan(20)), (6, 0.8)])
    b = b.makeFillet(0.6, EdgesWhere(b, lambda e: IsCircle(e, 9) and AtZ(e, 20)))
    b = b.cut(Cyl(1.2, 12, (0, 0, 10), (1, 0, 0)))
    for k in range(3):
        a = math.radians(120 * k + 60)
        b = b.cut(Cyl(1.8, 6, (13 * math.cos(a), 13 * math.sin(a), 19)))
    return b.removeSplitter()


def ChamferedLug():
    # A lifting lug: a plate with a round end, its square corners rounded
    # r3, the whole top outline chamfered 1 (round the r3 corners and the
    # r12 end: chamfers round rounds), a bore chamfered 0.8 both ends, a
    # slot in the foot.
    g = Box(30, 24, 10).fuse(Cyl(12, 10, (30, 12, 0))).removeSplitter()
    g = g.makeFillet(3.0, EdgesWhere(g, lambda e: IsLine(e, (0, 0, 1)) and
                                     Near(e.BoundBox.XMin, 0)))
    g = g.makeChamfer(1.0, EdgesWhere(g, lambda e: AtZ(e, 10)))
    g = g.cut(Cyl(5, 12, (30, 12, -1)))
    g = g.makeChamfer(0.8, EdgesWhere(g, lambda e: IsCircle(e, 5)))
    slot = Box(4, 10, 12, (6, 7, -1)).fuse(
        [Cyl(2, 12, (8, 7, -1)), Cyl(2, 12, (8, 17, -1))]).removeSplitter()
    return g.cut(slot).removeSplitter()


def DraftedPocket(x, y, dx, dy, r, z0, z1, draft):
    """A pocket solid: a rectangle dx by dy at z0 growing by the draft
    angle up to z1 (a ruled loft of two outlines), its sloping corners
    rounded r."""
    def Outline(z, g):
        return Part.makePolygon([V(x - g, y - g, z), V(x + dx + g, y - g, z),
                                 V(x + dx + g, y + dy + g, z), V(x - g, y + dy + g, z),
                                 V(x - g, y - g, z)])
    solid = Part.makeLoft([Outline(z0, 0), Outline(z1, (z1 - z0) * Tan(draft))], True, True)
    return solid.makeFillet(r, EdgesWhere(solid, lambda e: not AtZ(e, z0) and not AtZ(e, z1)))


def MouldInsert():
    # A mould insert: a block with a pocket whose walls are drafted 8 deg
    # and whose corners are r6 (tangent), a through hole in the pocket
    # floor chamfered 0.5, one top edge bevelled at 12 deg over 10 mm (a
    # 12-deg crease), the other top edges chamfered 2, four counterbored
    # screw holes.
    m = Box(80, 56, 24)
    bevel = Part.Face(Part.makePolygon([V(70, -1, 24), V(81, -1, 24 - 11 * Tan(12)),
                                        V(81, -1, 25), V(70, -1, 25), V(70, -1, 24)]))
    m = m.cut(bevel.extrude(V(0, 58, 0)))
    m = m.makeChamfer(2.0, EdgesWhere(m, lambda e: AtZ(e, 24) and
                                      not Near(e.BoundBox.XMax, 70) and e.BoundBox.XMin < 69))
    m = m.cut(DraftedPocket(22, 16, 36, 24, 6.0, 12, 24.5, 8))
    m = m.cut(Cyl(4, 14, (40, 28, -1)))
    m = m.makeChamfer(0.5, EdgesWhere(m, lambda e: IsCircle(e, 4) and AtZ(e, 12)))
    for x, y in ((8, 8), (62, 8), (8, 48), (62, 48)):
        m = m.cut(Counterbore(x, y, 24, 2.6, 4.2, 3, 26))
    return m.removeSplitter()


def TaperArbor():
    # A turned arbor: a shank with a 45-deg end chamfer and a drive slot, a
    # 10-deg taper up from it (a 10-deg circle), a collar chamfered at 30
    # deg both sides, a pilot with a 20-deg lead chamfer and a cross hole.
    z = [0, 25, 45, 52, 70]
    r_t = 8 + 20 * Tan(10)
    a = RevolveZ([(0, 0), (7, 0), (8, 1), (8, z[1]), (r_t, z[2]), (16 - 1.5 * Tan(60), z[2]),
                  (16, z[2] + 1.5), (16, z[3] - 1.5), (16 - 1.5 * Tan(60), z[3]), (6, z[3]),
                  (6, z[4] - 2), (6 - 2 * Tan(20), z[4]), (0, z[4])])
    a = a.cut(Box(3, 20, 5, (-1.5, -10, -1)))
    return a.cut(Cyl(1.5, 14, (-7, 0, 61), (1, 0, 0))).removeSplitter()


def CoverPlate():
    # A round cover: a disc whose top falls at 15 deg from a flat centre
    # (a 15-deg circle), its rim rounded r1 where the cone meets the side,
    # a spigot below chamfered 45, four 90-deg countersunk holes in the flat,
    # six holes through the cone (meeting a curved face), a centre bore.
    p = RevolveZ([(0, -3), (24, -3), (25, -2), (25, 0), (40, 0),
                  (40, 8 - 10 * Tan(15)), (30, 8), (0, 8)])
    p = p.makeFillet(1.0, EdgesWhere(p, lambda e: IsCircle(e, 40) and e.BoundBox.ZMin > 1))
    for k in range(4):
        a = math.radians(90 * k + 45)
        p = p.cut(Countersink(18 * math.cos(a), 18 * math.sin(a), 8, 2.2, 4.4, 45, 12))
    for k in range(6):
        a = math.radians(60 * k)
        p = p.cut(Cyl(2.2, 12, (35 * math.cos(a), 35 * math.sin(a), -1)))
    return p.cut(Cyl(6, 14, (0, 0, -4))).removeSplitter()


def SaddleBlock():
    # A pipe saddle: a block with a r14 cradle cut along its top (meeting
    # the top at 60 deg), the cradle edges chamfered 1, two holes drilled
    # down through the cradle (saddle curves), the bottom edges chamfered
    # 1.5 at 30/60 deg, two tapped-size holes in the ends.
    s = Box(60, 36, 30)
    s = s.cut(Cyl(14, 62, (-1, 18, 30 + 14 * math.cos(math.radians(60))), (1, 0, 0)))
    s = s.makeChamfer(1.0, EdgesWhere(s, lambda e: IsLine(e, (1, 0, 0)) and AtZ(e, 30) and
                                      e.BoundBox.YMin > 1 and e.BoundBox.YMax < 35))
    s = s.makeChamfer(1.5, 1.5 * Tan(60), EdgesWhere(s, lambda e: IsLine(e) and AtZ(e, 0)))
    for x in (15, 45):
        s = s.cut(Cyl(3, 40, (x, 18, -1)))
    for x in (-1, 49):
        s = s.cut(Cyl(2.1, 12, (x, 18, 12), (1, 0, 0)))
    return s.removeSplitter()


PARTS = [
    ("hinge_leaf", HingeLeaf),
    ("boss_plate", BossPlate),
    ("bearing_cap", BearingCap),
    ("shaft_collar", ShaftCollar),
    ("flanged_bushing", FlangedBushing),
    ("chamfered_lug", ChamferedLug),
    ("mould_insert", MouldInsert),
    ("taper_arbor", TaperArbor),
    ("cover_plate", CoverPlate),
    ("saddle_block", SaddleBlock),
]
