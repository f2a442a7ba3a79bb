#!/usr/bin/env bash
# A drill's work folder and what it prints while and after it runs: a passed
# drill's default folder (/tmp/hexswarm-drill-RUN) is removed, and kept with
# --keep; the header gives the time run against the cap and where the logs
# are; a plain progress line appears on stderr (not a terminal). Exit 77
# (skipped, with doctor's lines) when a prerequisite is missing.
#   keep_test.sh GROUND_WORLD
set -euo pipefail
gw="$1"
# shellcheck source-path=SCRIPTDIR source=../support/require.sh
source "$(dirname "$0")/../support/require.sh"
require "$gw" "netns drills"
tool="$(dirname "$0")/../../deploy/hosts/hexswarm-hosts"
run="k$(( $$ % 10000 ))"
work="$(mktemp -d /tmp/hexswarm-keep-test.XXXXXX)"
trap '"$tool" down --run "$run" >/dev/null 2>&1 || true; rm -rf "$work" "/tmp/hexswarm-drill-$run"' EXIT
fail() { echo "FAIL: $*"; cat "$work/out" "$work/err" 2>/dev/null; exit 1; }
cat > "$work/short.yaml" <<'YAML'
name: short
agents: 2
duration_s: 6
workload: probe
period_ms: 50
faults:
  - loss: {percent: 20}
    at_s: 2
    until_s: 4
YAML

"$gw" drill "$work/short.yaml" --run "$run" > "$work/out" 2> "$work/err" || fail "drill exited $?"
grep -Eq "ran [0-9.]+ s of at most 6 s: completed" "$work/out" || fail "no 'ran X s of at most 6 s' header"
grep -q "work folder /tmp/hexswarm-drill-$run removed (--keep keeps it)" "$work/out" || fail "no removal line"
[ ! -e "/tmp/hexswarm-drill-$run" ] || fail "/tmp/hexswarm-drill-$run left behind"
grep -Eq "^drill short: timeline, [0-9.]+ s of at most 6.0 s; faults in place: (none|loss)" "$work/err" ||
  fail "no progress line on stderr"

"$gw" drill "$work/short.yaml" --run "$run" --keep > "$work/out" 2> "$work/err" || fail "drill --keep exited $?"
grep -q "logs and records kept in /tmp/hexswarm-drill-$run" "$work/out" || fail "no 'kept in' line"
[ -d "/tmp/hexswarm-drill-$run/out" ] || fail "--keep removed the folder"
echo "OK"
