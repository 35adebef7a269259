# The parts of the fifth CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout5.py meshes
# them. None is like a part of ../kernel_exports, ../cad_holdout,
# ../cad_holdout3 or ../cad_holdout4.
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


def RevolveX(pts):
    """A solid revolved about x from a closed (x, r) polygon in z = 0."""
    wire = Part.makePolygon([V(x, r, 0) for x, r in pts] + [V(pts[0][0], pts[0][1], 0)])
    return Part.Face(wire).revolve(V(0, 0, 0), V(1, 0, 0), 360)


def Prism(points, h, z0=0.0):
    """A solid extruded along z from a closed polygon of (x, y) points."""
    wire = Part.makePolygon([V(x, y, z0) for x, y in points] + [V(*points[0], z0)])
    return Part.Face(wire).extrude(V(0, 0, h))


def Stadium(x0, x1, y, r, z0, h):
    """A slot from x0 to x1 (centres of its round ends) at y, radius r."""
    return Box(x1 - x0, 2 * r, h, (x0, y - r, z0)).fuse(
        [Cyl(r, h, (x0, y, z0)), Cyl(r, h, (x1, y, z0))]).removeSplitter()


def GroovedSleeve():
    # A revolved sleeve: outside, a V groove with flanks 30 deg off radial,
    # a dovetail groove whose walls lean 15 deg under the rim (an undercut:
    # creases of 75 and 105 deg), a 10-deg taper and a 60-deg end chamfer;
    # inside, a bore with an internal circlip groove and a 45-deg lead-in.
    t30, t15 = Tan(30), Tan(15)
    c60 = 0.8 * Tan(60)
    return RevolveX([
        (0, 8), (0, 17 - c60), (0.8, 17), (10, 17), (10 + 3 * t30, 14),
        (10 + 6 * t30, 17), (22, 17), (22 - 3 * t15, 14), (28 + 3 * t15, 14),
        (28, 17), (36, 17), (50, 17 - 14 * Tan(10)), (50, 8.8), (49.2, 8),
        (34, 8), (34, 9.2), (31, 9.2), (31, 8)])


def SheetProfile(phis, lengths, t, ri):
    """The closed x-z outline of a sheet of thickness t whose midline runs
    from the origin in straight pieces (directions phis in deg, flat lengths)
    joined by bends of inner radius ri (tangent arcs): a list of edges."""
    rc, h = ri + t / 2, t / 2
    p = V(0, 0, 0)
    sides = {1: [], -1: []}  # left / right offset edges, in order
    for k, (phi, length) in enumerate(zip(phis, lengths)):
        d = V(math.cos(math.radians(phi)), 0, math.sin(math.radians(phi)))
        n = V(-d.z, 0, d.x)
        q = p + d * length
        for s in (1, -1):
            sides[s].append(Part.LineSegment(p + n * (s * h), q + n * (s * h)))
        if k + 1 == len(phis):
            break
        turn = phis[k + 1] - phi
        sg = 1 if turn > 0 else -1
        c = q + n * (sg * rc)
        a0 = q - c
        d1 = V(math.cos(math.radians(phis[k + 1])), 0, math.sin(math.radians(phis[k + 1])))
        n1 = V(-d1.z, 0, d1.x)
        q1 = c - n1 * (sg * rc)
        mid = App.Rotation(V(0, -1, 0), turn / 2).multVec(a0)
        for s in (1, -1):
            r = rc - s * sg * h
            sides[s].append(Part.Arc(c + a0 * (r / rc), c + mid * (r / rc),
                                     c + (q1 - c) * (r / rc)))
        p = q1
    left = [e.toShape() for e in sides[1]]
    right = [e.toShape() for e in sides[-1]]
    start = Part.makeLine(right[0].Vertexes[0].Point, left[0].Vertexes[0].Point)
    end = Part.makeLine(left[-1].Vertexes[-1].Point, right[-1].Vertexes[-1].Point)
    return left + [end] + [e.reversed() for e in reversed(right)] + [start]


def BentBracket():
    # A 2 mm sheet-metal Z bracket with a lip: two 90-deg bends and a 45-deg
    # one (inner radius 1.5, outer 3.5, tangent: no features), a hole and a
    # slot in the flanges, a bend relief notched across the first bend, the
    # lower flange's outer corners rounded r4.
    edges = SheetProfile([0, 90, 0, -45], [24, 22, 18, 8], 2.0, 1.5)
    b = Part.Face(Part.Wire(edges)).extrude(V(0, 36, 0))
    b = b.makeFillet(4.0, EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1)) and
                                     Near(e.BoundBox.XMin, 0)))
    b = b.cut(Cyl(3.0, 4, (10, 18, -2)))
    b = b.cut(Stadium(34, 42, 18, 2.5, 20, 10))
    return b.cut(Box(8, 4, 12, (21, -1, -3))).removeSplitter()


