#!/usr/bin/env python3
"""docs/performance.md from one hb_micro JSON run (scripts/performance.sh).

Usage: performance_page.py MICRO_JSON COMMIT > docs/performance.md

Every benchmark's median CPU and wall time, grouped by family, and the ratios the project tracks
(a contender against its baseline, each pair measured in the same run). The machine is the one
Google Benchmark describes in the JSON context, plus the CPU model from /proc/cpuinfo.
"""
import json
import platform
import subprocess
import sys

# (numerator, denominator, what the ratio says, target or '')
RATIOS = [
    ("BM_Map_ControlEvaluation/paper_hybrid", "BM_Map_ControlEvaluation/paper_single",
     "hybrid / single barrier, one control evaluation, paper_ex52", "<= 2x"),
    ("BM_Map_ControlEvaluation/forest_hybrid", "BM_Map_ControlEvaluation/forest_single",
     "hybrid / single barrier, one control evaluation, forest20", "<= 2x"),
    ("BM_Map_Trial20s/paper_hybrid", "BM_Map_Trial20s/paper_single",
     "hybrid / single barrier, a 20 s trial, paper_ex52", "<= 2x"),
    ("BM_Map_Trial20s/forest_hybrid", "BM_Map_Trial20s/forest_single",
     "hybrid / single barrier, a 20 s trial, forest20", "<= 2x"),
    ("BM_Forest3d_ControlEvaluation/hybrid", "BM_Forest3d_ControlEvaluation/single",
     "3-D hybrid / single barrier, one control evaluation, sphere_forest_3d", "<= 2x"),
    ("BM_Forest3d_Trial20s/hybrid", "BM_Forest3d_Trial20s/single",
     "3-D hybrid / single barrier, a 20 s trial, sphere_forest_3d", "<= 2x"),
    ("BM_Forest3d_DistanceQuery", "BM_ObstacleQuery_Forest20",
     "a 3-D sphere forest's d(x) / the planar forest20's", "<= 2x"),
    ("BM_Hybrid2_ControlEvaluation/paper_hybrid2", "BM_Hybrid2_ControlEvaluation/paper_single",
     "avoidance hybrid / single barrier, one control evaluation, paper_ex52", ""),
    ("BM_Hybrid2_ControlEvaluation/sphere_hybrid2", "BM_Hybrid2_ControlEvaluation/sphere_single",
     "avoidance hybrid / single barrier, one control evaluation, sphere_world", ""),
    ("BM_Cbf_ControlEvaluation/paper_cbf", "BM_Cbf_SingleBarrierEvaluation/paper_single",
     "CBF-QP / single barrier, one control evaluation, paper_ex52", "<= 3x"),
    ("BM_Cbf_ControlEvaluation/forest_cbf", "BM_Cbf_SingleBarrierEvaluation/forest_single",
     "CBF-QP / single barrier, one control evaluation, forest20", "<= 3x"),
    ("BM_Cbf_Unpruned/forest_unpruned", "BM_Cbf_ControlEvaluation/forest_cbf",
     "CBF-QP without pruning far obstacles / with", ""),
    ("BM_Cbf_Trial20s/forest_cbf", "BM_Cbf_Trial20s/forest_single",
     "CBF-QP / single barrier, a 20 s trial, forest20", ""),
    ("BM_Baseline_PotentialField/forest20", "BM_Baseline_PotentialField/paper_ex52",
     "potential field, forest20 / paper_ex52", ""),
    ("BM_ObstacleBruteForce_Forest20", "BM_ObstacleQuery_Forest20",
     "d(x) on forest20, every obstacle / the broadphase", ""),
    ("BM_Example51_Trial20s/hybrid_uniform_dopri5", "BM_Example51_Trial20s/hybrid_uniform_rk4",
     "Example 5.1 trial, Dormand-Prince / RK4", ""),
    ("BM_Plant_FlowMap/unicycle_look_ahead_single", "BM_Plant_FlowMap/single_integrator_single",
     "flow map, look-ahead unicycle / single integrator (single barrier)", ""),
    ("BM_Plant_FlowMap/unicycle_heading_single", "BM_Plant_FlowMap/single_integrator_single",
     "flow map, heading unicycle / single integrator (single barrier)", ""),
    ("BM_Plant_FlowMap/double_integrator_single", "BM_Plant_FlowMap/single_integrator_single",
     "flow map, double integrator / single integrator (single barrier)", ""),
    ("BM_Tracker_Control/10000", "BM_Tracker_Control/100",
     "path tracker, 10 000-state path / 100-state path", ""),
    ("BM_Wrapper_Plan/RRTstar_paper_ex52/1000", "BM_Wrapper_Direct/RRTstar_paper_ex52/1000",
     "the planning wrapper / OMPL called directly, RRT*, paper_ex52", ""),
    ("BM_Wrapper_Plan/RRTConnect_paper_ex52/5000", "BM_Wrapper_Direct/RRTConnect_paper_ex52/5000",
     "the planning wrapper / OMPL called directly, RRTConnect, paper_ex52", ""),
    ("BM_Suite_RunnerTrial", "BM_Suite_BareTrial",
     "a trial as the suite runner runs it / bare", ""),
]


def cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def library_version():
    try:
        return subprocess.run(["dpkg-query", "-W", "-f=${Version}", "libbenchmark-dev"],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "(version unknown)"


def human(ns):
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return f"{ns / scale:.3g} {unit}"
    return f"{ns:.3g} ns"


def to_ns(value, unit):
    return value * {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}[unit]


def main():
    data = json.load(open(sys.argv[1]))
    commit = sys.argv[2]
    ctx = data["context"]
    medians = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        medians[b["run_name"]] = (to_ns(b["cpu_time"], b["time_unit"]),
                                  to_ns(b["real_time"], b["time_unit"]))
    reps = next((b.get("repetitions") for b in data["benchmarks"]), "?")
    out = []
    w = out.append
    w("# Performance\n")
    w("Generated by `bash scripts/performance.sh` (`scripts/performance_page.py`); do not edit by")
    w("hand. Medians of %s repetitions of every `build/bench/hb_micro` benchmark in one run." % reps)
    w("Absolute times drift by tens of percent between runs on a shared machine; the ratios, whose")
    w("two sides were measured in the same run, are the figures to compare.\n")
    w(f"- commit: `{commit}`")
    w(f"- measured: {ctx.get('date', '?')}")
    w(f"- machine: {cpu_model()}, {ctx.get('num_cpus', '?')} CPUs at "
      f"{ctx.get('mhz_per_cpu', '?')} MHz, host `{ctx.get('host_name', '?')}`, load average "
      f"{', '.join('%.2f' % x for x in ctx.get('load_avg', []))} at the start")
    w(f"- Google Benchmark {library_version()} (Debian's package, which reports "
      f"itself as a {ctx.get('library_build_type', '?')} build); hb_micro itself is built Release\n")
    w("## Ratios within the run\n")
    w("| what | median CPU times | ratio | target |")
    w("| --- | --- | --- | --- |")
    for num, den, what, target in RATIOS:
        if num not in medians or den not in medians:
            w(f"| {what} | (not measured) | | {target} |")
            continue
        a, b = medians[num][0], medians[den][0]
        verdict = ""
        if target:
            bound = float(target.split()[1].rstrip("x"))
            verdict = f"{target}: {'met' if a / b <= bound else 'not met'}"
        w(f"| {what} | {human(a)} / {human(b)} | {a / b:.2f}x | {verdict} |")
    w("\n## Every benchmark\n")
    w("The raw run (Google Benchmark's JSON, every repetition's aggregates): `docs/performance.json`.")
    families = {}  # BM_<Family>_<What>/<case>, in the order of first appearance
    for name in medians:
        families.setdefault(name.split("/")[0].split("_")[1], []).append(name)
    for family, names in families.items():
        w(f"\n### {family}\n")
        w("| benchmark | median CPU time | median wall time |")
        w("| --- | --- | --- |")
        for name in names:
            cpu, real = medians[name]
            w(f"| {name} | {human(cpu)} | {human(real)} |")
    print("\n".join(out))


if __name__ == "__main__":
    main()
