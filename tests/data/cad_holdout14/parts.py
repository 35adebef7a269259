# The parts of the fourteenth CAD holdout set, built with FreeCAD's
# OpenCASCADE kernel. Each function returns one valid solid;
# make_cad_holdout14.py meshes them. None is like a part of ../kernel_exports,
# ../cad_holdout, ../cad_holdout3 .. ../cad_holdout13, ../chamfered_blocks or
# ../turned_chamfers. They are part classes a CAD pipeline receives and the
# earlier sets lack: a forged connecting rod with drafted I-beam pockets, an
# aluminium T-slot extrusion piece, a gear rack segment, an open impeller, an
# open-end spanner, a turnbuckle body, a gear-pump cover, a bent hex key, a
# wing nut and a U-bolt; with shallow (20-30 deg) creases, chamfers of 20-60
# deg, countersinks, drafts, cones, tori and revolved hexagons.
import math

import FreeCAD as App
import Part
from brep_truth import Box, Cyl, EdgesWhere, IsLine

V = App.Vector


def Near(a, b):
    return abs(a - b) < 1e-6


def Tan(deg):
    return math.tan(math.radians(deg))


def Cos(deg):
    return math.cos(math.radians(deg))


def Sin(deg):
    return math.sin(math.radians(deg))


def Revolve(pts, axis=(0, 0, 1)):
    """A solid revolved about z from a closed (r, z) polygon in y = 0, then
    turned so that z becomes `axis` ((1, 0, 0) or (0, 1, 0))."""
    wire = Part.makePolygon([V(r, 0, z) for r, z in pts] + [V(pts[0][0], 0, pts[0][1])])
    s = Part.Face(wire).revolve(V(0, 0, 0), V(0, 0, 1), 360)
    if axis == (1, 0, 0):
        s.rotate(V(0, 0, 0), V(0, 1, 0), 90)
    elif axis == (0, 1, 0):
        s.rotate(V(0, 0, 0), V(1, 0, 0), -90)
    return s


def PrismZ(xy, z0, h):
    """A prism along z from z0, h tall, over a closed (x, y) polygon."""
    wire = Part.makePolygon([V(x, y, z0) for x, y in xy] + [V(xy[0][0], xy[0][1], z0)])
    return Part.Face(wire).extrude(V(0, 0, h))


def PrismY(xz, y0, length):
    """A prism along y from y0, length long, over a closed (x, z) polygon."""
    wire = Part.makePolygon([V(x, y0, z) for x, z in xz] + [V(xz[0][0], y0, xz[0][1])])
    return Part.Face(wire).extrude(V(0, length, 0))


def PrismX(yz, x0, length):
    """A prism along x from x0, length long, over a closed (y, z) polygon."""
    wire = Part.makePolygon([V(x0, y, z) for y, z in yz] + [V(x0, yz[0][0], yz[0][1])])
    return Part.Face(wire).extrude(V(length, 0, 0))


def Frustum(xy_bottom, xy_top, z0, z1):
    """A ruled solid between two closed (x, y) polygons of as many corners,
    at z0 and z1 (a drafted pocket or a chamfer band)."""
    wb = Part.makePolygon([V(x, y, z0) for x, y in xy_bottom] + [V(*xy_bottom[0], z0)])
    wt = Part.makePolygon([V(x, y, z1) for x, y in xy_top] + [V(*xy_top[0], z1)])
    return Part.makeLoft([wb, wt], True, True)


def Stadium(x0, x1, r, z):
    """A closed wire in the plane z: two half circles r about (x0, 0) and
    (x1, 0) joined by tangent lines."""
    return Part.Wire([
        Part.makeLine(V(x0, -r, z), V(x1, -r, z)),
        Part.makeCircle(r, V(x1, 0, z), V(0, 0, 1), -90, 90),
        Part.makeLine(V(x1, r, z), V(x0, r, z)),
        Part.makeCircle(r, V(x0, 0, z), V(0, 0, 1), 90, 270)])


