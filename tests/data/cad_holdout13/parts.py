# The parts of the thirteenth CAD holdout set, built with FreeCAD's
# OpenCASCADE kernel. Each function returns one valid solid;
# make_cad_holdout13.py meshes them. None is like a part of ../kernel_exports,
# ../cad_holdout, ../cad_holdout3 .. ../cad_holdout12, ../chamfered_blocks or
# ../turned_chamfers. They are part classes a CAD pipeline receives and the
# earlier sets lack: a stud-type cam follower, a pipe saddle clamp with a
# stamped bead, a male-female hex standoff, a die-cast motor end bell, a
# grooved thrust washer, a rod end, an eye bolt, a headed drill bushing, a
# stamped corner brace with a pressed dart and a hub-centric wheel spacer;
# and the places where detectors fail: shallow (15-34 deg) creases, cones
# and chamfers, a sphere and tori meeting planes, drafted walls meeting
# bosses, holes and grooves breaking out through curved faces.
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




def Solid(points_faces):
    """A polyhedron from a list of faces, each a list of corner Vectors."""
    faces = [Part.Face(Part.makePolygon(f + [f[0]])) for f in points_faces]
    return Part.Solid(Part.Shell(faces))


def CamFollower():
    # A stud-type cam follower (track roller): a roller 10 wide whose tread
    # is a sphere r16 about its middle (a crowned tread meeting the side
    # faces at 72 deg), a raised inner-ring face r9 on the stud side, a stud
    # r6 with a thread relief (a 30-deg flank back up to the stud), a 1 x 45
    # end chamfer, a hex socket 4 across flats in the roller's face with a
    # 118-deg drill point, and a radial lube hole r1 through the stud.
    roller = Part.makeSphere(16, V(0, 0, 5)).common(Cyl(17, 10, (0, 0, 0)))
    stud = RevolveZ([(0, 9.9), (9, 9.9), (9, 10.6), (6, 10.6), (6, 12), (5.3, 12),
                     (5.3, 13.5), (6, 13.5 + 0.7 / Tan(30)), (6, 29), (5, 30), (0, 30)])
    c = roller.fuse(stud).removeSplitter()
    sock = HexPrism(4, -1, 4.5).fuse(RevolveZ([(0, 3.5 + 2.31 * Tan(31)), (2.31, 3.5),
                                               (2.31, 3.4), (0, 3.4)]))
    c = c.cut(sock)
    return c.cut(Cyl(1, 14, (-7, 0, 22), (1, 0, 0))).removeSplitter()


def StrapProfile(r, t, w, bead):
    """The (x = radius, y) cross-section of a strap r .. r + t, w wide; with
    bead, a stamped bead 0.8 high with 25-deg flanks, pressed outward (the
    inside follows it)."""
    h, a = 0.8, 4.0
    b = a - h / Tan(25)
    if not bead:
        pts = [(r, -w / 2), (r + t, -w / 2), (r + t, w / 2), (r, w / 2)]
    else:
        pts = [(r, -w / 2), (r + t, -w / 2), (r + t, -a), (r + t + h, -b), (r + t + h, b),
               (r + t, a), (r + t, w / 2), (r, w / 2), (r, a), (r + h, b), (r + h, -b),
               (r, -a)]
    return Part.Face(Part.makePolygon([V(x, y, 0) for x, y in pts] + [V(pts[0][0], pts[0][1], 0)]))


def SaddleClamp():
    # A pipe saddle clamp for a pipe r12.5: a strap 1.5 thick and 16 wide
    # bent over the pipe, with a stamped bead (25-deg flanks, square ends)
    # along its middle from 25 to 155 deg; flat ears at the pipe's axis
    # height, bent out from the strap with an r1.5 inside round, their
    # outer corners rounded r3, a hole r2.75 in each.
    r, t, w = 12.5, 1.5, 16
    y = V(0, 1, 0)
    plain, beaded = StrapProfile(r, t, w, False), StrapProfile(r, t, w, True)
    s = plain.revolve(V(0, 0, 0), y, 25).fuse(
        [beaded.revolve(V(0, 0, 0), y, 130).rotate(V(0, 0, 0), y, 25),
         plain.revolve(V(0, 0, 0), y, 25).rotate(V(0, 0, 0), y, 155)])
    s = s.removeSplitter().rotate(V(0, 0, 0), V(1, 0, 0), 180)
    s = s.fuse([Box(14, w, t, (r, -w / 2, -t)), Box(14, w, t, (-r - 14, -w / 2, -t))])
    s = s.removeSplitter()
    s = s.makeFillet(1.5, EdgesWhere(s, lambda e: IsLine(e, (0, 1, 0)) and AtZ(e, 0) and
                                     abs(abs(e.BoundBox.XMin) - (r + t)) < 1e-6))
    s = s.makeFillet(3.0, EdgesWhere(s, lambda e: IsLine(e, (0, 0, 1)) and
                                     abs(abs(e.BoundBox.XMin) - (r + 14)) < 1e-6))
    for x in (r + 8, -r - 8):
        s = s.cut(Cyl(2.75, 4, (x, 0, -2)))
    return s.removeSplitter()


