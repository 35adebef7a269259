#!/usr/bin/env bash
# CI's image test: builds the Docker image from ./Dockerfile without a Docker
# engine or registry (as root on Debian 12: buildah with vfs storage, its
# debian:bookworm base made by debootstrap from Debian's mirror), then proves
# on host networking that
#   - the image runs its server as uid 10001, not root;
#   - its HEALTHCHECK command passes with TLS off and with TLS on;
#   - this checkout's client gets a Detect through, plaintext and TLS;
#   - Prometheus metrics are served and count those calls;
#   - SIGTERM drains the server to exit 0;
#   - the runtime image holds no -dev package.
# Needs build/client/ridgeline (deploy/run-tests.sh builds it). Prints the
# time each phase took.
#   bash deploy/image-ci-test.sh
#   REUSE_IMAGE=1 bash deploy/image-ci-test.sh   (checks an image built before)
set -euo pipefail
cd "$(dirname "$0")/.."
started=$SECONDS
phase() { echo "image-ci-test: [$((SECONDS - started)) s] $*"; }

if ! command -v buildah >/dev/null || ! command -v debootstrap >/dev/null; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq buildah debootstrap
fi
B=(buildah --storage-driver vfs)
IMAGE=localhost/ridgeline:ci
client=build/client/ridgeline
[[ -x $client ]] || { echo "image-ci-test: build $client first" >&2; exit 1; }

