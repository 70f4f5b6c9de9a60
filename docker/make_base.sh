#!/usr/bin/env bash
# The images' base, from Debian's packages only: debootstrap of bookworm (minbase), imported
# into podman as localhost/tecs-debian:bookworm. Root. Idempotent: an image already there is kept.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
export CONTAINERS_CONF=${CONTAINERS_CONF:-$top/docker/containers.conf}
if podman image exists localhost/tecs-debian:bookworm; then exit 0; fi
for p in podman runc debootstrap; do
  command -v "$p" > /dev/null || { apt-get update -qq && apt-get install -y -qq --no-install-recommends podman runc debootstrap > /dev/null; break; }
done
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
debootstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian > "$root.log" 2>&1 || { tail -20 "$root.log"; exit 1; }
tar -C "$root" -c . | podman import - localhost/tecs-debian:bookworm > /dev/null
echo "made localhost/tecs-debian:bookworm"
