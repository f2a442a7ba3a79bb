# Sourced by test scripts: `require GROUND_WORLD FEATURE...` skips the test
# (exit 77, ctest SKIP_RETURN_CODE) unless `ground_world doctor` finds
# everything the features need, and prints doctor's lines for what is missing.
require() {
  local gw="$1" features="" out
  shift
  features=$(IFS=,; echo "$*")
  if ! out=$("$gw" doctor --only "$features" 2>&1); then
    printf '%s\n' "$out" | grep -E '^ *(MISSING|ground_world:)' || printf '%s\n' "$out"
    echo "SKIPPED: ground_world doctor --only '$features' finds something missing"
    exit 77
  fi
}
