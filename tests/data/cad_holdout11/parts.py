# The parts of the eleventh CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout11.py
# meshes them. None is like a part of ../kernel_exports, ../cad_holdout or
# ../cad_holdout3 .. ../cad_holdout10. They vary the earlier sets' themes:
# patterns of features (fins, ribs, slots, holes), a filleted pocket, bosses
# on a curved face, draft angles, thin walls, turned parts with shallow
# cones, a hex turned to a diameter, a Woodruff keyseat, a square drive, a
# 30-deg chamfer running round rounded corners into countersinks, weld
# bevels; four parts have only steep features (37.5 deg and more), so that
# a coarse mesh of them is still fair (README).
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


def Piston():
    # A piston r20: a crown rising at 20 deg between r14 and r6 (a concave
    # and a convex 20-deg circle), two valve reliefs milled flat into the
    # crown (their floors meet the cone at 20 deg and cut the r6 circle
    # open), a 0.6 x 45 top chamfer, two ring grooves, a hollow skirt, a
    # gudgeon-pin bore r5 through both skirt walls.
    top = 52 + 8 * Tan(20)
    prof = [(0, 44), (16, 44), (16, 0), (19.5, 0), (20, 0.5)]
    for z in (43, 47):
        prof += [(20, z), (18.5, z), (18.5, z + 1.5), (20, z + 1.5)]
    prof += [(20, 51.4), (19.4, 52), (14, 52), (6, top), (0, top)]
    p = RevolveZ(prof)
    p = p.cut(Cyl(5, 50, (-25, 0, 28), (1, 0, 0)))
    for x in (-9, 9):
        p = p.cut(Cyl(4.5, 5, (x, 0, 54)))
    return p.removeSplitter()


def JicAdapter():
    # A 37-deg flare (JIC) adapter: a nose whose 37-deg flare cone meets its
    # tip at 53 deg, a thread diameter r7 stepping down to r6, a hex 19
    # across flats turned to r10.76 (twelve 28-deg lines where the turned
    # strips meet the flats), a straight thread end r6 with a 30-deg entry
    # chamfer, a bore r3 with a 45-deg mouth chamfer.
    a = RevolveZ([(3, 0), (4.5, 0), (7, 2.5 / Tan(37)), (7, 14), (6, 14),
                  (6, 38 - Tan(30)), (5, 38), (3.5, 38), (3, 37.5)])
    r = 9.5 / Cos(30)
    hexagon = Part.makePolygon([V(r * Cos(60 * k), r * Sin(60 * k), 16) for k in range(7)])
    h = Part.Face(hexagon).extrude(V(0, 0, 10)).common(Cyl(9.5 / Cos(28), 10, (0, 0, 16)))
    return a.fuse(h.cut(Cyl(3, 12, (0, 0, 15)))).removeSplitter()


def WoodruffShaft():
    # A shaft r10 x 60: a Woodruff keyseat 4 wide cut by an r11 cutter 5
    # deep, a square drive at one end (four flats 7.5 from the axis, 41.4
    # deg to the cylinder, cutting the 1 x 45 end chamfer), a 30-deg lead
    # chamfer at the other end, a cross hole r2.
    s = RevolveZ([(0, 0), (9, 0), (10, 1), (10, 60 - 1.5 * Tan(30)), (8.5, 60), (0, 60)])
    s = s.cut(Cyl(11, 4, (16, -2, 30), (0, 1, 0)))
    for k in range(4):
        s = s.cut(Box(10, 30, 13, (7.5, -15, -1)).rotate(V(0, 0, 0), V(0, 0, 1), 90 * k))
    s = s.cut(Cyl(2, 30, (-15, 0, 48), (1, 0, 0)))
    return s.removeSplitter()


def HeatSink():
    # An extruded heat sink: a base 40 x 30 x 4, seven fins 1.2 thick and 16
    # tall (thin walls in a row), their tips chamfered 0.4 x 45 on both
    # sides, their roots rounded r0.8, the base's bottom edges chamfered 0.5,
    # two mounting holes r1.6 between the outer fins.
    pitch = (40 - 1.2) / 6
    prof = [(0, 0), (40, 0)]
    for k in range(6, -1, -1):
        x0 = k * pitch
        if k < 6:
            prof.append((x0 + 1.2, 4))
        prof += [(x0 + 1.2, 20), (x0, 20)]
        if k > 0:
            prof.append((x0, 4))
    s = PrismY(prof, 0, 30)
    s = s.makeChamfer(0.4, EdgesWhere(s, lambda e: IsLine(e, (0, 1, 0)) and AtZ(e, 20)))
    s = s.makeFillet(0.8, EdgesWhere(s, lambda e: IsLine(e, (0, 1, 0)) and AtZ(e, 4)))
    s = s.makeChamfer(0.5, EdgesWhere(s, lambda e: IsLine(e) and AtZ(e, 0)))
    for x in (pitch / 2 + 0.6, 40 - pitch / 2 - 0.6):
        s = s.cut(Cyl(1.6, 10, (x, 15, -1)))
    return s.removeSplitter()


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


