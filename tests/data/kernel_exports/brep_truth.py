# Meshes a FreeCAD (OpenCASCADE) solid with FreeCAD's standard mesher
# (MeshPart.meshFromShape, i.e. BRepMesh, what CAD STL export uses) and
# writes the exact feature truth beside it; or meshes it with gmsh (ExportGmsh),
# a second tessellation style, with the same truth. Used by
# make_kernel_exports.py and ../cad_holdout*/make_cad_holdout*.py; runs only
# inside freecadcmd.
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
import subprocess
import sys
import tempfile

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


def IsLine(e, axis=None):
    """A straight edge; with `axis`, one along it (either way)."""
    if not isinstance(e.Curve, Part.Line):
        return False
    if axis is None:
        return True
    d = e.Vertexes[1].Point - e.Vertexes[0].Point
    d.normalize()
    return abs(d.dot(App.Vector(*axis))) > 0.999


def IsCircle(e, r=None):
    """A circular edge; with `r`, one of that radius."""
    return isinstance(e.Curve, Part.Circle) and (
        r is None or abs(e.Curve.Radius - r) < 1e-6)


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


def MeshWithFaces(shape, lin, ang, relative=False):
    mesh = MeshPart.meshFromShape(Shape=shape, LinearDeflection=lin,
                                  AngularDeflection=ang, Relative=relative,
                                  Segments=True)
    facet_face = [-1] * mesh.CountFacets
    if mesh.countSegments() != len(shape.Faces):
        raise RuntimeError("segments %d != faces %d" % (mesh.countSegments(), len(shape.Faces)))
    for s in range(mesh.countSegments()):
        for f in mesh.getSegment(s):
            facet_face[f] = s
    return mesh, facet_face


def TruthLines(shape, points, facets, facet_face, classes, tol):
    # One index per float32 position, as a reader of the STL welds them:
    # FreeCAD's mesh may hold a position twice (one copy per face), and an
    # edge between those faces would otherwise have one facet per copy.
    first = {}
    rep = [first.setdefault(tuple(F32(c) for c in (p.x, p.y, p.z)), i)
           for i, p in enumerate(points)]
    edge_faces = {}
    for fi, tri in enumerate(facets):
        for k in range(3):
            a, b = rep[tri[k]], rep[tri[(k + 1) % 3]]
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


def WriteTruth(stem, header, lines):
    with open(stem + ".truth", "w") as f:
        f.write("# %s\n" % header)
        f.write("\n".join(lines) + "\n")


def Export(out_dir, name, shape, setting, report_fold=False):
    """setting: (name, linear deflection as a fraction of the diagonal,
    angular deflection in rad), or with a 4th entry "relative": then the
    linear deflection is BRepMesh's relative one, a fraction of the size of
    each edge and face (small features get finer facets than large ones);
    with a 4th entry "mm", it is in mm, whatever the part's size."""
    tag, lin_rel, ang = setting[:3]
    relative = len(setting) > 3 and setting[3] == "relative"
    diag = shape.BoundBox.DiagonalLength
    if len(setting) > 3 and setting[3] == "mm":  # lin_rel is in mm, whatever the size
        lin_rel /= diag
    mesh, facet_face = MeshWithFaces(shape, lin_rel if relative else lin_rel * diag, ang,
                                     relative)
    classes = ClassifyEdges(shape)
    points, facets = mesh.Topology
    lines, sharp, ignored = TruthLines(shape, points, facets, facet_face, classes, 1e-5 * diag)
    stem = os.path.join(out_dir, "%s_%s" % (name, tag))
    mesh.write(stem + ".stl")
    header = ("%s: FreeCAD %s, LinearDeflection %.4g mm (%.3g of diagonal), "
              "AngularDeflection %.3g rad; %d sharp, %d ignored mesh edges"
              % (name, ".".join(App.Version()[:3]), lin_rel * diag, lin_rel, ang,
                 sharp, ignored))
    if relative:
        header = ("%s: FreeCAD %s, relative LinearDeflection %.3g (of each edge's "
                  "and face's size), AngularDeflection %.3g rad; %d sharp, %d ignored "
                  "mesh edges" % (name, ".".join(App.Version()[:3]), lin_rel, ang,
                                  sharp, ignored))
    if report_fold:  # the older sets' headers stay as they were written
        header += "; other edges fold at most %.1f deg" % MaxSmoothDihedral(
            points, facets, lines)
    WriteTruth(stem, header, lines)
    angles = sorted({round(lo) for _, lo, hi in classes.values() if lo > kTangentDeg})
    print("%-22s %-8s facets %6d sharp %5d ignored %4d angles %s" % (
        name, tag, mesh.CountFacets, sharp, ignored, angles))


