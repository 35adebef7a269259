# The parts of the twelfth CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout12.py
# meshes them. None is like a part of ../kernel_exports, ../cad_holdout,
# ../cad_holdout3 .. ../cad_holdout11, ../chamfered_blocks or
# ../turned_chamfers. They are part classes a CAD pipeline receives and the
# earlier sets lack: a flanged concentric reducer, a flanged elbow, a louvred
# sheet panel, a gusseted motor bracket with slotted holes, a cartridge-valve
# block, a hex flange nut, a taper-lock bush, a button-head socket screw, a
# bevel gear blank, a drafted ribbed cover and a hose barb; and the places
# where detectors fail: shallow (18-31 deg) cones, chamfers and louvres,
# chamfers meeting fillets, holes meeting curved faces, chamfered polygons.
import math

import FreeCAD as App
import Part
from brep_truth import Box, Cyl, EdgesWhere, IsCircle, IsLine

V = App.Vector


def Near(a, b):
    return abs(a - b) < 1e-6


def OnCircle(e, r):
    """IsCircle, for shapes with edges whose curve FreeCAD cannot type (a
    sphere's pole)."""
    try:
        return IsCircle(e, r)
    except Exception:  # FreeCAD's Base.FreeCADError
        return False


def AtZ(e, z):
    return Near(e.BoundBox.ZMin, z) and Near(e.BoundBox.ZMax, z)


def Tan(deg):
    return math.tan(math.radians(deg))


def Cos(deg):
    return math.cos(math.radians(deg))


def Sin(deg):
    return math.sin(math.radians(deg))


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


def HexPrism(across_flats, z0, h):
    r = across_flats / 2 / Cos(30)
    hexagon = Part.makePolygon([V(r * Cos(60 * k), r * Sin(60 * k), z0) for k in range(7)])
    return Part.Face(hexagon).extrude(V(0, 0, h))


def SlotZ(x, y0, y1, r, z0, h):
    """A straight slot along y from y0 to y1 (centres), radius r, through
    z0 .. z0 + h."""
    return Box(2 * r, y1 - y0, h, (x - r, y0, z0)).fuse(
        [Cyl(r, h, (x, y0, z0)), Cyl(r, h, (x, y1, z0))]).removeSplitter()


def RoundedRect(x0, y0, x1, y1, r, z):
    """A closed wire in the plane z: the rectangle x0..x1, y0..y1 with its
    corners rounded r, counter-clockwise."""
    c = [(x1 - r, y0 + r), (x1 - r, y1 - r), (x0 + r, y1 - r), (x0 + r, y0 + r)]
    edges = [Part.makeLine(V(x0 + r, y0, z), V(x1 - r, y0, z))]
    ends = [((x1, y0 + r), (x1, y1 - r)), ((x1 - r, y1), (x0 + r, y1)),
            ((x0, y1 - r), (x0, y0 + r))]
    for k in range(4):
        edges.append(Part.makeCircle(r, V(c[k][0], c[k][1], z), V(0, 0, 1),
                                     -90 + 90 * k, 90 * k))
        if k < 3:
            a, b = ends[k]
            edges.append(Part.makeLine(V(a[0], a[1], z), V(b[0], b[1], z)))
    return Part.Wire(edges)


def DrillZ(x, y, z_top, r, depth):
    """A blind drilled hole down from z_top, depth deep to the shoulder,
    ending in a 118-deg drill point (its cone meets the hole at 59 deg)."""
    tip = r / Tan(59)
    return RevolveZ([(0, z_top + 1), (r, z_top + 1), (r, z_top - depth),
                     (0, z_top - depth - tip)]).translate(V(x, y, 0))


