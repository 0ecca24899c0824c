#!/usr/bin/python3
"""Figures and a Markdown report from a benchmark-suite result directory.

Reads the files the suite runner writes (formats: the suite result files of
the project's contract) and writes DIR/figures/*.png and DIR/report.md:

  success_<env>.png     success rate against eps, one panel per noise model,
                        one colour per contender, one line style per start
                        set, the 95 % Wilson band (summary.csv) shaded
  held_<env>.png        the failed fraction against eps over each
                        contender's nominal starts (those whose zero-noise
                        trials all reached; trials.csv), as the success
                        figure, with 95 % Wilson bands
  tolerance.png         the measured noise tolerance eps* (tolerance.csv,
                        scored over each contender's nominal starts): one
                        panel per env and start set, bars grouped by noise
                        model, one bar per contender; all_pass drawn as a
                        lower bound (arrow), none_pass as a cross below the
                        grid, no_nominal not drawn
  trajectories_<env>.png  the selected arcs (arcs/<env>/<contender>/*.csv) on
                        the map (envs/<env>.json), one panel per noise model
                        and eps, endpoints marked by the trial's outcome
  successmap_<env>.png  for the start set "grid": the fraction of trials that
                        reached the target from each start, per contender,
                        pooled over every noise model and eps

Required: trials.csv, summary.csv, tolerance.csv, envs/<env>.json for every
env of trials.csv.  Optional: manifest.json (run facts in the report), arcs/
(no trajectory figure without it).  Any missing or malformed input gives one
line "plot_suite: FILE: reason" on stderr and exit 2; the outputs depend on
the inputs alone (no clock, no matplotlib version in the PNGs), so the same
directory always gives the same bytes.
Must run on Debian's /usr/bin/python3 (matplotlib 3.6, numpy).
"""

import math
import sys
from pathlib import Path

# The shared helpers live next to this script, whatever the working directory.
sys.path.insert(0, str(Path(__file__).resolve().parent))

import plot_common  # noqa: E402  (selects the Agg backend before pyplot)
from plot_common import (  # noqa: E402
    ARC_COLUMNS, MAX_COORDINATE, InputError, cell_float, cell_int, check_result_dir,
    figures_dir, make_parser, present, read_json, read_numeric_csv, read_rows, shown,
    write_text)
import plot_3d  # noqa: E402  (3-D maps: load_env3d, 3-D views and the section)
from plot_3d import load_env3d  # noqa: E402
from plot_env import (  # noqa: E402  (check-env --json loader, map drawing)
    CP_STYLE, draw_bounds, draw_obstacles, draw_target, frame, load_env,
    obstacle_handles, saddles, target_handle)

import matplotlib  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.colors import Normalize  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch, Rectangle  # noqa: E402

PROG = "plot_suite"
# No hash salt from the clock or the process: the same inputs give the same
# bytes (PNG metadata is dropped in save()).
matplotlib.rcParams["svg.hashsalt"] = "hybridbench"
PNG_METADATA = {"Software": None}

TRIAL_COLUMNS = (
    "id", "env", "contender", "family", "start_set", "start", "noise", "eps",
    "index", "seed", "x0_1", "x0_2", "outcome", "success", "time", "jumps",
    "path_length", "min_clearance", "plan_status", "plan_length", "plan_states",
    "replans", "homotopy_switches")
OUTCOMES = ("reached", "collision", "left_workspace", "timeout", "no_solution",
            "chattering", "jump_limit", "non_finite", "no_plan")
SUMMARY_COLUMNS = (
    "env", "contender", "family", "start_set", "noise", "eps", "trials",
    "successes", "rate", "wilson_lo", "wilson_hi") + OUTCOMES + (
    "mean_time", "mean_path_length", "mean_min_clearance")
TOLERANCE_COLUMNS = (
    "env", "contender", "family", "start_set", "noise", "threshold", "eps_star",
    "status", "eps_pass", "eps_fail", "trials_per_eps")
STATUSES = ("bisected", "all_pass", "none_pass", "no_nominal")

# Preferred orders (anything else follows, alphabetically).
NOISE_ORDER = ("zero", "uniform", "gaussian", "binary", "separatrix", "mode-aware")
FAMILY_ORDER = ("hybrid", "avoidance-hybrid", "switching", "single-barrier", "cbf-qp",
                "navigation-function", "potential-field", "ompl")
START_SET_ORDER = ("saddle", "grid")
MANIFEST_ORDER = ("suite", "seed", "commit", "started", "finished", "wall_time",
                  "trials", "trials_per_second", "threads")

# Contender colours avoid the obstacle gray and the success-map colours.
CONTENDER_COLOURS = ("#1f5fa8", "#d95f02", "#7570b3", "#e7298a", "#1b9e77",
                     "#a6761d", "#666666", "#e6ab02")
START_SET_STYLES = ("-", "--", ":", "-.")


def contender_colours(names):
    """One colour per contender, never shared: the palette first, then evenly spaced hues of
    matplotlib's hsv map (skipping none: the palette's hues may repeat only approximately)."""
    import matplotlib
    extra = max(0, len(names) - len(CONTENDER_COLOURS))
    hsv = matplotlib.colormaps["hsv"]
    more = [matplotlib.colors.to_hex(hsv((k + 0.5) / extra)) for k in range(extra)]
    palette = list(CONTENDER_COLOURS) + more
    return {c: palette[i] for i, c in enumerate(names)}
OUTCOME_MARKERS = {
    "reached": dict(marker="o", ms=7), "collision": dict(marker="X", ms=9),
    "left_workspace": dict(marker=">", ms=8), "timeout": dict(marker="s", ms=7),
    "no_solution": dict(marker="D", ms=6), "chattering": dict(marker="*", ms=11),
    "jump_limit": dict(marker="P", ms=8), "non_finite": dict(marker="h", ms=8),
    "no_plan": dict(marker="v", ms=8)}
OTHER_OUTCOME = dict(marker="d", ms=7)
SUCCESS_CMAP = "RdYlGn"
MAX_TRAJECTORY_PANELS = 9


def note(msg):
    plot_common.note(PROG, msg)


