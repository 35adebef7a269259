#!/usr/bin/python3
"""A second, independent Ridgeline client: Python's grpcio (Debian's
python3-grpcio, so run with /usr/bin/python3), stubs generated at build time
by protoc + grpc_python_plugin, the mesh encoded by Debian's draco_encoder.

Starts a real ridgeline-server on 127.0.0.1 (port chosen by the OS), then
checks Health, reflection and Detect answers against a unit cube's known
features: 12 feature edges at 90 degrees, 8 rank-3 junctions, 12 curves.

Usage: python_client_test.py SERVER_BINARY STUBS_DIR
"""
import os
import subprocess
import sys
import unittest

SERVER, STUBS = sys.argv[1], sys.argv[2]
sys.path.insert(0, STUBS)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import grpc  # noqa: E402
import health_pb2  # noqa: E402
import health_pb2_grpc  # noqa: E402
import reflection_pb2  # noqa: E402
import reflection_pb2_grpc  # noqa: E402
from ridgeline.v1 import feature_service_pb2 as pb  # noqa: E402
from ridgeline.v1 import feature_service_pb2_grpc as pb_grpc  # noqa: E402
from server_process import ServerProcess  # noqa: E402

CUBE_OBJ = """v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
"""


class PythonClientTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = ServerProcess(SERVER)
        cls.dir, cls.target = cls.server.dir, cls.server.target
        cls.channel = grpc.insecure_channel(cls.target)

        obj = os.path.join(cls.dir, "cube.obj")
        drc = os.path.join(cls.dir, "cube.drc")
        with open(obj, "w") as f:
            f.write(CUBE_OBJ)
        subprocess.run(["draco_encoder", "-i", obj, "-o", drc], check=True,
                       stdout=subprocess.DEVNULL)
        with open(drc, "rb") as f:
            cls.cube = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.channel.close()
        code = cls.server.stop()
        assert code == 0, "server exit code %d" % code

    def test_health(self):
        stub = health_pb2_grpc.HealthStub(self.channel)
        for service in ("", "ridgeline.v1.FeatureService"):
            reply = stub.Check(health_pb2.HealthCheckRequest(service=service),
                               timeout=10)
            self.assertEqual(reply.status,
                             health_pb2.HealthCheckResponse.SERVING)

    def test_reflection_lists_the_service(self):
        stub = reflection_pb2_grpc.ServerReflectionStub(self.channel)
        request = reflection_pb2.ServerReflectionRequest(list_services="")
        names = [s.name for reply in stub.ServerReflectionInfo(iter([request]),
                                                               timeout=10)
                 for s in reply.list_services_response.service]
        self.assertIn("ridgeline.v1.FeatureService", names)

    def requests(self, chunk=40):
        header = pb.DetectHeader(request_id="python-cube",
                                 encoding=pb.MESH_ENCODING_DRACO,
                                 total_bytes=len(self.cube))
        header.parameters.face_angle_upper_deg = 45.0
        yield pb.DetectRequest(header=header)
        for at in range(0, len(self.cube), chunk):
            yield pb.DetectRequest(chunk=self.cube[at:at + chunk])

    def test_detect_a_cube(self):
        stub = pb_grpc.FeatureServiceStub(self.channel)
        edges, corners, curves, progress, summary = [], [], [], 0, None
        for reply in stub.Detect(self.requests(), timeout=30):
            kind = reply.WhichOneof("kind")
            if kind == "progress":
                progress += 1
                self.assertIsNone(summary)
            elif kind == "batch":
                edges += reply.batch.feature_edges
                corners += reply.batch.feature_vertices
                curves += reply.batch.curves
            else:
                summary = reply.summary
        self.assertGreater(progress, 0)
        self.assertIsNotNone(summary)
        self.assertEqual(summary.request_id, "python-cube")
        self.assertEqual((summary.vertices, summary.faces), (8, 12))
        self.assertEqual(summary.feature_edge_count, len(edges))
        self.assertEqual(len(edges), 12)
        for e in edges:
            self.assertLess(e.v0, e.v1)
            self.assertAlmostEqual(e.face_angle_deg, 90.0, places=6)
        self.assertEqual(len(corners), 8)
        for c in corners:
            self.assertEqual((c.rank, c.kind), (3, pb.CORNER_KIND_JUNCTION))
        self.assertEqual(len(curves), 12)
        # The effective parameters: ours, and the defaults for the rest.
        self.assertTrue(summary.parameters.HasField("face_angle_lower_deg"))
        self.assertEqual(summary.parameters.face_angle_upper_deg, 45.0)
        self.assertEqual(summary.parameters.face_angle_lower_deg, 5.0)
        self.assertEqual(summary.received_bytes, len(self.cube))
        self.assertEqual(summary.intake.input_vertices, 8)

    def test_missing_header_is_invalid_argument(self):
        stub = pb_grpc.FeatureServiceStub(self.channel)
        with self.assertRaises(grpc.RpcError) as raised:
            list(stub.Detect(iter([pb.DetectRequest(chunk=self.cube)]),
                             timeout=10))
        self.assertEqual(raised.exception.code(),
                         grpc.StatusCode.INVALID_ARGUMENT)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
