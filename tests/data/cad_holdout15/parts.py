# The parts of the fifteenth CAD holdout set, built with FreeCAD's
# OpenCASCADE kernel. Each function returns one valid solid;
# make_cad_holdout15.py meshes them. None is like a part of ../kernel_exports,
# ../cad_holdout, ../cad_holdout3 .. ../cad_holdout14, ../chamfered_blocks or
# ../turned_chamfers. They are part classes a CAD pipeline receives and the
# earlier sets lack: a ground lathe tool bit, a relieved (diamond) locating
# pin, a ball-valve ball, an injection-mould sprue bushing, a machined vise
# jaw, a stamped external circlip, a sheet-metal P-clip, a moulded battery
# door, a carbide turning insert and a grease nipple; with shallow (15-30
# deg) ground faces, flats and chamfers, one-facet chamfers and lands,
# countersinks, drafts, creases that curve (planes on cylinders, cones and
# spheres), thin walls and short junction edges.
import math

import FreeCAD as App
import Part
from brep_truth import Box, Cyl

V = App.Vector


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


def Unit(x, y, z):
    v = V(x, y, z)
    v.normalize()
    return v


def HalfSpace(point, normal):
    """A large box holding every point p with (p - point) . normal > 0:
    what a grinding wheel or a saw takes off along that plane."""
    b = Box(400, 400, 200, (-200, -200, 0))
    b.Placement = App.Placement(point, App.Rotation(V(0, 0, 1), normal))
    return b


