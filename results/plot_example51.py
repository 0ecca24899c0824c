#!/usr/bin/python3
"""Figures for Example 5.1 of Sanfelice et al. (robust hybrid controllers).

Reads a result directory written by the C++ main job and writes PNGs into
RESULT_DIR/figures/:

  figure3.png    the paper's Figure 3: C_c^q and D_c^q per mode, level sets of
                 V_q, hybrid trajectories, existence and jump margins
  theorem26.png  switching rule vs hybrid controller under the "separatrix"
                 (Theorem 2.6) adversary
  tolerance.png  success rate against noise bound eps, with the margins
  runs.png       one small panel per run, coloured by mode q

sets.csv and margins.json are required; runs/ and tolerance.{csv,json} are
optional (the figures that need them are skipped with a note on stderr).
Must run on Debian's /usr/bin/python3 (matplotlib 3.6, numpy).
"""

import math
import sys
import textwrap
from pathlib import Path

# The shared helpers live next to this script, whatever the working directory.
sys.path.insert(0, str(Path(__file__).resolve().parent))

import plot_common  # noqa: E402  (selects the Agg backend before pyplot)
from plot_common import (  # noqa: E402
    C_COLOUR, C_EDGE, D_COLOUR, D_EDGE, MODES, InputError, boundary,
    cell_float, cell_int, check_result_dir, figures_dir, jump_rows, load_runs,
    load_sets, make_parser, mode_coloured_path, need, present, read_json,
    read_rows, run_styles, save, shade)

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

PROG = "plot_example51.py"
TARGETS = {1: (-1.0, 0.0), 2: (1.0, 0.0)}  # A_1, A_2 of Example 5.1

SETS_COLUMNS = ("x1", "x2", "V1", "V2", "hC1", "hC2", "hD1", "hD2")
TOL_COLUMNS = ("controller", "noise", "tau", "eps", "trials", "successes")

# Set colours (C_COLOUR, D_COLOUR: plot_common) are blue/orange; everything
# drawn on top avoids those two hues.
SET_ALPHA = 0.30
MODE_COLOURS = {1: "#1b9e77", 2: "#7570b3"}
# Run colours avoid the set hues and the two margin colours (red, green).
RUN_COLOURS = ("#000000", "#6a1b9a", "#0097a7", "#6d4c41", "#9e9d24",
               "#f06292", "#455a64", "#f9a825")
EXIST_COLOUR, JUMP_COLOUR = "#d62728", "#2e7d32"


def note(msg):
    plot_common.note(PROG, msg)


# --------------------------------------------------------------------------
# Input loading and validation (the generic part is in plot_common)
# --------------------------------------------------------------------------

def load_margins(path):
    m = read_json(path)
    for key in ("mu", "lambda", "gamma"):
        need(m, key, "num", path)
    for key in ("existence", "jump"):
        sub = need(m, key, "dict", path)
        need(sub, "distance", "num", path)
        need(sub, "a", "point", path)
        need(sub, "b", "point", path)
        need(sub, "mode_a", "mode", path)
        need(sub, "mode_b", "mode", path)
    paper = need(m, "paper", "dict", path)
    need(paper, "existence", "num", path)
    need(paper, "jump", "num", path)
    return m


def load_tolerance_csv(path):
    rows = []
    for n, r in read_rows(path, TOL_COLUMNS):
        row = {"controller": r["controller"].strip(), "noise": r["noise"].strip(),
               "tau": cell_float(r, "tau", path, n, minimum=0.0),
               "eps": cell_float(r, "eps", path, n, minimum=0.0),
               "trials": cell_int(r, "trials", path, n, minimum=1),
               "successes": cell_int(r, "successes", path, n, minimum=0)}
        if row["successes"] > row["trials"]:
            raise InputError(path, f"line {n}: successes > trials")
        rows.append(row)
    if not rows:
        raise InputError(path, "no data rows")
    return rows


def load_tolerance_json(path):
    data = read_json(path)
    if not isinstance(data, list):
        raise InputError(path, "expected a JSON list")
    for entry in data:
        need(entry, "controller", "str", path)
        need(entry, "noise", "str", path)
        need(entry, "tau", "num", path)
        # null tolerance = no eps on the grid succeeded; such entries get
        # no marker, so accept them rather than failing the whole figure.
        if entry.get("tolerance") is not None:
            need(entry, "tolerance", "num", path)
    return data


