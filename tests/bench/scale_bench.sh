#!/usr/bin/env bash
# How the in-process simulator scales with the swarm: whole `ground_world run`
# processes (start to exit) for 50, 200, 400, 800 and 1,000 drones on grids of
# 50x50, 100x100, 141x141, 200x200 and 250x250 (about 50 cells per drone),
# whrnn-src, seed 1 unless flags say otherwise. Prints, per size, the steps,
# user CPU, peak RSS, drone-steps per CPU-second and the trajectory hash; with
# a second build (e.g. of the code before a change) the same for it, side by
# side, in the same invocation, and checks that both give the same hash.
# A benchmark, not a test.
#
#   tests/bench/scale_bench.sh BUILD_DIR [BASELINE_BUILD_DIR|-] [extra run flags...]
#
# SCALE_BENCH_SIZES="drones:side ..." replaces the sizes (e.g. "10000:1000").
# To build a baseline from another commit:
#   git worktree add --detach /tmp/base REF && cmake -S /tmp/base -B /tmp/base/build \
#     -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build /tmp/base/build --target ground_world
set -euo pipefail
build="${1:-build}"
base="${2:--}"
shift $(( $# > 2 ? 2 : $# ))
sizes="${SCALE_BENCH_SIZES:-50:50 200:100 400:141 800:200 1000:250}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Prints "steps user_s rss_mb drone_steps_per_cpu_s hash" for one run.
measure() {
  local bin="$1/ground_world/ground_world" drones="$2" side="$3"
  shift 3
  /usr/bin/time -f "%U %M" -o "$work/time" \
    "$bin" run --drones "$drones" --width "$side" --height "$side" "$@" > "$work/out"
  local steps hash
  steps="$(grep -o 'full coverage in [0-9]*\|step limit [0-9]*' "$work/out" | grep -o '[0-9]*$' || echo 0)"
  hash="$(grep -o 'trajectory hash [0-9a-f]*' "$work/out" | awk '{ print $3 }')"
  awk -v s="$steps" -v d="$drones" -v h="$hash" '{
    u = $1 < 0.005 ? 0.005 : $1
    printf "%d %.2f %.0f %.0f %s\n", s, $1, $2 / 1024, d * s / u, h }' "$work/time"
}

echo "ground_world run --drones N --width W --height W $* (user CPU, peak RSS; whole processes)"
if [ "$base" = "-" ]; then
  printf '%-14s %6s %9s %9s %16s  %s\n' "drones, grid" steps "CPU s" "RSS MB" "drone-steps/CPU-s" hash
else
  printf '%-14s %6s | %9s %9s %16s | %9s %9s %16s | %s\n' "drones, grid" steps \
    "CPU s" "RSS MB" "drone-steps/CPU-s" "base CPU" "base RSS" "base d-s/CPU-s" hash
fi
for size in $sizes; do
  drones="${size%%:*}"; side="${size##*:}"
  read -r steps cpu rss rate hash < <(measure "$build" "$drones" "$side" "$@")
  label="$drones, ${side}x${side}"
  if [ "$base" = "-" ]; then
    printf '%-14s %6s %9s %9s %16s  %s\n' "$label" "$steps" "$cpu" "$rss" "$rate" "$hash"
  else
    read -r bsteps bcpu brss brate bhash < <(measure "$base" "$drones" "$side" "$@")
    same="same hash"
    if [ "$bhash" != "$hash" ] || [ "$bsteps" != "$steps" ]; then same="DIFFERENT: base $bhash, $bsteps steps"; fi
    printf '%-14s %6s | %9s %9s %16s | %9s %9s %16s | %s (%s)\n' "$label" "$steps" \
      "$cpu" "$rss" "$rate" "$bcpu" "$brss" "$brate" "$hash" "$same"
  fi
done