def HexStandoff():
    # A male-female hex standoff: a hex 10 across flats, 20 long, turned to
    # r5.5 (its corners become narrow cylinder strips meeting the flats at
    # 24.6 deg), both ends chamfered by 30-deg cones; an M5 stud 8 long with
    # a thread relief (a 30-deg flank) and a 0.5 x 45 end chamfer; a
    # tapped-size bore r2.1, 10 deep from the other end, with a 90-deg
    # countersink and a 118-deg drill point; a cross hole r1.5 through two
    # flats into the bore.
    rc = 5.5
    env = RevolveZ([(0, 0), (rc - 1.2, 0), (rc, 1.2 * Tan(30)), (rc, 20 - 1.2 * Tan(30)),
                    (rc - 1.2, 20), (0, 20)])
    s = HexPrism(10, 0, 20).common(env)
    s = s.fuse(RevolveZ([(0, 19.9), (2.0, 19.9), (2.0, 21.2), (2.5, 21.2 + 0.5 / Tan(30)),
                         (2.5, 27.5), (2.0, 28), (0, 28)])).removeSplitter()
    s = s.cut(RevolveZ([(0, -1), (3.1, -1), (3.1, 0), (2.1, 1), (2.1, 10),
                        (0, 10 + 2.1 * Tan(31))]))
    return s.cut(Cyl(1.5, 12, (0, -6, 6), (0, 1, 0))).removeSplitter()


def EndBell():
    # A die-cast motor end bell (drawn at r30, made at 0.5 scale): a cup
    # open below whose outer and inner walls are drafted 3 deg (cones), the
    # floor's outer rim rounded r2 and its inner corner r1.5 (tori); a
    # bearing boss drafted 2 deg with an r1 root round, a bore r8 with a 0.6
    # x 45 mouth chamfer; four lugs r4.5 cast onto the drafted wall (their
    # cylinders and tops meet the cone in curves) with holes r2; four vent
    # holes r2.5 through the floor.
    ro, ri = 30 - 28 * Tan(3), 27.5 - 25 * Tan(3)
    rb = 11 + 15 * Tan(2)
    b = RevolveZ([(27.5, 0), (30, 0), (ro, 28), (8.6, 28), (8, 27.4), (8, 10), (11, 10),
                  (rb, 25), (ri, 25)])
    b = b.makeFillet(2.0, EdgesWhere(b, lambda e: OnCircle(e, ro) and AtZ(e, 28)))
    b = b.makeFillet(1.5, EdgesWhere(b, lambda e: OnCircle(e, ri) and AtZ(e, 25)))
    b = b.makeFillet(1.0, EdgesWhere(b, lambda e: OnCircle(e, rb) and AtZ(e, 25)))
    lugs = [Cyl(4.5, 8, (33 * Cos(a), 33 * Sin(a), 0)) for a in (45, 135, 225, 315)]
    b = b.fuse(lugs).removeSplitter()
    for a in (45, 135, 225, 315):
        b = b.cut(Cyl(2, 10, (33 * Cos(a), 33 * Sin(a), -1)))
    for a in (0, 90, 180, 270):
        b = b.cut(Cyl(2.5, 5, (19 * Cos(a), 19 * Sin(a), 24)))
    # At 0.5 scale: full size, the chordal mesh took 37 000 facets.
    return b.removeSplitter().scale(0.5)


