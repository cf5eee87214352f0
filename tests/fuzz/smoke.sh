#!/usr/bin/env bash
# The CI smoke of the fuzz targets (scripts/test): each runs SECONDS (default 25) on its
# seed corpus; a crash, a hang over 1 s, a leak or a sanitizer report fails.
#   tests/fuzz/smoke.sh BUILD_DIR [SECONDS_PER_TARGET]
# Inputs, logs and failing inputs go to BUILD_DIR/fuzz-smoke/ (see run.sh); a failing
# input replays with BUILD_DIR/tests/fuzz/fuzz_<target> FILE.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:?usage: smoke.sh BUILD_DIR [SECONDS_PER_TARGET]}"
seconds="${2:-25}"
status=0
for target in preset checkpoint history urdf robot gait; do
  "$here/run.sh" "$build" "$target" 0 "$seconds" "$build/fuzz-smoke" || status=1
done
exit $status