def ordered(values, preferred=()):
    """Distinct values, those of `preferred` first in its order, then the
    rest sorted."""
    rank = {v: i for i, v in enumerate(preferred)}
    return sorted(set(values), key=lambda v: (rank.get(v, len(rank)), v))


def fmt(x):
    return f"{x:.4g}"


# --------------------------------------------------------------------------
# Input loading and validation (each error names file, line and column)
# --------------------------------------------------------------------------

def parse_rows(path, columns, parse, allow_empty=False):
    rows = [parse(r, path, n) for n, r in read_rows(path, columns)]
    if not rows and not allow_empty:
        raise InputError(path, "no data rows")
    return rows


def text_cells(r, path, n, columns):
    for col in columns:
        if not r[col].strip():
            raise InputError(path, f"line {n}: column '{col}' is empty")
    return {c: r[c].strip() for c in columns}


def parse_trial(r, path, n):
    t = text_cells(r, path, n, ("env", "contender", "family", "start_set",
                                "start", "noise", "outcome"))
    t["id"] = cell_int(r, "id", path, n, minimum=0)
    t["eps"] = cell_float(r, "eps", path, n, minimum=0.0)
    t["index"] = cell_int(r, "index", path, n, minimum=0)
    cell_int(r, "seed", path, n, minimum=0)
    t["x0"] = tuple(cell_float(r, c, path, n, minimum=-MAX_COORDINATE, maximum=MAX_COORDINATE)
                    for c in ("x0_1", "x0_2"))
    t["success"] = cell_int(r, "success", path, n)
    if t["success"] not in (0, 1):
        raise InputError(path, f"line {n}: column 'success' must be 0 or 1")
    for col in ("time", "path_length", "min_clearance", "plan_length"):
        t[col] = cell_float(r, col, path, n, optional=True, finite=False)
    for col in ("jumps", "plan_states", "replans", "homotopy_switches"):
        t[col] = cell_int(r, col, path, n, optional=True, minimum=0)
    t["plan_status"] = r["plan_status"].strip()
    return t


def parse_summary(r, path, n):
    s = text_cells(r, path, n, ("env", "contender", "family", "start_set", "noise"))
    s["eps"] = cell_float(r, "eps", path, n, minimum=0.0)
    s["trials"] = cell_int(r, "trials", path, n, minimum=0)
    s["successes"] = cell_int(r, "successes", path, n, minimum=0)
    if s["successes"] > s["trials"]:
        raise InputError(path, f"line {n}: successes > trials")
    for col in ("rate", "wilson_lo", "wilson_hi"):
        s[col] = cell_float(r, col, path, n, minimum=0.0)
    s["counts"] = {o: cell_int(r, o, path, n, minimum=0) for o in OUTCOMES}
    for col in ("mean_time", "mean_path_length", "mean_min_clearance"):
        s[col] = cell_float(r, col, path, n, optional=True, finite=False)
    return s


def parse_tolerance(r, path, n):
    t = text_cells(r, path, n, ("env", "contender", "family", "start_set",
                                "noise", "status"))
    if t["status"] not in STATUSES:
        raise InputError(path, f"line {n}: column 'status': unknown status "
                         f"{shown(t['status'])} (expected {', '.join(STATUSES)})")
    t["threshold"] = cell_float(r, "threshold", path, n)
    # no_nominal: no start reached without noise, so there is no tolerance to score.
    t["eps_star"] = cell_float(r, "eps_star", path, n, minimum=0.0,
                               optional=t["status"] == "no_nominal")
    for col in ("starts", "nominal_starts"):
        t[col] = cell_int(r, col, path, n, minimum=0) if r.get(col, "").strip() else None
    t["worst_case"] = (r.get("worst_case") or "").strip()
    t["worst_case_model"] = (r.get("worst_case_model") or "").strip()
    t["eps_pass"] = cell_float(r, "eps_pass", path, n, optional=True, minimum=0.0)
    t["eps_fail"] = cell_float(r, "eps_fail", path, n, optional=True, minimum=0.0)
    t["trials_per_eps"] = cell_int(r, "trials_per_eps", path, n, minimum=0)
    return t


def load_envs(result_dir, names):
    envs = {}
    for name in names:
        path = result_dir / "envs" / f"{name}.json"
        raw = read_json(path)
        envs[name] = load_env3d(path, raw) if plot_3d.is_3d(raw) else load_env(path, raw)
    return envs


def safe_name(s):
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in s)


def contender_of(dirname, contenders):
    """The contender an arcs/<env>/<dir>/ belongs to: its name verbatim, or
    with ':' and other unsafe characters replaced by '_'."""
    for c in contenders:
        if dirname == c or dirname == safe_name(c):
            return c
    return dirname


def load_arc(path, dimension):
    """One arc: x1, x2 (and x3 on a 3-D map), rows with a non-finite state
    dropped (an arc that ended non_finite is still drawn up to there); a
    unicycle's arc also has its heading theta, drawn along the path."""
    state = ("x1", "x2", "x3")[:dimension]
    arc = read_numeric_csv(path, ARC_COLUMNS + state[2:], optional=("theta",))
    ok = np.all([np.isfinite(arc[c]) for c in state], axis=0)
    if "theta" in arc:
        ok &= np.isfinite(arc["theta"])
    if not ok.any():
        raise InputError(path, f"no row with a finite state {', '.join(state)}")
    return {c: arc[c][ok] for c in state + ("theta",) if c in arc}


def arc_key(path):
    """<start>__<noise>__<eps>.csv -> (start, noise, eps)."""
    parts = path.stem.split("__")
    if len(parts) != 3 or not all(parts):
        raise InputError(path, "name is not <start>__<noise>__<eps>.csv")
    try:
        eps = float(parts[2])
    except ValueError:
        raise InputError(path, f"malformed eps {shown(parts[2])} in the name") from None
    return parts[0], parts[1], eps


