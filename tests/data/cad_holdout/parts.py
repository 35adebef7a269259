# The parts of the CAD holdout set, built with FreeCAD's OpenCASCADE kernel.
# Each function returns one valid solid; make_cad_holdout.py meshes them.
import math

import FreeCAD as App
import Part
from brep_truth import Box, Cyl, EdgesWhere, IsCircle, IsLine

V = App.Vector


def AtZ(e, z):
    return abs(e.BoundBox.ZMin - z) < 1e-6 and abs(e.BoundBox.ZMax - z) < 1e-6


def Revolve(pts, axis=(1, 0, 0)):
    """A solid revolved about the x axis from a closed (x, r) polyline."""
    wire = Part.makePolygon([V(x, y, 0) for x, y in pts])
    return Part.Face(wire).revolve(V(0, 0, 0), V(*axis), 360)


def Slot(x0, x1, y, r, z0, h):
    """A stadium-shaped slot from x0 to x1 (end centres), width 2 r."""
    s = Box(x1 - x0, 2 * r, h, (x0, y - r, z0))
    return s.fuse(Cyl(r, h, (x0, y, z0))).fuse(Cyl(r, h, (x1, y, z0))).removeSplitter()


def RibbedBracket():
    # A base plate with an upright, two ribs, a slot and two counterbored
    # holes, a hole through the upright; the plate's outer corners filleted
    # r3, the upright's top chamfered 1.5, the ribs' roots filleted r1.5.
    b = Box(70, 44, 6).fuse(Box(6, 44, 36)).removeSplitter()
    for y in (6, 34):
        rib = Part.Face(Part.makePolygon([V(6, y, 6), V(40, y, 6), V(6, y, 30),
                                          V(6, y, 6)])).extrude(V(0, 4, 0))
        b = b.fuse(rib)
    b = b.removeSplitter()
    roots = EdgesWhere(b, lambda e: IsLine(e) and (
        (IsLine(e, (1, 0, 0)) and AtZ(e, 6)) or
        (IsLine(e, (0, 0, 1)) and abs(e.BoundBox.XMax - 6) < 1e-6 and e.BoundBox.ZMin > 5.9))
        and min(abs(e.BoundBox.YMin - y) for y in (6, 10, 34, 38)) < 1e-6)
    b = b.makeFillet(1.5, roots)
    b = b.makeFillet(3.0, EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1)) and
                                abs(e.BoundBox.XMin - 70) < 1e-6))
    b = b.makeChamfer(1.5, EdgesWhere(b, lambda e: IsLine(e, (0, 1, 0)) and AtZ(e, 36)))
    for y in (12, 32):
        b = b.cut(Cyl(2.5, 6, (58, y, 0))).cut(Cyl(4.5, 2.5, (58, y, 3.5)))
    b = b.cut(Slot(20, 34, 22, 3, 0, 6))
    return b.cut(Cyl(3, 6, (0, 22, 24), (1, 0, 0)))


def CrossDrilledTube():
    # A tube (R 14, bore 9) with two radial holes through its cylindrical
    # wall, one chamfered end and one plain.
    t = Cyl(14, 60, axis=(1, 0, 0)).cut(Cyl(9, 60, axis=(1, 0, 0)))
    t = t.cut(Cyl(4, 30, (20, 0, -15)))
    t = t.cut(Cyl(2.5, 30, (42, -15, 0), (0, 1, 0)))
    ends = EdgesWhere(t, lambda e: IsCircle(e, 14) and e.BoundBox.XMin > 59)
    return t.makeChamfer(1.0, ends)


def GroovedShaft():
    # A shaft with a rectangular retaining-ring groove, a 60-degree V groove,
    # an open keyway run out at one end, and end chamfers.
    s = Revolve([(0, 0), (0, 10), (24, 10), (24, 8.8), (26, 8.8), (26, 10),
                 (40, 10), (42, 10 - 2 * math.tan(math.radians(60))), (44, 10),
                 (80, 10), (80, 0), (0, 0)])
    s = s.cut(Box(30, 6, 4, (55, -3, 7)))
    ends = EdgesWhere(s, lambda e: IsCircle(e, 10) and (e.BoundBox.XMin < 1e-6 or
                                                   e.BoundBox.XMin > 79.9))
    return s.makeChamfer(0.8, ends)


