#!/usr/bin/env bash
# The paper's crawl in three containers, root:
#   1. the base image from Debian's packages (docker/make_base.sh), then the image
#      (docker/Dockerfile, podman build; --rebuild to make it again);
#   2. the stack, docker/compose.yaml by podman-compose: plant, reel controller and crawler
#      planner, each in its own container at its own address on an internal network, until the
#      plant ends; every container's exit status and address;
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
# The stack is docker/compose.yaml, run by podman-compose: three containers, each at its own
# address on the internal network tecs-net (a bridge that reaches nothing outside this
# machine) with its own Cyclone configuration (docker/dds/NODE.xml, `tecs config`).
command -v podman-compose > /dev/null || { apt-get update -qq && apt-get install -y -qq --no-install-recommends podman-compose > /dev/null; }
project=tecs$$
compose=(podman-compose -f "$top/docker/compose.yaml" -p "$project")
created_net=
cleanup() {
  "${compose[@]}" down > /dev/null 2>&1 || true
  podman network rm -f "${project}_default" > /dev/null 2>&1 || true
  [ -z "$created_net" ] || podman network rm -f tecs-net > /dev/null 2>&1 || true
}
trap cleanup EXIT
if ! podman network exists tecs-net; then
  podman network create --internal --subnet 10.79.0.0/24 tecs-net > /dev/null
  created_net=1
fi
t0=$(date +%s.%N)
timeout 600 "${compose[@]}" up > "$top/out/containers/compose.log" 2>&1 || true
t1=$(date +%s.%N)
status=0
declare -A address=([plant]=10.79.0.11 [reel-controller]=10.79.0.12 [crawler]=10.79.0.13)
for node in plant reel-controller crawler; do
  container=${project}_${node}_1
  code=$(podman inspect "$container" --format '{{.State.ExitCode}}' 2>/dev/null || echo "no container")
  # The address podman was given (podman-compose logs each podman command); a node whose Cyclone
  # configuration names an address the container does not have cannot join and exits non-zero.
  grep -q -- "--network tecs-net:ip=${address[$node]} " "$top/out/containers/compose.log" && ip=${address[$node]} || ip="not ${address[$node]}"
  echo "$node ($ip): exit $code"
  [ "$code" = 0 ] && [ "$ip" = "${address[$node]}" ] || status=1
  podman logs "$container" > "$top/out/containers/$node.log" 2>&1 || true
done
echo "three containers (podman-compose up): $(echo "$t1 - $t0" | bc) s"
if [ -x "$top/build/bin/tecs" ]; then
  "$top/build/bin/tecs" launch "$top/scenarios/crawl_1km_to_5km.yaml" --no-record --out "$top/out/containers-launch" > /dev/null 2>&1
  if cmp -s "$top/out/containers/timeseries.csv" "$top/out/containers-launch/timeseries.csv"; then
    echo "bit-identical to tecs launch"
  else
    echo "DIFFERENT from tecs launch"; status=1
  fi
fi
exit $status
