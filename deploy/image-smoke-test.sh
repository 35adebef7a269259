#!/usr/bin/env bash
# Builds the Docker image from ./Dockerfile and proves it serves, on a
# machine without a Docker engine or registry access (as root, Debian 12):
#   - buildah with vfs storage builds the image, so no daemon is needed;
#   - the debian:bookworm(-slim) base is made with debootstrap from Debian's
#     mirror when it is not already in local storage (no registry pull);
#   - the image's server runs as its own user (uid 10001) on host
#     networking, the image's own client checks health, this checkout's
#     client sends tests/data/fandisk.off, and SIGTERM must drain it to
#     exit 0.
# With a Docker engine, `docker build -t ridgeline . && docker run ...` (see
# the Dockerfile) is the same image. Takes a few minutes; not part of CI.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v buildah >/dev/null || ! command -v debootstrap >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq buildah debootstrap
fi
B=(buildah --storage-driver vfs)
IMAGE=localhost/ridgeline:smoke

if ! "${B[@]}" inspect --type image docker.io/library/debian:bookworm \
    >/dev/null 2>&1; then
  rootfs=$(mktemp -d)
  debootstrap --variant=minbase bookworm "$rootfs" http://deb.debian.org/debian
  rm -f "$rootfs"/var/cache/apt/archives/*.deb
  ctr=$("${B[@]}" from scratch)
  mnt=$("${B[@]}" mount "$ctr")
  cp -a "$rootfs"/. "$mnt"/
  "${B[@]}" umount "$ctr"
  "${B[@]}" config --cmd /bin/bash \
    --env PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$ctr"
  "${B[@]}" commit -q --rm "$ctr" docker.io/library/debian:bookworm
  rm -rf "$rootfs"
fi
# The runtime stage's base; minbase is slim enough.
"${B[@]}" tag docker.io/library/debian:bookworm docker.io/library/debian:bookworm-slim

"${B[@]}" bud --pull=never --isolation chroot --network host -t "$IMAGE" .
echo "image: $("${B[@]}" inspect --type image --format '{{.FromImageID}} user={{.OCIv1.Config.User}}' "$IMAGE")"

# This checkout's client, to talk to the image from outside it.
if [[ ! -x build/client/ridgeline ]]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build build -j2 --target ridgeline
fi

port=$((20000 + RANDOM % 20000))
ctr=$("${B[@]}" from -q "$IMAGE")
log=$(mktemp)
cleanup() {
  pkill -TERM -f "^/usr/local/bin/ridgeline-server --address 127.0.0.1 --port $port" 2>/dev/null || true
  "${B[@]}" rm "$ctr" >/dev/null 2>&1 || true
}
trap cleanup EXIT
run_in_image() { "${B[@]}" run --isolation chroot --network host --user 10001 "$ctr" -- "$@"; }

run_in_image /usr/local/bin/ridgeline-server --address 127.0.0.1 --port "$port" >"$log" 2>&1 &
runner=$!
for _ in $(seq 50); do
  if run_in_image /usr/local/bin/ridgeline health --server "127.0.0.1:$port" 2>/dev/null; then
    break
  fi
  sleep 0.2
done
run_in_image /usr/local/bin/ridgeline health --server "127.0.0.1:$port"
out=$(mktemp)
build/client/ridgeline detect tests/data/fandisk.off --server "127.0.0.1:$port" -o "$out"
grep -q '"feature_edges"' "$out"

pkill -TERM -f "^/usr/local/bin/ridgeline-server --address 127.0.0.1 --port $port"
wait "$runner"  # buildah run's status is the server's: 0 after a clean drain.
cat "$log"
echo "image smoke test passed: $IMAGE"
