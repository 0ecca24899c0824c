#!/usr/bin/env python3
"""Line coverage per library of a subset of the tests run by run_tests_with_profiles.py.

Merges the .profraw files of the selected tests (llvm-profdata), asks llvm-cov for a per-file
summary over the build's executables, and sums the lines of each library's folder. Several
subsets (`--set NAME=RULE`) give one column each, so a table compares, say, every test against
the tests that CI's sanitizer step runs. A RULE is `all`, or `-LE REGEX` (tests none of whose
labels match REGEX, as `ctest -LE`), `-L REGEX`, or `-E REGEX` (tests whose name does not
match, as `ctest -E`).

Usage: coverage_table.py BUILD_DIR OUT_DIR --set all=all --set ci='-LE ^(sweep|cluster)$'
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys

LIBRARIES = ["core", "geometry", "plants", "environments", "controllers", "analysis", "planners",
             "contenders", "experiment", "suite", "bench/cli"]


def select(tests, rule):
    if rule == "all":
        return tests
    flag, _, regex = rule.partition(" ")
    pattern = re.compile(regex)
    hit = lambda t: any(pattern.search(label) for label in t["labels"])
    if flag == "-LE":
        return [t for t in tests if not hit(t)]
    if flag == "-L":
        return [t for t in tests if hit(t)]
    if flag == "-E":  # by name, as ctest -E
        return [t for t in tests if not pattern.search(t["name"])]
    sys.exit(f"coverage_table.py: --set: unknown rule {rule!r}")


def executables(build):
    found = []
    for path in glob.glob(os.path.join(build, "**", "*"), recursive=True):
        if os.path.isfile(path) and os.access(path, os.X_OK) and not path.endswith((".sh", ".py")):
            with open(path, "rb") as f:
                if f.read(4) == b"\x7fELF" and "CMakeFiles" not in path:
                    found.append(path)
    return sorted(found)


def per_library(build, out, name, tests, source):
    raws = [p for t in tests for p in glob.glob(os.path.join(t["profiles"], "*.profraw"))]
    profdata = os.path.join(out, f"{name}.profdata")
    listing = os.path.join(out, f"{name}.profraw-list")
    with open(listing, "w") as f:
        f.write("\n".join(raws) + "\n")
    subprocess.run(["llvm-profdata-14", "merge", "-sparse", "-f", listing, "-o", profdata],
                   check=True)
    objs = executables(build)
    cmd = ["llvm-cov-14", "export", "-summary-only", "-instr-profile", profdata, objs[0]]
    for o in objs[1:]:
        cmd += ["-object", o]
    data = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    totals = {lib: [0, 0] for lib in LIBRARIES}
    for f in data["data"][0]["files"]:
        rel = os.path.relpath(f["filename"], source)
        lib = next((lib for lib in sorted(LIBRARIES, key=len, reverse=True)
                    if rel.startswith(lib + "/")), None)
        if lib is None:
            continue
        lines = f["summary"]["lines"]
        totals[lib][0] += lines["covered"]
        totals[lib][1] += lines["count"]
    return totals, len(tests), sum(t["seconds"] for t in tests)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("out")
    ap.add_argument("--set", action="append", required=True)
    ap.add_argument("--source", default=os.path.abspath(os.path.join(os.path.dirname(__file__),
                                                                     "..", "..")))
    a = ap.parse_args()
    with open(os.path.join(a.out, "tests.json")) as f:
        tests = json.load(f)
    columns = []
    for s in a.set:
        name, _, rule = s.partition("=")
        columns.append((name, rule, per_library(a.build, a.out, name, select(tests, rule),
                                                a.source)))
    head = "| library | lines | " + " | ".join(f"{n} (`{r}`)" for n, r, _ in columns)
    if len(columns) > 1:
        head += " | change"
    print(head + " |")
    print("|" + " --- |" * (2 + len(columns) + (len(columns) > 1)))
    for lib in LIBRARIES:
        pct = [100.0 * c[2][0][lib][0] / max(1, c[2][0][lib][1]) for c in columns]
        row = f"| {lib} | {columns[0][2][0][lib][1]} | " + " | ".join(f"{p:.1f} %" for p in pct)
        if len(columns) > 1:
            row += f" | {pct[-1] - pct[0]:+.1f} pp"
        print(row + " |")
    print("| tests, CPU-bound seconds | | " +
          " | ".join(f"{c[2][1]} tests, {c[2][2]:.0f} s" for c in columns) +
          (" | |" if len(columns) > 1 else " |"))


if __name__ == "__main__":
    main()