def load_arcs(result_dir, envs, contenders, trials):
    """{env: [arc]} with each arc's contender, start, noise, eps and outcome
    (from the trials.csv row of that cell with the smallest index)."""
    first = {}
    for t in trials:
        key = (t["env"], t["contender"], t["start_set"], t["start"], t["noise"], t["eps"])
        if key not in first or t["index"] < first[key]["index"]:
            first[key] = t
    out = {}
    root = result_dir / "arcs"
    for env, env_data in envs.items():
        env_dir = root / env
        if not env_dir.is_dir():
            continue
        for cdir in sorted(d for d in env_dir.iterdir() if d.is_dir()):
            contender = contender_of(cdir.name, contenders)
            # arcs/<env>/<contender>/<start set>/<start>__<noise>__<eps>.csv
            for path in sorted(cdir.glob("*/*.csv")):
                start_set = path.parent.name
                start, noise, eps = arc_key(path)
                row = match_trial(first, env, contender, start_set, start, noise, eps)
                arc = load_arc(path, 3 if env_data.get("dimension") == 3 else 2)
                arc.update(contender=contender, start=start, noise=noise, eps=eps,
                           outcome=row["outcome"] if row else "unknown")
                out.setdefault(env, []).append(arc)
    return out


def match_trial(first, env, contender, start_set, start, noise, eps):
    row = first.get((env, contender, start_set, start, noise, eps))
    if row is not None:
        return row
    for (e, c, ss, s, n, x), t in first.items():  # eps printed with fewer digits
        if (e, c, ss, s, n) == (env, contender, start_set, start, noise) and \
                math.isclose(x, eps, rel_tol=1e-9, abs_tol=1e-15):
            return t
    return None


def load_manifest(path):
    if not present(path):
        note(f"{path} absent: no run facts in the report")
        return None
    m = read_json(path)
    if not isinstance(m, dict):
        raise InputError(path, "expected a JSON object")
    return m


def load(result_dir):
    check_result_dir(result_dir)
    d = {"trials": parse_rows(result_dir / "trials.csv", TRIAL_COLUMNS, parse_trial),
         "summary": parse_rows(result_dir / "summary.csv", SUMMARY_COLUMNS, parse_summary),
         # A suite without a tolerance sweep (e.g. zero noise only) writes
         # just the header.
         "tolerance": parse_rows(result_dir / "tolerance.csv", TOLERANCE_COLUMNS,
                                 parse_tolerance, allow_empty=True)}
    everything = d["trials"] + d["summary"] + d["tolerance"]
    d["env_names"] = ordered(r["env"] for r in everything)
    family = {r["contender"]: r["family"] for r in everything}
    rank = {f: i for i, f in enumerate(FAMILY_ORDER)}
    d["contenders"] = sorted(family, key=lambda c: (rank.get(family[c], len(rank)), c))
    d["colours"] = contender_colours(d["contenders"])
    d["noises"] = ordered((r["noise"] for r in everything), NOISE_ORDER)
    d["start_sets"] = ordered((r["start_set"] for r in everything), START_SET_ORDER)
    d["envs"] = load_envs(result_dir, d["env_names"])
    d["arcs"] = load_arcs(result_dir, d["envs"], d["contenders"], d["trials"])
    d["manifest"] = load_manifest(result_dir / "manifest.json")
    return d


# --------------------------------------------------------------------------
# Figure 1: success rate against eps
# --------------------------------------------------------------------------

def start_set_styles(start_sets):
    return {s: START_SET_STYLES[i % len(START_SET_STYLES)] for i, s in enumerate(start_sets)}


def series(rows):
    """(contender, start_set) -> rows sorted by eps."""
    out = {}
    for r in rows:
        out.setdefault((r["contender"], r["start_set"]), []).append(r)
    return {k: sorted(v, key=lambda r: r["eps"]) for k, v in out.items()}


def use_log_eps(eps):
    eps = np.asarray(eps)
    return bool(eps.size) and eps.min() > 0 and eps.max() / eps.min() >= 10


def draw_success_lines(ax, groups, d, styles):
    order = [(c, s) for c in d["contenders"] for s in d["start_sets"] if (c, s) in groups]
    for i, key in enumerate(order):
        rs = groups[key]
        eps = np.array([r["eps"] for r in rs])
        colour = d["colours"][key[0]]
        ax.fill_between(eps, [r["wilson_lo"] for r in rs], [r["wilson_hi"] for r in rs],
                        color=colour, alpha=0.12, lw=0)
        # Curves often coincide at rate 1: later ones thinner, so the
        # earlier ones stay visible underneath.
        ax.plot(eps, [r["rate"] for r in rs], styles[key[1]], color=colour,
                lw=max(2.6 - 0.35 * i, 1.0), marker="o", ms=3)
    if use_log_eps([r["eps"] for rs in groups.values() for r in rs]):
        ax.set_xscale("log")
    ax.set_xlabel("noise bound $\\varepsilon$")


def draw_success_points(ax, groups, d, styles):
    """A panel with a single eps (the zero noise): one point with its Wilson
    interval per contender and start set, side by side."""
    order = [(c, s) for c in d["contenders"] for s in d["start_sets"] if (c, s) in groups]
    for i, key in enumerate(order):
        r = groups[key][0]
        ax.errorbar([i], [r["rate"]], yerr=[[r["rate"] - r["wilson_lo"]],
                                            [r["wilson_hi"] - r["rate"]]],
                    fmt="o", color=d["colours"][key[0]], ms=6, capsize=3,
                    mfc=d["colours"][key[0]] if styles[key[1]] == "-" else "white")
    ax.set_xticks(range(len(order)))
    ax.set_xticklabels([f"{c}\n{s}" for c, s in order], fontsize=6, rotation=60,
                       ha="right")
    ax.set_xlim(-0.7, len(order) - 0.3)
    eps = groups[order[0]][0]["eps"] if order else 0.0
    ax.set_xlabel(f"$\\varepsilon$ = {eps:g}; filled: start set {d['start_sets'][0]}, "
                  "open: the others" if len(d["start_sets"]) > 1 else f"$\\varepsilon$ = {eps:g}")


def thresholds(tolerance, env, noise):
    return sorted({t["threshold"] for t in tolerance
                   if t["env"] == env and t["noise"] == noise})


