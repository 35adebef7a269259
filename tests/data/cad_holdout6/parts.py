# The parts of the sixth CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout6.py meshes
# them. None is like a part of ../kernel_exports, ../cad_holdout,
# ../cad_holdout3, ../cad_holdout4 or ../cad_holdout5.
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


def Prism(points, h, z0=0.0):
    """A solid extruded along z from a closed polygon of (x, y) points."""
    wire = Part.makePolygon([V(x, y, z0) for x, y in points] + [V(*points[0], z0)])
    return Part.Face(wire).extrude(V(0, 0, h))


def RevolveZ(pts):
    """A solid revolved about z from a closed (r, z) polygon in y = 0."""
    wire = Part.makePolygon([V(r, 0, z) for r, z in pts] + [V(pts[0][0], 0, pts[0][1])])
    return Part.Face(wire).revolve(V(0, 0, 0), V(0, 0, 1), 360)


def Stadium(x0, x1, y, r, z0, h):
    """A slot from x0 to x1 (centres of its round ends) at y, radius r."""
    return Box(x1 - x0, 2 * r, h, (x0, y - r, z0)).fuse(
        [Cyl(r, h, (x0, y, z0)), Cyl(r, h, (x1, y, z0))]).removeSplitter()


def Sprocket():
    # A chain sprocket: 14 teeth between round roller seats (cylinders r3.2
    # cut into a r30 disc), the tips' corners rounded r0.8 (tangent), the
    # top and bottom outline chain chamfered 0.6 at 45 deg (the chamfer
    # runs round seats and corners: curved 45-deg creases), a hub boss on
    # one side with a 30-deg chamfer, a bore with a keyway.
    s = Cyl(30, 8)
    for k in range(14):
        a = math.radians(360.0 * k / 14)
        s = s.cut(Cyl(3.2, 8, (30.5 * math.cos(a), 30.5 * math.sin(a), 0)))
    s = s.makeFillet(0.8, EdgesWhere(s, lambda e: IsLine(e, (0, 0, 1))))
    s = s.makeChamfer(0.6, EdgesWhere(s, lambda e: AtZ(e, 0) or AtZ(e, 8)))
    hub = Cyl(12, 6, (0, 0, 8))
    hub = hub.makeChamfer(1.0 * Tan(30), 1.0, EdgesWhere(hub, lambda e: AtZ(e, 14)))
    s = s.fuse(hub).removeSplitter()
    return s.cut(Cyl(6, 14)).cut(Box(3, 4, 14, (5, -2, 0))).removeSplitter()


def SlottedAngle():
    # A machined angle bracket: a base with two long through slots, an
    # upright with a through pocket whose corners are r3 (tangent) and
    # whose rim is chamfered 0.6 on the outside, the heel chamfered 2 at
    # 45 deg, the inner corner filleted r3, the upright's top corners cut
    # at 30 deg.
    b = Box(60, 50, 6).fuse(Box(60, 6, 44, (0, 0, 6))).removeSplitter()
    b = b.makeFillet(3.0, EdgesWhere(b, lambda e: IsLine(e, (1, 0, 0)) and
                                     Near(e.BoundBox.YMin, 6) and Near(e.BoundBox.ZMin, 6)))
    b = b.makeChamfer(2.0, EdgesWhere(b, lambda e: IsLine(e, (1, 0, 0)) and
                                      Near(e.BoundBox.YMin, 0) and Near(e.BoundBox.ZMin, 0)))
    b = b.cut(Stadium(14, 46, 22, 3.5, 0, 6)).cut(Stadium(14, 46, 38, 3.5, 0, 6))
    pocket = Box(30, 8, 18, (15, -1, 20))
    pocket = pocket.makeFillet(3.0, EdgesWhere(pocket, lambda e: IsLine(e, (0, 1, 0))))
    b = b.cut(pocket)
    b = b.makeChamfer(0.6, EdgesWhere(b, lambda e: Near(e.BoundBox.YMin, 0) and
                                      Near(e.BoundBox.YMax, 0) and e.BoundBox.ZMin > 19 and
                                      e.BoundBox.ZMax < 39 and e.BoundBox.XMin > 14))
    for x0, x1 in ((0, 12), (60, 48)):
        cut = Part.Face(Part.makePolygon([V(x0, -1, 50), V(x0, -1, 50 - 12 * Tan(30)),
                                          V(x1, -1, 50), V(x0, -1, 50)])).extrude(V(0, 8, 0))
        b = b.cut(cut)
    return b.removeSplitter()


