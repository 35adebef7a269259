# Builds mechanical parts with FreeCAD's OpenCASCADE kernel, exports each as
# binary STL through FreeCAD's standard mesher (MeshPart.meshFromShape, i.e.
# BRepMesh, what CAD STL export uses) and writes the exact feature truth.
#
# Run (Debian 12, `apt-get install -y freecad`), from this folder:
#   freecadcmd make_kernel_exports.py
# It rewrites NAME_SETTING.stl and NAME_SETTING.truth here.
#
# Truth: a B-rep edge is sharp when its two faces meet at a non-tangent angle
# at every sample point along it (angle between the face normals above
# kTangentDeg); it is "ignored" when tangent somewhere and not elsewhere.
# Fillet boundaries are tangent, hence not features; seams (one face on both
# sides) are not features. A mesh edge lies on a B-rep edge when its two
# triangles belong to different B-rep faces (the mesher keeps one segment
# per face) and both ends lie on that B-rep edge.
# The .truth file has one line per mesh edge on a sharp or partly sharp
# B-rep edge: "s|i x1 y1 z1 x2 y2 z2 min_angle_deg max_angle_deg brep_edge",
# coordinates exactly the float32 values of the STL.
import math
import os
import struct
import sys

import FreeCAD as App
import MeshPart
import Part

V = App.Vector
kTangentDeg = 3.0
kSamples = 9
# freecadcmd may run the script without __file__: then the current folder.
HERE = os.path.dirname(os.path.abspath(__file__)) if "__file__" in dir() else os.getcwd()


def Box(x, y, z, at=(0, 0, 0)):
    return Part.makeBox(x, y, z, V(*at))


def Cyl(r, h, at=(0, 0, 0), axis=(0, 0, 1)):
    return Part.makeCylinder(r, h, V(*at), V(*axis))


def EdgesWhere(shape, pred):
    return [e for e in shape.Edges if pred(e)]


def IsLineAlong(e, axis):
    if not isinstance(e.Curve, Part.Line):
        return False
    d = e.Vertexes[1].Point - e.Vertexes[0].Point
    d.normalize()
    return abs(d.dot(V(*axis))) > 0.999


def AtZ(e, z):
    return abs(e.BoundBox.ZMin - z) < 1e-6 and abs(e.BoundBox.ZMax - z) < 1e-6


def Chamfer45Block():
    b = Box(40, 30, 20)
    return b.makeChamfer(4.0, EdgesWhere(b, lambda e: AtZ(e, 20)))


def Chamfer30And60Block():
    # An asymmetric chamfer 2 x 2*tan(30): the chamfer face meets the top at
    # 30 degrees and the side at 60.
    b = Box(40, 30, 20)
    top = EdgesWhere(b, lambda e: AtZ(e, 20))
    return b.makeChamfer(5.0, 5.0 * math.tan(math.radians(30)), top)


def FilletBlock():
    b = Box(40, 30, 20)
    vertical = EdgesWhere(b, lambda e: IsLineAlong(e, (0, 0, 1)))
    b = b.makeFillet(5.0, vertical)
    return b.makeFillet(3.0, EdgesWhere(b, lambda e: AtZ(e, 20)))


def RoundedChamferBlock():
    # Rounded vertical corners, then a 45-degree chamfer around the top: the
    # chamfer runs straight along the sides and conical round the corners.
    b = Box(50, 30, 15)
    b = b.makeFillet(6.0, EdgesWhere(b, lambda e: IsLineAlong(e, (0, 0, 1))))
    return b.makeChamfer(2.0, EdgesWhere(b, lambda e: AtZ(e, 15)))


def PlateWithHoles():
    p = Box(80, 50, 6)
    for x, y, r in [(10, 10, 3), (70, 10, 3), (10, 40, 3), (70, 40, 3),
                    (40, 25, 8)]:
        p = p.cut(Cyl(r, 6, (x, y, 0)))
    return p


def CountersunkPlate():
    # 90-degree countersinks (45 to the top and to the bore) and 45-degree
    # chamfered holes.
    p = Box(70, 40, 8)
    for x in (12, 35):
        p = p.cut(Cyl(3, 8, (x, 20, 0)))
        p = p.cut(Part.makeCone(0, 6, 6, V(x, 20, 2), V(0, 0, 1)))
    p = p.cut(Cyl(4, 8, (58, 20, 0)))
    holes = EdgesWhere(p, lambda e: isinstance(e.Curve, Part.Circle) and
                       abs(e.Curve.Radius - 4) < 1e-6)
    return p.makeChamfer(1.0, holes)


def BossPlate():
    p = Box(60, 60, 8).fuse(Cyl(12, 20, (30, 30, 8))).removeSplitter()
    base = EdgesWhere(p, lambda e: isinstance(e.Curve, Part.Circle) and
                      AtZ(e, 8))
    p = p.makeFillet(3.0, base)
    return p.cut(Cyl(6, 28, (30, 30, 0)))


