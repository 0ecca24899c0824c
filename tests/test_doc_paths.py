#!/usr/bin/env python3
"""Every repository path a Markdown document writes in backquotes exists.

Usage: test_doc_paths.py SOURCE_DIR

A backquoted span is taken for a path when it has no whitespace and starts with one of the
repository's top-level folders (`core/...`, `docs/...`, `.ci/run`) or, inside a folder's README,
names a file of that folder (`suite_plan.hpp`). It must then exist relative to the repository
root or to the document's own folder. A bare C++ file name that is not in the document's folder
must be a file somewhere in the repository. Placeholders are not paths: spans holding `<`, `*`, `...`,
`$`, `{`, upper-case words such as DIR or FILE, and `build/` (made by the build). Files the main
job writes but the repository does not commit are listed in NOT_COMMITTED. Exit 1 with one line
per missing path.
"""
import os
import re
import subprocess
import sys

TOP = {"analysis", "bench", "construction", "contenders", "controllers", "core", "docs",
       "environments", "experiment", "geometry", "planners", "plants", "results", "scripts",
       "suite", "tests", ".ci"}
EXTENSIONS = (".hpp", ".cpp", ".py", ".sh", ".yaml", ".md", ".txt", ".json", ".csv", ".png",
              ".dict", ".supp")
# Written by the main job or a run, not committed (each folder's README says so).
NOT_COMMITTED = re.compile(r"(^|/)(trials\.csv|timings\.csv|journal\.csv|sets\.csv|arc\.csv|"
                           r"arcs/|ompl/|runs/[^/]+/arc\.csv)")
PLACEHOLDER = re.compile(r"[<>*${}]|\.\.\.|\b[A-Z][A-Z0-9_]{1,}\b")


def candidates(text):
    in_fence = False
    for number, line in enumerate(text.split("\n"), 1):
        if line.lstrip().startswith("```"):
            in_fence = not in_fence
            continue
        if in_fence:
            continue
        for span in re.findall(r"`([^`\s]+)`", line):
            yield number, span.rstrip(".,:;)")


def is_path(span, folder_files):
    if PLACEHOLDER.search(span) or span.startswith(("build/", "/", "-")):
        return False
    head = span.split("/")[0]
    if head in TOP and "/" in span:
        return True
    return span in folder_files and span.endswith(EXTENSIONS)


def is_source_name(span):
    """A bare C++ file name (`suite_plan.hpp`): it must exist somewhere in the repository."""
    return "/" not in span and span.endswith((".hpp", ".cpp")) and not PLACEHOLDER.search(span)


def main():
    root = os.path.abspath(sys.argv[1])
    docs = subprocess.run(["git", "-C", root, "ls-files", "*.md"], capture_output=True,
                          text=True, check=True).stdout.split()
    missing = []
    checked = 0
    files = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True,
                           check=True).stdout.split()
    basenames = {os.path.basename(f) for f in files}
    for doc in docs:
        folder = os.path.dirname(doc)
        folder_files = set(os.listdir(os.path.join(root, folder or ".")))
        with open(os.path.join(root, doc), encoding="utf-8") as f:
            text = f.read()
        for number, span in candidates(text):
            if is_source_name(span) and span not in folder_files:
                checked += 1
                if span not in basenames:
                    missing.append(f"{doc}:{number}: `{span}` is no file of the repository")
                continue
            if not is_path(span, folder_files) or NOT_COMMITTED.search(span):
                continue
            checked += 1
            path = span.rstrip("/")
            if not (os.path.exists(os.path.join(root, path)) or
                    os.path.exists(os.path.join(root, folder, path))):
                missing.append(f"{doc}:{number}: `{span}` does not exist")
    for m in missing:
        print(m)
    print(f"{checked} backquoted paths in {len(docs)} documents, {len(missing)} missing")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
