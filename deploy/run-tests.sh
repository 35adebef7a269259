#!/usr/bin/env bash
# The README's test command: from a fresh clone on Debian 12 (as root),
# installs the dependencies, builds everything and runs the whole CTest suite.
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2 --timeout 300