def Gear():
    # A 16-tooth wheel: tooth flanks are arcs, tips and roots arcs of the
    # tip and root circles; a bore with a keyway, the bore's rims chamfered.
    z, rt, rr = 16, 24.0, 19.0
    edges = []
    pitch = 2 * math.pi / z

    def P(r, a):
        return V(r * math.cos(a), r * math.sin(a), 0)
    for i in range(z):
        a0 = i * pitch
        a = [a0, a0 + 0.18 * pitch, a0 + 0.32 * pitch, a0 + 0.68 * pitch, a0 + 0.82 * pitch]
        edges.append(Part.Arc(P(rr, a[0]), P(rr, (a[0] + a[1]) / 2), P(rr, a[1])).toShape())
        edges.append(Part.Arc(P(rr, a[1]), P(0.5 * (rr + rt), a[1] + 0.04 * pitch),
                              P(rt, a[2])).toShape())
        edges.append(Part.Arc(P(rt, a[2]), P(rt, 0.5 * pitch + a0), P(rt, a[3])).toShape())
        edges.append(Part.Arc(P(rt, a[3]), P(0.5 * (rr + rt), a[4] - 0.04 * pitch),
                              P(rr, a[4])).toShape())
        edges.append(Part.Arc(P(rr, a[4]), P(rr, (a[4] + a0 + pitch) / 2),
                              P(rr, a0 + pitch)).toShape())
    g = Part.Face(Part.Wire(edges)).extrude(V(0, 0, 10))
    g = g.cut(Cyl(6, 10)).cut(Box(3, 4, 10, (5, -2, 0))).removeSplitter()
    return g.makeChamfer(0.6, EdgesWhere(g, lambda e: IsCircle(e, 6)))


def ShelledHousing():
    # An open box, vertical edges filleted r6 and bottom edges r3, shelled
    # to 2 mm walls, with two mounting bosses inside and a cable hole.
    b = Box(60, 40, 30)
    b = b.makeFillet(6.0, EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1))))
    b = b.makeFillet(3.0, EdgesWhere(b, lambda e: AtZ(e, 0)))
    top = [f for f in b.Faces if abs(f.BoundBox.ZMin - 30) < 1e-6 and
           abs(f.BoundBox.ZMax - 30) < 1e-6]
    h = b.makeThickness(top, -2.0, 1e-3)
    for x in (14, 46):
        h = h.fuse(Cyl(4, 20, (x, 20, 2))).removeSplitter()
        h = h.cut(Cyl(1.6, 20, (x, 20, 4)))
    return h.cut(Cyl(5, 6, (-1, 20, 15), (1, 0, 0)))


def ConeTransition():
    # Revolved: a cylinder runs into a cone through a tangent r8 round (no
    # feature), the cone meets a smaller cylinder at a 20-degree crease (a
    # feature) and that ends on a face with a 30-degree chamfer.
    half = math.radians(20)  # cone half angle
    r0, r1 = 16.0, 8.0
    # A tangent round from the r0 cylinder into the cone: centre below.
    rf = 8.0
    cx, cy = 20.0, r0 - rf
    ex, ey = cx + rf * math.sin(half), cy + rf * math.cos(half)
    arc = Part.Arc(V(cx, r0, 0), V(cx + rf * math.sin(half / 2), cy + rf * math.cos(half / 2), 0),
                   V(ex, ey, 0))
    xc = ex + (ey - r1) / math.tan(half)
    c = 1.0
    pts = [V(xc + 30, r1 - c * math.tan(math.radians(30)), 0), V(xc + 30, 0, 0)]
    wire = Part.Wire([Part.makeLine(V(0, 0, 0), V(0, r0, 0)), Part.makeLine(V(0, r0, 0), V(cx, r0, 0)),
                      arc.toShape(), Part.makeLine(V(ex, ey, 0), V(xc, r1, 0)),
                      Part.makeLine(V(xc, r1, 0), V(xc + 30 - c, r1, 0)),
                      Part.makeLine(V(xc + 30 - c, r1, 0), pts[0]),
                      Part.makeLine(pts[0], pts[1]), Part.makeLine(pts[1], V(0, 0, 0))])
    return Part.Face(wire).revolve(V(0, 0, 0), V(1, 0, 0), 360)