def RibbedCap():
    # A moulded motor end cap: a cup drafted 3 deg outside and in on a base
    # flange, six radial ribs whose tops slope (the rib tops meet the cup in
    # curves), three drafted screw bosses on the flange with chamfered
    # tops and holes, a central bore with a 45-deg chamfer.
    d = Tan(3)
    cup = Part.makeCone(24, 24 - 22 * d, 22, V(0, 0, 0))
    cup = cup.cut(Part.makeCone(21 - 2 * d, 21 - 20 * d, 18, V(0, 0, 0)))
    flange = Cyl(40, 4)
    cap = flange.fuse(cup)
    slope = Part.Face(Part.makePolygon([V(20, -2, 0), V(38, -2, 0), V(38, -2, 7),
                                        V(20, -2, 18 + 2 * 11 / 15.0), V(20, -2, 0)]))
    slope = slope.extrude(V(0, 4, 0))
    for k in range(6):
        rib = Prism([(22, -0.8), (37, -0.8), (37, 0.8), (22, 0.8)], 14, 4).common(slope)
        rib.rotate(V(0, 0, 0), V(0, 0, 1), 60 * k + 30)
        cap = cap.fuse(rib)
    for k in range(3):
        a = math.radians(120 * k)
        x, y = 33 * math.cos(a), 33 * math.sin(a)
        boss = Part.makeCone(5, 5 - 6 * d, 6, V(x, y, 4))
        boss = boss.makeChamfer(0.6, EdgesWhere(boss, lambda e: AtZ(e, 10)))
        cap = cap.fuse(boss)
    cap = cap.removeSplitter()
    for k in range(3):
        a = math.radians(120 * k)
        cap = cap.cut(Cyl(2.2, 10, (33 * math.cos(a), 33 * math.sin(a), 0)))
    cap = cap.cut(Cyl(6, 24))
    cap = cap.makeChamfer(1.0, EdgesWhere(cap, lambda e: IsCircle(e, 6) and AtZ(e, 22)))
    return cap.removeSplitter()


def FlattedShaft():
    # A stepped shaft: a D-flat on the small end (a plane meeting the r8
    # cylinder at 36 deg) ending at a wall, a hole through the flat, a
    # closed (end-milled) keyseat in the large step, a 30-deg end chamfer
    # and a 45-deg one, the shoulder filleted r1 (tangent).
    s = RevolveX([(0, 0), (0, 8 - 0.6 * Tan(30)), (0.6, 8), (30, 8), (30, 11),
                  (69, 11), (70, 10), (70, 0)])
    s = s.makeFillet(1.0, EdgesWhere(s, lambda e: IsCircle(e, 8) and
                                     Near(e.BoundBox.XMin, 30)))
    s = s.cut(Box(18, 20, 5, (-1, -10, 6.5)))
    s = s.cut(Cyl(2.0, 20, (8, 0, -10)))
    return s.cut(Stadium(40, 56, 0, 2.0, 8.5, 5)).removeSplitter()


def Countersink(x, y, top, r_hole, r_top, included_deg, below=False):
    """A through hole with a countersink at z = top, or at z = 0 below."""
    depth = (r_top - r_hole) / Tan(included_deg / 2)
    if below:
        cone = Part.makeCone(r_top, r_hole, depth, V(x, y, 0))
    else:
        cone = Part.makeCone(r_hole, r_top, depth, V(x, y, top - depth))
    return Cyl(r_hole, top, (x, y, 0)).fuse(cone).removeSplitter()


def HoleSizes():
    # A plate with countersinks of 100 and 120 deg in three sizes (one from
    # below), two counterbores of different sizes (the larger's rim
    # chamfered 0.5), a 1.5 mm hole beside a 24 mm bore chamfered 1 at 30
    # deg, the plate's top edges chamfered at 15 deg.
    p = Box(90, 60, 12)
    p = p.makeChamfer(3.0, 3.0 * Tan(15), EdgesWhere(p, lambda e: AtZ(e, 12)))
    p = p.cut(Countersink(12, 12, 12, 2.2, 4.6, 100))
    p = p.cut(Countersink(12, 48, 12, 4.2, 8.5, 120))
    p = p.cut(Countersink(30, 48, 12, 1.6, 3.2, 100, below=True))
    for x, y, r, rc, dc in ((78, 12, 3.3, 5.5, 4.0), (78, 48, 5.5, 9.0, 6.0)):
        p = p.cut(Cyl(r, 12, (x, y, 0))).cut(Cyl(rc, dc, (x, y, 12 - dc)))
    p = p.makeChamfer(0.5, EdgesWhere(p, lambda e: IsCircle(e, 9.0) and AtZ(e, 12)))
    p = p.cut(Cyl(12, 12, (48, 30, 0))).cut(Cyl(0.75, 12, (30, 30, 0)))
    return p.makeChamfer(1.0 * Tan(30), 1.0, EdgesWhere(
        p, lambda e: IsCircle(e, 12) and AtZ(e, 12))).removeSplitter()


