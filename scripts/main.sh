#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job, which
# reproduces Examples 5.1 and 5.2 of the paper into results/example51/ and results/example52/,
# and reports every shipped map (regions, critical points, hybrid validity) into results/maps/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
bash scripts/example51.sh results/example51
bash scripts/example52.sh results/example52
bash scripts/maps.sh results/maps
