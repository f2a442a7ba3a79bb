#!/bin/sh
# One fuzz target for a fixed time, as a ctest test (label fuzz):
#   fuzz_test.sh FUZZER SEEDS WORK SECONDS [libFuzzer flags...]
# New inputs go to WORK/corpus (the committed SEEDS are read only), a crash
# to WORK/crash-* (its path is printed). Fails on any finding.
set -eu
fuzzer=$1 seeds=$2 work=$3 seconds=$4
shift 4
mkdir -p "$work/corpus"
exec "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/" "$@" "$work/corpus" "$seeds"