def Clevis():
    # A rod-end clevis: a fork whose two prongs end in full rounds, the
    # slot's root filleted r2, a pin hole through both prongs chamfered 0.6,
    # a round stem with two wrench flats (planes meeting the r7 cylinder at
    # 38 deg) and a 45-deg end chamfer.
    body = Box(30, 24, 20, (0, -12, -10)).fuse(Cyl(10, 24, (30, -12, 0), (0, 1, 0)))
    body = body.removeSplitter()
    body = body.cut(Box(30, 10, 30, (14, -5, -15)))
    body = body.makeFillet(2.0, EdgesWhere(body, lambda e: IsLine(e, (0, 0, 1)) and
                                           Near(e.BoundBox.XMin, 14)))
    body = body.cut(Cyl(4, 24, (30, -12, 0), (0, 1, 0)))
    body = body.makeChamfer(0.6, EdgesWhere(body, lambda e: IsCircle(e, 4) and
                                            (Near(abs(e.BoundBox.YMin), 12))))
    stem = Cyl(7, 26, (-26, 0, 0), (1, 0, 0))
    stem = stem.makeChamfer(1.0, EdgesWhere(stem, lambda e: IsCircle(e) and
                                            Near(e.BoundBox.XMin, -26)))
    for y in (5.5, -25.5):
        stem = stem.cut(Box(12, 20, 20, (-20, y, -10)))
    return body.fuse(stem).removeSplitter()


def SnapClip():
    # An injection-moulded clip, walls 1.0-1.2 thick: a base, a short wall
    # and a cantilever arm whose hook has a 30-deg lead-in ramp and a
    # square retention face, the arm and wall roots filleted r0.6, the
    # outer heel rounded r1, a hole in the base.
    pts = [(0, 0), (30, 0), (30, 20), (29.0, 20), (26.5, 20 - 2.5 / Tan(30)),
           (28.8, 20 - 2.5 / Tan(30)), (28.8, 1.2), (1.0, 1.2), (1.0, 8), (0, 8)]
    c = Part.Face(Part.makePolygon([V(x, 0, z) for x, z in pts] + [V(0, 0, 0)]))
    c = c.extrude(V(0, 8, 0))
    c = c.makeFillet(0.6, EdgesWhere(c, lambda e: IsLine(e, (0, 1, 0)) and
                                     AtZ(e, 1.2)))
    c = c.makeFillet(1.0, EdgesWhere(c, lambda e: IsLine(e, (0, 1, 0)) and
                                     AtZ(e, 0) and Near(e.BoundBox.XMin, 30)))
    return c.cut(Cyl(1.5, 2, (14, 4, -0.5))).removeSplitter()


def Manifold():
    # A hydraulic manifold block: a main gallery bored along x with a flat
    # end, a vertical port drilled through it and on to a blind end with a
    # drill point (ground flat at its tip: a 31-deg crease and a 59-deg
    # one), a side port drilled into the gallery (saddle curves; its drill
    # point lies inside the gallery), spot faces
    # 1 deep round the port entries, a 45-deg entry chamfer on the main
    # gallery, the block's edges chamfered 1.
    blk = Box(60, 40, 36)
    blk = blk.makeChamfer(1.0, blk.Edges)
    t59 = Tan(59)

    def Drill(r, depth, at, axis):
        """A 118-deg drill point, ground to a 0.8 mm flat (gmsh's Delaunay
        crowded a true cone apex with hundreds of slivers)."""
        tip = (r - 0.8) / t59
        a = V(*axis)
        return Cyl(r, depth, at, axis).fuse(
            Part.makeCone(r, 0.8, tip, V(*at) + a * depth, a)).removeSplitter()

    blk = blk.cut(Cyl(5, 44, (0, 20, 16), (1, 0, 0)))
    blk = blk.cut(Drill(3.5, 26, (30, 20, 36), (0, 0, -1)))
    blk = blk.cut(Drill(2.5, 20, (38, 40, 16), (0, -1, 0)))
    blk = blk.cut(Cyl(8, 1, (30, 20, 35))).cut(Cyl(6, 1, (38, 39, 16), (0, 1, 0)))
    blk = blk.makeChamfer(1.0, EdgesWhere(blk, lambda e: IsCircle(e, 5) and
                                          Near(e.BoundBox.XMin, 0)))
    return blk.removeSplitter()


