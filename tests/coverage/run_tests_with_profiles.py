#!/usr/bin/env python3
"""Runs every ctest test of a coverage build one by one, each with its own profile directory.

A clang source-based coverage build (-DHB_COVERAGE=ON) writes one .profraw per process; ctest
alone cannot tell which test wrote which. This runner reads the test list from
`ctest --show-only=json-v1` and runs each test's command itself, with LLVM_PROFILE_FILE pointing
into OUT/profiles/<index>/ (the %p keeps the executables a test starts apart), the test's
environment, working directory and timeout, N at a time. It writes OUT/tests.json: name, labels,
exit code, seconds, profile directory. coverage_table.py then merges the profiles of any subset
of the tests (all of them, or those a CI step runs) and reports line coverage per library.

Usage: run_tests_with_profiles.py BUILD_DIR OUT_DIR [-j N] [--env K=V ...]
"""
import argparse
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor


def test_list(build):
    out = subprocess.run(["ctest", "--test-dir", build, "--show-only=json-v1"], check=True,
                         capture_output=True, text=True).stdout
    tests = []
    for t in json.loads(out)["tests"]:
        props = {p["name"]: p["value"] for p in t.get("properties", [])}
        if props.get("DISABLED"):
            continue  # ctest does not run it either
        tests.append({
            "name": t["name"],
            "command": t["command"],
            "labels": props.get("LABELS", []),
            "env": props.get("ENVIRONMENT", []),
            "cwd": props.get("WORKING_DIRECTORY", build),
            "timeout": float(props.get("TIMEOUT", 1500)),
            "cost": float(props.get("COST", 0)),
        })
    return tests


def run_one(index, test, out, base_env):
    prof = os.path.join(out, "profiles", str(index))
    os.makedirs(prof, exist_ok=True)
    env = dict(base_env)
    for kv in test["env"]:
        k, _, v = kv.partition("=")
        env[k] = v
    env["LLVM_PROFILE_FILE"] = os.path.join(prof, "%p-%m.profraw")
    t0 = time.monotonic()
    try:
        with open(os.path.join(prof, "log.txt"), "wb") as log:
            rc = subprocess.run(test["command"], cwd=test["cwd"], env=env, stdout=log,
                                stderr=subprocess.STDOUT, timeout=test["timeout"]).returncode
    except subprocess.TimeoutExpired:
        rc = "timeout"
    return {"name": test["name"], "labels": test["labels"], "rc": rc,
            "seconds": round(time.monotonic() - t0, 3), "profiles": prof}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("out")
    ap.add_argument("-j", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--env", action="append", default=[])
    a = ap.parse_args()
    base_env = dict(os.environ)
    for kv in a.env:
        k, _, v = kv.partition("=")
        base_env[k] = v
    tests = test_list(a.build)
    # Longest first (COST), as ctest -j does, so no long test starts last.
    order = sorted(range(len(tests)), key=lambda i: -tests[i]["cost"])
    results = [None] * len(tests)
    done = 0
    with ThreadPoolExecutor(max_workers=a.j) as pool:
        futures = {pool.submit(run_one, i, tests[i], a.out, base_env): i for i in order}
        for f in futures:
            i = futures[f]
            results[i] = f.result()
            done += 1
            if results[i]["rc"] != 0:
                print(f"FAILED ({results[i]['rc']}): {tests[i]['name']}", flush=True)
    with open(os.path.join(a.out, "tests.json"), "w") as f:
        json.dump(results, f, indent=1)
    failed = sum(1 for r in results if r["rc"] != 0)
    print(f"{len(results) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