def ThrustWasher():
    # A thrust washer r10 .. r20, 3 thick: its outer top edge chamfered at
    # 30 deg to the face, the inner one 0.5 x 45; four radial oil grooves
    # (cylinders r1.5 sunk 0.4, meeting the face at 43 deg and running out
    # through both chamfers; sunk 0.5, a groove's floor grazed the outer
    # chamfer's foot circle); an anti-rotation tab 6 wide out of the rim
    # with r1.5 corners; a dowel hole r1.5.
    w = 0.5 / Tan(30)
    s = RevolveZ([(10, 0), (20, 0), (20, 2.5), (20 - w, 3), (10.5, 3), (10, 2.5)])
    s = s.fuse(Box(5.5, 6, 3, (19.5, -3, 0))).removeSplitter()
    s = s.makeFillet(1.5, EdgesWhere(s, lambda e: IsLine(e, (0, 0, 1)) and
                                     Near(e.BoundBox.XMin, 25)))
    for a in (0, 90, 180, 270):
        s = s.cut(Cyl(1.5, 14, (8 * Cos(a + 45), 8 * Sin(a + 45), 4.1),
                      (Cos(a + 45), Sin(a + 45), 0)))
    return s.cut(Cyl(1.5, 5, (15 * Cos(90), 15 * Sin(90), -1))).removeSplitter()


def RodEnd():
    # A rod end: an eye boss r11, 14 thick, its rims chamfered 0.8 x 45, an
    # eye bore r6 chamfered 0.8 x 45 both sides; a shank r6 along x joining
    # the boss (saddle curves) with two wrench flats 10 apart (planes meeting
    # the shank at 34 deg, square shoulders), a 1 x 45 end chamfer and a
    # tapped-size hole r2.5 with a 90-deg countersink and a 118-deg drill
    # point; a grease hole r1.2 into the eye opposite the shank.
    e = RevolveZ([(6.8, -7), (10.2, -7), (11, -6.2), (11, 6.2), (10.2, 7), (6.8, 7), (6, 6.2),
                  (6, -6.2)])
    sh = RevolveZ([(0, 0), (6, 0), (6, 27), (5, 28), (0, 28)])
    sh = sh.rotate(V(0, 0, 0), V(0, 1, 0), 90).translate(V(8, 0, 0))
    e = e.fuse(sh).removeSplitter()
    for y0 in (5, -11):
        e = e.cut(Box(8, 6, 14, (18, y0, -7)))
    tap = RevolveZ([(0, -1), (3.5, -1), (3.5, 0), (2.5, 1), (2.5, 12), (0, 12 + 2.5 * Tan(31))])
    e = e.cut(tap.rotate(V(0, 0, 0), V(0, 1, 0), -90).translate(V(36, 0, 0)))
    return e.cut(Cyl(1.2, 8, (-13, 0, 0), (1, 0, 0))).removeSplitter()


def EyeBolt():
    # An eye bolt (drawn M8, made at 0.5 scale): a ring (a torus r8 / r2.5
    # in the xz plane) sunk 1 mm into a collar r9 whose top rim is chamfered
    # 0.5 x 45 (the torus meets the collar's top in curves); a shank r4 with
    # a thread relief under the collar (a 30-deg flank) and a 0.6 x 45 end
    # chamfer.
    b = RevolveZ([(0, -20), (3.4, -20), (4, -19.4), (4, -2.5 - 0.7 / Tan(30)), (3.3, -2.5),
                  (3.3, 0), (9, 0), (9, 2.5), (8.5, 3), (0, 3)])
    ring = Part.makeTorus(8, 2.5, V(0, 0, 12.5), V(0, 1, 0))
    # At 0.5 scale: full size, the chordal mesh took 20 000 facets.
    return b.fuse(ring).removeSplitter().scale(0.5)


def DrillBushing():
    # A headed drill bushing: a head r12, 6 tall, its top rim chamfered at
    # 30 deg to the face and its underside rim 0.4 x 45, a lock-screw flat
    # 1.5 deep on the head (a plane meeting the head at 29 deg); a body r8
    # with a relief under the head (a 15-deg flank back to the body) and a
    # 15-deg lead chamfer at its end; a bore r4 with a 20-deg lead-in cone
    # at the top and a 0.3 x 45 mouth below.
    w = 0.5 / Tan(30)
    b = RevolveZ([(4.3, -18), (8 - 2 * Tan(15), -18), (8, -16), (8, -1.2 - 0.5 / Tan(15)),
                  (7.5, -1.2), (7.5, 0), (11.6, 0), (12, 0.4), (12, 5.5), (12 - w, 6),
                  (4 + 1.5 * Tan(20), 6), (4, 4.5), (4, -17.7)])
    return b.cut(Box(30, 10, 8, (-15, 10.5, -1))).removeSplitter()