def noise_panels(noises):
    """One panel per noise model, at most three a row; the unused ones hidden."""
    ncols = min(len(noises), 3)
    nrows = math.ceil(len(noises) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(4.6 * ncols, 3.5 * nrows + 0.5),
                             squeeze=False)
    for ax in axes.flat[len(noises):]:
        ax.set_visible(False)
    return fig, axes, ncols


def finish_noise_panels(fig, axes, ncols, count, ylabel, title, handles, name, out_dir, dpi):
    """Labels the first column, titles the figure, puts the legend below it, saves it."""
    for k, ax in enumerate(axes.flat[:count]):
        if k % ncols == 0:
            ax.set_ylabel(ylabel)
    fig.suptitle(title, fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0),
               ncol=min(len(handles), 4), fontsize=8, frameon=False)
    plot_common.save(fig, out_dir, name, dpi, PNG_METADATA)
    return name


def plot_success(env, d, out_dir, dpi):
    rows = [r for r in d["summary"] if r["env"] == env]
    noises = [n for n in d["noises"] if any(r["noise"] == n for r in rows)]
    if not noises:
        note(f"success_{env}.png skipped: no summary.csv rows for env {env}")
        return None
    styles = start_set_styles(d["start_sets"])
    fig, axes, ncols = noise_panels(noises)
    for ax, noise in zip(axes.flat, noises):
        groups = series(r for r in rows if r["noise"] == noise)
        if len({r["eps"] for rs in groups.values() for r in rs}) == 1:
            draw_success_points(ax, groups, d, styles)
        else:
            draw_success_lines(ax, groups, d, styles)
        for th in thresholds(d["tolerance"], env, noise):
            ax.axhline(th, color="0.35", lw=0.8, ls=":", zorder=0)
        ax.set_ylim(-0.04, 1.06)
        ax.set_title(f"noise: {noise}", fontsize=10)
        ax.grid(True, alpha=0.3)
    handles = [Line2D([], [], color=d["colours"][c], lw=2.4, label=c)
               for c in d["contenders"] if any(r["contender"] == c for r in rows)]
    handles += [Line2D([], [], color="k", ls=styles[s], lw=1.5, label=f"start set {s}")
                for s in d["start_sets"] if any(r["start_set"] == s for r in rows)]
    handles += [Patch(fc="0.5", alpha=0.25, label="95 % Wilson interval"),
                Line2D([], [], color="0.35", ls=":", lw=0.8,
                       label="tolerance threshold")]
    return finish_noise_panels(fig, axes, ncols, len(noises), "success rate",
                               f"{env}: success rate against the noise bound", handles,
                               f"success_{safe_name(env)}.png", out_dir, dpi)


# --------------------------------------------------------------------------
# Figure 1b: held fraction over the nominal starts
# --------------------------------------------------------------------------

def wilson(failures, n, z=1.959963984540054):
    """The 95 % Wilson score interval of a binomial fraction (0, 1 for n = 0)."""
    if n == 0:
        return 0.0, 1.0
    p = failures / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def nominal_starts(trials):
    """(env, contender, start_set) -> the starts whose every zero-noise trial
    reached the target: what eps* is scored over."""
    reached = {}
    for t in trials:
        if t["noise"] != "zero":
            continue
        cell = reached.setdefault((t["env"], t["contender"], t["start_set"]), {})
        cell[t["start"]] = cell.get(t["start"], True) and t["success"] == 1
    return {k: {s for s, ok in v.items() if ok} for k, v in reached.items()}


def held_series(trials, nominal):
    """(contender, start_set, noise) -> [(eps, failures, trials)] over the
    nominal starts, eps > 0, sorted by eps."""
    counts = {}
    for t in trials:
        starts = nominal.get((t["env"], t["contender"], t["start_set"]), set())
        if t["noise"] == "zero" or t["eps"] <= 0 or t["start"] not in starts:
            continue
        c = counts.setdefault((t["contender"], t["start_set"], t["noise"]), {})
        f, n = c.get(t["eps"], (0, 0))
        c[t["eps"]] = (f + (t["success"] == 0), n + 1)
    return {k: sorted((e, f, n) for e, (f, n) in v.items()) for k, v in counts.items()}


def plot_held(env, d, out_dir, dpi):
    trials = [t for t in d["trials"] if t["env"] == env]
    series_by = held_series(trials, nominal_starts(trials))
    noises = [n for n in d["noises"] if any(k[2] == n for k in series_by)]
    if not noises:
        note(f"held_{env}.png skipped: no noisy trials from nominal starts on {env}")
        return None
    styles = start_set_styles(d["start_sets"])
    fig, axes, ncols = noise_panels(noises)
    for ax, noise in zip(axes.flat, noises):
        keys = [(c, s) for c in d["contenders"] for s in d["start_sets"]
                if (c, s, noise) in series_by]
        for i, (c, s) in enumerate(keys):
            pts = series_by[(c, s, noise)]
            eps = [e for e, _, _ in pts]
            band = [wilson(f, n) for _, f, n in pts]
            colour = d["colours"][c]
            ax.fill_between(eps, [b[0] for b in band], [b[1] for b in band], color=colour,
                            alpha=0.12, lw=0)
            ax.plot(eps, [f / n for _, f, n in pts], styles[s], color=colour,
                    lw=max(2.6 - 0.35 * i, 1.0), marker="o", ms=3)
        if use_log_eps([e for k in keys for e, _, _ in series_by[(k[0], k[1], noise)]]):
            ax.set_xscale("log")
        ax.set_xlabel("noise bound $\\varepsilon$")
        ax.set_ylim(-0.04, 1.06)
        ax.set_title(f"noise: {noise}", fontsize=10)
        ax.grid(True, alpha=0.3)
    shown_c = {k[0] for k in series_by}
    shown_s = {k[1] for k in series_by}
    handles = [Line2D([], [], color=d["colours"][c], lw=2.4, label=c)
               for c in d["contenders"] if c in shown_c]
    handles += [Line2D([], [], color="k", ls=styles[s], lw=1.5, label=f"start set {s}")
                for s in d["start_sets"] if s in shown_s]
    handles += [Patch(fc="0.5", alpha=0.25, label="95 % Wilson interval")]
    return finish_noise_panels(
        fig, axes, ncols, len(noises), "failed fraction (nominal starts)",
        f"{env}: failed fraction over the starts each contender reaches without noise", handles,
        f"held_{safe_name(env)}.png", out_dir, dpi)


