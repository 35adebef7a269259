"""A real ridgeline-server process on 127.0.0.1 for the Python tests (the
Python twin of server_process.h): the OS picks the port, the server writes
it to a file, and stop() sends SIGTERM and returns the exit code.

Used by tests/server/python_client_test.py and
client/python/tests/test_ridgeline.py.
"""
import os
import signal
import subprocess
import tempfile
import time


class ServerProcess:
    """Starts `binary` with two workers in a fresh temporary directory
    (self.dir, which also holds the server's log); self.target is
    "127.0.0.1:PORT". Raises RuntimeError if the server exits or writes no
    port within 30 seconds."""

    def __init__(self, binary, prefix="ridgeline_py_"):
        self.dir = tempfile.mkdtemp(prefix=prefix)
        port_file = os.path.join(self.dir, "port")
        self.log = open(os.path.join(self.dir, "server.log"), "w")
        self.process = subprocess.Popen(
            [binary, "--address=127.0.0.1", "--port=0",
             "--port_file=" + port_file, "--workers=2"],
            stderr=self.log)
        deadline = time.time() + 30
        while not os.path.exists(port_file):
            if time.time() > deadline or self.process.poll() is not None:
                self.process.kill()
                raise RuntimeError("the server did not start; its log: " +
                                   os.path.join(self.dir, "server.log"))
            time.sleep(0.02)
        with open(port_file) as f:
            self.target = "127.0.0.1:" + f.read().strip()

    def stop(self):
        """SIGTERM, then the exit code (0 after a clean drain)."""
        self.process.send_signal(signal.SIGTERM)
        code = self.process.wait(timeout=30)
        self.log.close()
        return code