def CornerBrace():
    # A stamped corner brace: a sheet 2 thick and 20 wide bent 90 deg (an
    # inside round r2, outside r4), legs 40 long with r3 corners and a hole
    # r2.6 each; a dart pressed into the bend (two planes meeting in a ridge
    # at 81 deg, meeting the legs at 57 deg and cutting the inside round).
    s = PrismY([(0, 0), (40, 0), (40, 2), (2, 2), (2, 40), (0, 40)], 0, 20)
    s = s.makeFillet(2.0, EdgesWhere(s, lambda e: IsLine(e, (0, 1, 0)) and
                                     Near(e.BoundBox.XMin, 2) and AtZ(e, 2)))
    s = s.makeFillet(4.0, EdgesWhere(s, lambda e: IsLine(e, (0, 1, 0)) and
                                     Near(e.BoundBox.XMin, 0) and AtZ(e, 0)))
    s = s.makeFillet(3.0, EdgesWhere(s, lambda e: IsLine(e) and Near(e.Length, 2) and (
        (IsLine(e, (0, 0, 1)) and Near(e.BoundBox.XMin, 40)) or
        (IsLine(e, (1, 0, 0)) and AtZ(e, 40)))))
    S, c = 11.0, 1.2
    h = (S - 4) / c
    p = [V(2, 10 - h, 2), V(2, 10 + h, 2), V(S - 2, 10, 2), V(2, 10, S - 2)]
    dart = Solid([[p[0], p[2], p[1]], [p[0], p[1], p[3]], [p[0], p[3], p[2]],
                  [p[1], p[2], p[3]]])
    s = s.fuse(dart).removeSplitter()
    s = s.cut(Cyl(2.6, 4, (25, 10, -1)))
    return s.cut(Cyl(2.6, 4, (-1, 10, 25), (1, 0, 0))).removeSplitter()


def WheelSpacer():
    # A hub-centric wheel spacer (drawn at r32, made at 0.5 scale): a disc
    # r32, 10 thick, its top rim chamfered 1 x 45 and its bottom rim 0.8 x
    # 30 deg (BRepMesh folded an r1 round there by 25-40 deg); a centre
    # bore r16 with a pilot ring r19 on top whose rim has a 20-deg lead
    # chamfer; five holes r3 with 60-deg conical nut seats from the top, five
    # holes r3.5 counterbored r5.5 from the bottom between them.
    b = RevolveZ([(16, 0), (32 - 0.8 / Tan(30), 0), (32, 0.8), (32, 9), (31, 10), (19, 10),
                  (19, 11.5), (19 - 1.5 * Tan(20), 13), (16, 13)])
    seat = RevolveZ([(0, -1), (3, -1), (3, 8), (3 + 2 * Tan(30), 10), (3 + 2 * Tan(30), 11),
                     (0, 11)])
    for k in range(5):
        a = 72 * k
        b = b.cut(seat.copy().translate(V(24 * Cos(a), 24 * Sin(a), 0)))
        a += 36
        b = b.cut(Cyl(3.5, 12, (24 * Cos(a), 24 * Sin(a), -1)))
        b = b.cut(Cyl(5.5, 4, (24 * Cos(a), 24 * Sin(a), -1)))
    # At 0.5 scale: full size, the chordal mesh took 17 000 facets.
    return b.removeSplitter().scale(0.5)


PARTS = [
    ("cam_follower", CamFollower),
    ("saddle_clamp", SaddleClamp),
    ("hex_standoff", HexStandoff),
    ("end_bell", EndBell),
    ("thrust_washer", ThrustWasher),
    ("rod_end", RodEnd),
    ("eye_bolt", EyeBolt),
    ("drill_bushing", DrillBushing),
    ("corner_brace", CornerBrace),
    ("wheel_spacer", WheelSpacer),
]