def FlangedReducer():
    # A flanged concentric reducer (drawn at r30, made at 0.5 scale): a flange
    # r30 with a raised face r20 and a 1 x 45 rim chamfer, four holes r3; a
    # neck r14 (not rounded into the flange: BRepMesh folds a small torus
    # round by 19-22 deg at the middle styles); a 20-deg cone (a convex and a concave 20-deg circle
    # outside, the same inside) down to r9; a flange r22 with a raised face
    # r15 and four holes r2.5; bore r11 to r6 with 0.5 x 45 mouth chamfers.
    z1 = 12 + 5 / Tan(20)
    z2 = z1 + 5
    zi = 10 + 5 / Tan(20)
    r = RevolveZ([(11.5, 0), (20, 0), (20, 1.5), (29, 1.5), (30, 2.5), (30, 7.5), (14, 7.5),
                  (14, 12), (9, z1), (9, z2), (22, z2), (22, z2 + 5), (15, z2 + 5),
                  (15, z2 + 6.5), (6.5, z2 + 6.5), (6, z2 + 6), (6, zi), (11, 10), (11, 0.5)])
    for k in range(4):
        a = 45 + 90 * k
        r = r.cut(Cyl(3, 10, (25 * Cos(a), 25 * Sin(a), -1)))
        r = r.cut(Cyl(2.5, 10, (18.5 * Cos(a), 18.5 * Sin(a), z2 - 1)))
    # At 0.5 scale (a flange r15): full size, the chordal mesh took 20 400
    # facets.
    return r.removeSplitter().scale(0.5)


def FlangedElbow():
    # A 90-deg flanged elbow: a pipe r8 (bore r6) bent on r24 (a torus), a
    # flange r16 x 5 at each end with a raised face r10.5, a 1 x 45 rim
    # chamfer and four holes r1.8; the torus rounded r1.5 into each flange's
    # back; the bore's mouths chamfered 0.5 x 45.
    pipe = Part.Face(Part.Wire(Part.makeCircle(8, V(24, 0, 0), V(0, 1, 0)))).revolve(
        V(0, 0, 0), V(0, 0, 1), 90)
    flange = RevolveZ([(0, 0), (15, 0), (16, 1), (16, 5), (10.5, 5), (10.5, 6.5), (0, 6.5)])
    fa = flange.copy().rotate(V(0, 0, 0), V(1, 0, 0), 90).translate(V(24, 0, 0))
    fb = flange.copy().rotate(V(0, 0, 0), V(0, 1, 0), -90).translate(V(0, 24, 0))
    e = pipe.fuse([fa, fb]).removeSplitter()
    e = e.makeFillet(1.5, EdgesWhere(e, lambda c: IsCircle(c, 8)))
    bore = Part.Face(Part.Wire(Part.makeCircle(6, V(24, 0, 0), V(0, 1, 0)))).revolve(
        V(0, 0, 0), V(0, 0, 1), 90)
    mouth = RevolveZ([(0, 0), (6, 0), (6, 6), (6.5, 6.5), (6.5, 8), (0, 8)])
    e = e.cut(bore.fuse([mouth.copy().rotate(V(0, 0, 0), V(1, 0, 0), 90).translate(V(24, 0, 0)),
                         mouth.copy().rotate(V(0, 0, 0), V(0, 1, 0), -90).translate(
                             V(0, 24, 0))]).removeSplitter())
    for k in range(4):
        a = 45 + 90 * k
        e = e.cut(Cyl(1.8, 8.5, (24 + 13 * Cos(a), -8, 13 * Sin(a)), (0, 1, 0)))
        e = e.cut(Cyl(1.8, 8.5, (-8, 24 + 13 * Cos(a), 13 * Sin(a)), (1, 0, 0)))
    return e.removeSplitter()


