#!/usr/bin/python3
"""Margins beside measured tolerances: one Markdown table row per map of a suite result directory.

For each map in DIR/envs/*.json: the hybrid controller's least existence and jump margins over its
saddles (outside the apex band, analysis/map_margins.hpp; m), half the jump margin (what the
mode-aware adversary should reach), and from DIR/tolerance.csv the saddle start set's eps* of the
hybrid controller and the single barrier under each noise model. Usage:
  /usr/bin/python3 scripts/margins_table.py results/paper [start_set]
"""
import csv
import json
import pathlib
import sys


def least(sites, key):
    values = [s[key]["distance"] for s in sites if s.get(key, {}).get("distance") is not None]
    return min(values) if values else None


def fmt(x):
    if isinstance(x, str):  # a reported eps*: a number, or one after ">=" or "<"
        head = x.rstrip("0123456789.e-+")
        return head + f"{float(x[len(head):]):.4g}"
    return "-" if x is None else f"{x:.4g}"


def main():
    root = pathlib.Path(sys.argv[1])
    start_set = sys.argv[2] if len(sys.argv) > 2 else "saddle"
    eps = {}
    with open(root / "tolerance.csv") as f:
        for r in csv.DictReader(f):
            # `reported`: eps* with its bound (">=0.2" at the grid's top, "<0.001" below it).
            if r["start_set"] == start_set and r.get("reported", "") != "":
                eps[(r["env"], r["contender"], r["noise"])] = r["reported"]
    noises = ["separatrix", "mode-aware", "binary", "uniform"]
    print("| map | existence margin | jump margin | jump / 2 | hybrid eps*: " +
          " / ".join(noises) + " | single barrier eps*: " + " / ".join(noises[:1] + noises[2:]) +
          " |")
    print("|---|---|---|---|---|---|")
    for path in sorted((root / "envs").glob("*.json")):
        env = json.loads(path.read_text())
        name = path.stem
        hybrid = env.get("hybrid", {})
        sites = hybrid.get("margins", [])
        if not sites and "example" in env:
            continue  # Example 5.1: hybridbench margins gives its margins (results/README.md)
        jump = least(sites, "jump_away")
        row = [name, fmt(least(sites, "existence_away")), fmt(jump),
               fmt(jump / 2 if jump is not None else None)]
        if hybrid.get("valid") is False:
            h = "refused: " + (hybrid.get("reasons") or ["?"])[0][:60]
        else:
            h = " / ".join(fmt(eps.get((name, "hybrid", n))) for n in noises)
        s = " / ".join(fmt(eps.get((name, "single-barrier", n))) for n in noises[:1] + noises[2:])
        print("| " + " | ".join(row + [h, s]) + " |")


if __name__ == "__main__":
    main()
