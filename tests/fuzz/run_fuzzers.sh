#!/bin/sh
# Builds the libFuzzer targets in a build folder of their own (clang,
# address and undefined sanitizers, no DDS vendor) and runs each for a short
# time over its committed seeds (ctest label fuzz):
#   tests/fuzz/run_fuzzers.sh [BUILD_DIR [SECONDS]]
# BUILD_DIR defaults to build-fuzz in the source tree, SECONDS to 20. Only
# the fuzz targets and what they link are built. Exit status non-zero on a
# finding; the crashing input is under BUILD_DIR/tests/fuzz/<target>.work/.
set -eu
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build-fuzz}
seconds=${2:-20}
targets="scenario_loader_fuzz drill_spec_fuzz cdr_decode_fuzz mcap_reader_fuzz"
launcher=""
if command -v ccache >/dev/null 2>&1; then
  launcher="-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache"
fi
# shellcheck disable=SC2086
CC=clang CXX=clang++ cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHEXSWARM_FUZZERS=ON -DHEXSWARM_SANITIZE=address,undefined -DHEXSWARM_FUZZ_SECONDS="$seconds" \
  -DHEXSWARM_WITH_FASTDDS=OFF -DHEXSWARM_WITH_CYCLONEDDS=OFF -DHEXSWARM_BUILD_BENCHMARKS=OFF \
  $launcher >/dev/null
# shellcheck disable=SC2086
nice cmake --build "$build" -j2 --target $targets
ctest --test-dir "$build" -L fuzz --output-on-failure