# --------------------------------------------------------------------------
# Figure 2: noise tolerance eps*
# --------------------------------------------------------------------------

def draw_tolerance_bar(ax, x, width, t, colour, scale):
    """scale = (floor, top, log): bars start at floor (0, or below the
    smallest eps* on a log axis, where none_pass crosses sit)."""
    floor, top, log = scale
    status = t["status"]
    if status == "no_nominal":
        return  # nothing reached without noise: no bar, the report says so
    if status == "none_pass" or t["eps_star"] <= 0:
        ax.plot(x, floor, "X", color=colour, mec="k", mew=0.6, ms=8, zorder=4,
                clip_on=False)
        return
    ax.bar(x, t["eps_star"] - floor, width, bottom=floor, color=colour, ec="k", lw=0.5,
           hatch="//" if status == "all_pass" else None, zorder=3)
    if status == "all_pass":
        head = t["eps_star"] * 1.6 if log else t["eps_star"] + 0.09 * top
        ax.annotate("", xy=(x, head), xytext=(x, t["eps_star"]),
                    arrowprops=dict(arrowstyle="-|>", color=colour, lw=1.4,
                                    mutation_scale=9), zorder=4)
    elif t["eps_pass"] is not None and t["eps_fail"] is not None:
        ax.plot([x, x], [t["eps_pass"], t["eps_fail"]], color="k", lw=1.0, zorder=4)


def tolerance_scale(rows):
    """(floor, top, log): a log axis when the positive eps* values span more
    than a factor 20 (small tolerances would vanish as linear bars)."""
    vals = [v for t in rows for v in (t["eps_star"] or 0.0, t["eps_fail"] or 0.0) if v > 0]
    if not vals:
        return 0.0, 1.0, False
    lo, top = min(vals), max(vals)
    if top / lo > 20:
        return lo / 4, top, True
    return 0.0, top, False


def draw_tolerance_panel(ax, rows, d):
    noises = [n for n in d["noises"] if any(t["noise"] == n for t in rows)]
    contenders = [c for c in d["contenders"] if any(t["contender"] == c for t in rows)]
    width = 0.8 / max(len(contenders), 1)
    scale = tolerance_scale(rows)
    cell = {(t["noise"], t["contender"]): t for t in rows}
    for i, noise in enumerate(noises):
        for k, c in enumerate(contenders):
            t = cell.get((noise, c))
            if t is not None:
                x = i - 0.4 + width * (k + 0.5)
                draw_tolerance_bar(ax, x, width, t, d["colours"][c], scale)
    ax.set_xticks(range(len(noises)))
    ax.set_xticklabels(noises, fontsize=8)
    floor, top, log = scale
    if log:
        ax.set_yscale("log")
        ax.set_ylim(floor, top * 2.5)
        ax.set_ylabel("tolerance $\\varepsilon^*$ (log; crosses: below the grid)")
    else:
        ax.set_ylim(0, top * 1.18)
        ax.set_ylabel("tolerance $\\varepsilon^*$")
    ax.grid(True, axis="y", alpha=0.3)


def plot_tolerance(d, out_dir, dpi):
    tol = d["tolerance"]
    panels = [(s, e) for s in d["start_sets"] for e in d["env_names"]
              if any(t["start_set"] == s and t["env"] == e for t in tol)]
    if not panels:
        note("tolerance.png skipped: tolerance.csv has no rows")
        return None
    ncols = min(len(panels), 2)
    nrows = math.ceil(len(panels) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(7.0 * ncols, 3.4 * nrows + 0.6),
                             squeeze=False)
    for ax, (s, e) in zip(axes.flat, panels):
        draw_tolerance_panel(ax, [t for t in tol if t["start_set"] == s and t["env"] == e], d)
        ax.set_title(f"{e}, start set {s}", fontsize=10)
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    handles = [Patch(fc=d["colours"][c], ec="k", lw=0.5, label=c)
               for c in d["contenders"] if any(t["contender"] == c for t in tol)]
    handles += [Patch(fc="white", ec="k", hatch="//",
                      label="all pass: $\\varepsilon^* \\geq$ largest swept (arrow)"),
                Line2D([], [], color="k", lw=1.0, label="bisection bracket"),
                Line2D([], [], marker="X", ls="", color="0.5", mec="k", ms=8,
                       label="fails at the smallest $\\varepsilon$ swept ($\\varepsilon^*$ below it)")]
    fig.suptitle("Measured noise tolerance $\\varepsilon^*$ (tolerance.csv)", fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0),
               ncol=min(len(handles), 4), fontsize=8, frameon=False)
    plot_common.save(fig, out_dir, "tolerance.png", dpi, PNG_METADATA)
    return "tolerance.png"


# --------------------------------------------------------------------------
# Figure 3: trajectories on the map
# --------------------------------------------------------------------------

def draw_map(ax, env, saddle_ms=None):
    draw_bounds(ax, env)
    rings = draw_obstacles(ax, env, ring=True, zorder=2)
    style = dict(CP_STYLE["saddle"])
    if saddle_ms:
        style.update(ms=saddle_ms, mew=1.0)
    for s in saddles(env):
        ax.plot(*s["position"], ls="", zorder=7, **style)
    draw_target(ax, env)
    frame(ax, env, pad=0.02)
    return rings


def outcome_style(outcome):
    return OUTCOME_MARKERS.get(outcome, OTHER_OUTCOME)


def draw_headings(ax, arc, colour, count=12):
    """The unicycle's heading at `count` points spread along its path, as arrows."""
    n = len(arc["x1"])
    idx = np.unique(np.linspace(0, n - 1, min(count, n)).astype(int))
    ax.quiver(arc["x1"][idx], arc["x2"][idx], np.cos(arc["theta"][idx]),
              np.sin(arc["theta"][idx]), color=colour, angles="xy", scale_units="width",
              scale=25, width=0.004, zorder=5)