def Star():
    # A six-point star wheel: tips filleted r2, valleys r1.5 (tangent), the
    # top edge chain chamfered 1 at 45 deg, the bottom one 0.6 at 30 deg, a
    # hex socket in the top, a bore through.
    pts = []
    for k in range(12):
        r = 30 if k % 2 == 0 else 17
        a = math.radians(30 * k)
        pts.append((r * math.cos(a), r * math.sin(a)))
    s = Prism(pts, 12)
    s = s.makeFillet(2.0, EdgesWhere(s, lambda e: IsLine(e, (0, 0, 1)) and
                                     e.BoundBox.XMax ** 2 + e.BoundBox.YMax ** 2 > 400 and
                                     Near(math.hypot(e.BoundBox.XMin, e.BoundBox.YMin), 30)))
    s = s.makeFillet(1.5, EdgesWhere(s, lambda e: IsLine(e, (0, 0, 1))))
    s = s.makeChamfer(1.0, EdgesWhere(s, lambda e: AtZ(e, 12)))
    s = s.makeChamfer(0.6 * Tan(30), 0.6, EdgesWhere(s, lambda e: AtZ(e, 0)))
    hexr = 5 / math.cos(math.radians(30))
    hexp = [(hexr * math.cos(math.radians(60 * k)), hexr * math.sin(math.radians(60 * k)))
            for k in range(6)]
    return s.cut(Prism(hexp, 5, 7)).cut(Cyl(3, 12)).removeSplitter()


def Handwheel():
    # A knurl-free handwheel: a round rim (a torus, tube r5), five round
    # spokes running into the rim and the hub (saddle curves), a hub with
    # 45-deg chamfered ends, a bore with a keyway.
    rim = Part.makeTorus(32, 5)
    hub = Cyl(9, 16, (0, 0, -8))
    hub = hub.makeChamfer(0.8, EdgesWhere(hub, IsCircle))
    w = rim.fuse(hub)
    for k in range(5):
        a = math.radians(72 * k + 18)
        w = w.fuse(Cyl(3.0, 26, (6 * math.cos(a), 6 * math.sin(a), 0),
                       (math.cos(a), math.sin(a), 0)))
    w = w.removeSplitter()
    return w.cut(Cyl(4, 16, (0, 0, -8))).cut(Box(2.5, 3, 16, (3, -1.5, -8))).removeSplitter()


def Lever():
    # A lever: a plate whose outline is two circles (r12, r8) joined by
    # tangent lines, its top outline filleted r1.5 round the tangent chain,
    # its bottom outline chamfered 0.8 at 45 deg, a raised boss on the big
    # end, bores through both ends, a stadium lightening pocket with a r1
    # floor fillet and a 0.5 chamfer round its top.
    c1, c2, r1, r2 = 0.0, 60.0, 12.0, 8.0
    s = math.asin((r1 - r2) / (c2 - c1))
    p1a = V(c1 + r1 * math.sin(s), r1 * math.cos(s), 0)
    p2a = V(c2 + r2 * math.sin(s), r2 * math.cos(s), 0)
    p1b, p2b = V(p1a.x, -p1a.y, 0), V(p2a.x, -p2a.y, 0)
    wire = Part.Wire([Part.makeLine(p1a, p2a),
                      Part.Arc(p2a, V(c2 + r2, 0, 0), p2b).toShape(),
                      Part.makeLine(p2b, p1b),
                      Part.Arc(p1b, V(c1 - r1, 0, 0), p1a).toShape()])
    lever = Part.Face(wire).extrude(V(0, 0, 8))
    lever = lever.makeChamfer(0.8, EdgesWhere(lever, lambda e: AtZ(e, 0)))
    lever = lever.makeFillet(1.5, EdgesWhere(lever, lambda e: AtZ(e, 8)))
    lever = lever.fuse(Cyl(8, 5, (0, 0, 8))).removeSplitter()
    pocket = Stadium(20, 40, 0, 3.5, 3, 6)
    pocket = pocket.makeFillet(1.0, EdgesWhere(pocket, lambda e: AtZ(e, 3)))
    lever = lever.cut(pocket).cut(Cyl(5, 13)).cut(Cyl(3, 8, (60, 0, 0)))
    return lever.makeChamfer(0.5, EdgesWhere(lever, lambda e: AtZ(e, 8) and
                                             e.BoundBox.XMin > 15 and
                                             e.BoundBox.XMax < 45)).removeSplitter()


PARTS = [
    ("grooved_sleeve", GroovedSleeve),
    ("bent_bracket", BentBracket),
    ("ribbed_cap", RibbedCap),
    ("flatted_shaft", FlattedShaft),
    ("hole_sizes", HoleSizes),
    ("clevis", Clevis),
    ("snap_clip", SnapClip),
    ("manifold", Manifold),
    ("star", Star),
    ("handwheel", Handwheel),
    ("lever", Lever),
]
