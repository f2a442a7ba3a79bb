#!/usr/bin/env bash
# Two "machines" without writing XML: network namespaces m1 and m2 on a
# private bridge (deploy/hosts/hexswarm-hosts), the world on m1 and both
# agents on m2, finding each other with --discovery peers:ADDRESS and then
# with --discovery subnet (a default route into the bridge); each run equals
# the in-process run. Exit 77 (skipped, with doctor's lines) when a
# prerequisite is missing.
#   two_machines_test.sh GROUND_WORLD DRONE_AGENT VENDOR
set -euo pipefail
gw="$1" agent="$2" dds="$3"
tool="$(dirname "$0")/../../deploy/hosts/hexswarm-hosts"
# shellcheck source-path=SCRIPTDIR source=../support/require.sh
source "$(dirname "$0")/../support/require.sh"
require "$gw" "netns drills" "dds:$dds"
run="m$(( $$ % 100000 ))"
work="$(mktemp -d /tmp/hexswarm-two-machines.XXXXXX)"
trap '"$tool" down --run "$run" >/dev/null 2>&1; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; for f in "$work"/*.log; do echo "--- $f"; cat "$f"; done; exit 1; }

"$tool" up --run "$run" --hosts "m1 m2" --dir "$work/hosts" >/dev/null
m1=10.213.0.10 m2=10.213.0.11
scenario=(--width 12 --height 12 --drones 2 --seed 4 --obstacles 0.1)
hash_of() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["trajectory_hash"])' "$1"; }
"$gw" run "${scenario[@]}" --json > "$work/in_process.json"
expected="$(hash_of "$work/in_process.json")"

play() {  # WORLD_DISCOVERY AGENT_DISCOVERY
  local world_pid rc=0
  "$tool" exec --run "$run" m1 -- "$gw" world --dds "$dds" --discovery "$1" --timeout 90 --json \
    "${scenario[@]}" > "$work/world.json" 2> "$work/world.log" &
  world_pid=$!
  "$tool" exec --run "$run" m2 -- "$agent" --dds "$dds" --id 0,1 --discovery "$2" \
    "${scenario[@]}" > "$work/agents.log" 2>&1 || rc=$?
  wait "$world_pid" || fail "world ($1) exited $?"
  [ "$rc" -eq 0 ] || fail "agents ($2) exited $rc"
  local got
  got="$(hash_of "$work/world.json")"
  [ "$got" = "$expected" ] || fail "--discovery $1 / $2: trajectory hash $got, in process $expected"
  echo "ok: world --discovery $1, agents --discovery $2: hash $got"
}

play "peers:$m2" "peers:$m1"
# A machine's subnet: multicast on the interface of its default route.
ip -n "$run-m1" route add default dev eth0
ip -n "$run-m2" route add default dev eth0
play subnet subnet
echo "OK"