def draw_trajectory_panel(ax, env, arcs, d):
    rings = draw_map(ax, env)
    rank = {c: i for i, c in enumerate(d["contenders"])}
    for arc in sorted(arcs, key=lambda a: (rank.get(a["contender"], len(rank)),
                                           a["contender"], a["start"])):
        colour = d["colours"].get(arc["contender"], "0.3")
        # Arcs of different contenders often coincide: the first ones
        # thicker, so that they show around the later ones.
        lw = max(3.0 - 0.6 * rank.get(arc["contender"], len(rank)), 1.0)
        ax.plot(arc["x1"], arc["x2"], "-", color=colour, lw=lw, alpha=0.9, zorder=4)
        if "theta" in arc:
            draw_headings(ax, arc, colour)
        ax.plot(arc["x1"][0], arc["x2"][0], "o", color="k", ms=3, zorder=6)
        ax.plot(arc["x1"][-1], arc["x2"][-1], ls="", color=colour, mec="k", mew=0.7,
                zorder=8, **outcome_style(arc["outcome"]))
    return rings


def trajectory_panels(arcs):
    keys = ordered(((a["noise"], a["eps"]) for a in arcs),
                   [(n, e) for n in NOISE_ORDER for e in sorted({a["eps"] for a in arcs})])
    return keys


def plot_trajectories(env_name, d, out_dir, dpi):
    arcs = d["arcs"].get(env_name, [])
    if not arcs:
        note(f"trajectories_{env_name}.png skipped: no arcs/{env_name}/*/*.csv")
        return None
    env = d["envs"][env_name]
    keys = trajectory_panels(arcs)
    if len(keys) > MAX_TRAJECTORY_PANELS:
        note(f"trajectories_{env_name}.png: drawing the first {MAX_TRAJECTORY_PANELS} "
             f"of {len(keys)} (noise, eps) pairs")
        keys = keys[:MAX_TRAJECTORY_PANELS]
    if env.get("dimension") == 3:
        return plot_3d.plot_trajectories3d(env_name, env, arcs, keys, d["colours"],
                                           d["contenders"], outcome_style, out_dir, dpi,
                                           PNG_METADATA, safe_name)
    ncols = min(len(keys), 2 if len(keys) <= 4 else 3)
    nrows = math.ceil(len(keys) / ncols)
    lx, ly = env["hi"][0] - env["lo"][0], env["hi"][1] - env["lo"][1]
    w = 6.5
    fig, axes = plt.subplots(nrows, ncols, figsize=(w * ncols, nrows * w * ly / lx + 0.9),
                             squeeze=False)
    rings = False
    for ax, (noise, eps) in zip(axes.flat, keys):
        sel = [a for a in arcs if a["noise"] == noise and a["eps"] == eps]
        rings |= draw_trajectory_panel(ax, env, sel, d)
        ax.set_title(f"noise {noise}, $\\varepsilon$ = {eps:g} "
                     f"({len({a['start'] for a in sel})} start(s))", fontsize=10)
    for ax in axes.flat[len(keys):]:
        ax.set_visible(False)
    drawn = {a["contender"] for a in arcs}
    handles = [Line2D([], [], color=d["colours"].get(c, "0.3"), lw=2, label=c)
               for c in d["contenders"] if c in drawn]
    handles += [Line2D([], [], ls="", color="0.75", mec="k", label=f"end: {o}",
                       **outcome_style(o))
                for o in ordered((a["outcome"] for a in arcs), OUTCOMES)]
    handles += [Line2D([], [], marker="o", color="k", ls="", ms=3, label="start"),
                Line2D([], [], ls="", label="saddle of V", **CP_STYLE["saddle"]),
                target_handle()] + obstacle_handles(rings, env)
    fig.suptitle(f"{env_name}: trajectories of every contender from the same starts",
                 fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 0.0),
               ncol=min(len(handles), 5), fontsize=8, frameon=False)
    name = f"trajectories_{safe_name(env_name)}.png"
    plot_common.save(fig, out_dir, name, dpi, PNG_METADATA)
    return name


# --------------------------------------------------------------------------
# Figure 4: success map over the grid of starts
# --------------------------------------------------------------------------

def grid_cells(trials):
    """(x0_1, x0_2) -> [successes, trials]."""
    cells = {}
    for t in trials:
        c = cells.setdefault(t["x0"], [0, 0])
        c[0] += t["success"]
        c[1] += 1
    return cells


def cell_size(points):
    """Smallest positive spacing of the start coordinates (the grid step)."""
    steps = []
    for axis in (0, 1):
        u = np.unique([p[axis] for p in points])
        if u.size > 1:
            steps.append(float(np.diff(u).min()))
    return min(steps) if steps else 0.1


def draw_success_cells(ax, cells, size, norm):
    pts = sorted(cells)
    squares = [Rectangle((x - 0.42 * size, y - 0.42 * size), 0.84 * size, 0.84 * size)
               for x, y in pts]
    # Translucent and with gaps, so the obstacles underneath show through.
    pc = PatchCollection(squares, cmap=SUCCESS_CMAP, norm=norm, lw=0, zorder=3,
                         alpha=0.75)
    pc.set_array(np.array([cells[p][0] / cells[p][1] for p in pts]))
    ax.add_collection(pc)
    return pc


def plot_section(env_name, d, out_dir, dpi):
    """3-D maps: the section through target and saddle (plot_3d.py)."""
    env = d["envs"][env_name]
    if env.get("dimension") != 3:
        return None
    return plot_3d.plot_section3d(env_name, env, d["arcs"].get(env_name, []), d["colours"],
                                  d["contenders"], out_dir, dpi, PNG_METADATA, safe_name)


