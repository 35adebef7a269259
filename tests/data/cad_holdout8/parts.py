# The parts of the eighth CAD holdout set, built with FreeCAD's OpenCASCADE
# kernel. Each function returns one valid solid; make_cad_holdout8.py meshes
# them. None is like a part of ../kernel_exports, ../cad_holdout or
# ../cad_holdout3 .. ../cad_holdout7.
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


def RevolveZ(pts):
    """A solid revolved about z from a closed (r, z) polygon in y = 0."""
    wire = Part.makePolygon([V(r, 0, z) for r, z in pts] + [V(pts[0][0], 0, pts[0][1])])
    return Part.Face(wire).revolve(V(0, 0, 0), V(0, 0, 1), 360)


def Countersink(x, y, top, r_hole, r_top, half_deg, depth):
    """A drilled hole of radius r_hole down from z = top, depth deep, under
    a countersink cone opening to r_top at half-angle half_deg."""
    h = (r_top - r_hole) / Tan(half_deg)
    cone = Part.makeCone(r_hole, r_top, h, V(x, y, top - h))
    return cone.fuse(Cyl(r_hole, depth + 1, (x, y, top - depth))).fuse(
        Cyl(r_top, 1, (x, y, top))).removeSplitter()


def IsRing(e, r):
    """IsCircle for shapes with blend edges: FreeCAD cannot name the curve
    type of some vertex-blend edges (it raises), and those are no circles."""
    try:
        return IsCircle(e, r)
    except Exception:
        return False


def Slot(x0, x1, y, r, z0, h):
    """A straight slot along x from x0 to x1 (centres), radius r, through
    z0 .. z0 + h."""
    return Box(x1 - x0, 2 * r, h, (x0, y - r, z0)).fuse(
        [Cyl(r, h, (x0, y, z0)), Cyl(r, h, (x1, y, z0))]).removeSplitter()


def KeyedHub():
    # A pulley hub: a flange disc r28 whose rim is chamfered 30 deg on the
    # front (a 30-deg circle) and 1 mm at 45 on the back, a hub r13
    # standing out of it with a r1.5 root fillet and a 45-deg end chamfer,
    # a bore r7 chamfered both ends with a keyway cut through the chamfers,
    # a radial set-screw hole through the hub (into the curved face and the
    # keyway), four bolt holes through the flange.
    h = RevolveZ([(7, 0), (27, 0), (28, 1), (28, 8 - 5 * Tan(30)), (23, 8), (13, 8),
                  (13, 21), (12, 22), (7, 22)])
    h = h.makeFillet(1.5, EdgesWhere(h, lambda e: IsCircle(e, 13) and AtZ(e, 8)))
    h = h.makeChamfer(0.8, EdgesWhere(h, lambda e: IsCircle(e, 7)))
    h = h.cut(Box(4, 4, 24, (-2, 5.5, -1)))
    h = h.cut(Cyl(2.5, 14, (0, 0, 16), (0, 1, 0)))
    for k in range(4):
        a = math.radians(90 * k + 45)
        h = h.cut(Cyl(2.6, 10, (19 * math.cos(a), 19 * math.sin(a), -1)))
    return h.removeSplitter()


def EccentricShaft():
    # A cam shaft: a journal r8 with a 15-deg lead chamfer at its end (a
    # 15-deg circle), an eccentric lobe r13 off the axis by 3 (its faces
    # meet the journals at 90 deg on circles not round the axis), chamfered
    # 45 deg both sides, a relief groove with a 30-deg wall, a smaller
    # journal r6 with a 45-deg end chamfer and a flat milled on it.
    s = RevolveZ([(0, 0), (8 - 4 * Tan(15), 0), (8, 4), (8, 30), (0, 30)])
    lobe = Cyl(13, 12, (0, 3, 30))
    lobe = lobe.makeChamfer(1.0, lobe.Edges)
    s = s.fuse(lobe).fuse(RevolveZ([(0, 42), (8, 42), (8, 46), (6, 46 + 2 * Tan(60)),
                                    (6, 64), (5, 65), (0, 65)])).removeSplitter()
    s = s.cut(Box(20, 10, 14, (-10, 4.8, 52)))
    return s.removeSplitter()


