#!/usr/bin/env bash
# Runs a libFuzzer harness once over every file in the given directories (the committed corpus
# and the crash reproducers): exit status non-zero on any crash, leak, timeout or sanitizer report.
# Usage: replay.sh HARNESS DIR...   (missing directories are skipped)
set -euo pipefail
harness=$1
shift
files=()
for d in "$@"; do
  [ -d "$d" ] || continue
  d=$(cd "$d" && pwd)  # absolute: the CLI harness changes directory
  while IFS= read -r -d '' f; do files+=("$f"); done < <(find "$d" -type f ! -name 'README*' -print0 | sort -z)
done
if [ ${#files[@]} -eq 0 ]; then
  echo "replay: no inputs in $*" >&2
  exit 1
fi
echo "replay: $(basename "$harness") over ${#files[@]} input(s)"
# Files given as arguments are run once each (no fuzzing, nothing written).
exec "$harness" -timeout=60 -rss_limit_mb=4096 -close_fd_mask=3 "${files[@]}"