def KeyedShaft():
    s = Cyl(10, 60, axis=(1, 0, 0)).cut(Box(30, 6, 4, (15, -3, 7)))
    ends = EdgesWhere(s, lambda e: isinstance(e.Curve, Part.Circle) and
                      abs(e.Curve.Radius - 10) < 1e-6)
    return s.makeChamfer(1.0, ends)


def HexNut():
    # A hexagonal prism 24 across flats, bore 12, both faces chamfered 30
    # degrees by a double cone, as real nuts are.
    r = 12.0 / math.cos(math.radians(30))
    pts = [V(r * math.cos(math.radians(60 * i)), r * math.sin(math.radians(60 * i)), 0)
           for i in range(7)]
    prism = Part.Face(Part.makePolygon(pts)).extrude(V(0, 0, 10))
    slope = math.tan(math.radians(30))
    # Cones whose surface makes 30 degrees with the end faces.
    h = (r + 1 - 11.5) * slope
    c0 = Part.makeCone(11.5, r + 1, h, V(0, 0, 0))
    c1 = Part.makeCone(r + 1, 11.5, h, V(0, 0, 10 - h))
    keep = c0.fuse(Cyl(r + 1, 10 - 2 * h, (0, 0, h))).fuse(c1)
    return prism.common(keep).cut(Cyl(6, 10)).removeSplitter()


def Flange():
    f = Cyl(40, 8).fuse(Cyl(18, 20, (0, 0, 8))).removeSplitter()
    neck = EdgesWhere(f, lambda e: isinstance(e.Curve, Part.Circle) and AtZ(e, 8)
                      and abs(e.Curve.Radius - 18) < 1e-6)
    f = f.makeFillet(4.0, neck)
    f = f.cut(Cyl(10, 28))
    for i in range(6):
        a = math.radians(60 * i + 30)
        f = f.cut(Cyl(3.5, 8, (30 * math.cos(a), 30 * math.sin(a), 0)))
    rim = EdgesWhere(f, lambda e: isinstance(e.Curve, Part.Circle) and AtZ(e, 8)
                     and abs(e.Curve.Radius - 40) < 1e-6)
    return f.makeChamfer(1.5, rim)


def Bracket():
    # An L bracket: inner bend filleted, outer corners rounded, two holes in
    # each leg and a triangular gusset.
    b = Box(50, 40, 5).fuse(Box(5, 40, 40)).removeSplitter()
    inner = EdgesWhere(b, lambda e: IsLineAlong(e, (0, 1, 0)) and
                       abs(e.BoundBox.XMin - 5) < 1e-6 and AtZ(e, 5))
    b = b.makeFillet(4.0, inner)
    gusset = Part.Face(Part.makePolygon([V(5, 18, 5), V(35, 18, 5), V(5, 18, 35),
                                         V(5, 18, 5)])).extrude(V(0, 4, 0))
    b = b.fuse(gusset).removeSplitter()
    for y in (8, 32):
        b = b.cut(Cyl(3, 5, (35, y, 0)))
        b = b.cut(Cyl(3, 5, (0, y, 28), (1, 0, 0)))
    outer = EdgesWhere(b, lambda e: IsLineAlong(e, (0, 0, 1)) and
                       abs(e.BoundBox.XMin - 50) < 1e-6)
    return b.makeFillet(5.0, outer)


def SteppedShaft():
    # Revolved: steps with a 45-degree chamfer, a 60-degree cone and a groove.
    pts = [(0, 0), (0, 12), (20, 12), (21, 13), (45, 13), (45, 9), (50, 9),
           (50, 13), (70, 13), (70 + 8 / math.tan(math.radians(60)), 5),
           (90, 5), (90, 0), (0, 0)]
    wire = Part.makePolygon([V(x, y, 0) for x, y in pts])
    return Part.Face(wire).revolve(V(0, 0, 0), V(1, 0, 0), 360)


def PocketBlock():
    b = Box(60, 40, 20)
    pocket = Box(36, 20, 8, (12, 10, 12))
    pocket = pocket.makeFillet(4.0, EdgesWhere(pocket, lambda e: IsLineAlong(e, (0, 0, 1))))
    return b.cut(pocket).removeSplitter()


PARTS = [
    ("chamfer45_block", Chamfer45Block),
    ("chamfer30_60_block", Chamfer30And60Block),
    ("fillet_block", FilletBlock),
    ("rounded_chamfer_block", RoundedChamferBlock),
    ("plate_holes", PlateWithHoles),
    ("countersunk_plate", CountersunkPlate),
    ("boss_plate", BossPlate),
    ("keyed_shaft", KeyedShaft),
    ("hex_nut", HexNut),
    ("flange", Flange),
    ("bracket", Bracket),
    ("stepped_shaft", SteppedShaft),
    ("pocket_block", PocketBlock),
]

# (name, linear deflection as a fraction of the bounding-box diagonal,
# angular deflection in radians). FreeCAD's Standard mesher defaults to
# 0.1 mm and about 28.5 degrees (0.5 rad); our parts are 40-100 mm across
# (diagonals 45-115 mm), so "fine" is near that default.
SETTINGS = [("fine", 0.002, 0.35), ("typical", 0.005, 0.5), ("coarse", 0.02, 1.0)]


