"""detect, match and health against a Ridgeline server."""
import dataclasses
import hashlib
import os

import grpc
import numpy as np

from ridgeline import _mesh
from ridgeline.v1 import feature_service_pb2 as pb
from ridgeline.v1 import feature_service_pb2_grpc as pb_grpc

CHUNK_BYTES = 256 * 1024
# Spread calls over every address a target resolves to (dns:///name:port),
# as the C++ client does.
_SERVICE_CONFIG = '{"loadBalancingConfig": [{"round_robin": {}}]}'
_DETECT_FIELDS = set(pb.DetectParameters.DESCRIPTOR.fields_by_name)
_MATCH_FIELDS = set(pb.MatchParameters.DESCRIPTOR.fields_by_name)
_KIND_NAMES = {v.number: v.name[len("CORNER_KIND_"):].lower()
               for v in pb.CornerKind.DESCRIPTOR.values}


@dataclasses.dataclass
class DetectionResult:
    """One mesh's features. Vertex ids index the caller's vertex list."""
    edges: np.ndarray            # (K, 2) int64, each row sorted.
    edge_angles_deg: np.ndarray  # (K,) float64: face angle of each edge.
    corners: np.ndarray          # (C,) int64 vertex ids.
    corner_ranks: np.ndarray     # (C,) int32: -1 open end, 0 tip, 1, 2, >= 3.
    corner_kinds: list           # C names: tip, terminus, turn, junction, open_end.
    curves: list                 # Vertex-id arrays (int64), in curve order.
    curve_closed: np.ndarray     # (len(curves),) bool.
    summary: object              # The server's DetectSummary message.


@dataclasses.dataclass
class MatchResult:
    """Two meshes' detections and how their features correspond."""
    a: DetectionResult
    b: DetectionResult
    matched_corners: np.ndarray  # (K, 2) int64: vertex of A, vertex of B.
    matched_curves: np.ndarray   # (L, 2) int64: index into curves_a, curves_b.
    curves_a: list               # The curves the matching judged, per side.
    curves_b: list
    unmatched_corners: int
    unmatched_curves: int
    summary: object              # The server's MatchSummary message.


class _Upload:
    """A mesh as sent: its Draco bytes and how server ids map back."""

    def __init__(self, mesh):
        if isinstance(mesh, (str, os.PathLike)):
            path = os.fspath(mesh)
            if path.lower().endswith(".drc"):
                with open(path, "rb") as f:
                    self.encoded, self.ids = f.read(), None
                return
            positions, triangles = _mesh.read_mesh_file(path)
        else:
            positions, triangles = _mesh.as_arrays(*mesh)
        self.ids = _mesh.server_vertex_ids(positions)
        self.encoded = _mesh.encode_draco(positions, triangles)

    def chunks(self):
        for at in range(0, len(self.encoded), CHUNK_BYTES):
            yield self.encoded[at:at + CHUNK_BYTES]

    def to_caller(self, server_ids):
        a = np.asarray(server_ids, dtype=np.int64)
        return a if self.ids is None else self.ids[a]


def _channel(server, tls, ca, cert, key):
    options = [("grpc.service_config", _SERVICE_CONFIG),
               ("grpc.max_receive_message_length", 64 << 20)]
    if not (tls or ca or cert):
        return grpc.insecure_channel(server, options=options)

    def read(path):
        if not path:
            return None
        with open(path, "rb") as f:
            return f.read()
    credentials = grpc.ssl_channel_credentials(read(ca), read(key), read(cert))
    return grpc.secure_channel(server, credentials, options=options)


def _metadata(token, token_file):
    if token_file:
        with open(token_file) as f:
            token = f.read().strip()
    return [("authorization", "Bearer " + token)] if token else []


def _parameters(message, params, fields, what):
    unknown = set(params) - fields
    if unknown:
        raise TypeError(f"unknown {what} parameter(s) {sorted(unknown)}; "
                        f"known: {sorted(fields)}")
    for name, value in params.items():
        field = message.DESCRIPTOR.fields_by_name[name]
        if field.label != field.LABEL_REPEATED:
            setattr(message, name, value)
            continue
        # rules_off: a list of names, or one string "a,b" as on the CLI.
        if isinstance(value, str):
            value = value.split(",")
        getattr(message, name).extend(value)
    return message