# A second tessellation style: gmsh's Frontal-Delaunay surface mesher
# (isotropic triangles, vertices inside plane faces, no long slivers).
# (name, largest element size as a fraction of the diagonal, elements per
# 2 pi of curvature). 12 per 2 pi is 30 degrees a step: a facet then stays
# within about 15-20 degrees of its surface and two facets of a smooth face
# meet at 33 degrees at most (MaxSmoothDihedral, in each truth file's
# header), as the issue asks of the meshes a detector is judged on (within
# 20 degrees of the surface). At 6 per 2 pi (60 degrees a step) fillet and
# bend facets met at 45-62 degrees, which no detector can tell from a
# chamfer. Sizes are not grown inward from the boundary, so plane faces keep
# large triangles.
GMSH_SETTINGS = [("gmsh", 0.05, 12)]
# gmsh's surface algorithms by number (a setting's optional 4th entry; 6
# when absent).
GMSH_ALGORITHMS = {1: "MeshAdapt", 5: "Delaunay", 6: "Frontal-Delaunay",
                   9: "packing of parallelograms"}


def ReadMsh2(path):
    """-> (node id -> Vector, [(surface tag, (id, id, id))]) of a gmsh
    ASCII 2.2 file's triangles."""
    lines = open(path).read().split("\n")
    nodes, tris = {}, []
    k = lines.index("$Nodes") + 2
    while lines[k] != "$EndNodes":
        f = lines[k].split()
        nodes[int(f[0])] = App.Vector(float(f[1]), float(f[2]), float(f[3]))
        k += 1
    k = lines.index("$Elements") + 2
    while lines[k] != "$EndElements":
        f = [int(x) for x in lines[k].split()]
        if f[1] == 2:  # a 3-node triangle: id type ntags tags... nodes
            tris.append((f[3 + f[2] - 1], tuple(f[3 + f[2]:])))
        k += 1
    return nodes, tris


def OrientOutward(facets):
    """Turns facets (lists of 3 indices) so that neighbours agree and the
    volume they enclose is positive; gmsh orients each surface on its own."""
    by_edge = {}
    for fi, t in enumerate(facets):
        for k in range(3):
            by_edge.setdefault(frozenset((t[k], t[(k + 1) % 3])), []).append(fi)
    if any(len(v) != 2 for v in by_edge.values()):
        raise RuntimeError("gmsh mesh is not closed and manifold")
    done, stack = {0}, [0]
    while stack:
        fi = stack.pop()
        t = facets[fi]
        for k in range(3):
            a, b = t[k], t[(k + 1) % 3]
            for fj in by_edge[frozenset((a, b))]:
                if fj in done:
                    continue
                u = facets[fj]
                if any(u[m] == a and u[(m + 1) % 3] == b for m in range(3)):
                    u.reverse()  # the same edge direction: opposite orientation
                done.add(fj)
                stack.append(fj)
    if len(done) != len(facets):
        raise RuntimeError("gmsh mesh has more than one component")
    return facets