def PillowBlock():
    # A pillow block: a base plate with two bolt slots, its top edges
    # chamfered 1.5, a housing (a cylinder r18 across it, meeting the base
    # top at 90 deg on lines, a r2 fillet at the root), a bore r10
    # chamfered 1 both ends, a grease hole down from the top of the housing
    # through the curved face into the bore, the housing ends chamfered 1.
    b = Box(90, 30, 10, (-45, -15, 0))
    b = b.makeChamfer(1.5, EdgesWhere(b, lambda e: AtZ(e, 10)))
    house = Cyl(18, 24, (0, -12, 26), (0, 1, 0)).fuse(Box(36, 24, 16, (-18, -12, 10)))
    b = b.fuse(house.removeSplitter()).removeSplitter()
    b = b.makeFillet(2.0, EdgesWhere(b, lambda e: IsLine(e, (0, 1, 0)) and AtZ(e, 10) and
                                     abs(abs(e.BoundBox.XMin) - 18) < 1e-6))
    b = b.cut(Cyl(10, 26, (0, -13, 26), (0, 1, 0)))
    b = b.makeChamfer(1.0, EdgesWhere(b, lambda e: IsCircle(e, 10)))
    b = b.cut(Cyl(1.5, 12, (0, 0, 33)))
    for x in (-33, 33):
        b = b.cut(Slot(x - 4, x + 4, 0, 3.3, -1, 12).rotate(V(x, 0, 0), V(0, 0, 1), 90))
    return b.removeSplitter()


def SocketScrew():
    # A socket-head cap screw: a head r8 whose top edge is chamfered 0.8 at
    # 30 deg from the top (a 30-deg circle), a hexagonal socket with a
    # 118-deg drill-point cone at its bottom, a r0.6 fillet under the head,
    # a shank r5 with a 45-deg end chamfer and a relief groove under the
    # head.
    s = RevolveZ([(0, 0), (4, 0), (5, 1), (5, 24), (4.3, 24.5), (4.3, 26), (5, 26.5), (5, 30),
                  (8, 30), (8, 40 - 0.8 * Tan(30)), (7.2, 40), (0, 40)])
    s = s.makeFillet(0.6, EdgesWhere(s, lambda e: IsCircle(e, 5) and AtZ(e, 30)))
    hexagon = Part.makePolygon([V(4 / math.cos(math.radians(30)) * math.cos(math.radians(60 * k)),
                                  4 / math.cos(math.radians(30)) * math.sin(math.radians(60 * k)),
                                  34) for k in range(7)])
    socket = Part.Face(hexagon).extrude(V(0, 0, 7))
    depth = 3.0 / Tan(59)
    socket = socket.fuse(Part.makeCone(0.6, 3.6, depth, V(0, 0, 34 - depth))).removeSplitter()
    return s.cut(socket).removeSplitter()


def ValveBody():
    # A valve body: a block with a main bore along x chamfered 30 deg at
    # both ends, a cylindrical bonnet boss r11 on top (meeting the block at
    # 90 deg, a r1.5 root fillet), a stem bore down through it into the
    # main bore, a cross hole along y through the block crossing the main
    # bore, two drain holes drilled at 45 deg into the main bore, the block's
    # vertical edges rounded r3.
    v = Box(60, 32, 32, (-30, -16, 0))
    v = v.makeFillet(3.0, EdgesWhere(v, lambda e: IsLine(e, (0, 0, 1))))
    v = v.fuse(Cyl(11, 14, (0, 0, 32))).removeSplitter()
    v = v.makeFillet(1.5, EdgesWhere(v, lambda e: IsCircle(e, 11) and AtZ(e, 32)))
    v = v.makeChamfer(1.0, EdgesWhere(v, lambda e: IsCircle(e, 11) and AtZ(e, 46)))
    v = v.cut(RevolveZ([(0, -1), (8 + 3 * Tan(60), -1), (8, 2), (8, 58), (8 + 3 * Tan(60), 61),
                        (0, 61)]).rotate(V(0, 0, 0), V(0, 1, 0), 90).translate(V(-30, 0, 16)))
    v = v.cut(Cyl(4, 40, (0, 0, 20)))
    v = v.cut(Cyl(3, 40, (12, -20, 16), (0, 1, 0)))
    for x in (-20, 20):
        v = v.cut(Cyl(1.6, 24, (x, -22, -2), (0, 1, 1)))
    return v.removeSplitter()


