"""Meshes into Draco buffers, and the vertex ids the server will use.

Debian ships no Draco binding for Python, so meshes are encoded by Debian's
`draco_encoder` tool (package `draco`) from a binary PLY, with sequential
connectivity (which keeps the point order, unreferenced points included)
and no quantization. Its PLY reader takes float32 positions only, so
positions travel as float32; the C++ client sends float64 losslessly.

Such a buffer has no "ridgeline_vertex_id" attribute, so the server numbers
vertices by the protocol's rule for other encoders: Draco's point order,
points with bitwise-equal positions welded into the first. This module
computes that numbering on the caller's side and maps the server's ids
back to the caller's: every id in a result is an index into the caller's
vertex list, as with the C++ client. Vertices whose float32 positions are
equal are one vertex to the server; results name the first of them.
"""
import os
import struct
import subprocess
import tempfile

import numpy as np


def read_mesh_file(path):
    """(positions (N,3) float64, triangles (M,3) int64) of an OBJ or OFF file,
    vertices in file order (polygons are fanned into triangles)."""
    ext = os.path.splitext(path)[1].lower()
    if ext == ".obj":
        return _read_obj(path)
    if ext == ".off":
        return _read_off(path)
    raise ValueError(f"{path}: unsupported mesh type {ext!r}; pass an .obj, "
                     ".off or .drc file, or (positions, triangles) arrays")


def _fan(polygon):
    return [(polygon[0], polygon[i], polygon[i + 1])
            for i in range(1, len(polygon) - 1)]


def _read_obj(path):
    positions, triangles = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                positions.append([float(x) for x in parts[1:4]])
            elif parts[0] == "f":
                ids = [int(p.split("/")[0]) for p in parts[1:]]
                ids = [i - 1 if i > 0 else len(positions) + i for i in ids]
                triangles += _fan(ids)
    return _arrays(positions, triangles, path)


def _read_off(path):
    with open(path) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    if not words or not words[0].endswith("OFF"):
        raise ValueError(f"{path}: not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    at = 4
    positions = [[float(x) for x in words[at + 3 * i:at + 3 * i + 3]]
                 for i in range(nv)]
    at += 3 * nv
    triangles = []
    for _ in range(nf):
        n = int(words[at])
        triangles += _fan([int(x) for x in words[at + 1:at + 1 + n]])
        at += 1 + n
    return _arrays(positions, triangles, path)


def _arrays(positions, triangles, what):
    p = np.asarray(positions, dtype=np.float64).reshape(-1, 3)
    t = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    if t.size and (t.min() < 0 or t.max() >= len(p)):
        raise ValueError(f"{what}: a face names a vertex out of range")
    return p, t


def as_arrays(positions, triangles):
    """Checked (N,3) float64 and (M,3) int64 copies of array-likes."""
    return _arrays(positions, triangles, "the mesh arrays")


def server_vertex_ids(positions):
    """For the server's vertex s, the caller's vertex it stands for: the
    first caller vertex of each distinct float32 position, in order."""
    p32 = np.ascontiguousarray(positions, dtype=np.float32)
    keys = p32.view(np.dtype((np.void, 12))).ravel()
    _, first = np.unique(keys, return_index=True)
    return np.sort(first)


def encode_draco(positions, triangles):
    """A Draco buffer of the mesh (sequential, unquantized float32)."""
    header = ("ply\nformat binary_little_endian 1.0\n"
              f"element vertex {len(positions)}\n"
              "property float x\nproperty float y\nproperty float z\n"
              f"element face {len(triangles)}\n"
              "property list uchar int vertex_indices\nend_header\n").encode()
    faces = np.empty(len(triangles), dtype=[("n", "u1"), ("v", "<i4", 3)])
    faces["n"] = 3
    faces["v"] = triangles
    with tempfile.TemporaryDirectory(prefix="ridgeline_") as d:
        ply, drc = os.path.join(d, "mesh.ply"), os.path.join(d, "mesh.drc")
        with open(ply, "wb") as f:
            f.write(header)
            f.write(np.asarray(positions, dtype="<f4").tobytes())
            f.write(faces.tobytes())
        run = subprocess.run(["draco_encoder", "-i", ply, "-o", drc, "-cl", "0",
                              "-qp", "0"], capture_output=True, text=True)
        if run.returncode != 0:
            raise RuntimeError("draco_encoder failed: " +
                               (run.stdout + run.stderr).strip()[-300:])
        with open(drc, "rb") as f:
            return f.read()
