#!/usr/bin/env bash
# The README's main job, end to end from a fresh clone on Debian 12 (as root):
# installs the dependencies, builds the server and the client, starts the
# server on a loopback port the OS picks, sends a bundled CAD mesh
# (tests/data/fandisk.off) through the client, prints the summary, writes the
# full result as JSON, and stops the server.
#   bash deploy/run-example.sh [MESH [OUT.json]]
set -euo pipefail
cd "$(dirname "$0")/.."

mesh=${1:-tests/data/fandisk.off}
out=${2:-out/$(basename "${mesh%.*}").features.json}

bash deploy/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j2 --target ridgeline-server ridgeline

workdir=$(mktemp -d)
server_pid=
cleanup() {
  if [ -n "$server_pid" ] && kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid" && wait "$server_pid" || true
  fi
  rm -rf "$workdir"
}
trap cleanup EXIT

build/server/ridgeline-server --address 127.0.0.1 --port 0 \
  --port_file "$workdir/port" 2>"$workdir/server.log" &
server_pid=$!
for _ in $(seq 100); do
  [ -s "$workdir/port" ] && break
  kill -0 "$server_pid" 2>/dev/null || { cat "$workdir/server.log" >&2; exit 1; }
  sleep 0.1
done
[ -s "$workdir/port" ] || { echo "server did not start" >&2; exit 1; }
port=$(cat "$workdir/port")
echo "ridgeline-server listening on 127.0.0.1:$port"

mkdir -p "$(dirname "$out")"
build/client/ridgeline detect --server "127.0.0.1:$port" -o "$out" "$mesh"
echo "full result: $out"
echo "server log:"
cat "$workdir/server.log"
