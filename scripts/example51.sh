#!/usr/bin/env bash
# Example 5.1 end to end into the directory $1: margins, sets, sample runs of both controllers
# under each noise model, the noise-tolerance sweep, and the figures.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-results/example51}
HB=${HB:-build/bench/hybridbench}
PY=/usr/bin/python3
start=$(date +%s)
mkdir -p "$OUT/runs"

"$HB" margins --example 5.1 --mu 2 --lambda 0.7 --gamma 0.5 --json --out "$OUT/margins.json" >/dev/null
"$HB" margins --example 5.1 --mu 2 --lambda 0.7 --gamma 0.5
"$HB" sets --example 5.1 --mu 2 --lambda 0.7 --gamma 0.5 --spacing 0.02 --out "$OUT/sets.csv"

run() {  # name, then simulate options
  local name=$1
  shift
  "$HB" simulate --example 5.1 --name "$name" --out "$OUT/runs/$name" "$@"
}
# Figure 3's trajectory, and the nominal switching rule.
run hybrid_nominal        --controller hybrid    --start -0.005,1 --noise zero
run switching_nominal     --controller switching --start -0.005,1 --noise zero
# Theorem 2.6: the adversary holds the switching rule on M; the hybrid controller goes on.
run switching_separatrix  --controller switching --start 0.0005,1 --noise separatrix --eps 1e-3
run hybrid_separatrix     --controller hybrid    --start 0.0005,1 --noise separatrix --eps 1e-3 --mode 1
# The mode-aware adversary just below and just above half the jump margin (0.0655).
run hybrid_modeaware_0.06 --controller hybrid --start 0,0.05 --mode 1 --noise mode-aware --eps 0.06 --goal-radius 0.1
run hybrid_modeaware_0.07 --controller hybrid --start 0,0.05 --mode 1 --noise mode-aware --eps 0.07 --goal-radius 0.1
# Random and binary noise below the margins.
run hybrid_uniform_0.05   --controller hybrid --start 0.02,1 --mode 1 --noise uniform --eps 0.05 --goal-radius 0.1 --seed 3
run hybrid_binary_0.05    --controller hybrid --start 0.02,1 --mode 1 --noise binary --eps 0.05 --goal-radius 0.1

# Noise tolerance by simulation: 58 trials per eps (21 starts around the source in both modes,
# 16 random starts), grid step 0.002, refined by bisection to 1e-4.
"$HB" tolerance --example 5.1 --controller hybrid,switching \
  --noise mode-aware,separatrix,binary,uniform --tau 0.01 \
  --eps-max 0.2 --eps-step 0.002 --refine 1e-4 --goal-radius 0.25 --horizon 20 --seed 1 \
  --out "$OUT"

"$PY" results/plot_example51.py "$OUT"
echo "example 5.1 done in $(( $(date +%s) - start )) s; results in $OUT"