def ConRod():
    # A forged connecting rod: a big-end boss r14 x 12 and a small-end boss
    # r8 x 10, 60 apart, joined by a shank 10 thick tapering from 16 to 11
    # wide; on both faces of the shank an I-beam pocket 1 deep whose walls
    # rise at 30 deg (they meet the face and the pocket floor at about 30
    # deg); a big-end bore r9 and a small-end bore r4.5, each chamfered
    # 0.6 x 45 both sides; an oil hole r1 through the top of the small end.
    s = Cyl(14, 12, (0, 0, -6)).fuse([
        Cyl(8, 10, (60, 0, -5)),
        PrismZ([(0, -8), (60, -5.5), (60, 5.5), (0, 8)], -5, 10)]).removeSplitter()
    run = 1 / Tan(30)

    def Outline(inset):
        def Half(x):
            return 8 - 2.5 * x / 60 - 2 - inset
        x0, x1 = 17 + inset, 49 - inset
        return [(x0, -Half(x0)), (x1, -Half(x1)), (x1, Half(x1)), (x0, Half(x0))]

    # Each pocket: a ruled solid from its floor (z 4) through the face (z 5)
    # to z 6, clear of the bosses (x 15.3 .. 50.7 there).
    s = s.cut(Frustum(Outline(run), Outline(-run), 4, 6))
    s = s.cut(Frustum(Outline(-run), Outline(run), -6, -4))
    for x, r, h in ((0, 9, 6), (60, 4.5, 5)):
        s = s.cut(Revolve([(0, -h - 1), (r + 1.6, -h - 1), (r + 1.6, -h), (r + 0.6, -h),
                           (r, -h + 0.6), (r, h - 0.6), (r + 0.6, h), (r + 1.6, h),
                           (r + 1.6, h + 1), (0, h + 1)]).translate(V(x, 0, 0)))
    return s.cut(Cyl(1, 6, (66, 0, 0), (1, 0, 0))).removeSplitter()


def TSlotProfile():
    # A piece of aluminium T-slot extrusion, 20 x 20 (slot 6.2), sawn 30
    # long: outer corners rounded r1.5; on each side a slot whose lips are
    # 1.8 thick and whose cavity narrows under them by 45-deg flanks to a
    # floor; a centre bore r2.1 with a 90-deg countersink at each end (for
    # tapping an end cap).
    s = Box(20, 20, 30, (-10, -10, 0))
    s = s.makeFillet(1.5, EdgesWhere(s, lambda e: IsLine(e, (0, 0, 1))))
    slot = PrismZ([(-3.1, 10.5), (-3.1, 8.2), (-5.5, 8.2), (-5.5, 6.5), (-2.5, 3.5),
                   (2.5, 3.5), (5.5, 6.5), (5.5, 8.2), (3.1, 8.2), (3.1, 10.5)], -1, 32)
    for k in range(4):
        s = s.cut(slot.copy().rotate(V(0, 0, 0), V(0, 0, 1), 90 * k))
    return s.cut(Revolve([(0, -1), (3.1, -1), (3.1, 0), (2.1, 1), (2.1, 29), (3.1, 30),
                          (3.1, 31), (0, 31)])).removeSplitter()


def GearRack():
    # A module-2 gear rack segment, 12 wide: eight teeth with 20-deg
    # pressure-angle flanks (meeting tip and root lands at 70 deg), a body
    # 14 deep whose lower long edges are chamfered 1.5 at 30 deg to the
    # bottom; two blind tapped-size holes r2.5 from below, 8 deep with
    # 118-deg drill points.
    p, ha, hf, n, base = 2 * math.pi, 2.0, 2.5, 8, 14.0
    tip = p / 2 - 2 * ha * Tan(20)
    half_root = tip / 2 + (ha + hf) * Tan(20)  # a tooth's half width at its root
    prof = [(1.5, 0), (n * p - 1.5, 0), (n * p, 1.5 * Tan(30)), (n * p, base)]
    for k in reversed(range(n)):
        c = k * p + p / 2  # the tooth's centre
        prof += [(c + half_root, base), (c + tip / 2, base + ha + hf),
                 (c - tip / 2, base + ha + hf), (c - half_root, base)]
    prof += [(0, base), (0, 1.5 * Tan(30))]
    s = PrismY(prof, 0, 12)
    drill = Revolve([(0, -1), (2.5, -1), (2.5, 8), (0, 8 + 2.5 * Tan(31))])
    for x in (1.5 * p, 6.5 * p):
        s = s.cut(drill.copy().translate(V(x, 6, 0)))
    return s.removeSplitter()


def Impeller():
    # An open pump impeller: a back plate r20 x 2 whose top rim is
    # chamfered 0.6 deep at 30 deg to the face; a hub r6 to z 12 with a
    # 1 x 45 top chamfer, a bore r3 with a keyway 2 wide; six straight
    # radial vanes 1.6 thick from the hub to r18 (clear of the rim
    # chamfer) whose tops are a cone falling at 25 deg from z 10 at the hub.
    w = 0.6 / Tan(30)
    s = Revolve([(3, 0), (20, 0), (20, 1.4), (20 - w, 2), (6, 2), (6, 11), (5, 12), (3, 12)])
    top = Revolve([(0, 0), (18, 0), (18, 10 - 12 * Tan(25)), (6, 10), (0, 10)])
    vane = Box(15, 1.6, 11, (5, -0.8, 1)).common(top)
    s = s.fuse([vane.copy().rotate(V(0, 0, 0), V(0, 0, 1), 60 * k) for k in range(6)])
    s = s.removeSplitter()
    return s.cut(Box(2, 2, 14, (2.5, -1, -1))).removeSplitter()