def ReliefPin():
    # A turned pin: a shoulder with a rounded relief groove (a torus r0.8
    # cut where the pin meets the shoulder face: an undercut), a ring
    # groove, a 15-deg lead chamfer and a 45-deg one, a head with a 30-deg
    # chamfer, a cross hole through the pin.
    p = RevolveZ([(0, 0), (6 - 1.5 * Tan(15), 0), (6, 1.5), (6, 30), (10 - 0.8, 30),
                  (10, 30.8), (10, 38 - 0.6 * Tan(60)), (10 - 0.6, 38), (0, 38)])
    p = p.cut(Part.makeTorus(6.0, 0.8, V(0, 0, 30)))
    p = p.cut(RevolveZ([(5.0, 10), (7, 10), (7, 11.6), (5.0, 11.6)]))
    p = p.makeChamfer(0.5, EdgesWhere(p, lambda e: IsCircle(e, 5.0)))
    return p.cut(Cyl(1.5, 14, (-7, 0, 20), (1, 0, 0))).removeSplitter()


def ChamferedHousing():
    # A die-cast housing: a box whose vertical edges are filleted r6, its
    # top edges chamfered 1.5 (the chamfer runs round the fillets: conical
    # chamfer faces meeting the flat ones tangentially), a cavity from below
    # with r4 corners, a round boss on the top filleted r1 at its root and
    # chamfered 0.8 at its top, a bore.
    h = Box(64, 44, 30, (-32, -22, 0))
    h = h.makeFillet(6.0, EdgesWhere(h, lambda e: IsLine(e, (0, 0, 1))))
    h = h.makeChamfer(1.5, EdgesWhere(h, lambda e: AtZ(e, 30)))
    cav = Box(56, 36, 26, (-28, -18, 0))
    cav = cav.makeFillet(4.0, EdgesWhere(cav, lambda e: IsLine(e, (0, 0, 1))))
    h = h.cut(cav)
    boss = Cyl(10, 8, (0, 0, 30))
    h = h.fuse(boss).removeSplitter()
    h = h.makeFillet(1.0, EdgesWhere(h, lambda e: IsCircle(e, 10) and AtZ(e, 30)))
    h = h.makeChamfer(0.8, EdgesWhere(h, lambda e: IsCircle(e, 10) and AtZ(e, 38)))
    return h.cut(Cyl(5, 40)).removeSplitter()


def BlendCorner():
    # A block with one vertical edge filleted r6 and the top edge chain
    # round it filleted r4 (a r4 blend rolling round a r6 fillet: tangent
    # everywhere, no features), the other two top edges chamfered 1 (the
    # chamfers meet the r4 fillet's ends in curved creases), a flat-bottomed
    # blind hole in the top.
    b = Box(50, 40, 30)
    b = b.makeFillet(6.0, EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1)) and
                                     Near(e.BoundBox.XMin, 50) and Near(e.BoundBox.YMin, 40)))
    b = b.makeFillet(4.0, EdgesWhere(b, lambda e: IsLine(e, (1, 0, 0)) and
                                     Near(e.BoundBox.YMin, 40) and AtZ(e, 30)))
    b = b.makeChamfer(1.0, EdgesWhere(b, lambda e: IsLine(e) and AtZ(e, 30) and
                                      (Near(e.BoundBox.XMax, 0) or Near(e.BoundBox.YMax, 0))))
    return b.cut(Cyl(6, 12, (18, 16, 18))).removeSplitter()


