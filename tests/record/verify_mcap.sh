#!/usr/bin/env bash
# Writes recordings with our writer (zstd, lz4, none) and has Foxglove's
# TypeScript MCAP reader verify each. Exit 77 (skipped) without the node
# packages: `npm ci --prefix tests/record` installs them (.ci/run does).
#   verify_mcap.sh WRITER_BINARY WORK_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
writer="$1"
work="$2"
if ! command -v node >/dev/null; then
  echo "SKIP: node is not installed"
  exit 77
fi
if [ ! -d "$here/node_modules/@mcap/core" ]; then
  echo "SKIP: $here/node_modules is absent; run: npm ci --prefix tests/record"
  exit 77
fi
mkdir -p "$work"
for c in zstd lz4 none; do
  "$writer" "$work/cross_$c.mcap" "$work/cross_$c.json" "$c"
  node "$here/verify_mcap.mjs" "$work/cross_$c.mcap" "$work/cross_$c.json"
done
