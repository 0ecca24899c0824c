#!/usr/bin/env bash
# Measures the hot paths with Google Benchmark (build/bench/hb_micro, every benchmark, medians of
# REPS repetitions) and writes docs/performance.md: each figure with the commit and the machine
# it was measured on, and each contender's cost as a ratio to a baseline measured in the same
# run (absolute times drift between runs on a shared machine; ratios within one run do not).
# Usage: bash scripts/performance.sh [REPS]   (default 3; about 5 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-3}
bash scripts/setup.sh
bash scripts/build.sh
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
build/bench/hb_micro --benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true \
  --benchmark_format=json --benchmark_out="$out/micro.json" --benchmark_out_format=json >/dev/null
commit=$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
# Only the libraries and hb_micro's own sources change what is measured.
git diff --quiet HEAD -- bench core geometry environments plants controllers analysis planners \
  contenders experiment suite CMakeLists.txt ':(exclude)*.md' 2>/dev/null ||
  commit="$commit (with uncommitted changes to the code)"
/usr/bin/python3 scripts/performance_page.py "$out/micro.json" "$commit" >docs/performance.md.tmp
mv docs/performance.md.tmp docs/performance.md
cp "$out/micro.json" docs/performance.json
echo "docs/performance.md: $(grep -c '^| BM_' docs/performance.md) benchmarks at $commit"