def HatChannel():
    # A sheet-metal hat channel 50 long, 1.2 thick: flanges, walls leaning
    # at 75 deg and a top, the four bends rounded (inside r1.5, outside
    # r2.7: tangent, no feature), three obround slots 3 wide across the top
    # and four holes r2 in the flanges (patterns of punched features).
    t, r = 1.2, 1.5
    bottom = [(-25, 0), (-12, 0), (-8, 15), (8, 15), (12, 0), (25, 0)]
    top = Offset(bottom, t)
    s = PrismX(bottom + top[::-1], 0, 50)
    turns = []
    for k in range(1, 5):
        (ax, ay), (bx, by), (cx, cy) = bottom[k - 1], bottom[k], bottom[k + 1]
        left = (bx - ax) * (cy - by) - (by - ay) * (cx - bx) > 0
        # At a left turn the sheet's top side is inside the bend.
        turns.append((bottom[k], r + t if left else r))
        turns.append((top[k], r if left else r + t))
    for (y, z), radius in turns:
        s = s.makeFillet(radius, EdgesWhere(s, lambda e: IsLine(e, (1, 0, 0)) and
                                            Near(e.BoundBox.YMin, y) and AtZ(e, z)))
    for x in (12, 25, 38):
        s = s.cut(SlotZ(x, -3, 3, 1.5, 10, 10))
    for x in (8, 42):
        for y in (-19, 19):
            s = s.cut(Cyl(2, 5, (x, y, -1)))
    return s.removeSplitter()


def RadialRibMount():
    # A cast mount: a base disc r24 x 5 with its rims chamfered 0.8 x 45, a
    # boss r10 to z 25 with its top rim rounded r1.5 (bore r5, its mouth
    # chamfered 1 x 45), six radial ribs 3 thick whose tops fall at 30 deg
    # and end on the base (a 30-deg concave line, 3 mm long, at each), six
    # spot-faced bolt holes r2.5 between the ribs.
    m = RevolveZ([(5, 0), (23.2, 0), (24, 0.8), (24, 4.2), (23.2, 5), (10, 5), (10, 25),
                  (6, 25), (5, 24)])
    m = m.makeFillet(1.5, EdgesWhere(m, lambda e: IsCircle(e, 10) and AtZ(e, 25)))
    rib = PrismY([(9, 5), (20, 5), (9, 5 + 11 * Tan(30))], -1.5, 3)
    for k in range(6):
        m = m.fuse(rib.copy().rotate(V(0, 0, 0), V(0, 0, 1), 60 * k))
    m = m.removeSplitter()
    for k in range(6):
        x, y = 16 * Cos(60 * k + 30), 16 * Sin(60 * k + 30)
        m = m.cut(Cyl(2.5, 10, (x, y, -1))).cut(Cyl(3.8, 2, (x, y, 4)))
    return m.removeSplitter()


def InstrumentLid():
    # A lid 60 x 40 x 8 with corners rounded r6, its top edge chamfered at
    # 30 deg all round (planes along the sides, cones round the corners: a
    # chamfer meeting rounds), a pocket 46 x 26 x 5 from below with corners
    # r5 and its floor edges rounded r1 (a filleted pocket), four holes r1.6
    # at the corner centres whose 90-deg countersinks cut into the chamfer
    # cones (the top face's corner arcs are cut open).
    w, h = 2.0, 2.0 * Tan(30)
    lid = Part.Face(RoundedRect(0, 0, 60, 40, 6, 0)).extrude(V(0, 0, 8 - h))
    lid = lid.fuse(Part.makeLoft([RoundedRect(0, 0, 60, 40, 6, 8 - h),
                                  RoundedRect(w, w, 60 - w, 40 - w, 6 - w, 8)], True, True))
    lid = lid.removeSplitter()
    pocket = Part.Face(RoundedRect(7, 7, 53, 33, 5, -1)).extrude(V(0, 0, 6))
    pocket = pocket.makeFillet(1.0, EdgesWhere(pocket, lambda e: AtZ(e, 5)))
    lid = lid.cut(pocket)
    for x in (6, 54):
        for y in (6, 34):
            lid = lid.cut(Countersink(x, y, 8, 1.6, 4.6, 45, 10))
    return lid.removeSplitter()


def CastPedestal():
    # A cast pedestal: a base 60 x 40 x 6 with corners rounded r8 and four
    # spot-faced holes r3, a pedestal drafted at 8 deg (82-deg top edges, a
    # concave 98-deg root line) whose rounded corners, r5 at the root, are
    # drafted too (cones), its top edge chamfered 1 (41 deg to each face), a
    # blind bore r6 with a 45-deg mouth chamfer, a cross hole r2.5 through
    # the drafted walls into the bore.
    base = Part.Face(RoundedRect(0, 0, 60, 40, 8, 0)).extrude(V(0, 0, 6))
    d = 20 * Tan(8)
    ped = Part.makeLoft([RoundedRect(15, 10, 45, 30, 5, 6),
                         RoundedRect(15 + d, 10 + d, 45 - d, 30 - d, 5 - d, 26)], True, True)
    p = base.fuse(ped).removeSplitter()
    p = p.makeChamfer(1.0, EdgesWhere(p, lambda e: AtZ(e, 26)))
    p = p.cut(RevolveZ([(0, 10), (6, 10), (6, 25), (7, 26), (7, 27), (0, 27)]).translate(
        V(30, 20, 0)))
    p = p.cut(Cyl(2.5, 40, (30, -5, 16), (0, 1, 0)))
    for x in (8, 52):
        for y in (8, 32):
            p = p.cut(Cyl(3, 10, (x, y, -1))).cut(Cyl(5, 2, (x, y, 5)))
    return p.removeSplitter()