def DomedCylinder():
    # A cylinder with a hemispherical dome on top (tangent: no feature) and
    # a shallow spherical cap underneath, whose normal at the rim is 65
    # degrees from the axis, so it meets the side at a 25-degree crease.
    r, h = 12.0, 30.0
    body = Cyl(r, h).fuse(Part.makeSphere(r, V(0, 0, h))).removeSplitter()
    a = math.radians(65)
    R = r / math.sin(a)
    cap = Part.makeSphere(R, V(0, 0, R * math.cos(a))).common(Cyl(r, 10, (0, 0, -10)))
    return body.fuse(cap).removeSplitter()


def Pulley():
    # A revolved V-belt pulley: a 38-degree belt groove between two rims,
    # a hub with a bore, a web filleted r2 into the rims and the hub, the
    # rims' outer circles chamfered 0.8.
    t = math.tan(math.radians(19))
    pts = [(0, 6), (0, 12), (8, 12), (8, 22), (2, 22), (2, 30), (6, 30),
           (6 + 7 * t, 23), (14 - 7 * t, 23), (14, 30), (18, 30), (18, 22),
           (12, 22), (12, 12), (20, 12), (20, 6), (0, 6)]
    p = Revolve(pts)
    web = EdgesWhere(p, lambda e: IsCircle(e, 22) and (abs(e.BoundBox.XMin - 8) < 1e-6 or
                                                  abs(e.BoundBox.XMin - 12) < 1e-6))
    p = p.makeFillet(2.0, web)
    return p.makeChamfer(0.8, EdgesWhere(p, lambda e: IsCircle(e, 30) and (
        abs(e.BoundBox.XMin - 2) < 1e-6 or abs(e.BoundBox.XMin - 18) < 1e-6)))


def FilletSizes():
    # A block whose vertical edges have small fillets (r 0.4, far below the
    # mesh size) and whose top edges have large ones (r 10: asked on two,
    # the kernel runs it round the tangent chain), with a pocket in the
    # bottom whose inner edges are filleted r 0.5.
    b = Box(60, 40, 24)
    b = b.makeFillet(0.4, EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1))))
    b = b.makeFillet(10.0, EdgesWhere(b, lambda e: AtZ(e, 24) and IsLine(e, (0, 1, 0))))
    pocket = Box(20, 16, 8, (20, 12, 0))
    pocket = pocket.makeFillet(0.5, EdgesWhere(pocket, lambda e: AtZ(e, 8)))
    return b.cut(pocket).removeSplitter()


def RoofBlock():
    # Shallow creases: a block with a roof of 12-degree slopes (24-degree
    # ridge, 12-degree eaves) and a 15-degree draft on one side.
    s = math.tan(math.radians(12))
    d = 20 * math.tan(math.radians(15))
    prof = [V(0, 0, 0), V(50, 0, 0), V(50 + d, 0, 20), V(25, 0, 20 + 25 * s), V(0, 0, 20),
            V(0, 0, 0)]
    return Part.Face(Part.makePolygon(prof)).extrude(V(0, 30, 0))


PARTS = [
    ("ribbed_bracket", RibbedBracket),
    ("cross_drilled_tube", CrossDrilledTube),
    ("grooved_shaft", GroovedShaft),
    ("gear", Gear),
    ("shelled_housing", ShelledHousing),
    ("cone_transition", ConeTransition),
    ("domed_cylinder", DomedCylinder),
    ("pulley", Pulley),
    ("fillet_sizes", FilletSizes),
    ("roof_block", RoofBlock),
]
