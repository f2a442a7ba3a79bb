#!/usr/bin/env bash
# SIGINT in the middle of a drill (a fault applied, probes running): the
# runner must undo the fault, stop every process and tear the hosts down, and
# exit 130. Exit 77 (skipped, with doctor's lines) when a prerequisite is missing.
#   interrupt_test.sh GROUND_WORLD DRILL_FILE HOSTS
set -euo pipefail
# shellcheck source-path=SCRIPTDIR source=leftovers.sh
source "$(dirname "$0")/leftovers.sh"
gw="$1" drill="$2" hosts="$3"
# shellcheck source-path=SCRIPTDIR source=../support/require.sh
source "$(dirname "$0")/../support/require.sh"
if [ "$hosts" = podman ]; then require "$gw" "netns drills" "podman drills"; else require "$gw" "netns drills"; fi
run="i$(( $$ % 100000 ))"
work="$(mktemp -d /tmp/hexswarm-drill-int.XXXXXX)"
trap 'rm -rf "$work"' EXIT
"$gw" drill "$drill" --hosts "$hosts" --dds cyclonedds --run "$run" --work-dir "$work/run" --json \
  > "$work/out.json" 2>&1 &
pid=$!
# Until the first fault is in place (the drills used here apply one at 2-3 s).
for _ in $(seq 1 300); do
  if [ -f "$work/run/hosts.tsv" ] && [ -n "$(ls "$work/run/out" 2>/dev/null)" ]; then break; fi
  sleep 0.1
done
sleep 4
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
cat "$work/out.json"
[ "$rc" -eq 130 ] || { echo "FAIL: exit $rc, expected 130"; exit 1; }
grep -q '"interrupted": true' "$work/out.json" || { echo "FAIL: not reported as interrupted"; exit 1; }
grep -q '"cleaned_up": true' "$work/out.json" || { echo "FAIL: not cleaned up"; exit 1; }
left="$(leftovers "$run" "$hosts")"
left+="$(pgrep -f "hexswarm_drill_probe.*$work" || true)"
[ -z "$left" ] || { echo "FAIL: left behind: $left"; exit 1; }
echo "OK: interrupted, fault undone, nothing left behind"
