# The parts of the fourth CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout4.py meshes
# them. None is like a part of ../kernel_exports, ../cad_holdout or
# ../cad_holdout3.
import math

import FreeCAD as App
import Part
from brep_truth import Box, Cyl, EdgesWhere, IsCircle, IsLine

V = App.Vector


def Near(a, b):
    return abs(a - b) < 1e-6


def AtZ(e, z):
    return Near(e.BoundBox.ZMin, z) and Near(e.BoundBox.ZMax, z)


def Prism(points, h, z0=0.0):
    """A solid extruded along z from a closed polygon of (x, y) points."""
    wire = Part.makePolygon([V(x, y, z0) for x, y in points] + [V(*points[0], z0)])
    return Part.Face(wire).extrude(V(0, 0, h))


def BearingHousing():
    # A pillow-block bearing housing: a base with two bolt holes and 45-deg
    # chamfered ends, a round body whose bore holds a spherical seat (the
    # sphere meets the two end bores in circles at about 30 deg), a grease
    # hole drilled into the sphere from the top.
    base = Box(90, 30, 12, (-45, -15, 0))
    base = base.makeChamfer(4.0, EdgesWhere(base, lambda e: IsLine(e, (0, 1, 0)) and
                                            Near(e.BoundBox.ZMin, 12)))
    body = Cyl(22, 30, (0, -15, 32), (0, 1, 0))
    h = base.fuse([body, Box(44, 30, 20, (-22, -15, 12))]).removeSplitter()
    h = h.cut(Part.makeSphere(17, V(0, 0, 32)))
    h = h.cut(Cyl(14.7, 30, (0, -15, 32), (0, 1, 0)))
    h = h.cut(Cyl(2.0, 20, (0, 0, 40)))
    for x in (-35, 35):
        h = h.cut(Cyl(4.5, 12, (x, 0, 0)))
    return h.removeSplitter()


def PocketPlate():
    # A machined plate with a rectangular pocket whose corners carry drilled
    # reliefs (dog-bone circles that cut into the walls: creases where the
    # relief cylinders meet the walls and the floor), a through slot in the
    # floor and a 60-deg chamfer (30 deg off the top) round the plate.
    p = Box(100, 70, 14)
    top = EdgesWhere(p, lambda e: AtZ(e, 14))
    p = p.makeChamfer(1.0, 1.0 * math.tan(math.radians(60)), top)
    pocket = Box(60, 40, 8, (20, 15, 6))
    for x, y in ((20, 15), (80, 15), (20, 55), (80, 55)):
        pocket = pocket.fuse(Cyl(3, 8, (x, y, 6)))
    p = p.cut(pocket.removeSplitter())
    return p.cut(Box(30, 6, 6, (35, 32, 0))).removeSplitter()


def LoftedHandle():
    # A cabinet pull: a grip lofted through five ellipses, arched, its ends
    # entering the sides of two round feet (curved creases of 29-45 deg
    # where the loft meets the cylinders), the feet chamfered below and
    # drilled.
    secs = []
    for x, a, b, z in ((-40, 6, 4, 14), (-20, 5, 3.5, 19), (0, 4, 3, 21), (20, 5, 3.5, 19),
                       (40, 6, 4, 14)):
        e = Part.Ellipse(V(x, 0, z), a, b)
        e.Axis = V(1, 0, 0)
        e.XAxis = V(0, 1, 0)
        secs.append(Part.Wire(e.toShape()))
    h = Part.makeLoft(secs, True, False)
    for x in (-40, 40):
        foot = Cyl(7, 24, (x, 0, 0))
        h = h.fuse(foot.makeChamfer(1.0, EdgesWhere(foot, lambda e: AtZ(e, 0))))
    h = h.removeSplitter()
    for x in (-40, 40):
        h = h.cut(Cyl(2.5, 10, (x, 0, 0)))
    return h


def Thumbscrew():
    # A knurl-free thumbscrew, revolved about x: a domed head (a sphere cap
    # meeting the head's side at 44 deg), a 20-deg chamfer under the head
    # (creases of 20 and 70 deg), a shoulder, a shank with a 45-deg end
    # chamfer and a rectangular undercut.
    r, cx = 58 / 3.0, 80 / 3.0  # the dome's sphere: through (40, 14), (46, 0)
    c20 = 2 * math.tan(math.radians(20))
    pts = [(0, 0), (0, 2), (1, 3), (22, 3), (22, 2.5), (24, 2.5), (24, 3), (28, 3),
           (28, 5), (32, 5), (32, 12), (32 + c20, 14), (40, 14)]
    segs = [Part.makeLine(V(a[0], a[1], 0), V(b[0], b[1], 0)) for a, b in zip(pts, pts[1:])]
    mid = V(cx + r * math.cos(math.radians(20)), r * math.sin(math.radians(20)), 0)
    segs.append(Part.Arc(V(40, 14, 0), mid, V(46, 0, 0)).toShape())
    segs.append(Part.makeLine(V(46, 0, 0), V(0, 0, 0)))
    return Part.Face(Part.Wire(segs)).revolve(V(0, 0, 0), V(1, 0, 0), 360)


