#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job: the
# default suite bench/suites/paper.yaml into results/paper/ (tables, report.md, figures), after
# the paper's Examples 5.1 and 5.2 into results/example51/ and results/example52/ and a report of
# every shipped map into results/maps/, the baselines suite bench/suites/baselines.yaml into
# results/baselines/, the plants suite bench/suites/plants.yaml into results/plants/ and the 3-D
# suite bench/suites/3d.yaml into results/3d/. A run that is interrupted resumes where it stopped; one
# whose inputs changed since (suite, maps, program: results/paper/inputs.json) starts over.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
bash scripts/example51.sh results/example51
bash scripts/example52.sh results/example52
bash scripts/maps.sh results/maps
build/bench/hybridbench run bench/suites/paper.yaml --out results/paper --on-change restart
build/bench/hybridbench plot results/paper
build/bench/hybridbench run bench/suites/baselines.yaml --out results/baselines --on-change restart
build/bench/hybridbench plot results/baselines
build/bench/hybridbench run bench/suites/plants.yaml --out results/plants --on-change restart
build/bench/hybridbench plot results/plants
build/bench/hybridbench run bench/suites/3d.yaml --out results/3d --on-change restart
build/bench/hybridbench plot results/3d
