#!/usr/bin/env python3
"""Peak RSS a large upload costs the server (server/CONFIGURATION.md).

  /usr/bin/python3 tests/benchmarks/upload_rss.py build/server/ridgeline-server \
      build/tests/python [MIB]

Starts the server on a free loopback port, uploads MIB (default 129) MiB
of non-Draco bytes in 1 MiB chunks (the upload completes; the decode
refuses it at once), and prints the server's VmHWM before and after.
Measures only; asserts nothing.
"""
import os
import subprocess
import sys
import tempfile
import time

SERVER, STUBS = sys.argv[1], sys.argv[2]
MIB = int(sys.argv[3]) if len(sys.argv) > 3 else 129
sys.path.insert(0, STUBS)

import grpc  # noqa: E402
from ridgeline.v1 import feature_service_pb2 as pb  # noqa: E402
from ridgeline.v1 import feature_service_pb2_grpc as pb_grpc  # noqa: E402


def vm_hwm_mib(pid):
    with open(f"/proc/{pid}/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    return -1


def requests(total):
    header = pb.DetectHeader(encoding=pb.MESH_ENCODING_DRACO, total_bytes=total)
    yield pb.DetectRequest(header=header)
    chunk = b"\x55" * (1 << 20)
    for at in range(0, total, len(chunk)):
        yield pb.DetectRequest(chunk=chunk[: total - at])


def main():
    work = tempfile.mkdtemp()
    port_file = os.path.join(work, "port")
    server = subprocess.Popen(
        [SERVER, "--port=0", f"--port_file={port_file}", "--workers=1"],
        stderr=subprocess.DEVNULL)
    try:
        while not os.path.exists(port_file):
            time.sleep(0.05)
        port = open(port_file).read().strip()
        channel = grpc.insecure_channel(f"127.0.0.1:{port}")
        stub = pb_grpc.FeatureServiceStub(channel)
        before = vm_hwm_mib(server.pid)
        try:
            for _ in stub.Detect(requests(MIB << 20)):
                pass
            outcome = "OK"
        except grpc.RpcError as error:
            outcome = f"{error.code().name}: {error.details()}"
        after = vm_hwm_mib(server.pid)
        print(f"upload of {MIB} MiB: {outcome}\n"
              f"server VmHWM {before:.0f} MiB before, {after:.0f} MiB after:"
              f" +{after - before:.0f} MiB ({(after - before) / MIB:.2f} x)")
    finally:
        server.terminate()
        server.wait()


if __name__ == "__main__":
    main()
