#!/bin/sh
# Lockstep over DDS: steps/s, per-step latency, bytes per drone per step,
# discovery time and agent VmRSS, for 8 and 32 agents and every fleet.
# Usage: tests/bench/dds_bench.sh [BUILD_DIR]   (prints the launcher's bench lines)
set -u
build=${1:-build}
for n in 8 32; do
  for fleet in fastdds cyclonedds mixed; do
    echo "== $n agents, $fleet"
    "$build/ground_world/ground_world" launch --agents "$n" --dds "$fleet" \
      --width 40 --height 40 --seed 1 --bench --timeout 300 2>&1 >/dev/null | grep '^bench:'
  done
done