# --------------------------------------------------------------------------
# Small drawing helpers
# --------------------------------------------------------------------------

def in_mode(arc, q):
    """x1, x2 with rows of other modes set to NaN, which breaks the line."""
    mask = arc["q"] == q
    return np.where(mask, arc["x1"], np.nan), np.where(mask, arc["x2"], np.nan)


def draw_targets(ax, size=9):
    for a1, a2 in TARGETS.values():
        ax.plot(a1, a2, "x", color="k", ms=size, mew=2, zorder=6)


def finite_limits(xs, ys, pad_frac=0.08, min_span=0.2):
    """Axis limits covering the finite points (LineCollections with NaNs do
    not autoscale reliably)."""
    xs, ys = np.concatenate(xs), np.concatenate(ys)
    ok = np.isfinite(xs) & np.isfinite(ys)
    xs, ys = xs[ok], ys[ok]
    lims = []
    for v in (xs, ys):
        lo, hi = v.min(), v.max()
        span = max(hi - lo, min_span)
        mid = 0.5 * (lo + hi)
        lims.append((mid - 0.5 * span * (1 + 2 * pad_frac),
                     mid + 0.5 * span * (1 + 2 * pad_frac)))
    return lims


def run_label(s):
    return f"{s['name']} ({s['controller']}): {s['outcome']}"


def layout_below_title(fig):
    """tight_layout (which reserves the suptitle) plus a little slack: with
    equal-aspect panels the reserved space can come out a few points short."""
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.15 / fig.get_figheight()))


# --------------------------------------------------------------------------
# Figure 3: sets, level sets, margins, hybrid trajectories
# --------------------------------------------------------------------------

def v_levels(grid):
    """Level sets of V_q in a geometric ladder, as in the paper's figure."""
    vmax = float(np.nanmax(np.minimum(grid["V1"], grid["V2"])))
    levels = [0.0625 * 2 ** k for k in range(12) if 0.0625 * 2 ** k < vmax]
    return levels or [vmax / 2]


def draw_sets_panel(ax, grid, q, levels):
    shade(ax, grid, grid[f"hC{q}"], C_COLOUR, SET_ALPHA)
    shade(ax, grid, grid[f"hD{q}"], D_COLOUR, SET_ALPHA)
    cs = ax.contour(grid["x1"], grid["x2"], grid[f"V{q}"], levels=levels,
                    colors="0.45", linewidths=0.6, zorder=1)
    return cs


def draw_boundaries(ax, grid, q, width=1.6):
    boundary(ax, grid, grid[f"hC{q}"], C_EDGE, "solid", width)
    boundary(ax, grid, grid[f"hD{q}"], D_EDGE, "dashed", width)
    # The jump margin is measured to the *other* mode's D boundary, so show
    # it faintly; otherwise that segment would end in empty space.
    boundary(ax, grid, grid[f"hD{3 - q}"], D_EDGE, "dotted", 0.8 * width)


def margin_panels(margin):
    return sorted({margin["mode_a"], margin["mode_b"]})


def draw_margin(ax, margin, colour, side, label=True, fontsize=8):
    """Closest-pair segment; the distance is written on `side` (+1 / -1) of
    the segment so the two margins' labels do not collide."""
    (a1, a2), (b1, b2) = margin["a"], margin["b"]
    ax.plot([a1, b1], [a2, b2], "-", color=colour, lw=2.2, zorder=7,
            solid_capstyle="butt")
    ax.plot([a1, b1], [a2, b2], "o", color=colour, ms=3.5, zorder=7)
    if not label:
        return
    dx, dy = b1 - a1, b2 - a2
    norm = math.hypot(dx, dy) or 1.0
    nx, ny = -dy / norm, dx / norm
    if ny < 0 or (ny == 0 and nx < 0):  # make the normal point "up"
        nx, ny = -nx, -ny
    nx, ny = nx * side, ny * side  # side=+1 -> above, side=-1 -> below
    ax.annotate(f"{margin['distance']:.3f}", ((a1 + b1) / 2, (a2 + b2) / 2),
                xytext=(14 * nx, 14 * ny), textcoords="offset points",
                ha="center", va="center", fontsize=fontsize, color=colour,
                fontweight="bold", zorder=8,
                bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none",
                          alpha=0.8))


