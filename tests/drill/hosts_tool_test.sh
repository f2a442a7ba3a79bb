#!/usr/bin/env bash
# deploy/hosts/hexswarm-hosts: addresses, multicast route, generated DDS files
# (peers mode names every host), idempotent down, and `with` tearing down
# after a failing command. Exit 77 (skipped, with doctor's lines) when a
# prerequisite is missing.
#   hosts_tool_test.sh GROUND_WORLD
set -euo pipefail
tool="$(dirname "$0")/../../deploy/hosts/hexswarm-hosts"
# shellcheck source-path=SCRIPTDIR source=../support/require.sh
source "$(dirname "$0")/../support/require.sh"
require "$1" "netns drills"
run="h$(( $$ % 100000 ))"
work="$(mktemp -d /tmp/hexswarm-hosts-test.XXXXXX)"
trap '"$tool" down --run "$run"; rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$tool" up --run "$run" --hosts "world a0 a1" --dir "$work" --discovery peers
[ "$(wc -l < "$work/hosts.tsv")" -eq 3 ] || fail "hosts.tsv: $(cat "$work/hosts.tsv")"
ip -n "$run-a1" -br addr show eth0 | grep -q "10.213.0.12/24" || fail "a1 address"
ip -n "$run-a0" route | grep -q "^224.0.0.0/4 dev eth0" || fail "a0 multicast route"
ip -n "$run-a0" link show eth0 | grep -q MULTICAST || fail "a0 eth0 multicast flag"
for f in fastdds_profiles.xml cyclonedds.xml hexswarm_qos.yaml; do
  [ -s "$work/a0/$f" ] || fail "missing a0/$f"
done
xmllint --noout "$work/a0/fastdds_profiles.xml" "$work/a0/cyclonedds.xml" || fail "XML not well formed"
for addr in 10.213.0.10 10.213.0.11 10.213.0.12; do
  grep -q "<address>$addr</address>" "$work/a0/fastdds_profiles.xml" || fail "Fast DDS peer $addr"
  grep -q "<Peer address=\"$addr\"/>" "$work/a0/cyclonedds.xml" || fail "Cyclone peer $addr"
done
grep -q '<NetworkInterface address="10.213.0.11"/>' "$work/a0/cyclonedds.xml" || fail "Cyclone interface"
"$tool" down --run "$run"
"$tool" down --run "$run"   # idempotent
[ -z "$(ip netns list | grep "^$run-" || true)" ] || fail "namespaces left after down"

rc=0
"$tool" with --run "$run" --hosts "a b" --dir "$work/w" -- false || rc=$?
[ "$rc" -eq 1 ] || fail "with: exit $rc, expected the command's 1"
[ -z "$(ip netns list | grep "^$run-" || true)$(ip -o link show | grep -E ": ${run}(br|v[0-9]+)[@:]" || true)" ] ||
  fail "with left hosts behind"
echo "OK"
