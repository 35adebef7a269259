"""The --export files as other tools read them.

VTK's own vtkXMLPolyDataReader (Debian's python3-vtk9, the reader ParaView
uses) must load the .vtp and see exactly the mesh, patches, feature lines
and corners of the JSON next to it; the PLY and OBJ feature lines must
hold the same edges and curves. Usage: vtk_export_test.py RIDGELINE MESH
"""
import json
import subprocess
import sys
import tempfile
import unittest

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

CLIENT, MESH = sys.argv[1], sys.argv[2]
KIND_CODES = {"tip": 1, "terminus": 2, "turn": 3, "junction": 4, "open_end": 5}


class VtkExportTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="ridgeline_export_")
        subprocess.run([CLIENT, "detect", "--local", "--progress=false",
                        "--export", "vtp,ply,obj", "--out_dir", cls.dir, MESH],
                       check=True, stdout=subprocess.DEVNULL)
        stem = MESH.rsplit("/", 1)[-1].rsplit(".", 1)[0]
        cls.base = f"{cls.dir}/{stem}"
        with open(cls.base + ".json") as f:
            cls.result = json.load(f)

    def test_vtk_reader_sees_the_result(self):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(self.base + ".vtp")
        reader.Update()
        self.assertEqual(reader.GetErrorCode(), 0)
        poly = reader.GetOutput()
        r = self.result
        self.assertEqual(poly.GetNumberOfPoints(), r["mesh"]["vertices"])
        self.assertEqual(poly.GetNumberOfPolys(), r["mesh"]["faces"])
        self.assertEqual(poly.GetNumberOfLines(), len(r["feature_edges"]))
        self.assertEqual(poly.GetNumberOfVerts(), len(r["feature_vertices"]))
        self.assertEqual(poly.GetPoints().GetDataType(), 11)  # VTK_DOUBLE

        n_verts, n_lines = poly.GetNumberOfVerts(), poly.GetNumberOfLines()
        cells = poly.GetCellData()
        patch = vtk_to_numpy(cells.GetArray("patch"))
        self.assertEqual(list(patch[n_verts + n_lines:]),
                         r["patches"]["face_patch"])
        self.assertEqual(int(patch.max()) + 1, len(r["patches"]["list"]))
        curve = vtk_to_numpy(cells.GetArray("curve"))
        self.assertEqual(list(curve[n_verts:n_verts + n_lines]),
                         r["feature_edge_curves"])
        angle = vtk_to_numpy(cells.GetArray("face_angle_deg"))
        self.assertEqual(list(angle[n_verts:n_verts + n_lines]),
                         r["feature_edge_angles_deg"])
        # Lines join the JSON's vertex pairs, in order.
        for i in (0, n_lines // 2, n_lines - 1):
            ids = poly.GetCell(n_verts + i).GetPointIds()
            self.assertEqual([ids.GetId(0), ids.GetId(1)], r["feature_edges"][i])

        kind = vtk_to_numpy(poly.GetPointData().GetArray("kind"))
        rank = vtk_to_numpy(poly.GetPointData().GetArray("rank"))
        for c in r["feature_vertices"]:
            self.assertEqual(kind[c["vertex"]], KIND_CODES[c["kind"]])
            self.assertEqual(rank[c["vertex"]], c["rank"])
            # Double precision: the position reads back bit for bit.
            self.assertEqual(list(poly.GetPoint(c["vertex"])), c["position"])
        self.assertEqual(int((kind > 0).sum()), len(r["feature_vertices"]))

    def test_ply_holds_the_feature_edges(self):
        with open(self.base + ".ply") as f:
            text = f.read()
        header, body = text.split("end_header\n")
        counts = dict(line.split()[1:3] for line in header.splitlines()
                      if line.startswith("element"))
        self.assertEqual(int(counts["edge"]), len(self.result["feature_edges"]))
        rows = body.splitlines()
        vertices = int(counts["vertex"])
        edge_rows = rows[vertices:]
        self.assertEqual([int(x.split()[2]) for x in edge_rows],
                         self.result["feature_edge_curves"])

    def test_obj_has_one_polyline_per_curve(self):
        with open(self.base + ".obj") as f:
            lines = f.read().splitlines()
        objects = [x for x in lines if x.startswith("o curve_")]
        polylines = [x for x in lines if x.startswith("l ")]
        self.assertEqual(len(objects), len(self.result["curves"]))
        segments = sum(len(x.split()) - 2 for x in polylines)
        self.assertEqual(segments, len(self.result["feature_edges"]))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