def zoom_window(margins):
    """Square window around the margin segments (they live near the origin,
    ~0.1 long, invisible at the full-grid scale)."""
    pts = np.array([margins[k][p] for k in ("existence", "jump")
                    for p in ("a", "b")], dtype=float)
    centre = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
    half = max(0.5 * np.ptp(pts, axis=0).max() * 2.2, 0.15)
    return (centre[0] - half, centre[0] + half), (centre[1] - half, centre[1] + half)


def draw_hybrid_runs(ax, runs, q, styles, width=1.5):
    for run, (colour, ls) in zip(runs, styles):
        arc = run["arc"]
        x1, x2 = in_mode(arc, q)
        ax.plot(x1, x2, ls, color=colour, lw=width, zorder=4)
        if arc["q"][0] == q:
            ax.plot(arc["x1"][0], arc["x2"][0], "o", color=colour, mec="white",
                    ms=11, zorder=6)  # larger than the jump marker: both show
        # A jump belongs to both modes (x^+ = x), so mark it in both panels.
        for i in jump_rows(arc):
            ax.plot(arc["x1"][i], arc["x2"][i], "D", mfc="white", mec=colour,
                    mew=1.4, ms=4.5, zorder=7)


def draw_fig3_panel(ax, grid, q, margins, runs, styles, levels):
    cs = draw_sets_panel(ax, grid, q, levels)
    ax.clabel(cs, fmt="%g", fontsize=6, inline_spacing=2)
    draw_boundaries(ax, grid, q)
    draw_targets(ax)
    draw_hybrid_runs(ax, runs, q, styles)
    for key, colour in (("existence", EXIST_COLOUR), ("jump", JUMP_COLOUR)):
        if q in margin_panels(margins[key]):
            draw_margin(ax, margins[key], colour, 1, label=False)
    ax.set_xlim(grid["x1"].min(), grid["x1"].max())
    ax.set_ylim(grid["x2"].min(), grid["x2"].max())
    ax.set_aspect("equal")
    ax.set_xlabel("$x_1$")
    ax.set_ylabel("$x_2$")
    ax.set_title(f"$q = {q}$: $C_c^{{{q}}}$, $D_c^{{{q}}}$ and level sets of $V_{{{q}}}$")


def draw_fig3_inset(ax, grid, q, margins, runs, styles, levels):
    """Zoom near the origin, where both margins are measured."""
    (x0, x1), (y0, y1) = zoom_window(margins)
    ins = ax.inset_axes([0.58, 0.03, 0.40, 0.40])
    draw_sets_panel(ins, grid, q, levels)
    draw_boundaries(ins, grid, q, width=1.2)
    draw_hybrid_runs(ins, runs, q, styles, width=1.0)
    for key, colour, side in (("existence", EXIST_COLOUR, 1),
                              ("jump", JUMP_COLOUR, -1)):
        if q in margin_panels(margins[key]):
            draw_margin(ins, margins[key], colour, side)
    ins.set_xlim(x0, x1)
    ins.set_ylim(y0, y1)
    ins.set_aspect("equal")
    ins.tick_params(labelsize=7)
    ins.set_facecolor("white")
    ax.indicate_inset_zoom(ins, edgecolor="0.2")


