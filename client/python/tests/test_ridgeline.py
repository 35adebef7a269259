#!/usr/bin/python3
"""The Python client against a real ridgeline-server process.

Checks that its vertex ids are the caller's (the same ids as the C++
client's JSON for the same file, and the caller's own order for arrays in
any order, with unused and duplicate vertices), match, health, errors, the
README's Python example, and that pip installs the package from the
repository.

Usage: test_ridgeline.py SERVER_BINARY CLIENT_BINARY REPO_ROOT
"""
import json
import os
import re
import shutil
import subprocess
import sys
import unittest

SERVER, CLIENT, REPO = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, os.path.join(REPO, "tests", "server"))

import grpc  # noqa: E402
import numpy as np  # noqa: E402
import ridgeline  # noqa: E402
from server_process import ServerProcess  # noqa: E402

FANDISK = os.path.join(REPO, "tests", "data", "fandisk.off")
CUBE_POSITIONS = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0),
                  (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
CUBE_TRIANGLES = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5),
                  (0, 5, 4), (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6),
                  (3, 0, 4), (3, 4, 7)]


class RidgelineClientTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = ServerProcess(SERVER, prefix="ridgeline_pyclient_")
        cls.dir, cls.target = cls.server.dir, cls.server.target

    @classmethod
    def tearDownClass(cls):
        code = cls.server.stop()
        shutil.rmtree(cls.dir, ignore_errors=True)
        assert code == 0, "server exit code %d" % code

    def test_same_ids_as_the_cpp_client(self):
        out = os.path.join(self.dir, "fandisk.json")
        subprocess.run([CLIENT, "detect", FANDISK, "--server", self.target,
                        "-o", out, "--progress=false"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(out) as f:
            cpp = json.load(f)
        py = ridgeline.detect(FANDISK, server=self.target)
        self.assertEqual(py.summary.vertices, cpp["mesh"]["vertices"])
        self.assertEqual(sorted(map(tuple, py.edges.tolist())),
                         sorted(map(tuple, cpp["feature_edges"])))
        self.assertEqual(sorted(py.corners.tolist()),
                         sorted(v["vertex"] for v in cpp["feature_vertices"]))
        self.assertEqual(sorted(c.tolist() for c in py.curves),
                         sorted(c["vertices"] for c in cpp["curves"]))
        self.assertEqual(py.edge_angles_deg.shape, (len(py.edges),))

    def test_arrays_in_any_order_keep_the_callers_ids(self):
        # Reversed order, an unused vertex first, and a duplicate of a cube
        # corner that no face uses.
        order = list(reversed(range(8)))
        positions = [(9, 9, 9)] + [CUBE_POSITIONS[i] for i in order]
        positions.append(CUBE_POSITIONS[order[0]])
        new_id = {old: 1 + k for k, old in enumerate(order)}
        triangles = [[new_id[v] for v in t] for t in CUBE_TRIANGLES]
        result = ridgeline.detect((np.array(positions, dtype=float), triangles),
                                  server=self.target, face_angle_upper_deg=45.0)
        p = np.array(positions, dtype=float)
        self.assertEqual(len(result.edges), 12)
        lengths = np.linalg.norm(p[result.edges[:, 0]] - p[result.edges[:, 1]],
                                 axis=1)
        np.testing.assert_allclose(lengths, 1.0)  # Cube edges, not diagonals.
        np.testing.assert_allclose(result.edge_angles_deg, 90.0)
        self.assertEqual(sorted(result.corners.tolist()), list(range(1, 9)))
        self.assertEqual(set(result.corner_kinds), {"junction"})
        self.assertEqual(len(result.curves), 12)
        self.assertEqual(result.summary.parameters.face_angle_upper_deg, 45.0)

    def test_a_draco_file_as_is(self):
        drc = os.path.join(self.dir, "cube.drc")
        from ridgeline import _mesh
        with open(drc, "wb") as f:
            f.write(_mesh.encode_draco(np.array(CUBE_POSITIONS, float),
                                       np.array(CUBE_TRIANGLES)))
        result = ridgeline.detect(drc, server=self.target)
        self.assertEqual(sorted(result.corners.tolist()), list(range(8)))

    def test_match_a_mesh_with_itself(self):
        m = ridgeline.match(FANDISK, FANDISK, server=self.target)
        self.assertEqual(len(m.a.corners), len(m.b.corners))
        self.assertGreater(len(m.matched_corners), 0)
        np.testing.assert_array_equal(m.matched_corners[:, 0],
                                      m.matched_corners[:, 1])
        self.assertEqual(len(m.matched_curves), len(m.curves_a))
        self.assertEqual((m.unmatched_corners, m.unmatched_curves), (0, 0))

    def test_health(self):
        self.assertEqual(ridgeline.health(self.target), "SERVING")
        self.assertEqual(
            ridgeline.health(self.target, "ridgeline.v1.FeatureService"),
            "SERVING")
        with self.assertRaises(grpc.RpcError):
            ridgeline.health("127.0.0.1:1", timeout=2)

    def test_errors_name_the_problem(self):
        with self.assertRaises(TypeError):
            ridgeline.detect(FANDISK, server=self.target, face_angle=3)
        with self.assertRaises(grpc.RpcError) as raised:
            ridgeline.detect(FANDISK, server=self.target,
                             face_angle_upper_deg=200.0)
        self.assertEqual(raised.exception.code(),
                         grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn("face_angle", raised.exception.details())
        with self.assertRaises(ValueError):
            ridgeline.detect(os.path.join(REPO, "README.md"), server=self.target)

    def test_rules_switched_off_by_name(self):
        out = os.path.join(self.dir, "fandisk_rules.json")
        subprocess.run([CLIENT, "detect", FANDISK, "--server", self.target,
                        "--rules_off=crisp_seeds", "-o", out,
                        "--progress=false"], check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(out) as f:
            cpp = json.load(f)
        off = ridgeline.detect(FANDISK, server=self.target,
                               rules_off=["crisp_seeds"])
        self.assertEqual(list(off.summary.parameters.rules_off),
                         ["crisp_seeds"])
        self.assertEqual(cpp["parameters"]["rules_off"], ["crisp_seeds"])
        self.assertFalse(cpp["parameters"]["rules_run"]["crisp_seeds"])
        self.assertEqual(sorted(map(tuple, off.edges.tolist())),
                         sorted(map(tuple, cpp["feature_edges"])))
        # The rule matters on this mesh, so the comparison above shows it
        # was switched off rather than ignored.
        default = ridgeline.detect(FANDISK, server=self.target)
        self.assertEqual(list(default.summary.parameters.rules_off), [])
        self.assertNotEqual(len(default.edges), len(off.edges))
        # A comma list as on the CLI; the summary lists the rules in the
        # detector's order.
        two = ridgeline.detect(FANDISK, server=self.target,
                               rules_off="second_look,crisp_seeds")
        self.assertEqual(list(two.summary.parameters.rules_off),
                         ["crisp_seeds", "second_look"])
        with self.assertRaises(grpc.RpcError) as raised:
            ridgeline.detect(FANDISK, server=self.target,
                             rules_off=["crease_gap"])
        self.assertEqual(raised.exception.code(),
                         grpc.StatusCode.INVALID_ARGUMENT)
        self.assertIn('unknown detector rule "crease_gap"',
                      raised.exception.details())
        self.assertIn("crease_gaps", raised.exception.details())

    def test_readme_example(self):
        with open(os.path.join(REPO, "README.md")) as f:
            readme = f.read()
        block = re.search(r"<!-- python-example -->\s*```python\n(.*?)```",
                          readme, re.S)
        self.assertIsNotNone(block, "README has no marked Python example")
        env = dict(os.environ, RIDGELINE_SERVER=self.target)
        run = subprocess.run([sys.executable, "-c", block.group(1)], cwd=REPO,
                             env=env, capture_output=True, text=True,
                             timeout=60)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertRegex(run.stdout, r"\d+ feature edges")

    def test_pip_installs_it_from_the_repository(self):
        # A copy, so the build leaves nothing in the source tree.
        src = os.path.join(self.dir, "repo")
        shutil.copytree(os.path.join(REPO, "client", "python"),
                        os.path.join(src, "client", "python"),
                        ignore=shutil.ignore_patterns("build", "*.egg-info"))
        shutil.copytree(os.path.join(REPO, "proto"), os.path.join(src, "proto"))
        target = os.path.join(self.dir, "site")
        subprocess.run([sys.executable, "-m", "pip", "install", "--quiet",
                        "--no-build-isolation", "--no-deps", "--no-index",
                        "--target", target, os.path.join(src, "client", "python")],
                       check=True, capture_output=True)
        code = ("import ridgeline, sys; "
                "print(ridgeline.health(sys.argv[1]), ridgeline.__file__)")
        run = subprocess.run([sys.executable, "-c", code, self.target],
                             env=dict(os.environ, PYTHONPATH=target),
                             capture_output=True, text=True, timeout=60)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("SERVING " + target, run.stdout)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