def plot_success_map(env_name, d, out_dir, dpi):
    if d["envs"][env_name].get("dimension") == 3:
        note(f"successmap_{env_name}.png skipped: a 3-D grid (see the success table)")
        return None
    grid = [t for t in d["trials"] if t["env"] == env_name and t["start_set"] == "grid"]
    if not grid:
        note(f"successmap_{env_name}.png skipped: no trials with start_set grid")
        return None
    env = d["envs"][env_name]
    contenders = [c for c in d["contenders"] if any(t["contender"] == c for t in grid)]
    points = {t["x0"] for t in grid}
    size = cell_size(points)
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    xlim = (min(xs) - size, max(xs) + size)
    ylim = (min(ys) - size, max(ys) + size)
    ncols = min(len(contenders), 2)
    nrows = math.ceil(len(contenders) / ncols)
    w = 6.0
    h = min(w * (ylim[1] - ylim[0]) / (xlim[1] - xlim[0]), 7.0)
    fig, axes = plt.subplots(nrows, ncols, figsize=(w * ncols + 1.0, h * nrows + 0.8),
                             squeeze=False)
    norm = Normalize(0.0, 1.0)
    pc = None
    for ax, c in zip(axes.flat, contenders):
        mine = [t for t in grid if t["contender"] == c]
        cells = grid_cells(mine)
        draw_map(ax, env, saddle_ms=5)
        pc = draw_success_cells(ax, cells, size, norm)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        k = sum(t["success"] for t in mine)
        ax.set_title(f"{c}: {k}/{len(mine)} reached ({100 * k / len(mine):.1f} %)",
                     fontsize=10)
    for ax in axes.flat[len(contenders):]:
        ax.set_visible(False)
    fig.suptitle(f"{env_name}: fraction of trials reaching the target from each grid "
                 "start\n(pooled over all noise models and $\\varepsilon$)", fontsize=11)
    fig.tight_layout(rect=(0, 0, 0.92, 0.95))
    cax = fig.add_axes((0.93, 0.15, 0.015, 0.7))
    fig.colorbar(pc, cax=cax, label="success fraction")
    name = f"successmap_{safe_name(env_name)}.png"
    plot_common.save(fig, out_dir, name, dpi, PNG_METADATA)
    return name


# --------------------------------------------------------------------------
# report.md
# --------------------------------------------------------------------------

def md_table(header, rows):
    lines = ["| " + " | ".join(header) + " |",
             "| " + " | ".join("---" for _ in header) + " |"]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return lines


def manifest_value(v):
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, list):
        return ", ".join(manifest_value(x) for x in v)
    return str(v).replace("|", "\\|").replace("\n", " ")


def manifest_facts(m):
    """Scalar (and list-of-scalar) entries, one level of nesting flattened
    as 'a.b'; the usual facts first."""
    flat = {}
    for k, v in m.items():
        if isinstance(v, dict):
            for k2, v2 in v.items():
                if not isinstance(v2, (dict, list)) or \
                        all(not isinstance(x, (dict, list)) for x in v2):
                    flat[f"{k}.{k2}"] = v2
        elif not isinstance(v, list) or all(not isinstance(x, (dict, list)) for x in v):
            flat[k] = v
    return [(k, manifest_value(flat[k])) for k in ordered(flat, MANIFEST_ORDER)
            if flat[k] is not None]


def report_intro(d):
    tr = d["trials"]
    lines = ["# hybridbench suite report" + (
        f": {d['manifest']['suite']}" if d["manifest"] and
        isinstance(d["manifest"].get("suite"), str) else ""), ""]
    lines.append(
        f"{len(tr)} trials on {len(d['env_names'])} map(s) ({', '.join(d['env_names'])}), "
        f"contenders {', '.join(d['contenders'])}; start sets "
        f"{', '.join(d['start_sets'])}; noise models {', '.join(d['noises'])}. "
        "A trial succeeds when it reaches the target; ε bounds the measurement "
        "noise, |e| ≤ ε in y = x + e.")
    lines.append("")
    if d["manifest"]:
        lines += ["## Run", ""]
        lines += md_table(["fact", "value"], manifest_facts(d["manifest"]))
        lines.append("")
    return lines


def tolerance_cell(t):
    if t["status"] == "no_nominal":
        return "no nominal start"
    if t["status"] == "all_pass":
        text = f"≥ {fmt(t['eps_star'])}"
    elif t["status"] == "none_pass":
        text = f"< {fmt(t['eps_fail'])}"
    else:
        text = fmt(t["eps_star"])
    if t["starts"] is not None and t["nominal_starts"] is not None \
            and t["nominal_starts"] < t["starts"]:
        text += f" ({t['nominal_starts']}/{t['starts']} nominal)"
    return text


def report_tolerance(d):
    tol = d["tolerance"]
    if not tol:
        return ["## Noise tolerance (tolerance.csv)", "", "No tolerance rows.", ""]
    th = sorted({t["threshold"] for t in tol})
    lines = ["## Noise tolerance (tolerance.csv)", "",
             "ε\\* is the largest noise bound at which the success rate over the starts the "
             "contender reaches without noise (its nominal starts) is at least the "
             f"threshold ({', '.join(fmt(x) for x in th)}): a plain number was bisected, "
             "`≥ x` means every ε swept passed (x is the largest, a lower bound), "
             "`< x` that the smallest ε tried, x, already failed; `(n/N nominal)` that the "
             "contender failed N − n starts without noise, which are not scored. ε\\* is an "
             "upper bound found by the suite's adversaries, not a proof of robustness.", ""]
    for s in d["start_sets"]:
        rows_s = [t for t in tol if t["start_set"] == s]
        if not rows_s:
            continue
        noises = [n for n in d["noises"] if any(t["noise"] == n for t in rows_s)]
        cell = {(t["env"], t["contender"], t["noise"]): t for t in rows_s}
        body = []
        for e in d["env_names"]:
            for c in d["contenders"]:
                if any((e, c, n) in cell for n in noises):
                    first = next(cell[(e, c, n)] for n in noises if (e, c, n) in cell)
                    worst = (f"{first['worst_case']} ({first['worst_case_model']})"
                             if first["worst_case_model"] else "–")
                    body.append([e, c] + [tolerance_cell(cell[(e, c, n)])
                                          if (e, c, n) in cell else "–" for n in noises]
                                + [worst])
        lines += [f"Start set **{s}** (trials per eps: "
                  f"{', '.join(str(x) for x in sorted({t['trials_per_eps'] for t in rows_s}))}):",
                  ""]
        lines += md_table(["env", "contender"] + noises + ["worst case"], body) + [""]
    return lines


