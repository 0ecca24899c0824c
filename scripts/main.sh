#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job, which
# reproduces Example 5.1 of the paper into results/example51/ (tables, summaries, figures).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
bash scripts/example51.sh results/example51