def BungTube():
    # A tube r12 (bore r10) x 60 with 37.5-deg weld bevels at both ends
    # (0.8 lands), a weld bung r6 standing on its curved top (a concave
    # saddle curve meeting the tube at 60-90 deg), its top chamfered 0.8 x
    # 45, drilled r3 into the bore; a second boss r4 at 45 deg round the
    # tube, drilled r1.5, its top chamfered 0.5.
    a = 1.2 * Tan(37.5)
    t = RevolveZ([(10, 0), (10.8, 0), (12, a), (12, 60 - a), (10.8, 60), (10, 60)])
    t = t.rotate(V(0, 0, 0), V(0, 1, 0), 90)  # now along x, from x 0 to 60
    b = RevolveZ([(0, 8), (6, 8), (6, 16.2), (5.2, 17), (0, 17)]).translate(V(30, 0, 0))
    c = RevolveZ([(0, 8), (4, 8), (4, 15.5), (3.5, 16), (0, 16)])
    c = c.rotate(V(0, 0, 0), V(1, 0, 0), -45).translate(V(12, 0, 0))
    t = t.fuse([b, c]).removeSplitter()
    t = t.cut(Cyl(10, 60, (0, 0, 0), (1, 0, 0)))
    t = t.cut(Cyl(3, 20, (30, 0, 0)))
    # A last removeSplitter here leaves an invalid solid; the cuts split no
    # face.
    return t.cut(Cyl(1.5, 20, (12, 0, 0), (0, Sin(45), Cos(45))))


def SlottedLocknut():
    # A slotted round lock nut r20 x 8 on a bore r12.5: both outer rims
    # chamfered at 30 deg (the four slots 4 wide and 2.5 deep cut each
    # chamfer circle into four arcs and their walls meet the cones), the
    # bore rims chamfered 0.8 x 45, a radial locking-screw hole r1.5
    # between two slots.
    c = 1.5 * Tan(30)
    n = RevolveZ([(12.5, 0.8), (13.3, 0), (18.5, 0), (20, c), (20, 8 - c), (18.5, 8),
                  (13.3, 8), (12.5, 7.2)])
    for k in range(4):
        n = n.cut(Box(10, 4, 10, (17.5, -2, -1)).rotate(V(0, 0, 0), V(0, 0, 1), 90 * k))
    n = n.cut(Cyl(1.5, 20, (0, 0, 4), (Cos(45), Sin(45), 0)))
    return n.removeSplitter()


def SensorSleeve():
    # A thin-walled sensor sleeve (1 mm walls): a flange r16 x 2 with a 0.5
    # x 45 rim chamfer and three holes r1.6, a body r10 tapering at 15 deg
    # (a 15-deg crease circle at each end of the taper) to a nose r8.5 with
    # a 0.3 x 45 end chamfer, an inner step, an obround window 2 wide
    # through one side of the body.
    z1 = 30 + 1.5 / Tan(15)
    s = RevolveZ([(9, 0), (16, 0), (16, 1.5), (15.5, 2), (10, 2), (10, 30), (8.5, z1),
                  (8.5, 39.7), (8.2, 40), (7.5, 40), (7.5, 28), (9, 28)])
    for k in range(3):
        s = s.cut(Cyl(1.6, 5, (13 * Cos(120 * k + 60), 13 * Sin(120 * k + 60), -1)))
    win = Box(20, 2, 8, (0, -1, 10)).fuse([Cyl(1, 20, (0, 0, 10), (1, 0, 0)),
                                          Cyl(1, 20, (0, 0, 18), (1, 0, 0))])
    return s.cut(win).removeSplitter()


PARTS = [
    ("piston", Piston),
    ("jic_adapter", JicAdapter),
    ("woodruff_shaft", WoodruffShaft),
    ("heat_sink", HeatSink),
    ("hat_channel", HatChannel),
    ("radial_rib_mount", RadialRibMount),
    ("instrument_lid", InstrumentLid),
    ("cast_pedestal", CastPedestal),
    ("bung_tube", BungTube),
    ("slotted_locknut", SlottedLocknut),
    ("sensor_sleeve", SensorSleeve),
]
# Parts whose every feature is 37.5 deg or steeper (the tube's weld-bevel
# lands, the pedestal's 41-deg chamfer on its 82-deg top edge; the others
# 45 and more): the only ones meshed coarse.
STEEP = ("heat_sink", "hat_channel", "cast_pedestal", "bung_tube")
