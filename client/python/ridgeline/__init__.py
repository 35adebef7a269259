"""Ridgeline's Python client: feature detection and matching of triangle
meshes on a Ridgeline server, results as numpy arrays.

    import ridgeline
    result = ridgeline.detect("part.obj", server="127.0.0.1:50051")
    result.edges        # (K, 2) vertex ids of the feature edges
    result.corners      # (C,) vertex ids of the ranked corners
    result.curves       # list of vertex-id arrays, one per feature curve

Every vertex id is an index into the caller's own vertex list (the file's
order, or the positions array passed in). Uses Debian's python3-grpcio,
python3-protobuf and python3-numpy, and the `draco_encoder` tool.
"""
import pkgutil

# The generated stubs (ridgeline.v1) may live in another sys.path entry
# (a build tree) than this package.
__path__ = pkgutil.extend_path(__path__, __name__)

from ridgeline._client import (  # noqa: E402
    DetectionResult, MatchResult, detect, health, match)

__all__ = ["DetectionResult", "MatchResult", "detect", "health", "match"]