def _curves(messages):
    """FeatureCurve messages, `continued` parts joined: (ids, closed) lists."""
    curves, closed, pending = [], [], []
    for c in messages:
        pending += c.vertices
        if not c.continued:
            curves.append(pending)
            closed.append(c.closed)
            pending = []
    return curves, closed


class _Detection:
    """Collects one Detect response stream's batches."""

    def __init__(self):
        self.edges, self.vertices, self.curves, self.summary = [], [], [], None

    def add(self, response):
        kind = response.WhichOneof("kind")
        if kind == "batch":
            self.edges += response.batch.feature_edges
            self.vertices += response.batch.feature_vertices
            self.curves += response.batch.curves
        elif kind == "summary":
            self.summary = response.summary

    def result(self, upload):
        pairs = upload.to_caller([(e.v0, e.v1) for e in self.edges]).reshape(-1, 2)
        curves, closed = _curves(self.curves)
        return DetectionResult(
            edges=np.sort(pairs, axis=1),
            edge_angles_deg=np.array([e.face_angle_deg for e in self.edges]),
            corners=upload.to_caller([v.vertex for v in self.vertices]),
            corner_ranks=np.array([v.rank for v in self.vertices], dtype=np.int32),
            corner_kinds=[_KIND_NAMES.get(v.kind, "unspecified")
                          for v in self.vertices],
            curves=[upload.to_caller(c) for c in curves],
            curve_closed=np.array(closed, dtype=bool),
            summary=self.summary)


def detect(mesh, server="127.0.0.1:50051", *, tls=False, ca=None, cert=None,
           key=None, token=None, token_file=None, timeout=300.0,
           request_id="", **params):
    """Detects the features of one triangle mesh on `server`.

    mesh: a path to an .obj or .off file (vertices in file order) or a .drc
      Draco buffer (numbered by the server's rule for other encoders), or a
      (positions (N,3), triangles (M,3)) pair of array-likes.
    server: host:port or any gRPC target (dns:///name:port spreads calls
      round-robin over its addresses).
    tls, ca, cert, key: TLS, its root CA file, and a client certificate and
      key file for mTLS. token / token_file: a bearer token.
    params: detection parameters by their proto names, e.g.
      face_angle_upper_deg=45.0, adaptive_rules=False,
      rules_off=["crease_gaps", "second_look"] (or "crease_gaps,second_look");
      summary.parameters says what ran (adaptive_rules, rules_off).
    Raises grpc.RpcError with the server's status code and message (e.g.
    INVALID_ARGUMENT naming a bad mesh or parameter), ValueError for a file
    it cannot read, TypeError for an unknown parameter.
    """
    header = pb.DetectHeader(request_id=request_id,
                             encoding=pb.MESH_ENCODING_DRACO)
    _parameters(header.parameters, params, _DETECT_FIELDS, "detection")
    upload = _Upload(mesh)
    header.total_bytes = len(upload.encoded)
    header.sha256 = hashlib.sha256(upload.encoded).digest()

    def requests():
        yield pb.DetectRequest(header=header)
        for chunk in upload.chunks():
            yield pb.DetectRequest(chunk=chunk)

    detection = _Detection()
    with _channel(server, tls, ca, cert, key) as channel:
        stub = pb_grpc.FeatureServiceStub(channel)
        for response in stub.Detect(requests(), timeout=timeout,
                                    metadata=_metadata(token, token_file)):
            detection.add(response)
    return detection.result(upload)


