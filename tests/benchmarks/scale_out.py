#!/usr/bin/python3
"""Scale-out on loopback: one batch of meshes through the `ridgeline` CLI
against 1 and 3 real server processes.

Servers listen on 127.0.0.1, 127.0.0.2 and 127.0.0.3 at one port, so the
same three are reached both as a comma list and as dns:///ridgeline.test
(a name a tiny DNS server in this script resolves to the three addresses;
gRPC asks it through dns://127.0.0.1:PORT/, so no system file changes).

  scale_out.py SERVER CLIENT REPO --check   (CTest: scale_out_test)
      Every server gets requests, over the comma list and over DNS; a server
      SIGKILLed mid-batch loses no mesh (the client retries elsewhere).
      Asserts no speed.
  scale_out.py SERVER CLIENT REPO [--meshes N]   (the benchmark)
      Throughput of 1 vs 3 servers (comma list and DNS) in one run, their
      ratio, and CPU seconds per request (servers' and client's).
"""
import os
import shutil
import signal
import socket
import struct
import subprocess
import sys
import tempfile
import threading
import time

SERVER, CLIENT, REPO = sys.argv[1], sys.argv[2], sys.argv[3]
MESH = os.path.join(REPO, "tests", "data", "fandisk.off")
ADDRESSES = ["127.0.0.1", "127.0.0.2", "127.0.0.3"]
NAME = "ridgeline.test"


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


class Dns:
    """A DNS server on 127.0.0.1 (UDP) answering A queries for NAME with
    ADDRESSES and every other question with no records."""

    def __init__(self):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.port = self.sock.getsockname()[1]
        threading.Thread(target=self.serve, daemon=True).start()

    def serve(self):
        while True:
            query, peer = self.sock.recvfrom(512)
            self.sock.sendto(self.answer(query), peer)

    @staticmethod
    def answer(query):
        at, labels = 12, []
        while query[at]:
            labels.append(query[at + 1:at + 1 + query[at]].decode().lower())
            at += 1 + query[at]
        question = query[12:at + 5]
        qtype = struct.unpack(">H", query[at + 1:at + 3])[0]
        records = ADDRESSES if ".".join(labels) == NAME and qtype == 1 else []
        header = query[:2] + struct.pack(">HHHHH", 0x8180, 1, len(records), 0, 0)
        body = b"".join(struct.pack(">HHHIH", 0xC00C, 1, 1, 5, 4) +
                        socket.inet_aton(a) for a in records)
        return header + question + body