def FaceOfSurface(shape, points, facets, tag_of):
    """gmsh's surface tags -> indices of shape.Faces. gmsh numbers an OCC
    shape's faces in the order FreeCAD lists them, from 1; checked: the
    corners of a few triangles of each surface lie on that face."""
    by_tag = {}
    for fi, tag in enumerate(tag_of):
        by_tag.setdefault(tag, []).append(fi)
    if sorted(by_tag) != list(range(1, len(shape.Faces) + 1)):
        raise RuntimeError("gmsh surfaces are not the solid's faces")
    tol = 1e-5 * shape.BoundBox.DiagonalLength
    for tag, tris in by_tag.items():
        face = shape.Faces[tag - 1]
        for fi in tris[:: max(1, len(tris) // 5)][:5]:
            if max(face.distToShape(Part.Vertex(points[i]))[0] for i in facets[fi]) > tol:
                raise RuntimeError("gmsh surface %d is not face %d" % (tag, tag - 1))
    return {tag: tag - 1 for tag in by_tag}


def GmshMesh(shape, size, per_2pi, algorithm=6, extend=0):
    """-> (points, facets, facet_face) of gmsh's mesh of shape. extend 1
    grows element sizes inward from the boundary curves' (gmsh's default;
    0, the older sets', lets plane faces keep large elements)."""
    with tempfile.TemporaryDirectory() as tmp:
        brep, msh = os.path.join(tmp, "part.brep"), os.path.join(tmp, "part.msh")
        shape.exportBrep(brep)
        # Algorithm 9 orders some of its work by memory address: its meshes
        # differ from run to run unless address randomization is off.
        fixed = ["setarch", "-R"] if algorithm == 9 else []
        subprocess.run(fixed + ["gmsh", brep, "-2", "-format", "msh2", "-o", msh, "-v", "2",
                        "-setnumber", "Mesh.Algorithm", str(algorithm),
                        "-setnumber", "Mesh.MeshSizeMax", repr(size),
                        "-setnumber", "Mesh.MeshSizeExtendFromBoundary", str(extend),
                        "-setnumber", "Mesh.MeshSizeFromCurvature", str(per_2pi)],
                       check=True, stdout=subprocess.DEVNULL)
        nodes, tris = ReadMsh2(msh)
    index, points, facets, tag_of = {}, [], [], []
    for tag, ids in tris:
        for i in ids:
            if i not in index:
                index[i] = len(points)
                points.append(nodes[i])
        facets.append([index[i] for i in ids])
        tag_of.append(tag)
    facets = OrientOutward(facets)
    if SignedVolume(points, facets) < 0:
        for t in facets:
            t.reverse()
    face_of = FaceOfSurface(shape, points, facets, tag_of)
    return points, facets, [face_of[t] for t in tag_of]


def MaxSmoothDihedral(points, facets, lines):
    """-> the largest angle (deg) between the normals of two facets that
    meet at a mesh edge not in the truth lines: how far the mesher lets a
    smooth surface fold."""
    truth = set()
    for line in lines:
        c = [F32(float(x)) for x in line.split()[1:7]]
        truth.add(frozenset((tuple(c[:3]), tuple(c[3:]))))
    # Edges are keyed by their ends' float32 positions, as the STL has them:
    # FreeCAD's mesh may hold one position twice (then an index edge has a
    # single facet).
    key = [tuple(F32(x) for x in (p.x, p.y, p.z)) for p in points]
    normals, by_edge = [], {}
    for fi, (a, b, c) in enumerate(facets):
        n = (points[b] - points[a]).cross(points[c] - points[a])
        normals.append(n.normalize() if n.Length > 0 else n)
        for u, v in ((a, b), (b, c), (c, a)):
            by_edge.setdefault(frozenset((key[u], key[v])), []).append(fi)
    worst = 0.0
    for ends, fs in by_edge.items():
        if len(fs) == 2 and ends not in truth:
            cos = max(-1.0, min(1.0, normals[fs[0]].dot(normals[fs[1]])))
            worst = max(worst, math.degrees(math.acos(cos)))
    return worst


def SignedVolume(points, facets):
    return sum(points[a].dot(points[b].cross(points[c])) for a, b, c in facets) / 6


def WriteStl(path, points, facets):
    """A binary STL of float32 corners, as FreeCAD writes them."""
    with open(path, "wb") as f:
        f.write(b"gmsh mesh of an OpenCASCADE solid".ljust(80, b" "))
        f.write(struct.pack("<I", len(facets)))
        for a, b, c in facets:
            n = (points[b] - points[a]).cross(points[c] - points[a])
            if n.Length > 0:
                n.normalize()
            f.write(struct.pack("<12fH", n.x, n.y, n.z, *[
                x for i in (a, b, c) for x in (points[i].x, points[i].y, points[i].z)], 0))


def ExportGmsh(out_dir, name, shape, setting):
    tag, size_rel, per_2pi = setting[:3]
    algorithm = setting[3] if len(setting) > 3 else 6
    extend = setting[4] if len(setting) > 4 else 0
    diag = shape.BoundBox.DiagonalLength
    points, facets, facet_face = GmshMesh(shape, size_rel * diag, per_2pi, algorithm, extend)
    classes = ClassifyEdges(shape)
    lines, sharp, ignored = TruthLines(shape, points, facets, facet_face, classes, 1e-5 * diag)
    stem = os.path.join(out_dir, "%s_%s" % (name, tag))
    WriteStl(stem + ".stl", points, facets)
    fold = MaxSmoothDihedral(points, facets, lines)
    WriteTruth(stem, "%s: gmsh (%s), largest element %.4g mm (%.3g of "
               "diagonal), %d elements per 2 pi of curvature; %d sharp, %d ignored mesh "
               "edges; other edges fold at most %.1f deg%s"
               % (name, GMSH_ALGORITHMS[algorithm], size_rel * diag, size_rel, per_2pi,
                  sharp, ignored, fold,
                  "; sizes grown from the boundary" if extend else ""), lines)
    print("%-22s %-8s facets %6d sharp %5d ignored %4d max smooth dihedral %.1f" % (
        name, tag, len(facets), sharp, ignored, fold))


def Run(out_dir, parts, gmsh_settings=(), settings=SETTINGS, report_fold=False):
    """Meshes and writes every (name, make) of parts, or only the one named
    by the last command-line argument, by FreeCAD's mesher at `settings`;
    with gmsh_settings, gmsh meshes them too. report_fold writes the largest
    smooth fold into the FreeCAD meshes' truth headers too."""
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
        for setting in settings:
            Export(out_dir, name, shape, setting, report_fold)
        for setting in gmsh_settings:
            ExportGmsh(out_dir, name, shape, setting)
