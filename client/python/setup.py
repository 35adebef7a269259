"""Generates the ridgeline.v1 gRPC stubs from the repository's proto at
build time, with Debian's protoc and grpc_python_plugin (packages
protobuf-compiler and protobuf-compiler-grpc), so they always match it."""
import os
import shutil
import subprocess

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))
PROTO_ROOT = os.path.join(HERE, "..", "..", "proto")
PROTO = "ridgeline/v1/feature_service.proto"


class BuildWithStubs(build_py):
    def run(self):
        super().run()
        out = self.build_lib
        plugin = shutil.which("grpc_python_plugin")
        if plugin is None:
            raise RuntimeError("grpc_python_plugin not found (Debian package "
                               "protobuf-compiler-grpc)")
        subprocess.run(["protoc", f"--python_out={out}", f"--grpc_python_out={out}",
                        f"--plugin=protoc-gen-grpc_python={plugin}",
                        f"-I{PROTO_ROOT}", os.path.join(PROTO_ROOT, PROTO)],
                       check=True)
        open(os.path.join(out, "ridgeline", "v1", "__init__.py"), "a").close()


setup(cmdclass={"build_py": BuildWithStubs})
