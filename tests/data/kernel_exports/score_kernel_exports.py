#!/usr/bin/python3
# Scores Ridgeline results on the kernel exports against their truth, beside
# plain dihedral thresholds (40 degrees, and the best of 20..60 per mesh).
#
#   for f in tests/data/kernel_exports/*.stl; do
#     build/client/ridgeline detect --local $f -o /tmp/ke/$(basename $f .stl).json
#   done
#   python3 tests/data/kernel_exports/score_kernel_exports.py /tmp/ke [--misses]
#
# --data=DIR scores the meshes of another folder made the same way (e.g.
# tests/data/cad_holdout); --parts adds pooled figures per part.
#
# Topology (the "topo" columns, 1 when exact): the feature edges' graph, cut
# at every vertex where other than two feature edges meet, has the truth's
# number of curves, junctions of each rank and open ends; and for Ridgeline,
# each turn corner (rank 2) sits at a vertex of the B-rep (where two B-rep
# edges meet), never in the middle of one uniform crease. Turns are not
# required at B-rep vertices: the truth does not say which joins are tangent.
#
# Vertex ids follow Ridgeline's STL rule: distinct corner positions in order
# of first appearance (these files have no near-duplicates, so the 1e-6 weld
# is the identity weld; the script checks the count against the result).
import glob
import json
import math
import os
import struct
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
THRESHOLDS = (20, 30, 40, 50, 60)


def ReadStl(path):
    data = open(path, "rb").read()
    n = struct.unpack_from("<I", data, 80)[0]
    if 84 + 50 * n != len(data):
        raise ValueError(path + ": not a binary STL")
    ids, pos, tris = {}, [], []
    for i in range(n):
        vals = struct.unpack_from("<12f", data, 84 + 50 * i)
        tri = []
        for k in range(3):
            p = vals[3 + 3 * k: 6 + 3 * k]
            if p not in ids:
                ids[p] = len(pos)
                pos.append(p)
            tri.append(ids[p])
        tris.append(tri)
    return ids, np.array(pos), np.array(tris)


def ReadTruth(path, ids):
    sharp, ignored, info = set(), set(), {}
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        a = ids[tuple(struct.unpack("<3f", struct.pack("<3f", *map(float, f[1:4]))))]
        b = ids[tuple(struct.unpack("<3f", struct.pack("<3f", *map(float, f[4:7]))))]
        e = (min(a, b), max(a, b))
        (sharp if f[0] == "s" else ignored).add(e)
        info[e] = (float(f[7]), float(f[8]), int(f[9]))
    return sharp, ignored, info


def Dihedrals(pos, tris):
    n = np.cross(pos[tris[:, 1]] - pos[tris[:, 0]], pos[tris[:, 2]] - pos[tris[:, 0]])
    n /= np.linalg.norm(n, axis=1)[:, None]
    faces = {}
    for fi, t in enumerate(tris):
        for k in range(3):
            a, b = int(t[k]), int(t[(k + 1) % 3])
            faces.setdefault((min(a, b), max(a, b)), []).append(fi)
    angle = {}
    for e, fs in faces.items():
        if len(fs) != 2:
            angle[e] = 180.0
        else:
            c = float(np.clip(np.dot(n[fs[0]], n[fs[1]]), -1, 1))
            angle[e] = math.degrees(math.acos(c))
    return angle


def GraphTopology(edges):
    # (curves, {rank: count} of vertices with other than two edges).
    adj = {}
    for a, b in edges:
        adj.setdefault(a, []).append(b)
        adj.setdefault(b, []).append(a)
    ranks = {}
    for v, nb in adj.items():
        if len(nb) != 2:
            ranks[len(nb)] = ranks.get(len(nb), 0) + 1
    seen, curves = set(), 0

    def Walk(v, w):
        while True:
            seen.add((min(v, w), max(v, w)))
            if len(adj[w]) != 2:
                return
            nxt = [u for u in adj[w] if (min(w, u), max(w, u)) not in seen]
            if not nxt:
                return
            v, w = w, nxt[0]

    for v, nb in sorted(adj.items()):
        if len(nb) == 2:
            continue
        for w in nb:
            if (min(v, w), max(v, w)) not in seen:
                curves += 1
                Walk(v, w)
    for a, b in sorted(edges):
        if (a, b) not in seen:
            curves += 1
            Walk(a, b)
    return curves, ranks


def BrepVertices(sharp, info):
    # Vertices where truth edges of two different B-rep edges meet.
    ids = {}
    for e in sharp:
        for v in e:
            ids.setdefault(v, set()).add(info[e][2])
    return {v for v, s in ids.items() if len(s) > 1}


def TopologyExact(truth_topology, detected, ignored, turns=(), brep=()):
    return int(GraphTopology(detected - ignored) == truth_topology and
               all(v in brep for v in turns))


def Score(sharp, ignored, detected):
    d = detected - ignored
    tp = len(d & sharp)
    return tp, len(d - sharp), len(sharp - d)


def F1(tp, fp, fn):
    return 2 * tp / (2 * tp + fp + fn) if tp + fp + fn else 1.0


