#!/usr/bin/env bash
# On a machine where deploy/install_deps.sh ran, `ground_world doctor` reports
# nothing missing. The drills need root, so without root this is skipped
# (exit 77) with doctor's line for it.
set -uo pipefail
gw="$1"
if [ "$(id -u)" -ne 0 ]; then
  "$gw" doctor --only root | grep -F root
  echo "SKIPPED: doctor's drill checks need root"; exit 77
fi
out=$("$gw" doctor --json) ; rc=$?
missing=$(printf '%s' "$out" | python3 -c 'import json,sys; print(json.load(sys.stdin)["missing"])')
"$gw" doctor
if [ "$rc" -ne 0 ] || [ "$missing" != 0 ]; then
  echo "FAIL: doctor exited $rc with $missing missing (install with deploy/install_deps.sh)"; exit 1
fi
echo "PASS: nothing missing"
