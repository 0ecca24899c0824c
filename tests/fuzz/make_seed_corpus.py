#!/usr/bin/python3
"""Writes the seed corpus of the fuzz harnesses from the shipped files (see README.md here).

corpus/map:   environments/maps/*.yaml and tests/maps/*.yaml but HEAVY_MAP_SEEDS
corpus/suite: tests/suites/*.yaml, and bench/suites/*.yaml cut to fuzz size (fuzz_seed_suite):
              without their comments and without their entries on the maps in HEAVY_MAPS
corpus/cli:   the command lines of README.md and scripts/*.sh, one argument per line, with
              paths inside the harness's sandbox (maps and suites under their source paths)

Files are named by the SHA-1 of their content, as libFuzzer names the inputs it adds. Run from
anywhere: python3 tests/fuzz/make_seed_corpus.py. Existing files are kept (a corpus grown by
fuzzing stays); re-running only adds what is missing.
"""
import glob
import hashlib
import os
import re
import shlex

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# Larger files are left out (tests/maps/forest1000.yaml): libFuzzer cuts seeds to -max_len (4096
# in CI), and a 1000-obstacle map costs seconds per execution under the sanitizers.
MAX_SEED_BYTES = 16384
MAP = "environments/maps/paper_ex52.yaml"
# Maps whose planning costs seconds per execution under the sanitizers even with the coarse
# critical-point search (the hybrid construction's trap search on forest20, the 3-D hybrid's walls
# on mesh_3d: 5.5 s of the 3-D suite's 12.8 s). A shipped suite enters the corpus without its
# entries on them; the same maps stay in corpus/map, and the unit tests plan the whole suites.
HEAVY_MAPS = ("forest20.yaml", "mesh_3d.yaml")
# Map seeds left out of corpus/map for the same reason: the trap maps, whose trap search (even
# the coarse one) cost 2.9 s (the cup) and 1.5 s (the notch) per execution under the sanitizers,
# against 0.1-1 s for the others; their mutations took most of fuzz_map's 20 000 runs. The unit
# tests (test_trap_search.cpp, test_blade_hybrid.cpp) search them under the sanitizers.
HEAVY_MAP_SEEDS = ("bad_trap.yaml", "notch_trap.yaml")
CLI_LINES = [
    "--help",
    "simulate --help",
    "simulate --example 5.1 --controller hybrid --start 0.0005,1 --mode 1 --noise uniform "
    "--eps 0.05 --tau 0.01 --seed 12 --horizon 20 --goal-radius 0.1 --integrator rk4 "
    "--priority jumps --out out/run",
    "simulate --example 5.1 --controller switching --start 0.0005,1 --noise separatrix "
    "--eps 0.01 --out out/sep",
    "simulate --example 5.1 --controller hybrid --start -0.01,1 --noise gaussian --sigma 0.01 "
    "--eps 0.05 --integrator dopri5 --priority flows --jump-policy least --name g --out out",
    "simulate --example 5.1 --noise binary --direction 1,0 --eps 0.02 --tau 0.1 --step 0.001 "
    "--max-jumps 1000 --chatter-jumps 50 --chatter-window 0.001 --record-every 10 --out out",
    "margins --example 5.1 --mu 2 --lambda 0.7 --json",
    "margins --example 5.1 --mu 2 --lambda 0.7 --gamma 0.5 --json --out out/margins.json",
    "sets --example 5.1 --mu 2 --lambda 0.7 --gamma 0.5 --spacing 0.02 --out out/sets.csv",
    "tolerance --example 5.1 --controller hybrid,switching "
    "--noise mode-aware,separatrix,binary,uniform --eps-max 0.2 --eps-step 0.002 --out out",
    "tolerance --controller hybrid --noise mode-aware --refine 0.001 --seeds-per-start 2 "
    "--random-starts 4 --threads 1 --out out",
    f"check-env {MAP} --json",
    "check-env tests/maps/bad_trap.yaml",
    "check-env environments/maps/forest20.yaml",
    f"saddles --env {MAP} --modes --json",
    f"simulate --env {MAP} --controller single-barrier --start x0_0 --out out",
    f"simulate --env {MAP} --controller hybrid --start saddle0_u1 --noise separatrix "
    "--eps 0.01 --out out",
    f"sets --env {MAP} --spacing 0.02 --out out/sets.csv",
    "simulate --env environments/maps/clutter.yaml --controller ompl:RRTConnect --plan-time 1 "
    "--plan-iterations 5000 --replan-period 0.5 --lookahead 0.15 --track-speed 1 "
    "--track-gain 2 --path-spacing 0.05 --objective clearance --clearance-margin 0.01 "
    "--plan-resolution 0.01 --no-simplify --start 0,0 --out out",
    f"plan-bench --env {MAP},environments/maps/clutter.yaml --planners RRTConnect,RRTstar "
    "--runs 2 --time 0.5 --seed 3 --out out",
    "run bench/suites/smoke.yaml --out out --threads 2 --shard 0/3 --no-progress --plot",
    "run bench/suites/paper.yaml --out out",
    "merge out0 out1 --out out",
    "plot out --dpi 100",
]


def put(harness, data):
    if len(data) > MAX_SEED_BYTES:
        return
    d = os.path.join(HERE, "corpus", harness)
    os.makedirs(d, exist_ok=True)
    path = os.path.join(d, hashlib.sha1(data).hexdigest())
    if not os.path.exists(path):
        with open(path, "wb") as f:
            f.write(data)


def fuzz_seed_suite(text):
    """A shipped suite without comment lines and without its environment entries on HEAVY_MAPS
    (an entry: a "  - " line under environments: with its continuation lines), nor the names of
    those entries in the contenders' environment lists."""
    out, entry, section, dropped = [], [], None, []
    def flush():
        if entry and any(m in line for line in entry for m in HEAVY_MAPS):
            dropped.append(re.search(r"name:\s*([\w.-]+)", entry[0]).group(1))
        elif entry:
            out.extend(entry)
        entry.clear()
    for line in text.splitlines(keepends=True):
        if line.lstrip().startswith("#"):
            continue
        if not line.startswith(" "):
            flush()
            section = line.split(":", 1)[0]
            out.append(line)
        elif section == "environments" and line.startswith("  - "):
            flush()
            entry.append(line)
        elif section == "environments" and entry:
            entry.append(line)
        else:
            out.append(line)
    flush()
    result = "".join(out)
    for name in dropped:
        n = re.escape(name) + r"(?![\w-])"
        result = re.sub(r",\s*" + n, "", result)
        result = re.sub(r"(?<![\w-])" + n + r"\s*,\s*", "", result)
    return result


def main():
    for pattern in ("environments/maps/*.yaml", "tests/maps/*.yaml"):
        for p in sorted(glob.glob(os.path.join(ROOT, pattern))):
            if os.path.basename(p) not in HEAVY_MAP_SEEDS:
                put("map", open(p, "rb").read())
    for p in sorted(glob.glob(os.path.join(ROOT, "bench/suites/*.yaml"))):
        put("suite", fuzz_seed_suite(open(p).read()).encode())
    for p in sorted(glob.glob(os.path.join(ROOT, "tests/suites/*.yaml"))):
        put("suite", open(p, "rb").read())
    for line in CLI_LINES:
        put("cli", ("\n".join(shlex.split(line)) + "\n").encode())


if __name__ == "__main__":
    main()
