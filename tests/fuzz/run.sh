#!/usr/bin/env bash
# Runs one fuzz target of a PRONK_FUZZ build on its seed corpus (tests/fuzz/corpus/<target>/)
# until RUNS inputs (0: no limit) or SECONDS have gone by, with -timeout=1.
#   tests/fuzz/run.sh BUILD_DIR TARGET RUNS SECONDS WORK_DIR
# New inputs go to WORK_DIR/<target>/ (the checked-in corpus stays as it is), the log to
# WORK_DIR/<target>.log, a failing input to WORK_DIR/artifacts-<target>/.
# A timeout is checked again: the input is run three more times on its own with the same
# 1 s limit. If it passes each time, the timeout was the shared machine stalling the
# process (logged as "spurious timeout") and fuzzing goes on from the corpus reached; if
# not, it is a hang and the run fails. Any crash, leak or sanitizer report fails at once.
# Prints one line: the target, its verdict, the inputs executed and the wall time.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$1" target="$2" runs="$3" seconds="$4" work_dir="$5"
exe="$build/tests/fuzz/fuzz_$target"
work="$work_dir/$target"
artifacts="$work_dir/artifacts-$target/"
log="$work_dir/$target.log"
mkdir -p "$work" "$artifacts"
: >"$log"
export ASAN_OPTIONS=detect_leaks=1
export LSAN_OPTIONS="suppressions=$here/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
start=$(date +%s)
executed=0
spurious=0
verdict=ok
while :; do
  left=$((seconds - ($(date +%s) - start)))
  [ "$left" -ge 1 ] || break
  todo=-1
  if [ "$runs" -gt 0 ]; then
    todo=$((runs - executed))
    [ "$todo" -gt 0 ] || break
  fi
  part="$work_dir/$target.part.log"
  "$exe" "$work" "$here/corpus/$target" -runs="$todo" -max_total_time="$left" -timeout=1 -rss_limit_mb=2048 \
         -artifact_prefix="$artifacts" -print_final_stats=1 >"$part" 2>&1
  rc=$?
  cat "$part" >>"$log"
  n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$part" | tail -1)
  executed=$((executed + ${n:-0}))
  [ "$rc" -eq 0 ] && break
  input=$(sed -n "s/.*Test unit written to \(.*timeout-[0-9a-f]*\)$/\1/p" "$part" | tail -1)
  if [ -n "$input" ] && grep -q "ERROR: libFuzzer: timeout" "$part"; then
    again=0
    for _ in 1 2 3; do "$exe" -timeout=1 "$input" >>"$log" 2>&1 && again=$((again + 1)); done
    if [ "$again" -eq 3 ]; then
      spurious=$((spurious + 1))
      echo "spurious timeout: $input passes on its own ($(grep -h 'Executed' "$log" | tail -1))" >>"$log"
      mv "$input" "$input.spurious"
      continue
    fi
    verdict="HANG (input $input)"
  else
    verdict="FAILED (exit $rc, input in $artifacts)"
  fi
  break
done
rm -f "$work_dir/$target.part.log"
echo "fuzz_$target: $verdict, $executed inputs, $(($(date +%s) - start)) s wall, $spurious spurious timeouts (log $log)"
[ "$verdict" = ok ]
