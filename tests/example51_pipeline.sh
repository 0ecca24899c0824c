#!/usr/bin/env bash
# End-to-end: a small Example 5.1 result directory from the real binary, then the plotting
# script; asserts that every figure is written and that the tables say what the paper says.
set -euo pipefail
HB=$1
SRC=$2
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
trap 'echo "example51_pipeline: failed at line $LINENO: $BASH_COMMAND" >&2' ERR
"$HB" margins --json --out "$OUT/margins.json" >/dev/null
"$HB" sets --spacing 0.05 --out "$OUT/sets.csv"
"$HB" simulate --controller switching --noise separatrix --eps 1e-3 --horizon 3 --out "$OUT/runs/switching_separatrix" >/dev/null
"$HB" simulate --controller hybrid --noise separatrix --eps 1e-3 --out "$OUT/runs/hybrid_separatrix" >/dev/null
"$HB" tolerance --controller hybrid,switching --noise mode-aware,separatrix --eps-max 0.15 \
  --eps-step 0.01 --random-starts 2 --horizon 5 --out "$OUT" >/dev/null
/usr/bin/python3 "$SRC/results/plot_example51.py" "$OUT" >/dev/null
for f in figure3 theorem26 tolerance runs; do
  test -s "$OUT/figures/$f.png" || { echo "missing $f.png"; exit 1; }
done
expect_outcome() {  # run, outcome
  grep -q "\"outcome\": \"$2\"" "$OUT/runs/$1/summary.json" ||
    { echo "$1: expected outcome $2, got: $(grep '"outcome"' "$OUT/runs/$1/summary.json")"; exit 1; }
}
expect_outcome switching_separatrix timeout
expect_outcome hybrid_separatrix reached
# The switching rule tolerates no adversarial noise at all; the hybrid controller does.
/usr/bin/python3 - "$OUT/tolerance.json" <<'PY'
import json, sys
rows = {(r["controller"], r["noise"]): r["tolerance"] for r in json.load(open(sys.argv[1]))}
assert rows[("switching", "separatrix")] == 0.0, rows
assert 0.06 < rows[("hybrid", "mode-aware")] < 0.07, rows
assert 0.12 < rows[("hybrid", "separatrix")] < 0.14, rows
PY
echo "example 5.1 pipeline ok"