def SlantedBracket():
    # A bracket: a base plate and an upright whose top is cut by a face
    # slanted 35 deg, the upright's vertical outer edges blended r3, a hole
    # through the slanted face (an ellipse-like crease at 90 and one at
    # 55 deg), two base holes, a r2 fillet in the base-upright corner.
    base = Box(60, 40, 8)
    up = Box(12, 40, 45, (0, 0, 8))
    b = base.fuse(up).removeSplitter()
    b = b.makeFillet(2.0, EdgesWhere(b, lambda e: IsLine(e, (0, 1, 0)) and
                                     Near(e.BoundBox.XMin, 12) and AtZ(e, 8)))
    b = b.makeFillet(3.0, EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1)) and
                                     Near(e.BoundBox.XMin, 0) and e.Length > 40))
    cut = Box(40, 60, 40, (0, -10, 0))
    cut.rotate(V(0, 0, 0), V(0, 1, 0), -35)
    cut.translate(V(0, 0, 40))
    b = b.cut(cut)
    b = b.cut(Cyl(3, 30, (-5, 20, 36), (1, 0, 0)))
    for y in (10, 30):
        b = b.cut(Cyl(3.5, 8, (40, y, 0)))
    return b.removeSplitter()


def DovetailSlide():
    # A dovetail slide: a base rail with a 60-deg dovetail (creases at 60
    # and 120 deg), a carriage... kept as one part: the rail, its dovetail
    # undercut, 45-deg end chamfers on the dovetail top, counterbored
    # mounting holes in the base flanges.
    t60 = 1 / math.tan(math.radians(60))
    prof = [(-30, 0), (30, 0), (30, 8), (12 + 10 * t60, 8), (12, 18), (-12, 18),
            (-12 - 10 * t60, 8), (-30, 8)]
    rail = Part.Face(Part.makePolygon([V(x, 0, z) for x, z in prof] + [V(-30, 0, 0)]))
    rail = rail.extrude(V(0, 80, 0))
    rail = rail.makeChamfer(1.5, EdgesWhere(rail, lambda e: IsLine(e, (1, 0, 0)) and
                                            AtZ(e, 18)))
    for y in (15, 65):
        for x in (-22, 22):
            rail = rail.cut(Cyl(2.5, 8, (x, y, 0))).cut(Cyl(4.5, 3, (x, y, 5)))
    return rail.removeSplitter()


def Cam():
    # A plate cam: a non-circular (B-spline) profile, a hub boss with a
    # bore and a keyway, the profile's top edge chamfered 1 at 45 deg.
    pts = []
    for k in range(36):
        t = 2 * math.pi * k / 36
        r = 25 + 8 * max(0.0, math.cos(t)) ** 2 - 2 * math.sin(2 * t) * 0.5
        pts.append(V(r * math.cos(t), r * math.sin(t), 0))
    bs = Part.BSplineCurve()
    bs.interpolate(pts, PeriodicFlag=True)
    plate = Part.Face(Part.Wire(bs.toShape())).extrude(V(0, 0, 10))
    plate = plate.makeChamfer(1.0, EdgesWhere(plate, lambda e: AtZ(e, 10)))
    cam = plate.fuse(Cyl(10, 6, (0, 0, 10))).removeSplitter()
    cam = cam.cut(Cyl(5, 16)).cut(Box(3, 4, 16, (-1.5, 4, 0)))
    return cam.removeSplitter()


def PolygonFlange():
    # An octagonal flange: its top edges chamfered at 20 deg (2 mm wide,
    # 0.73 mm deep: creases of 20 and 70 deg), a hub with a 30-deg chamfer,
    # a bore, six bolt holes on a bolt circle.
    r = 40 / math.cos(math.radians(22.5))
    oct_ = [(r * math.cos(math.radians(22.5 + 45 * k)),
             r * math.sin(math.radians(22.5 + 45 * k))) for k in range(8)]
    f = Prism(oct_, 10)
    f = f.makeChamfer(2.0 * math.tan(math.radians(20)), 2.0,
                      EdgesWhere(f, lambda e: AtZ(e, 10)))
    hub = Cyl(20, 12, (0, 0, 10))
    hub = hub.makeChamfer(1.5 * math.tan(math.radians(30)), 1.5,
                          EdgesWhere(hub, lambda e: AtZ(e, 22)))
    f = f.fuse(hub).removeSplitter().cut(Cyl(12, 22))
    for k in range(6):
        a = math.radians(60 * k)
        x, y = 31 * math.cos(a), 31 * math.sin(a)
        f = f.cut(Cyl(3, 10, (x, y, 0)))
    return f.removeSplitter()