def fig3_legend(fig, margins, runs, styles):
    paper = margins["paper"]
    e, j = margins["existence"], margins["jump"]
    handles = [
        Patch(fc=C_COLOUR, alpha=SET_ALPHA, label="$C_c^q$ (flow set)"),
        Patch(fc=D_COLOUR, alpha=SET_ALPHA, label="$D_c^q$ (jump set)"),
        Line2D([], [], color=C_EDGE, lw=1.6, label="$\\partial C_c^q$"),
        Line2D([], [], color=D_EDGE, lw=1.6, ls="--", label="$\\partial D_c^q$"),
        Line2D([], [], color=D_EDGE, lw=1.3, ls=":",
               label="$\\partial D_c^{q'}$ (other mode)"),
        Line2D([], [], color="0.45", lw=0.6, label="level sets of $V_q$"),
        Line2D([], [], color="k", marker="x", ls="", ms=8, mew=2,
               label="targets $\\mathcal{A}_1, \\mathcal{A}_2$"),
        Line2D([], [], color=EXIST_COLOUR, lw=2.2, marker="o", ms=3.5,
               label=f"existence margin {e['distance']:.3f} (paper $\\approx${paper['existence']:g})"),
        Line2D([], [], color=JUMP_COLOUR, lw=2.2, marker="o", ms=3.5,
               label=f"jump margin {j['distance']:.3f} (paper $\\approx${paper['jump']:g})"),
    ]
    labels = [h.get_label() for h in handles]
    # A tuple handle overlays both patches, so the swatch shows the real
    # blended overlap colour instead of a guessed one.
    handles.insert(2, (handles[0], handles[1]))
    labels.insert(2, "$C_c^q \\cap D_c^q$ (overlap)")
    if runs:
        extra = [
            Line2D([], [], color="0.3", marker="o", mec="white", ls="", ms=9,
                   label="start"),
            Line2D([], [], color="0.3", marker="D", mfc="white", ls="", ms=5,
                   mew=1.4, label="jump ($q$ switches)"),
        ]
        extra += [Line2D([], [], color=c, ls=ls, lw=1.5, label=run_label(r["summary"]))
                  for r, (c, ls) in zip(runs, styles)]
        handles += extra
        labels += [h.get_label() for h in extra]
    # Anchored a little below the figure edge: tight_layout leaves the x
    # labels flush with it, and bbox_inches="tight" grows the canvas anyway.
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, -0.015),
               ncol=3, fontsize=8, frameon=False)


def plot_figure3(grid, margins, runs, out_dir, dpi):
    hybrid = [r for r in runs if r["summary"]["controller"] == "hybrid"]
    if not hybrid:
        note("figure3.png: no hybrid runs, drawing the sets without trajectories")
    styles = run_styles(len(hybrid), RUN_COLOURS)
    levels = v_levels(grid)
    fig, axes = plt.subplots(1, 2, figsize=(13, 6.8))
    for ax, q in zip(axes, MODES):
        draw_fig3_panel(ax, grid, q, margins, hybrid, styles, levels)
        draw_fig3_inset(ax, grid, q, margins, hybrid, styles, levels)
    e, j, p = margins["existence"], margins["jump"], margins["paper"]
    fig.suptitle(
        f"Example 5.1 / Figure 3: hybrid controller with $\\mu$={margins['mu']:g}, "
        f"$\\lambda$={margins['lambda']:g}, $\\gamma$={margins['gamma']:g}\n"
        f"existence margin {e['distance']:.3f} (paper $\\approx${p['existence']:g}), "
        f"jump margin {j['distance']:.3f} (paper $\\approx${p['jump']:g})",
        fontsize=11)
    layout_below_title(fig)
    fig3_legend(fig, margins, hybrid, styles)
    save(fig, out_dir, "figure3.png", dpi)


# --------------------------------------------------------------------------
# Theorem 2.6: separatrix adversary, switching vs hybrid
# --------------------------------------------------------------------------

def controller_style(controller):
    return "--" if controller == "switching" else "-"


def plot_theorem26(runs, out_dir, dpi):
    sep = [r for r in runs if r["summary"]["noise"] == "separatrix"]
    if not sep:
        note("theorem26.png skipped: no runs with noise 'separatrix'")
        return
    colours = [RUN_COLOURS[(i + 1) % len(RUN_COLOURS)] for i in range(len(sep))]
    switching = [(r, c) for r, c in zip(sep, colours)
                 if r["summary"]["controller"] == "switching"]
    fig = plt.figure(figsize=(14, 6.2))
    gs = fig.add_gridspec(2 if switching else 1, 2, width_ratios=[1, 1.35],
                          height_ratios=[1.6, 1] if switching else [1])
    draw_separatrix_plane(fig.add_subplot(gs[:, 0]), sep, colours)
    draw_separatrix_time(fig.add_subplot(gs[0, 1]), sep, colours)
    if switching:
        draw_chatter_zoom(fig.add_subplot(gs[1, 1]), *switching[0])
    lines = "\n".join(run_label(r["summary"]) for r in sep)
    fig.suptitle("Theorem 2.6 adversary (noise 'separatrix'): switching rule vs "
                 "hybrid controller\n" + lines, fontsize=10)
    layout_below_title(fig)
    save(fig, out_dir, "theorem26.png", dpi)


def band_eps(runs):
    return sorted({float(r["summary"]["eps"]) for r in runs if r["summary"]["eps"] > 0})