def SpotfacedFlange():
    # A weld-neck flange: a disc with a raised face 1.5 high below, its
    # outer bottom edge chamfered 1, eight bolt holes on a circle with 1 mm
    # spot faces on the back, a neck tapering at 7 deg to a 30-deg weld
    # bevel, the bore chamfered 1 where it leaves the raised face.
    z1 = 10 + 2.5 / Tan(7)
    f = RevolveZ([(12, -1.5), (25, -1.5), (25, 0), (41, 0), (42, 1), (42, 10), (18, 10),
                  (15.5, z1), (13, z1 + 2.5 * Tan(30)), (12, z1 + 2.5 * Tan(30))])
    for k in range(8):
        a = math.radians(45 * k + 22.5)
        x, y = 33 * math.cos(a), 33 * math.sin(a)
        f = f.cut(Cyl(3.5, 12, (x, y, -1))).cut(Cyl(6.0, 1.0, (x, y, 9)))
    return f.makeChamfer(1.0, EdgesWhere(f, lambda e: IsCircle(e, 12) and
                                         AtZ(e, -1.5))).removeSplitter()


def TaperGib():
    # A taper gib for a slide: a bar whose top falls at 8 deg along its
    # length (an 8-deg crease with the flat head), a T slot along its
    # underside, a 45-deg chamfer on the head's top edge, an adjusting slot
    # through the head into the T slot.
    pts = [(0, 0), (80, 0), (80, 18 - 60 * Tan(8)), (20, 18), (0, 18)]
    g = Part.Face(Part.makePolygon([V(x, 0, z) for x, z in pts] + [V(0, 0, 0)]))
    g = g.extrude(V(0, 30, 0))
    g = g.makeChamfer(2.0, EdgesWhere(g, lambda e: IsLine(e, (0, 1, 0)) and
                                      AtZ(e, 18) and Near(e.BoundBox.XMin, 0)))
    g = g.cut(Box(82, 8, 4, (-1, 11, 0))).cut(Box(82, 16, 3, (-1, 7, 4)))
    slot = Stadium(6, 14, 15, 2.5, 0, 20)
    slot.rotate(V(10, 15, 0), V(0, 0, 1), 90)
    return g.cut(slot).removeSplitter()


def SnailCam():
    # A snail cam: a spiral outline (a B-spline, radius 16 -> 28 over a
    # turn) closed by a radial drop face, its top and bottom outlines
    # chamfered 0.6, a hub with a radial set-screw hole (saddle curves into
    # the hub), a bore.
    pts = []
    for k in range(49):
        t = 2 * math.pi * k / 48 * 0.97
        r = 16 + 12 * t / (2 * math.pi * 0.97)
        pts.append(V(r * math.cos(t), r * math.sin(t), 0))
    spline = Part.BSplineCurve()
    spline.interpolate(pts)
    wire = Part.Wire([spline.toShape(), Part.makeLine(pts[-1], pts[0])])
    c = Part.Face(wire).extrude(V(0, 0, 10))
    c = c.makeChamfer(0.6, EdgesWhere(c, lambda e: AtZ(e, 0) or AtZ(e, 10)))
    c = c.fuse(Cyl(9, 8, (0, 0, 10))).removeSplitter()
    c = c.cut(Cyl(5, 18)).cut(Cyl(1.6, 10, (0, 0, 14), (1, 0, 0)))
    return c.removeSplitter()