def PipeCross():
    # A pipe cross: a main pipe (R 10) and a crossing branch (R 7) filleted
    # r1.5 where they meet (tangent: no feature), both bored through (the
    # bores meet in saddle curves of 53-90 deg), every outer end chamfered
    # 1 at 45 deg.
    main = Cyl(10, 70, (-35, 0, 0), (1, 0, 0))
    branch = Cyl(7, 50, (0, 0, -25), (0, 0, 1))
    c = main.fuse(branch).removeSplitter()
    c = c.makeFillet(1.5, EdgesWhere(c, lambda e: not IsCircle(e)))
    c = c.makeChamfer(1.0, EdgesWhere(c, IsCircle))
    c = c.cut(Cyl(7.5, 70, (-35, 0, 0), (1, 0, 0))).cut(Cyl(4.5, 50, (0, 0, -25)))
    return c.removeSplitter()


def DraftedBlock(inset0, z0, z1, size=(70, 50), r=6.0):
    """A block of plane walls drafted 4 deg, inset by inset0 at z0 (more
    above), its vertical corners filleted r. OCC's wedge has its height
    along y, hence the turn."""
    d0 = inset0
    d1 = inset0 + (z1 - z0) * math.tan(math.radians(4))
    x, y = size
    w = Part.makeWedge(d0, 0, -y + d0, -y + d1, d1, x - d0, z1 - z0, -d0, -d1, x - d1)
    w.rotate(V(0, 0, 0), V(1, 0, 0), 90)
    w.translate(V(0, 0, z0))
    return w.makeFillet(r, EdgesWhere(w, lambda e: not AtZ(e, z0) and not AtZ(e, z1)))


def DraftedShell():
    # A moulded cover shell, open below: walls drafted 4 deg (94-deg top
    # creases), drafted corners r6 outside and r4 inside (tangent), walls
    # 2 thick, a lip stepped into the open rim's inside, a drafted screw
    # boss inside, drilled. (Cut from two blocks, not OCC's makeThickness,
    # whose 1e-3 mm tolerances put B-rep vertices off their edges.)
    t4 = math.tan(math.radians(4))
    s = DraftedBlock(0.0, 0, 20).cut(DraftedBlock(2.0 - t4, -1, 18, r=4.0))
    lip = Box(68, 48, 1.5, (1, 1, 0))
    s = s.cut(lip.makeFillet(5.0, EdgesWhere(lip, lambda e: IsLine(e, (0, 0, 1)))))
    boss = Part.makeCone(4, 3.5, 18, V(35, 25, 0))
    s = s.fuse(boss).removeSplitter()
    return s.cut(Cyl(1.5, 16, (35, 25, 0))).removeSplitter()


def GussetedAngle():
    # A gusseted angle bracket: two 6 mm legs, three triangular gussets
    # whose sloped edges are chamfered 1 (45 deg), the outer heel chamfered
    # 3, slotted holes in both legs.
    a = Box(60, 50, 6).fuse(Box(60, 6, 50)).removeSplitter()
    a = a.makeChamfer(3.0, EdgesWhere(a, lambda e: IsLine(e, (1, 0, 0)) and
                                      Near(e.BoundBox.YMin, 0) and
                                      Near(e.BoundBox.ZMin, 0)))
    for x in (0, 27, 54):
        g = Part.Face(Part.makePolygon([V(x, 6, 6), V(x, 40, 6), V(x, 6, 40),
                                        V(x, 6, 6)])).extrude(V(6, 0, 0))
        g = g.makeChamfer(1.0, EdgesWhere(g, lambda e: IsLine(e) and not
                                          IsLine(e, (1, 0, 0)) and e.Length > 40))
        a = a.fuse(g)
    a = a.removeSplitter()
    for x in (15, 45):
        slot = Box(8, 5, 6, (x - 4, 32.5, 0)).fuse([Cyl(2.5, 6, (x - 4, 35, 0)),
                                                     Cyl(2.5, 6, (x + 4, 35, 0))])
        a = a.cut(slot.removeSplitter())
        a = a.cut(Cyl(3, 6, (x, 0, 32), (0, 1, 0)))
    return a.removeSplitter()


PARTS = [
    ("bearing_housing", BearingHousing),
    ("pocket_plate", PocketPlate),
    ("lofted_handle", LoftedHandle),
    ("thumbscrew", Thumbscrew),
    ("slanted_bracket", SlantedBracket),
    ("dovetail_slide", DovetailSlide),
    ("cam", Cam),
    ("polygon_flange", PolygonFlange),
    ("pipe_cross", PipeCross),
    ("drafted_shell", DraftedShell),
    ("gusseted_angle", GussetedAngle),
]