def draw_separatrix_plane(ax, runs, colours):
    for eps in band_eps(runs):
        ax.axvspan(-eps, eps, color="0.6", alpha=0.35, lw=0)
    ax.axvline(0.0, color="0.4", lw=0.8, ls=":", label="separatrix $x_1 = 0$")
    for i, (run, colour) in enumerate(zip(runs, colours)):
        arc, s = run["arc"], run["summary"]
        ax.plot(arc["x1"], arc["x2"], controller_style(s["controller"]),
                color=colour, lw=1.5, label=run_label(s))
        # Runs of a comparison usually share the start: shrink later markers
        # so the coincident ones show as concentric rings.
        ax.plot(arc["x1"][0], arc["x2"][0], "o", color=colour, mec="white",
                ms=max(11 - 3 * i, 4), zorder=5 + i)
    draw_targets(ax)
    xl, yl = finite_limits([r["arc"]["x1"] for r in runs] + [np.array([-1.0, 1.0])],
                           [r["arc"]["x2"] for r in runs] + [np.array([0.0, 0.0])])
    ax.set_xlim(*xl)
    ax.set_ylim(*yl)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("$x_1$")
    ax.set_ylabel("$x_2$")
    ax.set_title("plane trajectories")
    ax.legend(fontsize=7, loc="upper left")


