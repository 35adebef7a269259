#!/usr/bin/env bash
# Installs every Debian 12 package Ridgeline's build, tests, benchmarks and
# Docker build stage need. Idempotent and non-interactive; run as root.
# This is the one package list: the README, CI and the Dockerfile all call it.
set -euo pipefail

packages=(
  # Toolchain.
  cmake g++ make pkg-config ca-certificates
  # gRPC, protobuf and their code generators (C++ and Python).
  libgrpc++-dev protobuf-compiler-grpc libprotobuf-dev protobuf-compiler
  grpc-proto
  # OpenSSL: SHA-256 of uploads (libcrypto).
  libssl-dev
  # Core libraries.
  libabsl-dev libopenmesh-dev
  # Mesh file readers: correctly rounded text -> double (header-only).
  libfast-float-dev
  # Mesh transport: the library and Debian's own encoder/decoder tools,
  # which the tests use as an independent Draco producer.
  libdraco-dev draco
  # Prometheus metrics endpoint (prometheus-cpp with its civetweb exposer).
  prometheus-cpp-dev
  # Tests and benchmarks.
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # CI's sanitizer and fuzzing pass (tests/fuzz/run-ci.sh).
  clang-14 libfuzzer-14-dev
  # The format check in CI (deploy/check-format.sh).
  clang-format-14
  # The second, independent client in the tests (run with /usr/bin/python3).
  # It and the Python client package (client/python) use numpy for results.
  python3 python3-grpcio python3-protobuf python3-numpy
  # Certificates for the TLS and mTLS tests.
  openssl
  # The Kubernetes manifests' offline check (deploy/k8s/check-manifests.py).
  python3-yaml
  # Pictures (ridgeline render, report thumbnails) and their legend's font;
  # reading results back for render --result.
  libcairo2-dev fonts-dejavu-core nlohmann-json3-dev
  # Tests of what users take away: VTK's own reader for the .vtp export,
  # a real headless browser for the HTML report.
  python3-vtk9 chromium
)
# kubectl renders the manifests (kubectl kustomize) in that check: any
# kubectl already on PATH will do, else Debian's.
command -v kubectl >/dev/null || packages+=(kubernetes-client)

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps.sh: run as root (it calls apt-get)" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps.sh: all ${#packages[@]} packages already installed"
  exit 0
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps.sh: installed ${#missing[@]} packages"