if ! "${B[@]}" inspect --type image docker.io/library/debian:bookworm \
    >/dev/null 2>&1; then
  phase "debootstrap bookworm base"
  rootfs=$(mktemp -d)
  debootstrap --variant=minbase bookworm "$rootfs" http://deb.debian.org/debian \
    >"$rootfs.log" 2>&1 || { tail -20 "$rootfs.log"; exit 1; }
  rm -f "$rootfs"/var/cache/apt/archives/*.deb
  ctr=$("${B[@]}" from scratch)
  mnt=$("${B[@]}" mount "$ctr")
  cp -a "$rootfs"/. "$mnt"/
  "${B[@]}" umount "$ctr"
  "${B[@]}" config --cmd /bin/bash \
    --env PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$ctr"
  "${B[@]}" commit -q --rm "$ctr" docker.io/library/debian:bookworm
  rm -rf "$rootfs" "$rootfs.log"
fi
# The runtime stage's base; minbase is slim enough.
"${B[@]}" tag docker.io/library/debian:bookworm docker.io/library/debian:bookworm-slim

if [[ ${REUSE_IMAGE:-} == 1 ]] &&
    "${B[@]}" inspect --type image "$IMAGE" >/dev/null 2>&1; then
  phase "reusing $IMAGE"
else
  phase "building the image"
  # Earlier runs' untagged images: vfs storage keeps every layer in full.
  "${B[@]}" rmi --prune >/dev/null 2>&1 || true
  # Docker format keeps HEALTHCHECK (OCI has no such field).
  "${B[@]}" bud --format docker --pull=never --isolation chroot --network host \
    -t "$IMAGE" . >/tmp/ridgeline-image-build.log 2>&1 ||
    { tail -40 /tmp/ridgeline-image-build.log; exit 1; }
fi
user=$("${B[@]}" inspect --type image --format '{{.Docker.Config.User}}' "$IMAGE")
health_cmd=$("${B[@]}" inspect --type image \
  --format '{{range .Docker.Config.Healthcheck.Test}}{{.}} {{end}}' "$IMAGE")
phase "built: user=$user healthcheck=[$health_cmd]"
[[ $user == 10001 ]] || { echo "image user is '$user', not 10001" >&2; exit 1; }
[[ $health_cmd == "CMD "* ]] || { echo "no HEALTHCHECK in the image" >&2; exit 1; }
read -r -a health <<<"${health_cmd#CMD }"

work=$(mktemp -d)
chmod 0755 "$work"  # Mounted into the container, read by uid 10001.
ctr=$("${B[@]}" from -q "$IMAGE")
server_pid=
stop_server() {
  if [[ -n $server_pid ]] && kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid"
  fi
}
cleanup() {
  stop_server
  "${B[@]}" rm "$ctr" >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT

dev=$("${B[@]}" run --isolation chroot "$ctr" -- dpkg-query -W -f '${Package}\n' |
  grep -E -- '-dev(:|$)' || true)
[[ -z $dev ]] || { echo "runtime image has -dev packages: $dev" >&2; exit 1; }
phase "no -dev packages in the runtime image"

openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes \
  -keyout "$work/tls.key" -out "$work/tls.pem" -days 2 -subj /CN=localhost \
  -addext "subjectAltName=DNS:localhost,IP:127.0.0.1" 2>/dev/null
chmod 0644 "$work/tls.key"  # Read by uid 10001 in the container.

# Runs the image's server (its ENTRYPOINT, environment and user) with extra
# environment `$@`, on random ports; sets server_pid, port, health_port,
# metrics_port, log.
start_server() {
  port=$((20000 + RANDOM % 20000))
  health_port=$((port + 1))
  metrics_port=$((port + 2))
  log=$work/server-$port.log
  "${B[@]}" run --isolation chroot --network host --user 10001 \
    -v "$work:/certs:ro" \
    --env RIDGELINE_PORT=$port --env RIDGELINE_HEALTH_PORT=$health_port \
    --env RIDGELINE_METRICS_PORT=$metrics_port "$@" \
    "$ctr" -- /usr/local/bin/ridgeline-server >"$log" 2>&1 &
  runner=$!
  for _ in $(seq 100); do
    grep -q "event=listening" "$log" 2>/dev/null && break
    kill -0 "$runner" 2>/dev/null || { cat "$log"; exit 1; }
    sleep 0.2
  done
  grep -q "event=listening" "$log" || { cat "$log"; exit 1; }
  server_pid=$(grep -o ' pid=[0-9]*' "$log" | head -1 | cut -d= -f2)
  local uid
  uid=$(ps -o uid= -p "$server_pid" | tr -d ' ')
  [[ $uid == 10001 ]] || { echo "server runs as uid '$uid'" >&2; exit 1; }
}

# The image's own HEALTHCHECK command, with the health port of this run.
image_healthcheck() {
  local cmd=("${health[@]}")
  cmd[${#cmd[@]}-1]=127.0.0.1:$health_port
  "${B[@]}" run --isolation chroot --network host --user 10001 "$ctr" -- "${cmd[@]}"
}

drain() {
  kill -TERM "$server_pid"
  wait "$runner"  # buildah run's status is the server's: 0 after a drain.
  server_pid=
  grep -q "event=drained" "$log" || { cat "$log"; exit 1; }
}

scrape() {
  /usr/bin/python3 -c "import sys, urllib.request; sys.stdout.write(urllib.request.urlopen('http://127.0.0.1:$metrics_port/metrics', timeout=10).read().decode())"
}

phase "plaintext: server as uid 10001"
start_server
image_healthcheck
"$client" detect tests/data/fandisk.off --server "127.0.0.1:$port" -o "$work/plain.json" --progress=false >/dev/null
grep -q '"feature_edges"' "$work/plain.json"
scrape | grep -q '^ridgeline_requests_total{code="OK",rpc="detect"} 1$' ||
  { scrape | grep ridgeline_requests; exit 1; }
drain
phase "plaintext: healthcheck, Detect from outside, metrics, SIGTERM drain passed"

phase "TLS: server as uid 10001"
start_server --env RIDGELINE_TLS_CERT=/certs/tls.pem --env RIDGELINE_TLS_KEY=/certs/tls.key
grep -q "tls=on" "$log" || { cat "$log"; exit 1; }
image_healthcheck
"$client" health --server "127.0.0.1:$port" --tls --ca "$work/tls.pem"
if "$client" health --server "127.0.0.1:$port" >/dev/null 2>&1; then
  echo "the TLS port answered plaintext" >&2; exit 1
fi
"$client" detect tests/data/fandisk.off --server "127.0.0.1:$port" --tls \
  --ca "$work/tls.pem" -o "$work/tls.json" --progress=false >/dev/null
grep -q '"feature_edges"' "$work/tls.json"
drain
phase "TLS: healthcheck, Detect from outside, SIGTERM drain passed"
echo "image-ci-test: passed in $((SECONDS - started)) s ($IMAGE)"
