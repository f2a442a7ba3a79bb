#!/usr/bin/env bash
# Runs deploy/compose.yaml (a world and 4 agents, mixed vendors, real time)
# with podman-compose on this machine: builds localhost/hexswarm:latest FROM
# the scratch CI image with BUILD_DIR's binaries and deploy/container_qos/,
# runs until the world ends, prints its JSON, and removes the containers and
# network whatever happens.
#
#   compose-smoke.sh BUILD_DIR [WORK_DIR]
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$(cd "$1" && pwd)"
# Exit 77 (skipped) with doctor's lines when a prerequisite is missing.
if ! need=$("$build/ground_world/ground_world" doctor --only "netns drills,podman drills,compose"); then
  printf '%s\n' "$need" | grep MISSING
  echo "SKIPPED: ground_world doctor finds something missing"; exit 77
fi
work="${2:-$(mktemp -d /tmp/hexswarm-compose.XXXXXX)}"
mkdir -p "$work"
export CONTAINERS_CONF="$HERE/containers.conf"
ROOT="${HEXSWARM_PODMAN_ROOT:-/var/tmp/hexswarm-podman}"
export CONTAINERS_STORAGE_CONF="$ROOT/storage.conf"
"$HERE/hexswarm-podman" image --run hxcompose   # the scratch image and storage.conf
project="hx$$"

# shellcheck disable=SC2317  # called by the trap
cleanup() {
  podman-compose -p "$project" -f "$work/compose.yaml" -f "$work/compose.ci.yaml" down >/dev/null 2>&1 || true
  podman network rm -f "${project}_swarm" >/dev/null 2>&1 || true
}
trap cleanup EXIT

ctx="$work/image"
mkdir -p "$ctx/bin" "$ctx/lib" "$ctx/qos"
# The installed layout under /usr/local: the vendor adapter modules in
# lib/hexswarm, where the programs look when installed (install_paths.h).
cp "$build/ground_world/ground_world" "$build/drone_agent/drone_agent" "$ctx/bin/"
cp "$build"/lib/hexswarm/libhexswarm_*.so "$ctx/lib/"
cp "$HERE/../container_qos/"*.xml "$HERE/../../qos_profiles/hexswarm_qos.yaml" "$ctx/qos/"
printf '%s\n' 'FROM localhost/hexswarm-scratch:1' 'COPY bin/ /usr/local/bin/' \
  'COPY lib/ /usr/local/lib/hexswarm/' \
  'COPY qos/ /usr/local/share/hexswarm/qos_container/' > "$ctx/Containerfile"
podman build -q -t localhost/hexswarm:latest "$ctx" >/dev/null

cp "$HERE/../compose.yaml" "$HERE/compose.ci.yaml" "$work/"

# Detached, then wait for the world alone: with --abort-on-container-exit an
# agent that leaves a moment before the world (they all leave when the world
# ends the run) gets the world stopped mid-exit and the run reported as failed.
(cd "$work" && podman-compose -p "$project" -f compose.yaml -f compose.ci.yaml up -d) \
  > "$work/compose.log" 2>&1 || { cat "$work/compose.log"; echo "FAIL: podman-compose up"; exit 1; }
containers() {
  podman ps -a --filter "label=io.podman.compose.project=$project" "$@" --format '{{.Names}}'
}
world="$(containers --filter "label=com.docker.compose.service=world")" ||
  { echo "FAIL: podman ps"; exit 1; }
[ -n "$world" ] || { cat "$work/compose.log"; echo "FAIL: no world container"; exit 1; }
# One deadline for all the waits, well inside ctest's TIMEOUT (240 s) so that
# the EXIT trap always gets to remove the containers and the network. The world
# gives up by itself after its --timeout 120.
deadline=$((SECONDS + 160))
left() { local n=$((deadline - SECONDS)); [ "$n" -gt 1 ] && echo "$n" || echo 1; }
code="$(timeout "$(left)" podman wait "$world")" || code=timeout
case "$code" in ''|*[!0-9]*) rc=1 ;; *) rc="$code" ;; esac
echo "world exit: $code"
# The agents leave when the world ends the run; each must exit 0. If the world
# did not end, stop them all instead of waiting for each.
if [ "$code" = timeout ]; then
  containers | xargs -r podman stop -t 2 >/dev/null 2>&1 || true
else
  for c in $(containers); do
    [ "$c" = "$world" ] && continue
    a="$(timeout "$(left)" podman wait "$c")" || a=timeout
    [ "$a" = 0 ] || { echo "FAIL: agent container $c exit: $a"; rc=1; }
  done
fi
# Then keep every container's whole output (world JSON, agent summaries).
for c in $(containers); do
  podman logs "$c" > "$work/$c.log" 2>&1 || true
done
echo "logs: $work/*.log"
grep -E '^\s*"(finished|steps|redundant_visits|trajectory_hash)"' "$work/$world.log" || true
if [ "$rc" -ne 0 ]; then tail -n 20 "$work"/*.log; exit 1; fi
grep -qE '^\s*"finished": true' "$work/$world.log" || { echo "FAIL: the world did not finish"; exit 1; }
echo "OK: the compose run finished"