def GearBlank():
    # A gear blank: a disc r36 whose rim edges are chamfered at 15 deg from
    # the faces (two 15-deg circles), a recessed web (both faces pocketed
    # 2 deep between r14 and r29, the pocket floors filleted r1 at their
    # walls), a hub r14 standing 4 proud with a 45-deg chamfer, a bore with
    # a keyway, six lightening holes through the web.
    g = RevolveZ([(7, -4), (13, -4), (14, -3), (14, 2), (29, 2), (29, 0), (31, 0),
                  (36, 5 * Tan(15)), (36, 12 - 5 * Tan(15)), (31, 12), (29, 12), (29, 10),
                  (14, 10), (14, 15), (13, 16), (7, 16)])
    g = g.makeFillet(1.0, EdgesWhere(g, lambda e: IsCircle(e, 29) and (AtZ(e, 2) or AtZ(e, 10))))
    g = g.cut(Box(4, 4, 24, (-2, 5.5, -6)))
    for k in range(6):
        a = math.radians(60 * k + 30)
        g = g.cut(Cyl(4, 20, (21.5 * math.cos(a), 21.5 * math.sin(a), -2)))
    return g.removeSplitter()


def CastHousing():
    # A cast housing: a block whose sides are drafted 7 deg (a ruled loft),
    # its top and drafted corner edges filleted r3 (fillets along drafted
    # edges, blended at the top corners), a flange foot
    # with r4 corners, a bearing bore down from the top chamfered 45, a
    # side port drilled horizontally through a drafted face, four foot
    # holes with 90-deg countersinks.
    def Outline(z, g):
        return Part.makePolygon([V(-20 - g, -15 - g, z), V(20 + g, -15 - g, z),
                                 V(20 + g, 15 + g, z), V(-20 - g, 15 + g, z),
                                 V(-20 - g, -15 - g, z)])
    body = Part.makeLoft([Outline(6, 30 * Tan(7)), Outline(36, 0)], True, True)
    body = body.makeFillet(3.0, EdgesWhere(body, lambda e: not AtZ(e, 6)))
    foot = Box(70, 50, 6, (-35, -25, 0))
    foot = foot.makeFillet(4.0, EdgesWhere(foot, lambda e: IsLine(e, (0, 0, 1))))
    c = foot.fuse(body).removeSplitter()
    c = c.cut(Cyl(9, 40, (0, 0, 8)))
    c = c.makeChamfer(1.2, EdgesWhere(c, lambda e: IsRing(e, 9) and AtZ(e, 36)))
    c = c.cut(Cyl(3, 30, (0, 0, 20), (1, 0, 0)))
    for x, y in ((-29, -19), (29, -19), (-29, 19), (29, 19)):
        c = c.cut(Countersink(x, y, 6, 2.2, 4.2, 45, 8))
    return c.removeSplitter()