def match(mesh_a, mesh_b, server="127.0.0.1:50051", *, tls=False, ca=None,
          cert=None, key=None, token=None, token_file=None, timeout=600.0,
          request_id="", corner_tolerance_rel=None, curve_tolerance_rel=None,
          **params):
    """Detects the features of two meshes of one surface and matches them.

    Meshes, connection and errors as for detect(); `params` apply to both
    detections; the tolerances (relative to the bounding box) to the
    matching. Corner and curve vertex ids index each caller's own list.
    """
    uploads = {"a": _Upload(mesh_a), "b": _Upload(mesh_b)}
    header = pb.MatchHeader(request_id=request_id,
                            encoding=pb.MESH_ENCODING_DRACO)
    for side, upload in uploads.items():
        mesh = getattr(header, "mesh_" + side)
        mesh.total_bytes = len(upload.encoded)
        mesh.sha256 = hashlib.sha256(upload.encoded).digest()
        _parameters(mesh.parameters, params, _DETECT_FIELDS, "detection")
    tolerances = {"corner_tolerance_rel": corner_tolerance_rel,
                  "curve_tolerance_rel": curve_tolerance_rel}
    _parameters(header.parameters,
                {k: v for k, v in tolerances.items() if v is not None},
                _MATCH_FIELDS, "match")

    def requests():
        yield pb.MatchRequest(header=header)
        for chunk in uploads["a"].chunks():
            yield pb.MatchRequest(chunk_a=chunk)
        for chunk in uploads["b"].chunks():
            yield pb.MatchRequest(chunk_b=chunk)

    sides = {"a": _Detection(), "b": _Detection()}
    batches, summary = [], None
    with _channel(server, tls, ca, cert, key) as channel:
        stub = pb_grpc.FeatureServiceStub(channel)
        for response in stub.Match(requests(), timeout=timeout,
                                   metadata=_metadata(token, token_file)):
            kind = response.WhichOneof("kind")
            if kind in ("detection_a", "detection_b"):
                sides[kind[-1]].add(getattr(response, kind))
            elif kind == "batch":
                batches.append(response.batch)
            elif kind == "summary":
                summary = response.summary
    return _match_result(uploads, sides, batches, summary)


def _match_result(uploads, sides, batches, summary):
    a, b = uploads["a"], uploads["b"]
    corners = [(c.vertex_a, c.vertex_b)
               for batch in batches for c in batch.matched_corners]
    curves = [(c.curve_a, c.curve_b) for batch in batches
              for c in batch.matched_curves if not c.continued]
    curves_a, _ = _curves(c for batch in batches for c in batch.curves_a)
    curves_b, _ = _curves(c for batch in batches for c in batch.curves_b)
    pairs = np.array(corners, dtype=np.int64).reshape(-1, 2)
    return MatchResult(
        a=sides["a"].result(a), b=sides["b"].result(b),
        matched_corners=np.stack([a.to_caller(pairs[:, 0]),
                                  b.to_caller(pairs[:, 1])], axis=1),
        matched_curves=np.array(curves, dtype=np.int64).reshape(-1, 2),
        curves_a=[a.to_caller(c) for c in curves_a],
        curves_b=[b.to_caller(c) for c in curves_b],
        unmatched_corners=sum(len(x.unmatched_corners) for x in batches),
        unmatched_curves=sum(len(x.unmatched_curves) for x in batches),
        summary=summary)


def health(server="127.0.0.1:50051", service="", *, tls=False, ca=None,
           cert=None, key=None, timeout=10.0):
    """The server's grpc.health.v1 status for `service` ("" = the whole
    server): "SERVING", "NOT_SERVING", ... Raises grpc.RpcError if it cannot
    be asked (e.g. UNAVAILABLE when nothing listens)."""
    # HealthCheckRequest { string service = 1; } by hand: the health stubs
    # would need their own generated module for two fields.
    name = service.encode()
    request = b"\x0a" + _varint(len(name)) + name if name else b""
    with _channel(server, tls, ca, cert, key) as channel:
        check = channel.unary_unary("/grpc.health.v1.Health/Check")
        reply = check(request, timeout=timeout)
    # HealthCheckResponse { ServingStatus status = 1; }: 08 <status>.
    status = reply[1] if len(reply) >= 2 and reply[0] == 0x08 else 0
    return {0: "UNKNOWN", 1: "SERVING", 2: "NOT_SERVING",
            3: "SERVICE_UNKNOWN"}.get(status, "UNKNOWN")


def _varint(n):
    out = b""
    while True:
        byte, n = n & 0x7F, n >> 7
        out += bytes([byte | (0x80 if n else 0)])
        if not n:
            return out
