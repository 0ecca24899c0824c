#!/usr/bin/env bash
# The dimension is data: one code path serves 2-D and 3-D maps, so no library source beside a
# planar one repeats it for 3-D. This test fails when a source file outside tests/ whose name
# holds `3d` as a word part (foo3d.cpp, foo_3d.hpp, map3d_commands.cpp) is not listed in
# tests/dimension_files.txt, where each
# such file says why it is genuinely three-dimensional, and when a listed file is gone (so the
# list only shrinks with the tree). Usage: test_dimension_twins.sh SOURCE_DIR
set -euo pipefail
cd "$1"
list=tests/dimension_files.txt
allowed=$(grep -v '^#' "$list" | awk 'NF {print $1}' | sort)
# Every source folder of the project: the top-level folders holding a CMakeLists.txt, tests/ aside.
folders=$(for d in */; do if [ -f "$d/CMakeLists.txt" ] && [ "$d" != tests/ ]; then echo "${d%/}"; fi; done)
# shellcheck disable=SC2086  # one argument per folder
found=$(find $folders -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) |
  grep -E '3d[._]' | sort || true)
status=0
for f in $(comm -23 <(echo "$found") <(echo "$allowed")); do
  echo "$f: a source named for one dimension; write it once over Vec beside its planar" \
    "counterpart, or say in $list why it is genuinely 3-D" >&2
  status=1
done
for f in $(comm -13 <(echo "$found") <(echo "$allowed")); do
  echo "$list: $f is listed but gone; remove the line" >&2
  status=1
done
exit $status