def SlottedClamp():
    # A split clamp: a block with a bore r9 along y, split by a 1.5 mm slot
    # from the bore to its top, two screw holes across the split (through
    # the slot), an elongated mounting slot in each foot, the top edges
    # chamfered 1 (the chamfer cut by the split), the bore chamfered 0.8.
    c = Box(64, 20, 30, (-32, -10, 0))
    c = c.cut(Box(40, 22, 24, (-52, -11, 10))).cut(Box(40, 22, 24, (12, -11, 10)))
    c = c.removeSplitter()
    c = c.makeChamfer(1.0, EdgesWhere(c, lambda e: AtZ(e, 30)))
    c = c.cut(Cyl(7, 22, (0, -11, 17), (0, 1, 0)))
    c = c.makeChamfer(0.8, EdgesWhere(c, lambda e: IsCircle(e, 7)))
    c = c.cut(Box(1.5, 22, 14, (-0.75, -11, 20)))
    c = c.cut(Cyl(1.7, 30, (-15, 0, 27.5), (1, 0, 0)))
    for x in (-24, 24):
        c = c.cut(Slot(x - 3, x + 3, 0, 2.6, -1, 12))
    return c.removeSplitter()


def VeeBlock():
    # A vee block: a block with a 90-deg vee along its top (45-deg walls)
    # and a relief slot at its bottom, a shallow 20-deg bevel on one long
    # top edge (a 20-deg crease), clamp slots across both sides, the ends'
    # edges chamfered 1, two tapped-size holes in the bottom.
    b = Box(60, 40, 30)
    vee = Part.Face(Part.makePolygon([V(-1, 8, 31), V(-1, 20, 19), V(-1, 32, 31),
                                      V(-1, 8, 31)])).extrude(V(62, 0, 0))
    b = b.cut(vee).cut(Box(62, 3, 4, (-1, 18.5, 17)))
    b = b.cut(Part.Face(Part.makePolygon([V(-1, -1, 30 - 7 * Tan(20)), V(-1, 6, 30),
                                          V(-1, 6, 31), V(-1, -1, 31),
                                          V(-1, -1, 30 - 7 * Tan(20))])).extrude(V(62, 0, 0)))
    for y0 in (-1, 35):
        b = b.cut(Box(8, 6, 8, (26, y0, 12)))
    b = b.makeChamfer(1.0, EdgesWhere(b, lambda e: IsLine(e, (0, 0, 1)) and
                                      (Near(e.BoundBox.XMin, 0) or Near(e.BoundBox.XMin, 60))))
    for x in (15, 45):
        b = b.cut(Cyl(2.1, 10, (x, 20, -1)))
    return b.removeSplitter()


def WeldNeck():
    # A weld-neck flange: a disc r40 with a raised face r26 (1.5 proud), a
    # hub tapering from r22 at the disc's back to r16 at 12 deg off the
    # axis (a 12-deg circle where it meets the neck), a weld bevel at the
    # neck's end at 37.5 deg to its land, a bore r10 chamfered at the face,
    # eight bolt holes through the disc, the disc's front rim chamfered 1.
    top = 10 + 6 / Tan(12)
    end = top + 6 + 4.5 * Tan(37.5)
    f = RevolveZ([(10, 0), (26, 0), (26, 1.5), (39, 1.5), (40, 2.5), (40, 10), (22, 10),
                  (16, top), (16, top + 6), (11.5, end), (10, end)])
    f = f.makeChamfer(0.8, EdgesWhere(f, lambda e: IsCircle(e, 10) and AtZ(e, 0)))
    for k in range(8):
        a = math.radians(45 * k + 22.5)
        f = f.cut(Cyl(2.8, 14, (33 * math.cos(a), 33 * math.sin(a), 0)))
    return f.removeSplitter()


PARTS = [
    ("keyed_hub", KeyedHub),
    ("eccentric_shaft", EccentricShaft),
    ("pillow_block", PillowBlock),
    ("socket_screw", SocketScrew),
    ("valve_body", ValveBody),
    ("gear_blank", GearBlank),
    ("cast_housing", CastHousing),
    ("slotted_clamp", SlottedClamp),
    ("vee_block", VeeBlock),
    ("weld_neck", WeldNeck),
]