def EmbossedPanel():
    # A 1.5 mm sheet panel: two round embosses (a frustum with 30-deg walls
    # pressed up 3 mm: 30-deg circles at both rims, inside and out), a
    # louvre (a half-round hood over a slot, open at its ends), a hole in
    # one emboss, the corners rounded r5.
    t = 1.5
    p = Box(90, 60, t)
    p = p.makeFillet(5.0, EdgesWhere(p, lambda e: IsLine(e, (0, 0, 1))))
    run, d = 3.0 / Tan(30), t * Tan(15)
    for x, y in ((22, 30), (50, 30)):
        p = p.fuse(Part.makeCone(12, 12 - run, 3.0, V(x, y, t))).removeSplitter()
        p = p.cut(Part.makeCone(12 - d, 12 - d - run, 3.0, V(x, y, 0)))
    p = p.cut(Cyl(2.5, 10, (50, 30, -1)))
    hood = Cyl(4.0, 16, (66, 30, t), (1, 0, 0)).cut(Cyl(4.0 - t, 16, (66, 30, t), (1, 0, 0)))
    hood = hood.common(Box(16, 10, 5, (66, 25, t)))
    p = p.cut(Box(16, 2 * (4.0 - t), 3, (66, 30 - (4.0 - t), -1))).fuse(hood)
    return p.removeSplitter()


def Nozzle():
    # A turned spray nozzle: a tip whose end is a sphere cap (meeting the
    # tip cylinder at 35 deg), an outside cone at 20 deg to the axis into
    # a body with two wrench flats (30 deg to it), inside a 60-deg
    # convergent bore into a throat through the cap, the inlet chamfered.
    z2 = 6 + 6.5 / Tan(20)
    body = RevolveZ([(0, -1), (4.5, -1), (4.5, 6), (11, z2), (11, z2 + 10), (0, z2 + 10)])
    rs = 4.5 / math.sin(math.radians(55))
    tip = Part.makeSphere(rs, V(0, 0, rs))
    body = body.cut(Cyl(4.6, rs + 1, (0, 0, -1.5)).cut(tip))
    top = z2 + 10
    body = body.cut(Box(20, 24, 8, (9.5, -12, top - 8))).cut(Box(20, 24, 8, (-29.5, -12, top - 8)))
    zc = top - 10
    body = body.cut(RevolveZ([(0, top + 1), (0, zc - 4.7 / Tan(30)), (0.8, zc - 4.7 / Tan(30)),
                              (5.5, zc), (5.5, top + 1)]))
    body = body.cut(Cyl(0.8, zc, (0, 0, -1)))
    body = body.makeChamfer(0.8, EdgesWhere(body, lambda e: IsCircle(e, 5.5) and AtZ(e, top)))
    return body.removeSplitter()


def BallStud():
    # A ball stud: a sphere r8 with a flat ground on top (a 35-deg circle),
    # a neck r4 into the sphere (a 60-deg circle), a round collar with two
    # wrench flats and a 45-deg chamfer, a shank with a ring groove and a
    # 30-deg end chamfer.
    s = Part.makeSphere(8.0, V(0, 0, 40))
    s = s.cut(Box(20, 20, 10, (-10, -10, 40 + 8 * math.cos(math.radians(35)))))
    s = s.fuse(Cyl(4, 10, (0, 0, 28)))
    collar = Cyl(10, 6, (0, 0, 22))
    collar = collar.makeChamfer(1.0, EdgesWhere(collar, IsCircle))
    collar = collar.cut(Box(20, 6, 6, (-10, 8, 22))).cut(Box(20, 6, 6, (-10, -14, 22)))
    s = s.fuse(collar).fuse(Cyl(5, 22)).removeSplitter()
    s = s.cut(RevolveZ([(4.2, 6), (6, 6), (6, 7.5), (4.2, 7.5)]))
    return s.makeChamfer(1.0 * Tan(30), 1.0, EdgesWhere(
        s, lambda e: IsCircle(e, 5) and AtZ(e, 0))).removeSplitter()


PARTS = [
    ("sprocket", Sprocket),
    ("slotted_angle", SlottedAngle),
    ("relief_pin", ReliefPin),
    ("chamfered_housing", ChamferedHousing),
    ("blend_corner", BlendCorner),
    ("spotfaced_flange", SpotfacedFlange),
    ("taper_gib", TaperGib),
    ("snail_cam", SnailCam),
    ("embossed_panel", EmbossedPanel),
    ("nozzle", Nozzle),
    ("ball_stud", BallStud),
]