def LouvredPanel():
    # A sheet-metal panel 60 x 40 x 1.2 with corners rounded r4 and four
    # holes r1.6: three louvres lanced through it, each a hood 24 wide
    # rising at 25 deg over a 5-wide opening (25-deg lines where the hood
    # leaves the sheet above and below, a 65/115-deg lip), and an obround
    # slot 3 wide beside them.
    t = 1.2
    p = Part.Face(RoundedRect(0, 0, 60, 40, 4, 0)).extrude(V(0, 0, t))
    h = 5 * Tan(25)
    for y0 in (9, 17, 25):
        p = p.cut(Box(24, 5, 3, (18, y0, -1)))
        p = p.fuse(PrismX([(y0, 0), (y0 + 5, h), (y0 + 5, h + t), (y0, t)], 18, 24))
    p = p.removeSplitter()
    for x in (5, 55):
        for y in (5, 35):
            p = p.cut(Cyl(1.6, 3, (x, y, -1)))
    return p.cut(SlotZ(8, 12, 28, 1.5, -1, 3)).removeSplitter()


def GussetBracket():
    # A motor bracket: a base 60 x 40 x 5 whose front top edge is chamfered
    # at 20 deg, an upright 5 thick and 45 tall, the inner corner rounded r4,
    # two gussets 4 thick crossing that round (their faces meet the fillet)
    # with their sloping edges chamfered 0.8 x 45, two obround slots in the
    # base, a pilot bore r11 in the upright with a 20-deg countersink (the
    # cone meets the face at 20 deg), four holes r2 round it.
    c = 3 * Tan(20)
    b = PrismX([(0, 0), (40, 0), (40, 5 - c), (37, 5), (5, 5), (5, 45), (0, 45)], 0, 60)
    b = b.makeFillet(4.0, EdgesWhere(b, lambda e: IsLine(e, (1, 0, 0)) and
                                     Near(e.BoundBox.YMin, 5) and AtZ(e, 5)))
    for x in (8, 48):
        b = b.fuse(PrismX([(4, 4), (30, 4), (4, 35)], x, 4))
    b = b.removeSplitter()
    b = b.makeChamfer(0.8, EdgesWhere(b, lambda e: IsLine(e) and not IsLine(e, (1, 0, 0)) and
                                      e.BoundBox.ZMax > 20 and e.BoundBox.YMax > 20))
    for x in (20, 40):
        b = b.cut(SlotZ(x, 18, 30, 3, -1, 8))
    rs = 11 + 1.5 / Tan(20)
    sink = RevolveZ([(0, -1), (rs, -1), (rs, 0), (11, 1.5), (11, 6), (0, 6)])
    b = b.cut(sink.rotate(V(0, 0, 0), V(1, 0, 0), -90).translate(V(30, 0, 28)))
    for dx in (-15, 15):
        for dz in (-12, 12):
            b = b.cut(Cyl(2, 10, (30 + dx, -1, 28 + dz), (0, 1, 0)))
    return b.removeSplitter()


def CartridgeBlock():
    # A cartridge-valve block 50 x 40 x 40: a stepped cavity from the top
    # (r10, a 20-deg cone down to r8, a 118-deg drill point below, a 1 x 45
    # mouth chamfer), four counterbored holes, a side port r3 with a spot
    # face r7 drilled into the r8 bore, a bottom port r2.5 breaking into the
    # drill-point cone, a blind side port r2.5 ending in its own drill point,
    # the top's outer edges chamfered 1.
    b = Box(50, 40, 40)
    b = b.makeChamfer(1.0, EdgesWhere(b, lambda e: AtZ(e, 40)))
    zc = 32 - 2 / Tan(20)
    cav = RevolveZ([(0, 41), (11, 41), (11, 40), (10, 39), (10, 32), (8, zc), (8, 18),
                    (0, 18 - 8 / Tan(59))]).translate(V(25, 20, 0))
    b = b.cut(cav)
    for x in (6, 44):
        for y in (6, 34):
            b = b.cut(Cyl(3.3, 42, (x, y, -1))).cut(Cyl(5.5, 4, (x, y, 37)))
    b = b.cut(Cyl(3, 26, (-1, 20, 25), (1, 0, 0))).cut(Cyl(7, 2, (-1, 20, 25), (1, 0, 0)))
    b = b.cut(Cyl(2.5, 16, (25, 20, -1)))
    side = DrillZ(0, 0, 0, 2.5, 20).rotate(V(0, 0, 0), V(0, 1, 0), 90)
    b = b.cut(side.translate(V(50, 12, 8)))
    return b.removeSplitter()


