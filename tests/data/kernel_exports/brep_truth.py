# Meshes a FreeCAD (OpenCASCADE) solid with FreeCAD's standard mesher
# (MeshPart.meshFromShape, i.e. BRepMesh, what CAD STL export uses) and
# writes the exact feature truth beside it. Used by make_kernel_exports.py
# and ../cad_holdout/make_cad_holdout.py; runs only inside freecadcmd.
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

kTangentDeg = 3.0
kSamples = 9
# (name, linear deflection as a fraction of the bounding-box diagonal,
# angular deflection in radians). FreeCAD's Standard mesher defaults to
# 0.1 mm and about 28.5 degrees (0.5 rad); our parts are 40-100 mm across
# (diagonals 45-115 mm), so "fine" is near that default.
SETTINGS = [("fine", 0.002, 0.35), ("typical", 0.005, 0.5), ("coarse", 0.02, 1.0)]

def Box(x, y, z, at=(0, 0, 0)):
    """Shorthands both sets' parts are built with."""
    return Part.makeBox(x, y, z, App.Vector(*at))


def Cyl(r, h, at=(0, 0, 0), axis=(0, 0, 1)):
    return Part.makeCylinder(r, h, App.Vector(*at), App.Vector(*axis))


def EdgesWhere(shape, pred):
    return [e for e in shape.Edges if pred(e)]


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


def Export(out_dir, name, shape, setting):
    tag, lin_rel, ang = setting
    diag = shape.BoundBox.DiagonalLength
    mesh, facet_face = MeshWithFaces(shape, lin_rel * diag, ang)
    classes = ClassifyEdges(shape)
    lines, sharp, ignored = TruthLines(shape, mesh, facet_face, classes, 1e-5 * diag)
    stem = os.path.join(out_dir, "%s_%s" % (name, tag))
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


def Run(out_dir, parts):
    """Meshes and writes every (name, make) of parts, or only the one named
    by the last command-line argument."""
    only = sys.argv[-1] if len(sys.argv) > 1 and not sys.argv[-1].endswith(".py") else None
    for name, make in parts:
        if only and only != name:
            continue
        shape = make()
        if not shape.isValid() or len(shape.Solids) != 1:
            raise RuntimeError("%s: invalid or not one solid" % name)
        # isValid passes a solid revolved from a self-crossing profile; the
        # Boolean check finds the self-intersection (it raises).
        shape.check(True)
        for setting in SETTINGS:
            Export(out_dir, name, shape, setting)