class Server:
    def __init__(self, address, port, work):
        self.log_path = os.path.join(work, f"server-{address}.log")
        port_file = os.path.join(work, f"port-{address}")
        self.proc = subprocess.Popen(
            [SERVER, "--address", address, "--port", str(port),
             "--port_file", port_file], stderr=open(self.log_path, "w"))
        deadline = time.time() + 30
        while not os.path.exists(port_file):
            if time.time() > deadline or self.proc.poll() is not None:
                fail(f"server on {address} did not start")
            time.sleep(0.02)
        with open(port_file) as f:
            self.port = int(f.read())

    def cpu_seconds(self):
        with open(f"/proc/{self.proc.pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    def served(self):
        with open(self.log_path) as f:
            return sum(1 for line in f if "event=detect" in line and "status=OK" in line)

    def stop(self):
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        return self.proc.wait(timeout=60)


def start(count, work):
    first = Server(ADDRESSES[0], 0, work)
    return [first] + [Server(a, first.port, work) for a in ADDRESSES[1:count]]


def batch_command(target, files, out):
    return [CLIENT, "detect", "--server", target, "--jobs", "6",
            "--progress=false", "--out-dir", out] + files


def run_batch(target, files, out):
    """Runs the batch; (wall seconds, client CPU seconds)."""
    os.makedirs(out, exist_ok=True)
    before = os.times()
    began = time.monotonic()
    done = subprocess.run(batch_command(target, files, out),
                          stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - began
    after = os.times()
    if done.returncode != 0:
        fail(f"batch against {target} exited {done.returncode}: {done.stderr[-500:]}")
    check_outputs(files, out)
    return wall, (after.children_user - before.children_user +
                  after.children_system - before.children_system)


def check_outputs(files, out):
    missing = [f for f in files if not os.path.exists(
        os.path.join(out, os.path.splitext(os.path.basename(f))[0] + ".json"))]
    if missing:
        fail(f"{len(missing)} of {len(files)} meshes have no result, e.g. {missing[0]}")


def meshes(work, count):
    files = []
    for i in range(count):
        path = os.path.join(work, f"mesh{i:03d}.off")
        shutil.copyfile(MESH, path)
        files.append(path)
    return files


def targets(servers, dns):
    port = servers[0].port
    comma = ",".join(f"{a}:{port}" for a in ADDRESSES[:len(servers)])
    return {"comma": comma, "dns": f"dns://127.0.0.1:{dns.port}/{NAME}:{port}"}


def check(work):
    dns = Dns()
    files = meshes(work, 24)
    servers = start(3, work)
    for kind, target in targets(servers, dns).items():
        before = [s.served() for s in servers]
        run_batch(target, files, os.path.join(work, "out-" + kind))
        gained = [s.served() - b for s, b in zip(servers, before)]
        print(f"{kind}: requests per server {gained}")
        if min(gained) == 0:
            fail(f"{kind}: a server got no request: {gained}")
    # SIGKILL one server once it has started serving this batch.
    out = os.path.join(work, "out-kill")
    os.makedirs(out)
    victim, before = servers[1], servers[1].served()
    batch = subprocess.Popen(batch_command(targets(servers, dns)["comma"], files, out),
                             stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    while victim.served() == before and batch.poll() is None:
        time.sleep(0.01)
    victim.proc.send_signal(signal.SIGKILL)
    victim.proc.wait()
    _, err = batch.communicate(timeout=300)
    if batch.returncode != 0:
        fail(f"the batch lost meshes when a server died: {err[-500:]}")
    check_outputs(files, out)
    print(f"killed the server on {ADDRESSES[1]} mid-batch: all {len(files)} meshes done")
    for s in servers:
        if s is not victim and s.stop() != 0:
            fail("a server did not drain cleanly")
    print("scale-out check passed")


def bench(work, count):
    dns = Dns()
    files = meshes(work, count)
    rows = []
    for n in (1, 3):
        servers = start(n, work)
        for kind, target in targets(servers, dns).items():
            if n == 1 and kind == "dns":
                continue
            cpu_before = sum(s.cpu_seconds() for s in servers)
            wall, client_cpu = run_batch(target, files, os.path.join(work, f"out-{n}-{kind}"))
            server_cpu = sum(s.cpu_seconds() for s in servers) - cpu_before
            rows.append((n, kind, wall, count / wall, server_cpu / count,
                         client_cpu / count))
        for s in servers:
            s.stop()
    base = rows[0][3]
    print(f"{count} x fandisk.off (12,946 triangles), client --jobs 6, "
          f"{os.cpu_count()} CPUs")
    print("servers  target  wall_s  meshes/s  vs_1  server_cpu_ms/req  client_cpu_ms/req")
    for n, kind, wall, rate, scpu, ccpu in rows:
        print(f"{n:7d}  {kind:6s}  {wall:6.2f}  {rate:8.1f}  {rate / base:4.2f}"
              f"  {scpu * 1e3:17.1f}  {ccpu * 1e3:17.1f}")


def main():
    work = tempfile.mkdtemp(prefix="ridgeline_scale_")
    try:
        if "--check" in sys.argv:
            check(work)
        else:
            count = int(sys.argv[sys.argv.index("--meshes") + 1]) if "--meshes" in sys.argv else 48
            bench(work, count)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