def Prf(s):
    tp, fp, fn = s
    p = tp / (tp + fp) if tp + fp else 1.0
    r = tp / (tp + fn) if tp + fn else 1.0
    return p, r, F1(*s)


def Threshold(angle, t):
    return {e for e, a in angle.items() if a >= t}


def Add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def Main():
    results = sys.argv[1]
    misses = "--misses" in sys.argv
    data = HERE
    for arg in sys.argv[2:]:
        if arg.startswith("--data="):
            data = arg[len("--data="):]
    per_part = {}
    pooled = {"ridgeline": (0, 0, 0), "t40": (0, 0, 0), "best": (0, 0, 0)}
    topo = {k: 0 for k in pooled}
    print("| mesh | faces | truth | Ridgeline P / R / F1 | topo | 40 deg P / R / F1 | topo "
          "| best t | best F1 | topo |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for stl in sorted(glob.glob(os.path.join(data, "*.stl"))):
        stem = os.path.basename(stl)[:-4]
        ids, pos, tris = ReadStl(stl)
        sharp, ignored, info = ReadTruth(stl[:-4] + ".truth", ids)
        res = json.load(open(os.path.join(results, stem + ".json")))
        if res["mesh"]["vertices"] != len(pos):
            raise ValueError("%s: %d vertices, result has %d" % (stem, len(pos), res["mesh"]["vertices"]))
        got = {tuple(e) for e in res["feature_edges"]}
        angle = Dihedrals(pos, tris)
        rl = Score(sharp, ignored, got)
        by_t = {t: Score(sharp, ignored, Threshold(angle, t)) for t in THRESHOLDS}
        best_t = max(THRESHOLDS, key=lambda t: (F1(*by_t[t]), -abs(t - 40)))
        truth_topology = GraphTopology(sharp)
        turns = [c["vertex"] for c in res["feature_vertices"] if c["rank"] == 2]
        exact = {
            "ridgeline": TopologyExact(truth_topology, got, ignored, turns,
                                       BrepVertices(sharp, info)),
            "t40": TopologyExact(truth_topology, Threshold(angle, 40), ignored),
            "best": TopologyExact(truth_topology, Threshold(angle, best_t), ignored)}
        for k in topo:
            topo[k] += exact[k]
        pooled["ridgeline"] = Add(pooled["ridgeline"], rl)
        pooled["t40"] = Add(pooled["t40"], by_t[40])
        pooled["best"] = Add(pooled["best"], by_t[best_t])
        part = per_part.setdefault(stem.rsplit("_", 1)[0], {k: (0, 0, 0) for k in pooled})
        for k, v in (("ridgeline", rl), ("t40", by_t[40]), ("best", by_t[best_t])):
            part[k] = Add(part[k], v)
        print("| %s | %d | %d | %.3f / %.3f / **%.3f** | %d | %.3f / %.3f / %.3f | %d | %d | %.3f "
              "| %d |" % (stem, len(tris), len(sharp), *Prf(rl), exact["ridgeline"], *Prf(by_t[40]),
                          exact["t40"], best_t, F1(*by_t[best_t]), exact["best"]))
        if misses:
            Misses(stem, sharp, ignored, info, got, angle)
    if "--parts" in sys.argv:
        print("| part | Ridgeline P / R / F1 | 40 deg F1 | best per mesh F1 |")
        print("|---|---|---|---|")
        for name, p in sorted(per_part.items()):
            print("| %s | %.3f / %.3f / **%.3f** | %.3f | %.3f |" % (
                name, *Prf(p["ridgeline"]), F1(*p["t40"]), F1(*p["best"])))
    meshes = len(glob.glob(os.path.join(data, "*.stl")))
    for k, s in pooled.items():
        print("pooled %-9s P %.3f R %.3f F1 %.4f (tp %d fp %d fn %d) topology %d/%d" % (
            k, *Prf(s), *s, topo[k], meshes))


def Misses(stem, sharp, ignored, info, got, angle):
    # False negatives grouped by their B-rep edge's angle range: how many
    # B-rep edges lost edges, how many mesh edges, their mesh angles.
    fn = sharp - got
    fp = got - sharp - ignored
    by_range = {}
    for e in fn:
        lo, hi, ei = info[e]
        edges, mesh_angles = by_range.setdefault((round(lo), round(hi)), (set(), []))
        edges.add(ei)
        mesh_angles.append(angle[e])
    for (lo, hi), (edges, mesh_angles) in sorted(by_range.items()):
        print("   FN %d..%d deg: %d brep edges (%s), %d mesh edges, mesh angles %.0f..%.0f" % (
            lo, hi, len(edges), " ".join(map(str, sorted(edges)[:8])) +
            (" ..." if len(edges) > 8 else ""), len(mesh_angles), min(mesh_angles),
            max(mesh_angles)))
    if fp:
        hist = {}
        for e in fp:
            b = int(angle[e] // 10) * 10
            hist[b] = hist.get(b, 0) + 1
        print("   FP %d: mesh angle buckets %s" % (len(fp), sorted(hist.items())))


Main()
