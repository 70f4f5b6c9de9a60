#!/usr/bin/env bash
# The paper's crawl in three containers, root:
#   1. the base image from Debian's packages (docker/make_base.sh), then the image
#      (docker/Dockerfile, podman build; --rebuild to make it again);
#   2. the stack: plant, reel controller and crawler planner, each in its own container on an
#      internal network, until the plant ends; every container's exit status;
#   3. with a build of this checkout (build/bin/tecs), the same crawl by `tecs launch`, and
#      whether the two results are bit-identical.
# Output: out/containers (the plant's output folder and recording), out/containers-launch.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
export CONTAINERS_CONF=${CONTAINERS_CONF:-$top/docker/containers.conf}
image=localhost/tecs:latest
bash "$top/docker/make_base.sh"
if [ "${1:-}" = "--rebuild" ] || ! podman image exists "$image"; then
  t0=$(date +%s)
  podman build -f "$top/docker/Dockerfile" -t "$image" "$top" > "$top/out/containers-build.log" 2>&1 || { tail -30 "$top/out/containers-build.log"; exit 1; }
  echo "built $image in $(( $(date +%s) - t0 )) s: $(podman image inspect "$image" --format '{{.Size}}' | awk '{printf "%.0f MB", $1 / 1e6}')"
fi
rm -rf "$top/out/containers"
mkdir -p "$top/out/containers"
# Three containers on an internal network (a bridge that reaches nothing outside this machine),
# each at its own address with its own Cyclone configuration (docker/dds/NODE.xml, written by
# `tecs config --host ADDRESS --peers ...`). Debian 12's podman-compose (1.0.3) cannot give a
# service a fixed address, which unicast discovery needs, so podman runs them itself.
net=tecs-net-$$
declare -A address=([plant]=10.79.0.11 [reel-controller]=10.79.0.12 [crawler]=10.79.0.13)
cleanup() {
  for node in plant reel-controller crawler; do podman rm -f "tecs-$node-$$" > /dev/null 2>&1 || true; done
  podman network rm -f "$net" > /dev/null 2>&1 || true
}
trap cleanup EXIT
podman network create --internal --subnet 10.79.0.0/24 "$net" > /dev/null
common=(/scenarios/crawl_1km_to_5km.yaml --domain 42 --partition tecs-containers)
t0=$(date +%s.%N)
for node in plant reel-controller crawler; do
  extra=()
  [ "$node" = plant ] && extra=(--out /out --record /out/recording.mcap)
  [ "$node" = reel-controller ] && extra=(--controller paper)
  podman run -d --name "tecs-$node-$$" --network "$net" --ip "${address[$node]}" \
    -v "$top/docker/dds:/dds:ro" -v "$top/out/containers:/out" --entrypoint "/usr/local/bin/tecs-$node" "$image" \
    "${common[@]}" --dds-config "/dds/$node.xml" "${extra[@]}" > /dev/null
done
status=0
for node in plant reel-controller crawler; do
  code=$(timeout 600 podman wait "tecs-$node-$$")
  echo "$node (${address[$node]}): exit $code"
  [ "$code" = 0 ] || status=1
  podman logs "tecs-$node-$$" > "$top/out/containers/$node.log" 2>&1 || true
done
t1=$(date +%s.%N)
echo "three containers: $(echo "$t1 - $t0" | bc) s"
if [ -x "$top/build/bin/tecs" ]; then
  "$top/build/bin/tecs" launch "$top/scenarios/crawl_1km_to_5km.yaml" --no-record --out "$top/out/containers-launch" > /dev/null 2>&1
  if cmp -s "$top/out/containers/timeseries.csv" "$top/out/containers-launch/timeseries.csv"; then
    echo "bit-identical to tecs launch"
  else
    echo "DIFFERENT from tecs launch"; status=1
  fi
fi
exit $status
