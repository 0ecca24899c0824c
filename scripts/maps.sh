#!/usr/bin/env bash
# Every shipped map into $1/<map>/: the check-env report (text and JSON) and map.png. check-env
# exits 3 where the hybrid construction is refused; that is a finding, not a failure here.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${1:-results/maps}
HB=${HB:-build/bench/hybridbench}
for map in environments/maps/*.yaml; do
  name=$(basename "$map" .yaml)
  mkdir -p "$OUT/$name"
  rc=0
  "$HB" check-env "$map" --json > "$OUT/$name/env.json" || rc=$?
  "$HB" check-env "$map" > "$OUT/$name/check-env.txt" || true
  [ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] || { echo "check-env failed on $map"; exit 1; }
  /usr/bin/python3 results/plot_env.py "$OUT/$name" > /dev/null
  echo "$name: $(tail -n 1 "$OUT/$name/check-env.txt" | sed 's/^ *//')"
done
