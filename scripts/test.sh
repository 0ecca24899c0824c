#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, and runs every test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
# HB_CTEST_BATCH=1: the short unit tests run one process per GoogleTest suite
# (tests/test_properties.cmake); their one-test entries, labelled `batched`, are left out.
HB_CTEST_BATCH=1 ctest --test-dir build --output-on-failure -j "$(nproc)" -LE '^batched$'