def chatter_window(arc, eps, samples=60):
    """A short time window, in the middle of the stretch spent in the band,
    wide enough to resolve individual switches of the law."""
    t = arc["t"]
    inside = np.flatnonzero(np.abs(arc["x1"]) <= max(eps, 1e-12))
    if inside.size < 2:
        return None
    dts = np.diff(t)
    dt = np.median(dts[dts > 0]) if np.any(dts > 0) else 0.0
    mid = t[inside[inside.size // 2]]
    return mid, mid + max(samples * dt, 1e-9)


def draw_chatter_zoom(ax, run, colour):
    """Show x1 and the corrupted measurement y1 on a linear axis: y1 sits on
    the wrong side of x1 = 0, which is what keeps the switching rule stuck."""
    arc, s = run["arc"], run["summary"]
    eps = float(s["eps"])
    window = chatter_window(arc, eps)
    if window is None:
        ax.text(0.5, 0.5, f"{s['name']} never inside the band",
                transform=ax.transAxes, ha="center")
        return
    sel = (arc["t"] >= window[0]) & (arc["t"] <= window[1])
    if eps > 0:
        ax.axhspan(-eps, eps, color="0.6", alpha=0.35, lw=0)
    ax.plot(arc["t"][sel], arc["x1"][sel], "-", color=colour, lw=1.2,
            marker=".", ms=3, label="$x_1$ (state)")
    ax.plot(arc["t"][sel], arc["y1"][sel], color="0.25", lw=0.8,
            ls=":", label="$y_1 = x_1 + e_1$ (measured)")
    ax.axhline(0.0, color="0.4", lw=0.8, ls=":")
    ax.set_xlabel("$t$")
    ax.set_ylabel("$x_1$, $y_1$ (linear)")
    ax.set_title(f"zoom: {s['name']} inside the band", fontsize=10)
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
    ax.margins(y=0.3)  # headroom so the legend does not hide the peaks
    ax.legend(fontsize=7, loc="upper center", ncol=2)


def draw_separatrix_time(ax, runs, colours):
    eps_list = band_eps(runs)
    # symlog with linthresh = eps: the band |x1| <= eps is drawn linearly
    # (so chattering inside it is visible) and departures to |x1| ~ 1 are
    # compressed logarithmically.
    lin = eps_list[0] if eps_list else 1e-3
    for eps in eps_list:
        ax.axhspan(-eps, eps, color="0.6", alpha=0.35, lw=0,
                   label=f"band $|x_1| \\leq \\varepsilon$ = {eps:g}")
    for run, colour in zip(runs, colours):
        arc, s = run["arc"], run["summary"]
        ax.plot(arc["t"], arc["x1"], controller_style(s["controller"]),
                color=colour, lw=1.0, label=run_label(s))
    ax.set_yscale("symlog", linthresh=lin, linscale=1.5)
    ax.axhline(0.0, color="0.4", lw=0.8, ls=":")
    ax.set_xlabel("$t$")
    ax.set_ylabel("$x_1(t)$ (symlog)")
    ax.set_title(f"$x_1$ against time (linear scale for $|x_1| \\leq {lin:g}$)")
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7, loc="best")


# --------------------------------------------------------------------------
# Tolerance: success rate against eps
# --------------------------------------------------------------------------

def group_tolerance(rows):
    """(controller, noise, tau) -> (eps array, success-rate array), eps-sorted."""
    groups = {}
    for r in rows:
        groups.setdefault((r["controller"], r["noise"], r["tau"]), []).append(r)
    out = {}
    for key, rs in groups.items():
        rs.sort(key=lambda r: r["eps"])
        eps = np.array([r["eps"] for r in rs])
        rate = np.array([r["successes"] / r["trials"] if r["trials"] > 0
                         else np.nan for r in rs])
        out[key] = (eps, rate)
    return out


def draw_margin_lines(ax, margins):
    e, j = margins["existence"]["distance"], margins["jump"]["distance"]
    for x, colour, ls, label in (
            (e, EXIST_COLOUR, "-", f"existence margin {e:.3f}"),
            (j, JUMP_COLOUR, "-", f"jump margin {j:.3f}"),
            (j / 2, JUMP_COLOUR, "--", f"half jump margin {j / 2:.3f}")):
        ax.axvline(x, color=colour, ls=ls, lw=1.3, label=label, zorder=1)


def match_group(groups, entry):
    for key in groups:
        c, n, tau = key
        if (c == entry["controller"] and n == entry["noise"] and
                math.isclose(tau, entry["tau"], rel_tol=1e-9, abs_tol=1e-12)):
            return key
    return None


def draw_tolerance_markers(ax, groups, colours, entries):
    if any(e.get("tolerance") is not None for e in entries):
        # Neutral legend proxy: the real markers take their curve's colour.
        ax.plot([], [], "v", ms=10, mfc="white", mec="k",
                label="tolerance (tolerance.json)")
    for entry in entries:
        tol = entry.get("tolerance")
        if tol is None:
            continue
        key = match_group(groups, entry)
        # Place the marker on its curve when one exists (else at rate 1,
        # which is what "tolerated" means).
        y = 1.0 if key is None else float(np.interp(tol, *groups[key]))
        ax.plot(tol, y, "v", ms=10, mec="k", mew=0.8, zorder=5,
                color=colours.get(key, "0.5"))


def load_tolerance(result_dir):
    """(groups, entries), or None when tolerance.csv is absent (optional)."""
    csv_path, json_path = result_dir / "tolerance.csv", result_dir / "tolerance.json"
    if not present(csv_path):
        note(f"tolerance.png skipped: {csv_path} absent")
        return None
    groups = group_tolerance(load_tolerance_csv(csv_path))
    if not present(json_path):
        note(f"tolerance.png: {json_path} absent, no tolerance markers")
        return groups, []
    return groups, load_tolerance_json(json_path)


def draw_success_curves(ax, groups):
    colours, markers = {}, "osD^vP*Xph"
    for i, (key, (eps, rate)) in enumerate(groups.items()):
        colours[key] = RUN_COLOURS[(i + 1) % len(RUN_COLOURS)]
        c, n, tau = key
        # Curves often coincide at rate 1; shrinking markers/widths for later
        # curves keeps the earlier ones visible underneath.  markevery keeps
        # a fine eps grid from turning into a solid blob of markers.
        ax.plot(eps, rate, controller_style(c), marker=markers[i % len(markers)],
                ms=max(7.5 - 1.2 * i, 3), lw=max(2.6 - 0.4 * i, 1.0),
                markevery=max(1, len(eps) // 30), color=colours[key],
                label=f"{c}, {n}, $\\tau$={tau:g}")
    return colours


def plot_tolerance(tolerance, margins, out_dir, dpi):
    if tolerance is None:
        return
    groups, entries = tolerance
    fig, ax = plt.subplots(figsize=(10, 5.2))
    colours = draw_success_curves(ax, groups)
    draw_margin_lines(ax, margins)
    draw_tolerance_markers(ax, groups, colours, entries)
    ax.set_ylim(-0.04, 1.06)
    ax.set_xlabel("noise bound $\\varepsilon$")
    ax.set_ylabel("success rate (successes / trials)")
    ax.set_title("Robustness to measurement noise: success rate against $\\varepsilon$")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    save(fig, out_dir, "tolerance.png", dpi)


# --------------------------------------------------------------------------
# Runs overview
# --------------------------------------------------------------------------

def draw_run_panel(ax, run):
    arc, s = run["arc"], run["summary"]
    mode_coloured_path(ax, arc, MODE_COLOURS, linewidths=1.6, zorder=3,
                       capstyle="round", joinstyle="round")
    # Start larger than the jump marker, as a jump at t = 0 is common.
    ax.plot(arc["x1"][0], arc["x2"][0], "o", color="k", ms=8, zorder=5)
    for i in jump_rows(arc):
        ax.plot(arc["x1"][i], arc["x2"][i], "D", mfc="white", mec="k", ms=4,
                zorder=6)
    draw_targets(ax, size=6)
    xl, yl = finite_limits([arc["x1"], np.array([-1.0, 1.0])],
                           [arc["x2"], np.array([0.0, 0.0])])
    ax.set_xlim(*xl)
    ax.set_ylim(*yl)
    ax.set_aspect("equal", adjustable="datalim")
    ax.tick_params(labelsize=7)
    title = "\n".join(textwrap.wrap(s["name"], 34))
    ax.set_title(f"{title}\n{s['outcome']}", fontsize=9)
    ax.text(0.02, 0.02, f"{s['controller']}, {s['noise']}, $\\varepsilon$={s['eps']:g}",
            transform=ax.transAxes, fontsize=6.5, va="bottom",
            bbox=dict(fc="white", ec="none", alpha=0.7, pad=1))


def plot_runs(runs, out_dir, dpi):
    if not runs:
        note("runs.png skipped: no runs/ subdirectories")
        return
    ncols = min(len(runs), 4 if len(runs) <= 16 else 6)
    nrows = math.ceil(len(runs) / ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.3 * ncols, 3.3 * nrows + 0.6),
                             squeeze=False)
    for ax, run in zip(axes.flat, runs):
        draw_run_panel(ax, run)
    # Axis labels on the outer panels only (fig.supylabel collided with the
    # tick labels under tight_layout in matplotlib 3.6).
    for k, ax in enumerate(axes.flat[:len(runs)]):
        if k % ncols == 0:
            ax.set_ylabel("$x_2$", fontsize=9)
        if k + ncols >= len(runs):
            ax.set_xlabel("$x_1$", fontsize=9)
    for ax in axes.flat[len(runs):]:
        ax.set_visible(False)
    handles = [Line2D([], [], color=MODE_COLOURS[q], lw=2, label=f"$q = {q}$")
               for q in MODES]
    handles += [Line2D([], [], color="k", marker="o", ls="", ms=7, label="start"),
                Line2D([], [], color="k", marker="D", mfc="white", ls="", ms=4,
                       label="jump"),
                Line2D([], [], color="k", marker="x", ls="", ms=6, mew=2,
                       label="targets")]
    fig.suptitle("All runs: plane trajectories coloured by mode $q$", fontsize=11)
    layout_below_title(fig)
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.01),
               ncol=len(handles), fontsize=8, frameon=False)
    save(fig, out_dir, "runs.png", dpi)


