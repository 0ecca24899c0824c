#!/usr/bin/env bash
# Example 5.2 end to end into the directory $1: the map report (regions, critical points), the
# sets on a grid, the paper's runs of the single-barrier and the hybrid controller, and figures.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-results/example52}
HB=${HB:-build/bench/hybridbench}
MAP=environments/maps/paper_ex52.yaml
start=$(date +%s)
mkdir -p "$OUT/runs"

"$HB" check-env "$MAP" --json > "$OUT/env.json"
"$HB" check-env "$MAP"
"$HB" sets --env "$MAP" --spacing 0.02 --out "$OUT/sets.csv"

run() {  # name, then simulate options
  local name=$1
  shift
  "$HB" simulate --env "$MAP" --name "$name" --out "$OUT/runs/$name" "$@"
}
# Figure 4: without noise from x0_0 and x0_1; held at the saddle by the Theorem 2.6 adversary
# from a start within eps/2 of the saddle's stable manifold (the axis).
run single_x0_0 --controller single-barrier --start x0_0 --noise zero
run single_x0_1 --controller single-barrier --start x0_1 --noise zero
run single_held --controller single-barrier --start 0.2,0.0004 --noise separatrix --eps 1e-3
run single_saddle_free --controller single-barrier --start 0.2,0.0004 --noise zero
# Figure 5 (mu = 1.1, lambda = 0.09 from the map): x0_4 under binary noise 0.08 across the axis,
# x0_5 without noise; and the saddle start under the same adversary as above.
run hybrid_x0_4_binary --controller hybrid --start x0_4 --mode 1 --noise binary --eps 0.08 \
  --tau 0.1 --direction 0,1 --goal-radius 0.1
run hybrid_x0_5 --controller hybrid --start x0_5 --mode 1 --noise zero
run hybrid_held --controller hybrid --start 0.2,0.0004 --noise separatrix --eps 1e-3

if [ -f results/plot_env.py ]; then /usr/bin/python3 results/plot_env.py "$OUT"; fi
echo "example 5.2 done in $(( $(date +%s) - start )) s; results in $OUT"
