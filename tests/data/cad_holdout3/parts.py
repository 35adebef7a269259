# The parts of the third CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout3.py meshes
# them. None is like a part of ../kernel_exports or ../cad_holdout.
import math

import FreeCAD as App
import Part
from brep_truth import Box, Cyl, EdgesWhere, IsCircle, IsLine

V = App.Vector


def Near(a, b):
    return abs(a - b) < 1e-6


def AtZ(e, z):
    return Near(e.BoundBox.ZMin, z) and Near(e.BoundBox.ZMax, z)


def Frustum(x0, y0, x1, y1, z0, z1, inset):
    """A drafted block of plane faces from z0 to z1: the rectangle at z1 is
    inset by `inset` on each side (negative: outset). OCC's wedge has its
    height along y, hence the turn."""
    w = Part.makeWedge(x0, z0, -y1, -y1 + inset, x0 + inset, x1, z1, -y0, -y0 - inset,
                       x1 - inset)
    w.rotate(V(0, 0, 0), V(1, 0, 0), 90)
    return w


def Revolve(wire, angle=360, axis=(1, 0, 0), at=(0, 0, 0)):
    return Part.Face(wire).revolve(V(*at), V(*axis), angle)


def Stadium(x0, x1, y, r, z0, h):
    """A slot-shaped solid from x0 to x1 (end centres), width 2 r."""
    s = Box(x1 - x0, 2 * r, h, (x0, y - r, z0))
    return s.fuse(Cyl(r, h, (x0, y, z0))).fuse(Cyl(r, h, (x1, y, z0))).removeSplitter()


def MoldedTray():
    # An injection-moulded tray: outer walls drafted 5 degrees, the cavity's
    # walls 3 degrees, the cavity's drafted corners filleted r4 and its
    # floor edges r2 (tangent: no features), a drafted boss on the floor.
    t = Frustum(0, 0, 80, 50, 0, 25, 25 * math.tan(math.radians(5)))
    d = 22 * math.tan(math.radians(3))
    cav = Frustum(5 + d, 5 + d, 75 - d, 45 - d, 3, 25.01, -22.01 * math.tan(math.radians(3)))
    cav = cav.makeFillet(4.0, EdgesWhere(cav, lambda e: not AtZ(e, 3) and
                                         not AtZ(e, 25.01)))
    cav = cav.makeFillet(2.0, EdgesWhere(cav, lambda e: AtZ(e, 3)))
    t = t.cut(cav)
    boss = Part.makeCone(4.0, 4.0 - 10 * math.tan(math.radians(5)), 10, V(40, 25, 3))
    return t.fuse(boss).removeSplitter().cut(Cyl(1.5, 10, (40, 25, 5)))


def PipeTee():
    # A tee: a main pipe (R 10, bore 8) and a branch (R 7, bore 5) meet in
    # saddle curves whose angle runs from 90 down to about 45 degrees.
    main = Cyl(10, 60, (-30, 0, 0), (1, 0, 0))
    branch = Cyl(7, 25, (0, 0, 0), (0, 0, 1))
    t = main.fuse(branch).removeSplitter()
    return t.cut(Cyl(8, 60, (-30, 0, 0), (1, 0, 0))).cut(Cyl(5, 25, (0, 0, 0), (0, 0, 1)))


def PipeElbow():
    # A 90-degree elbow (a quarter torus, bend radius 25, pipe R 8 / bore 6)
    # with straight pipes joined tangentially at both ends (no features) and
    # a flange ring at one end.
    ring = Part.Face([Part.Wire(Part.makeCircle(8, V(25, 0, 0), V(0, 1, 0))),
                      Part.Wire(Part.makeCircle(6, V(25, 0, 0), V(0, 1, 0)))])
    bend = ring.revolve(V(0, 0, 0), V(0, 0, 1), 90)
    pipe_a = Cyl(8, 20, (25, 0, 0), (0, -1, 0)).cut(Cyl(6, 20, (25, 0, 0), (0, -1, 0)))
    pipe_b = Cyl(8, 15, (0, 25, 0), (-1, 0, 0)).cut(Cyl(6, 15, (0, 25, 0), (-1, 0, 0)))
    flange = Cyl(14, 3, (25, -20, 0), (0, -1, 0)).cut(Cyl(6, 3, (25, -20, 0), (0, -1, 0)))
    return bend.fuse([pipe_a, pipe_b, flange]).removeSplitter()


