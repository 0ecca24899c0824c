#!/usr/bin/env bash
# Fuzzes each harness for a fixed number of executions from the committed corpus (CI: .ci/run).
# Fails on any crash, sanitizer report, leak, timeout or out-of-memory, and prints the input that
# caused it (hex) with libFuzzer's report. New corpus entries go to a temporary directory, not
# into tests/fuzz/corpus.
# Usage: run_fuzzers.sh BUILD_DIR [RUNS] [HARNESS...]   (RUNS default 20000; harnesses: cli suite map)
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
runs=${2:-20000}
shift $(($# < 2 ? $# : 2))
harnesses=("$@")
# The longest first, so that the last one to start is the shortest.
[ ${#harnesses[@]} -gt 0 ] || harnesses=(cli suite map)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export LSAN_OPTIONS="suppressions=$src/tests/lsan.supp" UBSAN_OPTIONS=print_stacktrace=1
declare -A dict=([map]=yaml.dict [suite]=yaml.dict [cli]=cli.dict)
# One harness: its libFuzzer run, then its line of the report (and on failure the log's tail and
# the inputs that failed) into $work/$h/report; exit status 1 when it failed.
fuzz_one() {
  local h=$1 rc=0 t0 secs done_runs
  mkdir -p "$work/$h/new" "$work/$h/artifacts"
  t0=$(date +%s)
  # -seed fixed: the same executions on every CI run. -timeout: seconds per input (a hang);
  # -rss_limit_mb also caps any single allocation (malloc_limit_mb defaults to it).
  "$build/tests/fuzz/fuzz_$h" -runs="$runs" -seed=1 -timeout=30 -rss_limit_mb=2048 -max_len=4096 \
    -dict="$src/tests/fuzz/${dict[$h]}" -close_fd_mask=3 -print_final_stats=1 \
    -artifact_prefix="$work/$h/artifacts/" "$work/$h/new" "$src/tests/fuzz/corpus/$h" \
    >"$work/$h/log" 2>&1 || rc=$?
  secs=$(($(date +%s) - t0))
  done_runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$h/log" | grep -o '[0-9]*$' || echo "?")
  {
    echo "fuzz_$h: $done_runs executions in ${secs} s (exit $rc)"
    if [ "$rc" -ne 0 ] || compgen -G "$work/$h/artifacts/*" >/dev/null; then
      tail -n 60 "$work/$h/log"
      for a in "$work/$h/artifacts"/*; do
        [ -e "$a" ] || continue
        echo "--- $(basename "$a") ($(stat -c %s "$a") bytes), reproduce with: fuzz_$h FILE"
        od -A d -c "$a" | head -n 40
      done
      exit 1
    fi
  } >"$work/$h/report"
}

# Each harness is one single-threaded process: they run side by side, as many at a time as the
# machine has cores (HB_FUZZ_JOBS overrides), and report in the order given.
jobs_max=${HB_FUZZ_JOBS:-$(nproc)}
declare -A pid
for h in "${harnesses[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do wait -n || true; done
  fuzz_one "$h" &
  pid[$h]=$!
done
failed=0
for h in "${harnesses[@]}"; do
  wait "${pid[$h]}" || failed=1
  cat "$work/$h/report"
done
exit "$failed"