def selected_eps(rows, noise):
    """The largest eps and the middle one of the eps values present in every
    (env, contender, start set) series of this noise (bisection points are
    series-specific; the sweep grid is shared)."""
    sets = {}
    for r in rows:
        if r["noise"] == noise:
            sets.setdefault((r["env"], r["contender"], r["start_set"]), set()).add(r["eps"])
    common = sorted(set.intersection(*sets.values())) if sets else []
    if not common:
        return []
    return sorted({common[(len(common) - 1) // 2], common[-1]})


def report_success(d):
    summ = d["summary"]
    cols = [(n, e) for n in d["noises"] for e in selected_eps(summ, n)]
    lines = ["## Success at selected ε (summary.csv)", "",
             "Successes / trials per cell, at the largest and the middle ε of the grid "
             "every contender was swept over (bisection points left out).", ""]
    cell = {(r["env"], r["contender"], r["start_set"], r["noise"], r["eps"]): r for r in summ}
    for env in d["env_names"]:
        body = []
        for c in d["contenders"]:
            for s in d["start_sets"]:
                vals = [cell.get((env, c, s, n, e)) for n, e in cols]
                if any(v is not None for v in vals):
                    body.append([c, s] + [f"{v['successes']}/{v['trials']}" if v else "–"
                                          for v in vals])
        if body:
            lines += [f"**{env}**", ""]
            lines += md_table(["contender", "start set"] +
                              [f"{n} ε={e:g}" for n, e in cols], body) + [""]
    return lines


def report_outcomes(d):
    tr = d["trials"]
    outcomes = ordered((t["outcome"] for t in tr), OUTCOMES)
    counts = {}
    for t in tr:
        key = (t["env"], t["contender"])
        counts.setdefault(key, {}).setdefault(t["outcome"], 0)
        counts[key][t["outcome"]] += 1
    body = []
    for e in d["env_names"]:
        for c in d["contenders"]:
            if (e, c) in counts:
                n = counts[(e, c)]
                body.append([e, c, sum(n.values())] + [n.get(o, 0) for o in outcomes])
    lines = ["## Outcomes (trials.csv)", "",
             "Trials per outcome, over every start set, noise model and ε.", ""]
    return lines + md_table(["env", "contender", "trials"] + outcomes, body) + [""]


def report_figures(figures):
    """figures: [(heading, file name, alt text, caption)], grouped under
    one heading each."""
    lines = ["## Figures", ""]
    last = None
    for heading, name, alt, caption in figures:
        if heading != last:
            lines += [f"### {heading}", ""]
            last = heading
        lines += [f"![{alt}](figures/{name})", "", f"*{caption}*", ""]
    return lines


def write_report(d, figures, result_dir):
    lines = report_intro(d) + report_tolerance(d) + report_success(d) + \
        report_outcomes(d) + report_figures(figures)
    write_text(result_dir / "report.md", "\n".join(lines).rstrip("\n") + "\n")


# --------------------------------------------------------------------------

# kind -> (alt text, caption); captions are one sentence each.
CAPTIONS = {
    "success": ("{env}: success rate against eps",
                "Success rate on {env} against the noise bound ε, one panel per noise "
                "model, one colour per contender and one line style per start set, with "
                "the 95 % Wilson interval shaded."),
    "held": ("{env}: failed fraction over the nominal starts against eps",
             "The fraction of trials on {env} that fail from the starts each contender reaches "
             "without noise (the starts its ε\\* is scored over), against the noise bound ε, "
             "one panel per noise model, one colour per contender and one line style per start "
             "set, with the 95 % Wilson interval shaded."),
    "trajectories": ("{env}: trajectories",
                     "The selected arcs on {env} of every contender from the same starts, "
                     "one panel per noise model and ε, endpoints marked by the trial's "
                     "outcome and the saddle points of the single-barrier V drawn as white "
                     "circles."),
    "successmap": ("{env}: success map over the grid of starts",
                   "Fraction of trials on {env} reaching the target from each start of the "
                   "grid start set, per contender, pooled over all noise models and ε "
                   "(red 0, green 1), obstacles underneath."),
    "section": ("{env}: the section through the target and the saddle",
                "The plane of {env} through the target and the first saddle of the "
                "single-barrier V (spanned by target → saddle and the saddle's first unstable "
                "direction): V's level sets with the single barrier's arcs, and per mode q the "
                "hybrid controller's C_c^q (blue) and D_c^q (orange) from V_1, V_2 and "
                "(μ, λ), the wall W_q (violet) and the hybrid's arcs projected onto the plane."),
    "tolerance": ("noise tolerance",
                  "Measured noise tolerance ε\\* per map and start set, bars grouped by noise "
                  "model with one per contender: hatched bars with an arrow are lower bounds "
                  "(every ε passed) and crosses at the bottom mean that the smallest ε swept "
                  "already failed (ε\\* lies below it). Each is scored over the starts the "
                  "contender reaches without noise."),
}


def run(args):
    # Load and check everything before drawing (and plot_common.main renames
    # the outputs into place only when all are written).
    d = load(args.result_dir)
    out_dir = figures_dir(args.result_dir)
    figures = []
    for env in d["env_names"]:
        for kind, plot in (("success", plot_success), ("held", plot_held),
                           ("trajectories", plot_trajectories),
                           ("successmap", plot_success_map), ("section", plot_section)):
            name = plot(env, d, out_dir, args.dpi)
            if name:
                alt, caption = CAPTIONS[kind]
                figures.append((env, name, alt.format(env=env), caption.format(env=env)))
    name = plot_tolerance(d, out_dir, args.dpi)
    if name:
        alt, caption = CAPTIONS["tolerance"]
        figures.append(("all maps", name, alt, caption))
    write_report(d, figures, args.result_dir)


def parse_args(argv):
    return make_parser(
        PROG,
        description="Plot the benchmark-suite figures into RESULT_DIR/figures/ and "
                    "write RESULT_DIR/report.md.",
        epilog="Required: trials.csv, summary.csv, tolerance.csv, envs/<env>.json. "
               "Optional: manifest.json, arcs/<env>/<contender>/*.csv.",
        dir_help="directory written by the suite runner").parse_args(argv)


def main(argv=None):
    return plot_common.main(PROG, parse_args, run, argv)


if __name__ == "__main__":
    sys.exit(main())
