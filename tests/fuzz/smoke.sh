#!/usr/bin/env bash
# The CI smoke of the fuzz targets (scripts/test): each runs SECONDS (default 25) on its
# seed corpus; a crash, a hang over 1 s, a leak or a sanitizer report fails.
#   tests/fuzz/smoke.sh BUILD_DIR [SECONDS_PER_TARGET]
# Inputs, logs and failing inputs go to BUILD_DIR/fuzz-smoke/ (see run.sh); a failing
# input replays with BUILD_DIR/tests/fuzz/fuzz_<target> FILE.
# libFuzzer runs one process on one core, so the targets run side by side, as many at
# once as the machine has cores (PRONK_FUZZ_JOBS overrides): each still gets its SECONDS
# of one core, and the stage's wall time is divided by the core count.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:?usage: smoke.sh BUILD_DIR [SECONDS_PER_TARGET]}"
seconds="${2:-25}"
jobs="${PRONK_FUZZ_JOBS:-$(nproc)}"
status=0
running=0
finish_one() {   # waits for any one running target; a failure sets status
  wait -n || status=1
  running=$((running - 1))
}
for target in preset checkpoint history urdf robot gait; do
  [ "$running" -lt "$jobs" ] || finish_one
  "$here/run.sh" "$build" "$target" 0 "$seconds" "$build/fuzz-smoke" &
  running=$((running + 1))
done
while [ "$running" -gt 0 ]; do finish_one; done
exit $status
