#!/bin/sh
# Lockstep over DDS: steps/s, per-step latency, bytes per drone per step,
# discovery time and agent VmRSS, for 8 and 32 drones and every fleet, with
# one drone per agent process and, for 32 drones, 8 per process.
# Usage: tests/bench/dds_bench.sh [BUILD_DIR]   (prints the launcher's bench lines)
set -u
build=${1:-build}
run() {  # drones, fleet, drones per process
  echo "== $1 drones, $2, $3 per process"
  "$build/ground_world/ground_world" launch --agents "$1" --dds "$2" --agents-per-process "$3" \
    --width 40 --height 40 --seed 1 --bench --timeout 300 2>&1 >/dev/null | grep '^bench:\|^ground_world:'
}
for n in 8 32; do
  for fleet in fastdds cyclonedds mixed; do run "$n" "$fleet" 1; done
done
for fleet in fastdds cyclonedds mixed; do run 32 "$fleet" 8; done