def FaceNormal(face, p):
    u, v = face.Surface.parameter(p)
    n = face.normalAt(u, v)
    return n


def EdgeAngles(edge, f1, f2):
    angles = []
    a, b = edge.ParameterRange
    for k in range(kSamples):
        t = a + (b - a) * (k + 0.5) / kSamples
        p = edge.valueAt(t)
        n1, n2 = FaceNormal(f1, p), FaceNormal(f2, p)
        c = max(-1.0, min(1.0, n1.dot(n2) / (n1.Length * n2.Length)))
        angles.append(math.degrees(math.acos(c)))
    return min(angles), max(angles)


def ClassifyEdges(shape):
    """-> {edge index: (faces (i, j), min_deg, max_deg)} for two-face edges."""
    face_of = {}
    for fi, f in enumerate(shape.Faces):
        for e in f.Edges:
            face_of.setdefault(e.hashCode(), set()).add(fi)
    out = {}
    for ei, e in enumerate(shape.Edges):
        faces = sorted(face_of.get(e.hashCode(), ()))
        if len(faces) != 2 or e.Length < 1e-9:
            continue  # seams and degenerate edges
        lo, hi = EdgeAngles(e, shape.Faces[faces[0]], shape.Faces[faces[1]])
        out[ei] = (tuple(faces), lo, hi)
    return out


def F32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def MeshWithFaces(shape, lin, ang):
    mesh = MeshPart.meshFromShape(Shape=shape, LinearDeflection=lin,
                                  AngularDeflection=ang, Relative=False,
                                  Segments=True)
    facet_face = [-1] * mesh.CountFacets
    if mesh.countSegments() != len(shape.Faces):
        raise RuntimeError("segments %d != faces %d" % (mesh.countSegments(), len(shape.Faces)))
    for s in range(mesh.countSegments()):
        for f in mesh.getSegment(s):
            facet_face[f] = s
    return mesh, facet_face


def TruthLines(shape, mesh, facet_face, classes, tol):
    points, facets = mesh.Topology
    edge_faces = {}
    for fi, tri in enumerate(facets):
        for k in range(3):
            a, b = tri[k], tri[(k + 1) % 3]
            edge_faces.setdefault((min(a, b), max(a, b)), set()).add(facet_face[fi])
    by_pair = {}
    for ei, (faces, lo, hi) in classes.items():
        by_pair.setdefault(faces, []).append(ei)
    lines, sharp, ignored, seen = [], 0, 0, set()
    for (a, b), faces in edge_faces.items():
        if len(faces) != 2:
            continue
        pair = tuple(sorted(faces))
        for ei in by_pair.get(pair, ()):
            e = shape.Edges[ei]
            if max(e.distToShape(Part.Vertex(points[a]))[0],
                   e.distToShape(Part.Vertex(points[b]))[0]) > tol:
                continue
            _, lo, hi = classes[ei]
            if hi <= kTangentDeg:
                break
            tag = "s" if lo > kTangentDeg else "i"
            seen.add(ei)
            sharp += tag == "s"
            ignored += tag == "i"
            xyz = [F32(c) for p in (points[a], points[b]) for c in (p.x, p.y, p.z)]
            lines.append("%s %s %.3f %.3f %d" % (
                tag, " ".join("%.9g" % c for c in xyz), lo, hi, ei))
            break
    missing = [ei for ei, (_, lo, hi) in classes.items()
               if hi > kTangentDeg and ei not in seen]
    if missing:
        raise RuntimeError("sharp B-rep edges without mesh edges: %s" % missing)
    return lines, sharp, ignored


def Export(name, shape, setting):
    tag, lin_rel, ang = setting
    diag = shape.BoundBox.DiagonalLength
    mesh, facet_face = MeshWithFaces(shape, lin_rel * diag, ang)
    classes = ClassifyEdges(shape)
    lines, sharp, ignored = TruthLines(shape, mesh, facet_face, classes, 1e-5 * diag)
    stem = os.path.join(HERE, "%s_%s" % (name, tag))
    mesh.write(stem + ".stl")
    with open(stem + ".truth", "w") as f:
        f.write("# %s: FreeCAD %s, LinearDeflection %.4g mm (%.3g of diagonal), "
                "AngularDeflection %.3g rad; %d sharp, %d ignored mesh edges\n"
                % (name, ".".join(App.Version()[:3]), lin_rel * diag, lin_rel, ang,
                   sharp, ignored))
        f.write("\n".join(lines) + "\n")
    angles = sorted({round(lo) for _, lo, hi in classes.values() if lo > kTangentDeg})
    print("%-22s %-8s facets %6d sharp %5d ignored %4d angles %s" % (
        name, tag, mesh.CountFacets, sharp, ignored, angles))


def Main():
    only = sys.argv[-1] if len(sys.argv) > 1 and not sys.argv[-1].endswith(".py") else None
    for name, make in PARTS:
        if only and only != name:
            continue
        shape = make()
        if not shape.isValid() or len(shape.Solids) != 1:
            raise RuntimeError("%s: invalid or not one solid" % name)
        for setting in SETTINGS:
            Export(name, shape, setting)


Main()