# --------------------------------------------------------------------------

def parse_args(argv):
    return make_parser(
        PROG,
        description="Plot the Example 5.1 figures (Figure 3, Theorem 2.6 "
                    "comparison, noise tolerance, run overview) from a result "
                    "directory of the C++ main job into RESULT_DIR/figures/.",
        epilog="Required: sets.csv, margins.json. Optional: runs/<name>/"
               "{arc.csv,summary.json}, tolerance.csv, tolerance.json.",
        dir_help="directory written by the C++ main job").parse_args(argv)


def run(args):
    result_dir = args.result_dir
    check_result_dir(result_dir)
    # Load everything before drawing so a malformed input fails fast and
    # leaves no half-written figure set behind.
    grid = load_sets(result_dir / "sets.csv", SETS_COLUMNS)
    margins = load_margins(result_dir / "margins.json")
    runs = load_runs(result_dir)
    tolerance = load_tolerance(result_dir)
    out_dir = figures_dir(result_dir)
    plot_figure3(grid, margins, runs, out_dir, args.dpi)
    plot_theorem26(runs, out_dir, args.dpi)
    plot_tolerance(tolerance, margins, out_dir, args.dpi)
    plot_runs(runs, out_dir, args.dpi)


def main(argv=None):
    return plot_common.main(PROG, parse_args, run, argv)


if __name__ == "__main__":
    sys.exit(main())