def ToolBit():
    # A ground HSS lathe tool bit, 8 x 8 x 55, right hand: the side cutting
    # face at 15 deg to the bar in plan with 10 deg side relief (meeting the
    # bar's side at 18 deg), the end cutting face at 20 deg with 10 deg end
    # relief, a back rake ground 15 deg down from x 40 (a 15-deg crease
    # across the top), a nose chamfer about 0.4 wide (one facet across), a
    # chip-breaker groove ground along the side cutting edge by a wheel r3,
    # 0.4 deep, from 0.5 to 3.5 behind the edge (meeting the rake at 30 deg)
    # and the back end's edges chamfered 0.5 x 45.
    s = Box(55, 8, 8)
    s = s.makeChamfer(0.5, [e for e in s.Edges
                            if max(v.Point.x for v in e.Vertexes) < 1e-6])
    tip = V(50, 3.75, 8)
    n_side = V(Sin(15), -Cos(15), 0) * Cos(10) + V(0, 0, -Sin(10))
    n_end = V(Cos(20), Sin(20), 0) * Cos(10) + V(0, 0, -Sin(10))
    n_rake = Unit(Sin(15), 0, Cos(15))
    s = s.cut(HalfSpace(tip, n_side)).cut(HalfSpace(tip, n_end))
    s = s.cut(HalfSpace(V(40, 0, 8), n_rake))
    along = n_side.cross(n_end)
    along.normalize()
    mid = tip + along * ((4 - 8) / along.z)  # the nose line at z 4
    bis = n_side + n_end
    bis.normalize()
    s = s.cut(HalfSpace(mid - bis * 0.18, bis))
    # The cutting edge (side face on rake) where x = 46: two plane
    # equations in y and z.
    a1, b1 = n_side.y, n_side.z
    c1 = n_side.dot(tip) - n_side.x * 46
    a2, b2 = n_rake.y, n_rake.z
    c2 = n_rake.dot(V(40, 0, 8)) - n_rake.x * 46
    det = a1 * b2 - a2 * b1
    edge = V(46, (c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det)
    d = n_side.cross(n_rake)
    d.normalize()
    if d.x < 0:
        d = d * -1
    u = n_rake.cross(d)
    if u.y < 0:
        u = u * -1
    axis = edge + u * 2.0 + n_rake * 2.6
    start = axis + d * ((42 - axis.x) / d.x)
    s = s.cut(Part.makeCylinder(3, 14, start, d))
    return s.removeSplitter()


def DiamondPin():
    # A relieved (diamond) locating pin: a press-fit shank r4 below a
    # collar r8 x 4 (top edge 0.5 x 45, lower edge 0.3 x 45), the shank's
    # end chamfered at 30 deg; a body r5 up to z 20 whose nose is a 15-deg
    # lead chamfer (a cone at 20 deg to the body) to r4.2; two flats at
    # y = +-4.4 (meeting the body at 28 deg, the nose cone in curves) from
    # z 8, each ending in a square step.
    c = 0.8 / Tan(20)
    s = Revolve([(0, -12), (3.5, -12), (4, -12 + 0.5 / Tan(30)), (4, 0), (7.7, 0),
                 (8, 0.3), (8, 3.5), (7.5, 4), (5, 4), (5, 20 - c), (4.2, 20), (0, 20)])
    for sign in (1, -1):
        s = s.cut(Box(20, 10, 14, (-10, 4.4 if sign > 0 else -14.4, 8)))
    return s.removeSplitter()


def ValveBall():
    # A floating ball-valve ball r6: a through bore r2.5 along x chamfered
    # 45 deg at both ends (cones from r2.5 at x +-5.1 outwards), and on top
    # a stem slot 2 wide along the bore, its floor at z 4.8 (meeting the
    # sphere at 37 deg in two arcs).
    s = Part.makeSphere(6, V(0, 0, 0), V(1, 0, 0))
    s = s.cut(Revolve([(0, -7), (4.4, -7), (2.5, -5.1), (2.5, 5.1), (4.4, 7), (0, 7)],
                      (1, 0, 0)))
    return s.cut(Box(16, 2, 3, (-8, -1, 4.8))).removeSplitter()


def SprueBushing():
    # An injection-mould sprue bushing: a head r9 x 5 (top edge 1 x 45, an
    # anti-rotation flat at x 7.5 meeting the head at 34 deg and the top
    # chamfer in a curve), a shank r5 x 22 with a 30-deg lead chamfer, an
    # r1 fillet under the head; the nozzle seat a sphere r10 sunk 1.34 in
    # the top (its rim r5 a 30-deg crease), the sprue a bore tapering at
    # 1 deg from r1.75 at the seat.
    s = Revolve([(0, -22), (4.5, -22), (5, -22 + 0.5 / Tan(30)), (5, 0), (9, 0),
                 (9, 4), (8, 5), (0, 5)])
    s = s.makeFillet(1.0, [e for e in s.Edges if len(e.Vertexes) == 1 and
                           abs(e.Curve.Radius - 5) < 1e-6 and
                           abs(e.Vertexes[0].Point.z) < 1e-6])
    a = 10 * Sin(30)
    depth = 10 - math.sqrt(100 - a * a)
    s = s.cut(Part.makeSphere(10, V(0, 0, 5 - depth + 10)))
    z0 = 5 - depth
    s = s.cut(Revolve([(0, -23), (1.75 + (z0 + 23) * Tan(1), -23), (1.75, z0 + 0.5),
                       (0, z0 + 0.5)]))
    return s.cut(Box(5, 30, 8, (7.5, -15, -1))).removeSplitter()


def ViseJaw():
    # A machined vise jaw 80 x 10 x 25: the front face (y = 0) with a
    # horizontal 90-deg V-groove 2 deep at z 18 and a vertical 120-deg
    # V-groove 1.5 deep at x 40 (crossing it: short junction edges); the
    # top front edge chamfered 1.5 deep at 20 deg to the top; two screw
    # holes r3.3 with 90-deg countersinks r6.5 from the front; the lower
    # back edge 0.5 x 45.
    s = Box(80, 10, 25)
    s = s.cut(PrismX([(-1, 16), (-1, 20), (2, 18)], -1, 82))
    w = 1.5 * Tan(60)
    s = s.cut(PrismZ([(40 - w - 1 * Tan(60), -1), (40 + w + 1 * Tan(60), -1), (40, 1.5)], -1, 27))
    d = 1.5 * Tan(20)
    s = s.cut(PrismX([(-1, 25 - d - 1 * Tan(20)), (-1, 26), (1.5 + 1, 26), (1.5, 25)], -1, 82)
              .cut(Box(82, 20, 5, (-1, 1.5, 25))))
    cs = Revolve([(0, -1), (6.5 + 1, -1), (3.3, 6.5 - 3.3), (3.3, 11), (0, 11)], (0, 1, 0))
    for x in (15, 65):
        s = s.cut(cs.copy().translate(V(x, 0, 7)))
    s = s.cut(PrismX([(10.5, -1), (10.5, 0.5), (9.5, -1)], -1, 82))
    return s.removeSplitter()


def Circlip():
    # A stamped external circlip for a 20 mm shaft, 1.2 thick: inner edge
    # r9.4, outer r12.2 about a centre 0.6 lower (the ring narrows towards
    # its open ends), a gap 3.6 wide at the top, two lugs r2.4 standing out
    # at the ends with plier holes r0.9.
    s = Cyl(12.2, 1.2, (0, -0.6, 0)).cut(Cyl(9.4, 3, (0, 0, -1)))
    for x in (4.6, -4.6):
        s = s.fuse(Cyl(2.4, 1.2, (x, 10.9, 0)))
    s = s.removeSplitter().cut(Box(3.6, 10, 3, (-1.8, 6, -1)))
    for x in (4.6, -4.6):
        s = s.cut(Cyl(0.9, 3, (x, 10.9, -1)))
    return s.removeSplitter()


def PClip():
    # A sheet-metal P-clip, 1.0 thick and 12 wide: a loop about a 16-mm
    # pipe (inner r8) wrapped 310 deg from a tangent tab 20 long (the
    # loop's end stops 2.2 above the tab); the tab's end corners chamfered
    # 1.5 x 45 in the sheet's plane, the loop's end corners rounded r1.5, a
    # fixing hole r2.75 in the tab.
    def P(r, deg):
        return V(r * Cos(deg), 0, r * Sin(deg))
    end = 220
    wire = Part.Wire([
        Part.makeLine(V(-20, 0, -9), V(0, 0, -9)),
        Part.Arc(P(9, -90), P(9, (end - 90) / 2), P(9, end)).toShape(),
        Part.makeLine(P(9, end), P(8, end)),
        Part.Arc(P(8, end), P(8, (end - 90) / 2), P(8, -90)).toShape(),
        Part.makeLine(V(0, 0, -8), V(-20, 0, -8)),
        Part.makeLine(V(-20, 0, -8), V(-20, 0, -9))])
    s = Part.Face(wire).extrude(V(0, 12, 0))
    tab_corners = [e for e in s.Edges if e.BoundBox.XMax < -19.99 and e.BoundBox.YLength < 1e-6]
    s = s.makeChamfer(1.5, tab_corners)
    ends = [e for e in s.Edges if e.BoundBox.XMax < -1 and e.BoundBox.ZMin > -7 and
            e.BoundBox.YLength < 1e-6 and isinstance(e.Curve, Part.Line)]
    s = s.makeFillet(1.5, ends)
    return s.cut(Cyl(2.75, 4, (-12, 6, -10))).removeSplitter()


def RoundedRect(x0, y0, x1, y1, rc, inset, z):
    """A closed wire in the plane z: the rectangle [x0, x1] x [y0, y1] with
    corners rounded rc, offset inward by inset (same arc centres)."""
    r = rc - inset
    cx = (x0 + rc, x1 - rc)
    cy = (y0 + rc, y1 - rc)
    centres = [V(cx[1], cy[0], z), V(cx[1], cy[1], z), V(cx[0], cy[1], z), V(cx[0], cy[0], z)]
    edges = []
    for k, c in enumerate(centres):
        a0 = -90 + 90 * k
        p0 = c + V(Cos(a0), Sin(a0), 0) * r
        pm = c + V(Cos(a0 + 45), Sin(a0 + 45), 0) * r
        p1 = c + V(Cos(a0 + 90), Sin(a0 + 90), 0) * r
        edges.append(Part.Arc(p0, pm, p1).toShape())
        nc = centres[(k + 1) % 4]
        a1 = a0 + 90
        edges.append(Part.makeLine(p1, nc + V(Cos(a1), Sin(a1), 0) * r))
    return Part.Wire(edges)


def BatteryDoor():
    # A moulded battery door 40 x 25 x 1.5, its corners rounded r3: its
    # top's outline chamfered 0.35 deep at 30 deg (planes and cones); four
    # grip grooves 0.4 deep with 30-deg flanks across the top; under it a
    # perimeter rib 1 thick, 2 deep, drafted 2 deg on both faces, set in
    # 0.8; a snap hook (a 29-deg lead-in ramp under a 24-deg catch) inside
    # the rib at x 35; a tongue 2.5 x 8 x 0.8 out of the far end.
    w = 0.35 / Tan(30)

    def Outline(inset, z):
        return RoundedRect(0, 0, 40, 25, 3, inset, z)
    s = Part.Face(Outline(0, 0)).extrude(V(0, 0, 1.15))
    s = s.fuse(Part.makeLoft([Outline(0, 1.15), Outline(w, 1.5)], True, True)).removeSplitter()
    g = 0.4 / Tan(30)
    for x in (14, 18, 22, 26):
        s = s.cut(PrismY([(x - g - 0.2 / Tan(30), 1.7), (x + g + 0.2 / Tan(30), 1.7), (x, 1.1)],
                         4, 17))

    def Ring(inset, draft_out):
        dz = 2 * Tan(2) * draft_out
        return Part.makeLoft([Outline(inset + dz, -2), Outline(inset, 0)], True, True)
    rib = Ring(0.8, 1).cut(Ring(1.8, -1))
    hook = PrismY([(34.6, 0), (35.8, 0), (35.8, -2.8), (36.7, -3.2), (35.8, -4.8),
                   (34.6, -4.8)], 9, 7)
    s = s.fuse([rib, hook, Box(2.5, 8, 0.8, (-2.5, 8.5, 0.2))])
    return s.removeSplitter()


def RoundedTriangle(inradius, rc, inset, z):
    """A closed wire in the plane z: an equilateral triangle with that
    inscribed radius, corners rounded rc, offset inward by inset (same arc
    centres, radius rc - inset)."""
    c = inradius - rc  # the corner arcs' centres lie on a triangle of inradius c
    r = rc - inset
    edges, pts = [], []
    for k in range(3):
        a0 = 90 + 120 * k  # the outward normal of side k
        n0 = V(Cos(a0), Sin(a0), 0)
        n1 = V(Cos(a0 + 120), Sin(a0 + 120), 0)
        corner = (n0 + n1)
        corner.normalize()
        centre = corner * (c / Cos(60))
        centre.z = z
        pts.append((centre, n0, n1))
    for k in range(3):
        centre, n0, n1 = pts[k]
        mid = V(centre.x, centre.y, z) + ((n0 + n1) * (1 / (n0 + n1).Length)) * r
        edges.append(Part.Arc(centre + n0 * r, mid, centre + n1 * r).toShape())
        nxt_centre, nxt_n0, _ = pts[(k + 1) % 3]
        edges.append(Part.makeLine(centre + n1 * r, nxt_centre + nxt_n0 * r))
    return Part.Wire(edges)


def TurningInsert():
    # A carbide turning insert (TCMT 16T308-like): an equilateral
    # triangle of inradius 4.76, 3.97 thick, corner radius 0.8, its sides
    # with 7 deg clearance (narrowing down); a T-land 0.25 wide at 20 deg
    # along the top cutting edges (one facet across); a screw bore r2.2
    # with a 40-deg countersink (to r3.0) from the top.
    t, land = 3.97, 0.25
    zl = t - land * Tan(20)
    body = Part.makeLoft([RoundedTriangle(4.7625, 0.8, t * Tan(7) * zl / t, 0),
                          RoundedTriangle(4.7625, 0.8, 0, zl)], True, True)
    top = Part.makeLoft([RoundedTriangle(4.7625, 0.8, 0, zl),
                         RoundedTriangle(4.7625, 0.8, land, t)], True, True)
    s = body.fuse(top).removeSplitter()
    return s.cut(Revolve([(0, -1), (2.2, -1), (2.2, t - 0.8 / Tan(40)), (3.0, t),
                          (3.0, t + 1), (0, t + 1)])).removeSplitter()


def GreaseNipple():
    # A straight grease nipple (DIN 71412-like, M6): a hex 7 across flats,
    # 5 tall, both ends chamfered by 30-deg cones (meeting the flats in
    # curves); a thread shank r3 with a 30-deg lead chamfer and a run-out
    # groove r2.6 under the hex; a neck r2 to a ball head r3 (meeting it at
    # 48 deg), the ball's top cut flat at z 11.4 (a 37-deg crease); a
    # channel r0.75 through.
    r = 3.5 / Cos(30)
    hexagon = [(r * Cos(60 * k), r * Sin(60 * k)) for k in range(6)]
    t = Tan(30)
    h = PrismZ(hexagon, 0, 5).common(Revolve([(0, 0), (3.3, 0), (5, 1.7 * t),
                                               (5, 5 - 1.7 * t), (3.3, 5), (0, 5)]))
    shank = Revolve([(0, -6), (2.5, -6), (3, -6 + 0.5 / t), (3, -0.8), (2.6, -0.8),
                     (2.6, 0.1), (0, 0.1)])
    neck = Cyl(2, 2.5, (0, 0, 4.9))
    ball = Part.makeSphere(3, V(0, 0, 9)).cut(Box(10, 10, 3, (-5, -5, 11.4)))
    s = h.fuse([shank, neck, ball]).removeSplitter()
    return s.cut(Cyl(0.75, 20, (0, 0, -7))).removeSplitter()


PARTS = [
    ("tool_bit", ToolBit),
    ("diamond_pin", DiamondPin),
    ("valve_ball", ValveBall),
    ("sprue_bushing", SprueBushing),
    ("vise_jaw", ViseJaw),
    ("circlip", Circlip),
    ("p_clip", PClip),
    ("battery_door", BatteryDoor),
    ("turning_insert", TurningInsert),
    ("grease_nipple", GreaseNipple),
]