def HexFlangeNut():
    # A hex flange nut: a hex 13 across flats, 8 tall, its top chamfered by
    # a 30-deg cone (arcs on the six flats), on a flange r10 whose top is a
    # 20-deg cone running up into the flats; a bore r3.4 with 90-deg
    # countersinks at both ends.
    env = RevolveZ([(0, 0), (8, 0), (8, 11 - 1.82 * Tan(30)), (6.18, 11), (0, 11)])
    n = HexPrism(13, 0, 11).common(env)
    n = n.fuse(RevolveZ([(0, 0), (10, 0), (10, 1), (6, 1 + 4 * Tan(20)), (0, 1 + 4 * Tan(20))]))
    n = n.removeSplitter()
    n = n.cut(RevolveZ([(0, -1), (5.4, -1), (5.4, 0), (3.4, 2), (3.4, 9), (5.4, 11),
                        (5.4, 12), (0, 12)]))
    return n.removeSplitter()


def TaperLockBush():
    # A taper-lock bush: a 4-deg taper (8 included) from r20 to r18.25 over
    # 25, its big end's rim chamfered 1 x 45, a bore r9 with 0.5 x 45 mouth
    # chamfers and a keyway 4 x 2, a split 1 wide through the wall, two
    # blind holes r2.5 from the big end, and a half-hole r2.5 running along
    # the taper (a hole meeting a cone).
    top = 20 - 25 * Tan(4)
    s = RevolveZ([(9.5, 0), (19, 0), (20, 1), (top, 25), (9.5, 25), (9, 24.5), (9, 0.5)])
    s = s.cut(Box(4, 4, 27, (-2, 7, -1)))
    s = s.cut(Box(1, 14, 27, (-0.5, -22, -1)))
    for a in (30, 150):
        s = s.cut(Cyl(2.5, 15, (14.5 * Cos(a), 14.5 * Sin(a), -1)))
    s = s.cut(Cyl(2.5, 27, (19 * Cos(270 + 60), 19 * Sin(270 + 60), -1)))
    return s.removeSplitter()


def ButtonHeadScrew():
    # A button-head socket screw M8: a dome (a sphere r8.23) meeting the
    # head's rim cylinder r7 at 31.7 deg, a hex socket 5 across flats, 2.8
    # deep, whose mouth a 90-deg countersink chamfers (cutting the hex's
    # corners and the dome), a 118-deg drill point below it, the shank r4
    # rounded r0.4 under the head, a 1 x 45 chamfer at its end.
    zc = -3.83
    rs = math.hypot(7, 0.5 - zc)
    head = Part.makeSphere(rs, V(0, 0, zc)).common(Cyl(7, 4.5, (0, 0, 0)))
    head = head.common(Cyl(10, 10, (0, 0, 0)))
    top = zc + rs
    s = head.fuse(RevolveZ([(0, -16), (3, -16), (4, -15), (4, 0.1), (0, 0.1)]))
    s = s.removeSplitter()
    s = s.makeFillet(0.4, EdgesWhere(s, lambda e: OnCircle(e, 4) and AtZ(e, 0)))
    sock = HexPrism(5, top - 2.8, 4).fuse(RevolveZ([(0, top - 2.8 - 2.4 / Tan(59)),
                                                    (2.4, top - 2.8), (2.4, top - 2.7),
                                                    (0, top - 2.7)]))
    s = s.cut(sock)
    s = s.cut(RevolveZ([(0, top - 1.2), (2.2, top - 1.2), (3.6, top + 0.2), (0, top + 0.2)]))
    return s.removeSplitter()