def Spanner():
    # A 13 mm open-end spanner, 5 thick: a head disc r14 and an end disc
    # r7 with a hanging hole r3.5, joined by a handle 12 wide; every outline
    # edge of the top face chamfered 0.6 deep at 30 deg to the face (the
    # handle's as planes, the discs' as cones), the bottom ones 0.4 x 45;
    # the jaw 13 wide turned 15 deg to the handle, with relief bores r2 at
    # its root.
    w = 0.6 / Tan(30)

    def Disc(r, x):
        return Revolve([(0, 0), (r - 0.4, 0), (r, 0.4), (r, 4.4), (r - w, 5), (0, 5)]
                       ).translate(V(x, 0, 0))
    handle = PrismX([(-5.6, 0), (5.6, 0), (6, 0.4), (6, 4.4), (6 - w, 5), (-6 + w, 5),
                     (-6, 4.4), (-6, 0.4)], 10, 80)
    s = Disc(14, 0).fuse([Disc(7, 90), handle]).removeSplitter()
    jaw = Box(30, 13, 7, (0, -6.5, -1)).fuse([Cyl(2, 7, (0, 6, -1)), Cyl(2, 7, (0, -6, -1))])
    s = s.cut(jaw.removeSplitter().rotate(V(0, 0, 0), V(0, 0, 1), 180 + 15))
    return s.cut(Cyl(3.5, 7, (90, 0, -1))).removeSplitter()


def Turnbuckle():
    # A forged turnbuckle body along x: two bosses r6, 8 long, at each end
    # a 30-deg lead chamfer (a cone meeting the boss at 30 deg); tapped-size
    # bores r2.5 with a 90-deg countersink at each outer end; two side bars
    # 2.5 x 6 over a window 34 long (their corners stand out of the bosses,
    # meeting them in curves).
    c = 0.8
    boss = Revolve([(2, 17), (6, 17), (6, 25 - c / Tan(30)), (6 - c, 25), (2, 25)], (1, 0, 0))
    s = boss.fuse([boss.copy().rotate(V(0, 0, 0), V(0, 0, 1), 180),
                   Box(36, 2.5, 6, (-18, 3, -3)), Box(36, 2.5, 6, (-18, -5.5, -3))])
    s = s.removeSplitter()
    bore = Revolve([(0, 16), (2.5, 16), (2.5, 24), (3.5, 25), (3.5, 26), (0, 26)], (1, 0, 0))
    s = s.cut(bore).cut(bore.copy().rotate(V(0, 0, 0), V(0, 0, 1), 180))
    return s.removeSplitter()


def PumpCover():
    # A gear-pump cover 8 thick: a stadium outline (r18 about two gear
    # centres 24 apart) whose top edge is chamfered 0.5 deep at 20 deg to
    # the face (planes and cones); a drive-shaft bore r6 through with a
    # seal counterbore r9, 3 deep, its mouth a 20-deg lead-in (a cone 0.4
    # deep at 20 deg to the bore); a blind idler pocket r6, 5 deep, from
    # below; six clearance holes r2.25 with 90-deg countersinks r3.2 from
    # the top.
    w = 0.5 / Tan(20)
    body = Part.Face(Stadium(-12, 12, 18, 0)).extrude(V(0, 0, 7.5))
    band = Part.makeLoft([Stadium(-12, 12, 18, 7.5), Stadium(-12, 12, 18 - w, 8)], True, True)
    s = body.fuse(band).removeSplitter()
    s = s.cut(Revolve([(0, -1), (6, -1), (6, 5), (9, 5), (9, 7.6), (9 + 0.4 * Tan(20), 8),
                       (9 + 0.4 * Tan(20), 9), (0, 9)]).translate(V(-12, 0, 0)))
    s = s.cut(Cyl(6, 6, (12, 0, -1)))
    cs = Revolve([(0, -1), (2.25, -1), (2.25, 7.05), (3.2, 8), (3.2, 9), (0, 9)])
    for x, y in ((-12, 13), (-12, -13), (12, 13), (12, -13), (-25, 0), (25, 0)):
        s = s.cut(cs.copy().translate(V(x, y, 0)))
    return s.removeSplitter()