def Countersink(x, y, top, r_hole, r_top, included_deg, depth):
    h = (r_top - r_hole) / math.tan(math.radians(included_deg / 2))
    cone = Part.makeCone(r_hole, r_top, h, V(x, y, top - h))
    return Cyl(r_hole, depth, (x, y, top - depth)).fuse(cone)


def HolePattern():
    # A plate with two countersunk holes (90 and 82 degrees) and two
    # counterbored ones, the plate's outer corners rounded r5.
    p = Box(80, 50, 8)
    p = p.makeFillet(5.0, EdgesWhere(p, lambda e: IsLine(e, (0, 0, 1))))
    for x, ang in ((25, 90), (60, 82)):
        p = p.cut(Countersink(x, 14, 8, 2.75, 5.5, ang, 8))
    for x in (25, 60):
        p = p.cut(Cyl(2.75, 8, (x, 36, 0))).cut(Cyl(4.75, 4.5, (x, 36, 3.5)))
    return p


def SlotPlate():
    # An obround plate (full-round ends r 20) with a long through slot with
    # full-round ends and a blind slot with a flat floor.
    p = Stadium(20, 100, 20, 20, 0, 6)
    p = p.cut(Stadium(20, 95, 20, 4, 0, 6))
    return p.cut(Stadium(35, 80, 33, 3, 3, 3)).removeSplitter()


def ThinChamferCover():
    # A large cover plate whose every edge carries a 0.5 mm chamfer (two
    # 45-degree creases 0.5 mm apart), with a bore chamfered 0.5 both ends
    # and two corner holes chamfered 0.3 on top.
    p = Box(120, 80, 8)
    p = p.makeChamfer(0.5, p.Edges)
    p = p.cut(Cyl(12, 8, (60, 40, 0)))
    p = p.makeChamfer(0.5, EdgesWhere(p, lambda e: IsCircle(e, 12)))
    for x, y in ((10, 10), (110, 70)):
        p = p.cut(Cyl(3, 8, (x, y, 0)))
    return p.makeChamfer(0.3, EdgesWhere(p, lambda e: IsCircle(e, 3) and AtZ(e, 8)))


def TaperedSpindle():
    # A revolved spindle: a pilot, a shoulder, a rectangular and a round
    # (semicircular) groove, a 12-degree taper starting at a 12-degree
    # crease and ending in a cylinder (another 12-degree crease), a 45-degree
    # end chamfer.
    tan12 = math.tan(math.radians(12))
    rt = 9 - 20 * tan12
    segs = []

    def L(a, b):
        segs.append(Part.makeLine(V(a[0], a[1], 0), V(b[0], b[1], 0)))
    pts = [(0, 0), (0, 5), (1, 6), (12, 6), (12, 9), (20, 9), (20, 8), (22, 8), (22, 9),
           (28.5, 9)]
    for a, b in zip(pts, pts[1:]):
        L(a, b)
    segs.append(Part.Arc(V(28.5, 9, 0), V(30, 7.5, 0), V(31.5, 9, 0)).toShape())
    pts = [(31.5, 9), (36, 9), (56, rt), (66, rt), (66, 0), (0, 0)]
    for a, b in zip(pts, pts[1:]):
        L(a, b)
    return Revolve(Part.Wire(segs))


def RibGrid():
    # A plate with a grid of thin ribs (1 mm thick, 12 mm tall) crossing
    # each other, the ribs inset from the plate's edges, a hole in each of
    # the four middle cells.
    p = Box(80, 60, 3)
    for y in (15, 29.5, 44):
        p = p.fuse(Box(70, 1, 12, (5, y, 3)))
    for x in (20, 39.5, 59):
        p = p.fuse(Box(1, 50, 12, (x, 5, 3)))
    p = p.removeSplitter()
    for x, y in ((30, 22.5), (49.5, 22.5), (30, 37), (49.5, 37)):
        p = p.cut(Cyl(2.5, 3, (x, y, 0)))
    return p


def BlendedBoss():
    # A plate with a round boss (root fillet r2, top chamfer 1, a bore) and a
    # pad whose top long edges carry a variable fillet from r1 to r4.
    p = Box(70, 50, 5)
    boss = Cyl(8, 12, (22, 25, 5))
    p = p.fuse(boss).removeSplitter()
    p = p.makeFillet(2.0, EdgesWhere(p, lambda e: IsCircle(e, 8) and AtZ(e, 5)))
    p = p.makeChamfer(1.0, EdgesWhere(p, lambda e: IsCircle(e, 8) and AtZ(e, 17)))
    p = p.cut(Cyl(3, 17, (22, 25, 0)))
    pad = Box(20, 12, 8, (40, 19, 5))
    pad = pad.makeFillet(1.0, 4.0, EdgesWhere(pad, lambda e: IsLine(e, (1, 0, 0)) and
                                              AtZ(e, 13)))
    return p.fuse(pad).removeSplitter()