def BevelGearBlank():
    # A bevel gear blank: a back hub r14, a back face, a 45-deg back cone, a
    # 1-mm crown land r30, a face cone at 40 deg to the radial, a front face
    # and a front hub r12 whose rim has a 20-deg chamfer; a bore r8 with 0.5
    # x 45 mouth chamfers and a keyway 4 x 2; six lightening holes r2.2 that
    # break out through the face cone (holes meeting a cone).
    zf = 13 + 12 * Tan(40)
    g = RevolveZ([(8.5, 0), (14, 0), (14, 6), (24, 6), (30, 12), (30, 13), (18, zf), (12, zf),
                  (12, 27 - Tan(20)), (11, 27), (8.5, 27), (8, 26.5), (8, 0.5)])
    g = g.cut(Box(4, 4, 29, (-2, 6, -1)))
    for k in range(6):
        a = 60 * k + 30
        g = g.cut(Cyl(2.2, 30, (16.5 * Cos(a), 16.5 * Sin(a), 5)))
    return g.removeSplitter()


def DraftedRibCover():
    # A cast cover 70 x 50 with corners rounded r6: a base 4 thick whose top
    # edge is chamfered at 20 deg all round (planes along the sides, cones
    # round the corners), three parallel ribs 12 tall drafted at 3 deg, their
    # long roots rounded r1 (fillets meeting drafted faces, ending on the
    # ribs' sharp ends), four holes r2.
    w = 1 / Tan(20)
    c = Part.Face(RoundedRect(0, 0, 70, 50, 6, 0)).extrude(V(0, 0, 3))
    c = c.fuse(Part.makeLoft([RoundedRect(0, 0, 70, 50, 6, 3),
                              RoundedRect(w, w, 70 - w, 50 - w, 6 - w, 4)], True, True))
    d = 12 * Tan(3)
    c = c.fuse([PrismX([(y - 2, 3.9), (y + 2, 3.9), (y + 2 - d, 16), (y - 2 + d, 16)], 12, 46)
                for y in (15, 25, 35)])
    c = c.removeSplitter()
    c = c.makeFillet(1.0, EdgesWhere(c, lambda e: AtZ(e, 4) and IsLine(e, (1, 0, 0)) and
                                     e.BoundBox.XMin > 11 and e.BoundBox.YMin > 10))
    for x in (9, 61):
        for y in (9, 41):
            c = c.cut(Cyl(2, 6, (x, y, -1)))
    return c.removeSplitter()


def HoseBarb():
    # A hose barb: a thread end r4 with a 0.5 x 45 end chamfer, a hex 14
    # across flats chamfered by 30-deg cones at both ends (arcs on the
    # flats), a stem r3.6 with three barbs (cones rising at 18.4 deg to r4.6,
    # then a step back), a nose cone at 21.8 deg, a bore r2 with 0.4 x 45
    # mouth chamfers.
    prof = [(2.4, 0), (3.5, 0), (4, 0.5), (4, 8.5), (3.6, 8.5), (3.6, 17)]
    for z in (17, 21, 25):
        prof += [(4.6, z + 3), (3.6, z + 3), (3.6, z + 4)]
    prof = prof[:-1] + [(3.6, 29), (2.8, 31), (2.4, 31), (2, 30.6), (2, 0.4)]
    b = RevolveZ(prof)
    env = RevolveZ([(0, 8), (6.65, 8), (8.2, 8 + 1.55 * Tan(30)), (8.2, 15 - 1.55 * Tan(30)),
                    (6.65, 15), (0, 15)])
    b = b.fuse(HexPrism(14, 8, 7).common(env)).removeSplitter()
    return b.cut(Cyl(2, 40, (0, 0, -1))).removeSplitter()


PARTS = [
    ("flanged_reducer", FlangedReducer),
    ("flanged_elbow", FlangedElbow),
    ("louvred_panel", LouvredPanel),
    ("gusset_bracket", GussetBracket),
    ("cartridge_block", CartridgeBlock),
    ("hex_flange_nut", HexFlangeNut),
    ("taper_lock_bush", TaperLockBush),
    ("button_head_screw", ButtonHeadScrew),
    ("bevel_gear_blank", BevelGearBlank),
    ("drafted_rib_cover", DraftedRibCover),
    ("hose_barb", HoseBarb),
]