def ConeEnd(r_end):
    """What a 30-deg end chamfer takes off a bar along z that ends at z = 0:
    all outside the cone r_end at z = 0 widening at 30 deg from the axis,
    up to z = 2."""
    t = Tan(30)
    return Revolve([(r_end - t, -1), (6, -1), (6, 2), (r_end + 2 * t, 2)])


def HexKey():
    # A 5 mm hex key: a hexagon 5 across flats bent 90 deg about a radius
    # 5 (the bend is the hexagon revolved: planes, cones and circles), a
    # short leg 15 and a long leg 40 beyond the bend; both ends chamfered by
    # a 30-deg cone (meeting the flats in curves) to r2.2 at the end face.
    r, R = 2.5 / Cos(30), 5.0
    hexagon = [V(r * Cos(60 * k), 0, r * Sin(60 * k)) for k in range(6)]
    face = Part.Face(Part.makePolygon(hexagon + [hexagon[0]]))  # in y = 0, about x = z = 0
    bend = face.copy().revolve(V(R, 0, 0), V(0, 0, -1), 90)
    short = face.copy().extrude(V(0, -15, 0))
    end_face = face.copy()
    end_face.rotate(V(R, 0, 0), V(0, 0, 1), -90)
    s = short.fuse([bend, end_face.extrude(V(40, 0, 0))]).removeSplitter()
    cut1 = ConeEnd(2.2)
    cut1.rotate(V(0, 0, 0), V(1, 0, 0), -90)  # axis +y, the end at y = 0
    cut1.translate(V(0, -15, 0))
    cut2 = ConeEnd(2.2)
    cut2.rotate(V(0, 0, 0), V(0, 1, 0), -90)  # axis -x
    cut2.translate(V(R + 40, R, 0))
    return s.cut(cut1).cut(cut2).removeSplitter()


def WingNut():
    # A cast wing nut: a hub drafted 11.3 deg (a cone r7 at the base to r5
    # at z 10), its base rim chamfered 0.5 x 45 and its top rim 0.5 deep at
    # 30 deg to the face; two wings whose faces are drafted 2.7 deg and
    # whose outline rounds its top in planes meeting at 31-47 deg; a bore
    # r2.5 with a 90-deg countersink each end.
    def Hub(z):
        return 7 - 0.2 * z
    hub = Revolve([(2.5, 0), (Hub(0) - 0.5, 0), (Hub(0.5), 0.5), (Hub(9.5), 9.5),
                   (Hub(9.5) - 0.5 / Tan(30), 10), (2.5, 10)])
    outline = [(4.5, 1), (14, 3), (17, 10), (16, 13.5), (13.5, 15.8), (9, 16.5), (4.5, 13)]
    wedge = PrismX([(-2, 0), (2, 0), (1.2, 17), (-1.2, 17)], -20, 40)
    wing = PrismY(outline, -3, 6).common(wedge)
    s = hub.fuse([wing, wing.copy().rotate(V(0, 0, 0), V(0, 0, 1), 180)]).removeSplitter()
    return s.cut(Revolve([(0, -1), (3.5, -1), (3.5, 0), (2.5, 1), (2.5, 9), (3.5, 10),
                          (3.5, 11), (0, 11)])).removeSplitter()


def UBolt():
    # A U-bolt for a 40 mm pipe: a round bar r4 bent through 180 deg about
    # a centre-line radius 24 (a half torus), legs 35 long; each end a
    # 30-deg thread chamfer (a cone meeting the bar at 30 deg) to r3.2, and
    # 12 from the end a thread run-out groove 0.6 deep, square on the bend's
    # side and a 30-deg flank back up to the bar on the end's.
    R = 24.0
    circle = Part.Face(Part.Wire(Part.makeCircle(4, V(R, 0, 0), V(0, 1, 0))))
    bend = circle.revolve(V(0, 0, 0), V(0, 0, 1), 180)
    leg = Revolve([(0, 0), (4, 0), (4, 22), (3.4, 22), (3.4, 23), (4, 23 + 0.6 / Tan(30)),
                   (4, 35 - 0.8 / Tan(30)), (3.2, 35), (0, 35)], (0, 1, 0))
    leg.rotate(V(0, 0, 0), V(0, 0, 1), 180)  # along -y
    return bend.fuse([leg.copy().translate(V(R, 0, 0)),
                      leg.copy().translate(V(-R, 0, 0))]).removeSplitter()


PARTS = [
    ("con_rod", ConRod),
    ("tslot_profile", TSlotProfile),
    ("gear_rack", GearRack),
    ("impeller", Impeller),
    ("spanner", Spanner),
    ("turnbuckle", Turnbuckle),
    ("pump_cover", PumpCover),
    ("hex_key", HexKey),
    ("wing_nut", WingNut),
    ("u_bolt", UBolt),
]