def HexBolt():
    # A hex bolt: head 16 across flats with a 30-degree chamfer cone on top,
    # a washer face under the head, a r0.6 fillet under it into the shank,
    # a shank with a 45-degree end chamfer.
    r_corner = 8 / math.cos(math.radians(30))
    hexagon = Part.makePolygon([V(r_corner * math.cos(math.radians(60 * k)),
                                  r_corner * math.sin(math.radians(60 * k)), 0)
                                for k in range(7)])
    head = Part.Face(hexagon).extrude(V(0, 0, 6))
    # The cone meets the top face (r 7.2, inside the flats) at 30 degrees.
    cone = Part.makeCone(7.2 + 6 / math.tan(math.radians(30)), 7.2, 6)
    head = head.common(cone)
    washer = Cyl(7.6, 0.5, (0, 0, -0.5))
    shank = Cyl(5, 30, (0, 0, -30.5))
    b = head.fuse([washer, shank]).removeSplitter()
    b = b.makeFillet(0.6, EdgesWhere(b, lambda e: IsCircle(e, 5) and AtZ(e, -0.5)))
    return b.makeChamfer(1.0, EdgesWhere(b, lambda e: IsCircle(e, 5) and AtZ(e, -30.5)))


def Knob():
    # A 16-sided knob (22.5-degree creases between the flats) whose top is
    # cut by a 15-degree cone (a shallow crease round the flat top, curved
    # edges on the flats), on a round skirt, with a bore.
    n, r = 16, 15.0
    poly = Part.makePolygon([V(r * math.cos(2 * math.pi * k / n),
                               r * math.sin(2 * math.pi * k / n), 4) for k in range(n + 1)])
    body = Part.Face(poly).extrude(V(0, 0, 18))
    slope = math.tan(math.radians(15))
    r_top, h = 9.0, 25.0
    cone = Part.makeCone(r_top + h / slope, r_top, h, V(0, 0, 22 - h))
    body = body.common(cone.fuse(Cyl(r_top, 1, (0, 0, 22))).removeSplitter())
    body = body.fuse(Cyl(17, 4)).removeSplitter()
    return body.cut(Cyl(3, 12))


def SheetBracket():
    # A 2 mm sheet-metal L bracket: the bend is a quarter tube (inner r1,
    # outer r3, tangent to both flanges: no feature), holes near the bend,
    # the flange's outer corners cut at 45 degrees.
    t, ri = 2.0, 1.0
    ro = ri + t
    w = 30.0
    flange = Box(40 - ro, w, t, (ro, 0, 0))
    web = Box(t, w, 35 - ro, (0, 0, ro))
    tube = Cyl(ro, w, (ro, 0, ro), (0, 1, 0)).cut(Cyl(ri, w, (ro, 0, ro), (0, 1, 0)))
    bend = tube.common(Box(ro, w, ro))
    b = flange.fuse([web, bend]).removeSplitter()
    for y in (8, 22):
        b = b.cut(Cyl(2.5, t, (8, y, 0))).cut(Cyl(2.0, t, (0, y, 9), (1, 0, 0)))
    for y in (0, w):
        tri = Part.Face(Part.makePolygon([V(40, y, 0), V(34, y, 0),
                                          V(40, y + (6 if y == 0 else -6), 0),
                                          V(40, y, 0)])).extrude(V(0, 0, t))
        b = b.cut(tri)
    return b.cut(Stadium(15, 25, 15, 2, 0, t)).removeSplitter()


PARTS = [
    ("molded_tray", MoldedTray),
    ("pipe_tee", PipeTee),
    ("pipe_elbow", PipeElbow),
    ("hole_pattern", HolePattern),
    ("slot_plate", SlotPlate),
    ("thin_chamfer_cover", ThinChamferCover),
    ("tapered_spindle", TaperedSpindle),
    ("rib_grid", RibGrid),
    ("blended_boss", BlendedBoss),
    ("hex_bolt", HexBolt),
    ("knob", Knob),
    ("sheet_bracket", SheetBracket),
]
