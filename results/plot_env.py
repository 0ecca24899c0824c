#!/usr/bin/python3
"""Figures for Example 5.2 of Sanfelice et al. (obstacle avoidance), and a map
of any environment.

Reads a result directory (see scripts/example52.sh) and writes PNGs into
RESULT_DIR/figures/:

  figure4.png  the paper's Figure 4: obstacle, target, level sets of the
               single-barrier V (eq. 11), its saddle point(s) with stable and
               unstable directions, trajectories of the "single-barrier" runs,
               and a zoom on the saddle where the adversary holds a solution
  figure5.png  the paper's Figure 5: the wedges W_1, W_2 cut out of the plane
               (O_q = plane minus obstacles minus W_q), level sets of V_1, the
               sets C_c^1 and D_c^1, and the "hybrid" runs coloured by mode q
  map.png      any environment: bounds, obstacles, wedges of both modes,
               critical points of the single-barrier V, starts, target, and
               whether the hybrid construction is valid (or why not)

env.json (hybridbench check-env --json) is required; sets.csv
(hybridbench sets) and runs/<name>/{arc.csv,summary.json} are optional: what
needs them is left out or skipped with a note on stderr.
Must run on Debian's /usr/bin/python3 (matplotlib 3.6, numpy).
"""

import math
import sys
import textwrap
from pathlib import Path

# The shared helpers live next to this script, whatever the working directory.
sys.path.insert(0, str(Path(__file__).resolve().parent))

import plot_common  # noqa: E402  (selects the Agg backend before pyplot)
import plot_3d  # noqa: E402  (3-D maps: their view and section)
from plot_common import (  # noqa: E402
    C_COLOUR, C_EDGE, D_COLOUR, D_EDGE, MODES, InputError, check_result_dir,
    figures_dir, is_num, jump_rows, load_runs, load_sets, load_summary,
    make_parser, mode_coloured_path, need, present, read_json, run_styles, save, shown)

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap, LogNorm, to_rgba  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Patch, Polygon, Rectangle  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter  # noqa: E402

PROG = "plot_env.py"

SETS_COLUMNS = ("x1", "x2", "d", "V", "V1", "V2", "hC1", "hC2", "hD1", "hD2")
CP_KINDS = ("minimum", "saddle", "maximum", "degenerate")

OBSTACLE_FACE, OBSTACLE_EDGE = "0.55", "0.2"
# An obstacle smaller than this fraction of the workspace diagonal also gets
# an enlarged ring marker (the paper's disk has radius 0.035 in a 5 x 3 box).
TINY_FRACTION = 0.02
# Flow / jump sets: C_COLOUR, D_COLOUR (plot_common), blue and orange.
SET_ALPHA = 0.28
# Wedge W_q (the part of the plane excluded from O_q): faint fill, dark edge.
WEDGE_COLOURS = {1: "#d62728", 2: "#2ca02c"}
WEDGE_EDGES = {1: "#8b1a1a", 2: "#1b6e1b"}
WEDGE_STYLES = {1: "-", 2: ":"}  # the paper draws the O_2 lines dotted
WEDGE_ALPHA = 0.10
WEDGE_HATCH = {1: "//", 2: "\\\\"}
# Trajectory colours by mode (figure 5) avoid the set and wedge hues.
MODE_COLOURS = {1: "#111111", 2: "#c2185b"}
# Run colours (figure 4) avoid the viridis hues of the level sets.
RUN_COLOURS = ("#e41a1c", "#000000", "#ff7f0e", "#e377c2", "#8c564b",
               "#17becf", "#7f7f7f", "#bcbd22")
CP_STYLE = {  # kind -> marker kwargs for critical points of V
    "minimum": dict(marker="v", mfc="#2ca02c", mec="k", ms=8),
    "saddle": dict(marker="o", mfc="white", mec="k", mew=1.6, ms=9),
    "maximum": dict(marker="^", mfc="#d62728", mec="k", ms=8),
    "degenerate": dict(marker="s", mfc="#9467bd", mec="k", ms=7),
}


def note(msg):
    plot_common.note(PROG, msg)


# --------------------------------------------------------------------------
# Input loading and validation (the generic part is in plot_common)
# --------------------------------------------------------------------------

def optional_list(obj, key, path):
    """obj[key] as a list; [] when absent or null."""
    if obj.get(key) is None:
        return []
    return need(obj, key, "list", path)


def load_obstacle(o, path, where):
    kind = need(o, "type", "str", path, where)
    shape = {"name": o.get("name", "?") if isinstance(o.get("name"), str) else "?",
             "type": kind}
    # A circle is drawn from its centre and radius; every other type from the outline the map's
    # report writes for it (experiment/map_json.cpp), so a new polygonal type needs no code here.
    if kind == "circle":
        shape["center"] = need(o, "center", "point", path, where)
        shape["radius"] = float(need(o, "radius", "size", path, where))
    elif "outline" in o:
        shape["outline"] = np.array(need(o, "outline", "outline", path, where), float)
    else:
        raise InputError(path, f"key '{where}type' is {shown(kind)}, which is not a circle and "
                         "has no outline")
    return shape


def load_critical_point(c, path, where):
    kind = need(c, "kind", "str", path, where)
    if kind not in CP_KINDS:
        raise InputError(path, f"key '{where}kind' has unknown kind {shown(kind)}")
    cp = {"kind": kind, "position": need(c, "position", "point", path, where)}
    for key in ("stable_direction", "unstable_direction"):
        if key in c:  # optional: only used for the arrows of figure 4
            cp[key] = need(c, key, "point", path, where)
    if "value" in c and is_num(c["value"]):
        cp["value"] = float(c["value"])
    return cp


def load_env(path, raw=None):
    """env.json (check-env --json) of a 2-D map; `raw` is the file's JSON
    when the caller has read it already."""
    e = read_json(path) if raw is None else raw
    if not isinstance(e, dict):
        raise InputError(path, "expected a JSON object")
    bounds = need(e, "bounds", "dict", path)
    lo = need(bounds, "lo", "point", path, "bounds.")
    hi = need(bounds, "hi", "point", path, "bounds.")
    if not (hi[0] > lo[0] and hi[1] > lo[1]):
        raise InputError(path, f"key 'bounds' is empty ({lo} to {hi})")
    env = {"name": e.get("name") if isinstance(e.get("name"), str) else path.parent.name,
           "file": e.get("file") if isinstance(e.get("file"), str) else "",
           "lo": lo, "hi": hi,
           "target": need(e, "target", "point", path),
           "targets": [need({str(i): t}, str(i), "point", path, "targets.")
                       for i, t in enumerate(optional_list(e, "targets", path))],
           "vehicle_radius": 0.0}
    if e.get("vehicle_radius"):
        env["vehicle_radius"] = float(need(e, "vehicle_radius", "size", path))
    env["obstacles"] = [load_obstacle(o, path, f"obstacles[{i}].")
                        for i, o in enumerate(need(e, "obstacles", "list", path))]
    env["starts"] = []
    for i, s in enumerate(optional_list(e, "starts", path)):
        where = f"starts[{i}]."
        env["starts"].append({"name": need(s, "name", "str", path, where),
                              "position": need(s, "position", "point", path, where)})
    wedges = need(e, "wedges", "dict", path)
    env["wedges"] = {}
    for q in MODES:
        items = wedges.get(str(q), [])
        if not isinstance(items, list):
            raise InputError(path, f"key 'wedges.{q}' has bad value (not a list)")
        env["wedges"][q] = [np.array(need(w, "outline", "outline", path,
                                          f"wedges.{q}[{i}]."), float)
                            for i, w in enumerate(items)]
    cps = e.get("critical_points") or {}
    if not isinstance(cps, dict):
        raise InputError(path, "key 'critical_points' has bad value (not an object)")
    env["critical_points"] = {}
    for key in ("single_barrier", "V_1", "V_2"):
        items = cps.get(key, [])
        if not isinstance(items, list):
            raise InputError(path, f"key 'critical_points.{key}' is not a list")
        env["critical_points"][key] = [
            load_critical_point(c, path, f"critical_points.{key}[{i}].")
            for i, c in enumerate(items)]
    hybrid = need(e, "hybrid", "dict", path)
    env["valid"] = need(hybrid, "valid", "bool", path, "hybrid.")
    reasons = hybrid.get("reasons", [])
    if not isinstance(reasons, list):
        raise InputError(path, "key 'hybrid.reasons' is not a list")
    env["reasons"] = [str(r) for r in reasons]
    return env


def load_arc(path):
    return plot_common.load_arc(path, finite=("t", "j", "x1", "x2"))


def load_run(run_dir):
    spath = run_dir / "summary.json"
    s = load_summary(spath)
    hyst = s.get("hysteresis")
    if hyst is not None:
        need(s, "hysteresis", "dict", spath)
        for key in ("mu", "lambda"):
            need(hyst, key, "num", spath, "hysteresis.")
    return {"summary": s, "arc": load_arc(run_dir / "arc.csv")}


# --------------------------------------------------------------------------
# Geometry helpers
# --------------------------------------------------------------------------

def clip_polygon(poly, lo, hi):
    """Sutherland-Hodgman clip of a polygon (N x 2) to the box [lo, hi]."""
    pts = [tuple(p) for p in poly]
    for axis, bound, keep_above in ((0, lo[0], True), (0, hi[0], False),
                                    (1, lo[1], True), (1, hi[1], False)):
        def inside(p):
            return p[axis] >= bound if keep_above else p[axis] <= bound

        def cut(p, r):
            s = (bound - p[axis]) / (r[axis] - p[axis])
            return (p[0] + s * (r[0] - p[0]), p[1] + s * (r[1] - p[1]))

        out = []
        for k, cur in enumerate(pts):
            prev = pts[k - 1]
            if inside(cur):
                if not inside(prev):
                    out.append(cut(prev, cur))
                out.append(cur)
            elif inside(prev):
                out.append(cut(prev, cur))
        pts = out
        if not pts:
            break
    return np.array(pts, float).reshape(-1, 2)


def clip_segment(a, b, lo, hi):
    """Liang-Barsky: the part of segment ab inside [lo, hi], or None."""
    t0, t1 = 0.0, 1.0
    d = (b[0] - a[0], b[1] - a[1])
    for axis in (0, 1):
        for p, q in ((-d[axis], a[axis] - lo[axis]), (d[axis], hi[axis] - a[axis])):
            if p == 0:
                if q < 0:
                    return None
                continue
            r = q / p
            if p < 0:
                t0 = max(t0, r)
            else:
                t1 = min(t1, r)
    if t0 >= t1:
        return None
    return ([a[0] + t0 * d[0], a[0] + t1 * d[0]], [a[1] + t0 * d[1], a[1] + t1 * d[1]])


def polygon_area_centroid(poly):
    x, y = poly[:, 0], poly[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    cross = x * yn - xn * y
    area = 0.5 * cross.sum()
    if abs(area) < 1e-12:
        return 0.0, poly.mean(axis=0)
    cx = ((x + xn) * cross).sum() / (6 * area)
    cy = ((y + yn) * cross).sum() / (6 * area)
    return abs(area), np.array([cx, cy])


def obstacle_extent(o):
    if o["type"] == "circle":
        return 2 * o["radius"]
    return float(np.ptp(o["outline"], axis=0).max())


def obstacle_centre(o):
    if o["type"] == "circle":
        return np.array(o["center"], float)
    return o["outline"].mean(axis=0)


def diagonal(env):
    return math.hypot(env["hi"][0] - env["lo"][0], env["hi"][1] - env["lo"][1])


def finite(h):
    """Replace +-inf (and NaN, as +inf) by finite stand-ins, so that contourf
    can shade {h <= 0} including the infinite parts.  A node next to finite
    ones gets the largest neighbouring magnitude (with its own sign), which
    puts the zero crossing midway between the two nodes: the real boundary
    (obstacle or wedge edge) lies somewhere in that cell.  Nodes further in
    get a value beyond the whole data range."""
    h = np.where(np.isnan(h), np.inf, h)
    ok = np.isfinite(h)
    if not ok.any():
        return np.where(h > 0, 1.0, -1.0)
    big = 2.0 * max(float(np.abs(h[ok]).max()), 1.0)
    mag = np.where(ok, np.abs(h), 0.0)
    near = np.zeros_like(mag)
    near[1:, :] = np.maximum(near[1:, :], mag[:-1, :])
    near[:-1, :] = np.maximum(near[:-1, :], mag[1:, :])
    near[:, 1:] = np.maximum(near[:, 1:], mag[:, :-1])
    near[:, :-1] = np.maximum(near[:, :-1], mag[:, 1:])
    near = np.where(near > 0, near, big)
    return np.where(ok, h, np.where(h > 0, near, -near))


# --------------------------------------------------------------------------
# Drawing helpers shared by the figures
# --------------------------------------------------------------------------

def workspace_axes(env, width=10.0, max_h=8.5):
    """Figure sized to the workspace's aspect ratio (equal axes), at most
    width wide and max_h tall."""
    lx, ly = env["hi"][0] - env["lo"][0], env["hi"][1] - env["lo"][1]
    h = min(width * ly / lx, max_h)
    return plt.subplots(figsize=(width if h < max_h else max_h * lx / ly, h))


def frame(ax, env, pad=0.0):
    (x0, y0), (x1, y1) = env["lo"], env["hi"]
    px, py = pad * (x1 - x0), pad * (y1 - y0)
    ax.set_xlim(x0 - px, x1 + px)
    ax.set_ylim(y0 - py, y1 + py)
    ax.set_aspect("equal")
    ax.set_xlabel("$x_1$")
    ax.set_ylabel("$x_2$")


def draw_obstacles(ax, env, ring=True, zorder=5):
    """Obstacles to scale (gray); tiny ones also get a ring marker of fixed
    screen size.  Returns True when some ring was drawn."""
    rings = False
    for o in env["obstacles"]:
        kw = dict(fc=OBSTACLE_FACE, ec=OBSTACLE_EDGE, lw=0.8, zorder=zorder)
        if o["type"] == "circle":
            ax.add_patch(Circle(o["center"], o["radius"], **kw))
            if env["vehicle_radius"] > 0:  # what the vehicle's centre must avoid
                ax.add_patch(Circle(o["center"], o["radius"] + env["vehicle_radius"],
                                    fill=False, ec=OBSTACLE_EDGE, lw=0.8, ls="--",
                                    zorder=zorder))
        else:
            ax.add_patch(Polygon(o["outline"], closed=True, **kw))
        if ring and obstacle_extent(o) < TINY_FRACTION * diagonal(env):
            c = obstacle_centre(o)
            ax.plot(c[0], c[1], "o", ms=17, mfc="none", mec=OBSTACLE_EDGE,
                    mew=1.2, ls="", zorder=zorder)
            rings = True
    return rings


def obstacle_handles(rings, env):
    h = [Patch(fc=OBSTACLE_FACE, ec=OBSTACLE_EDGE, label="obstacle (to scale)")]
    if env["vehicle_radius"] > 0 and any(o["type"] == "circle" for o in env["obstacles"]):
        h.append(Line2D([], [], color=OBSTACLE_EDGE, lw=0.8, ls="--",
                        label=f"disk grown by the vehicle radius {env['vehicle_radius']:g}"))
    if rings:
        h.append(Line2D([], [], marker="o", ms=12, mfc="none", mec=OBSTACLE_EDGE,
                        mew=1.2, ls="", label="ring around a tiny obstacle"))
    return h


def annotate_tiny_obstacles(ax, env):
    """Name and size of each tiny obstacle, next to its ring."""
    for o in env["obstacles"]:
        if obstacle_extent(o) >= TINY_FRACTION * diagonal(env):
            continue
        size = (f"radius {o['radius']:.4g}" if o["type"] == "circle"
                else f"extent {obstacle_extent(o):.3g}")
        ax.annotate(f"{o['name']} ({size}, to scale)", obstacle_centre(o),
                    xytext=(13, 0), textcoords="offset points", ha="left",
                    va="center", fontsize=8, color=OBSTACLE_EDGE, zorder=9,
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none",
                              alpha=0.8))


def draw_target(ax, env, size=11):
    # A paper example (Example 5.1) has several targets; a map has one.
    for t in env.get("targets") or [env["target"]]:
        ax.plot(*t, "x", color="k", ms=size, mew=2.5, zorder=8)


def target_handle():
    return Line2D([], [], color="k", marker="x", ls="", ms=9, mew=2.5, label="target")


def draw_bounds(ax, env):
    (x0, y0), (x1, y1) = env["lo"], env["hi"]
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="k",
                           lw=1.2, zorder=2))


def draw_wedges(ax, env, fill=True, label=False, lw=1.6):
    """W_q clipped to the workspace: faint fill plus hatching (so it stays
    recognisable under other shading), and each edge of the triangle clipped
    too (the far edge lies outside, leaving the two lines from the apex)."""
    lo, hi = env["lo"], env["hi"]
    for q in MODES:
        for outline in env["wedges"][q]:
            clipped = clip_polygon(outline, lo, hi)
            if fill and len(clipped) >= 3:
                ax.add_patch(Polygon(clipped, closed=True,
                                     fc=to_rgba(WEDGE_COLOURS[q], WEDGE_ALPHA),
                                     ec=to_rgba(WEDGE_EDGES[q], 0.35), lw=0,
                                     hatch=WEDGE_HATCH[q], zorder=1))
            for k in range(len(outline)):
                seg = clip_segment(outline[k - 1], outline[k], lo, hi)
                if seg is not None:
                    ax.plot(*seg, WEDGE_STYLES[q], color=WEDGE_EDGES[q], lw=lw,
                            zorder=3, solid_capstyle="butt")
            if label and len(clipped) >= 3:
                area, centre = polygon_area_centroid(clipped)
                if area > 0.02 * (hi[0] - lo[0]) * (hi[1] - lo[1]):
                    ax.text(*centre, f"$W_{q}$: excluded from $O_{q}$",
                            ha="center", va="center", fontsize=10,
                            color=WEDGE_EDGES[q], fontweight="bold", zorder=9,
                            bbox=dict(boxstyle="round,pad=0.25", fc="white",
                                      ec=WEDGE_EDGES[q], alpha=0.85))


def wedge_handles(fill=True):
    h = []
    for q in MODES:
        if fill:
            h.append((Patch(fc=to_rgba(WEDGE_COLOURS[q], WEDGE_ALPHA * 1.5),
                            ec=to_rgba(WEDGE_EDGES[q], 0.35), lw=0,
                            hatch=WEDGE_HATCH[q]),
                      Line2D([], [], ls=WEDGE_STYLES[q], color=WEDGE_EDGES[q], lw=1.6)))
        else:
            h.append(Line2D([], [], ls=WEDGE_STYLES[q], color=WEDGE_EDGES[q], lw=1.2))
    labels = [f"$W_{q}$ (excluded from $O_{q}$)" for q in MODES]
    return h, labels


def log_levels(values, n=16, lo=None):
    """Geometric ladder of levels over the finite positive values."""
    v = values[np.isfinite(values) & (values > 0)]
    if v.size == 0:
        return []
    vmax = float(v.max())
    lo = lo or max(float(np.percentile(v, 0.5)), vmax * 1e-4)
    return list(np.geomspace(lo, vmax, n + 1)[:-1])


def run_label(s):
    noise = s["noise"] if s["noise"] == "zero" else f"{s['noise']}, $\\varepsilon$={s['eps']:g}"
    return f"{s['name']} ({noise}): {s['outcome']}"


# --------------------------------------------------------------------------
# Figure 4: single-barrier V, its saddle, single-barrier runs
# --------------------------------------------------------------------------

# viridis without its pale yellow end, which vanishes on white.
LEVEL_CMAP = ListedColormap(plt.get_cmap("viridis")(np.linspace(0.0, 0.82, 256)))
STABLE_COLOUR, UNSTABLE_COLOUR = "#1f77b4", "#6a3d9a"


def draw_direction_arrows(ax, cp, length, lw=1.6, start=0.3, alpha=1.0):
    """Stable direction: arrows pointing into the saddle; unstable: out.
    Each arrow spans start * length .. length from the saddle."""
    p = np.array(cp["position"], float)
    for key, inward, colour in (("stable_direction", True, STABLE_COLOUR),
                                ("unstable_direction", False, UNSTABLE_COLOUR)):
        if key not in cp:
            continue
        d = np.array(cp[key], float)
        n = np.linalg.norm(d)
        if n == 0:
            continue
        d = d / n
        for sign in (1, -1):
            near, far = p + sign * d * start * length, p + sign * d * length
            tail, head = (far, near) if inward else (near, far)
            ax.annotate("", xy=head, xytext=tail, zorder=9,
                        arrowprops=dict(arrowstyle="-|>", color=colour, lw=lw,
                                        alpha=alpha, mutation_scale=11,
                                        shrinkA=0, shrinkB=0))


def saddles(env):
    return [c for c in env["critical_points"]["single_barrier"] if c["kind"] == "saddle"]


def fmt_point(p, scale):
    """'(0.6008, 0)': coordinates below 1e-9 of the workspace size are 0."""
    return "(" + ", ".join("0" if abs(c) < 1e-9 * scale else f"{c:.4g}" for c in p) + ")"


def held_run(runs, sad):
    """The run the zoom is about: a single-barrier run with noise that did
    not reach the target and ended nearest the saddle (the paper's x_0^2,
    held there by the adversarial noise).  Noise-free runs that stopped at
    the saddle (started exactly on its stable manifold) count only when no
    noisy one did."""
    p = np.array(sad["position"], float)
    best, key = None, None
    for r in runs:
        if r["summary"]["outcome"] == "reached":
            continue
        a = r["arc"]
        k = (r["summary"]["noise"] == "zero",
             math.hypot(a["x1"][-1] - p[0], a["x2"][-1] - p[1]))
        if key is None or k < key:
            best, key = r, k
    return best


def saddle_window(env, held, sad):
    """Square window around the saddle framing the held run's second half."""
    p = np.array(sad["position"], float)
    half = 0.0
    if held is not None:
        arc = held["arc"]
        tail = slice(len(arc["t"]) // 2, None)  # the part spent near the saddle
        dev = np.abs(np.column_stack([arc["x1"][tail], arc["x2"][tail]]) - p)
        half = 2.5 * float(dev.max())
    half = min(max(half, 1e-4 * diagonal(env)), 0.05 * diagonal(env))
    return (p[0] - half, p[0] + half), (p[1] - half, p[1] + half)


def run_widths(n):
    """Later runs thinner, so an earlier run that shares their path (the
    noise-free saddle start and x_0^1 leave the saddle the same way) still
    shows as a border around them."""
    return [max(2.8 - 0.45 * i, 1.1) for i in range(n)]


def draw_starts(ax, runs, colours, marker=">", base=11):
    """Start markers; a start that coincides with an earlier one is drawn
    smaller on top, so coincident starts show as nested markers."""
    seen = []
    for i, (run, colour) in enumerate(zip(runs, colours)):
        p = (run["arc"]["x1"][0], run["arc"]["x2"][0])
        same = sum(1 for s in seen if math.isclose(s[0], p[0], abs_tol=1e-9) and
                   math.isclose(s[1], p[1], abs_tol=1e-9))
        seen.append(p)
        ax.plot(*p, marker, color=colour, mec="white", mew=0.8,
                ms=max(base - 3.5 * same, 4), zorder=7 + i)


def axes_fraction(ax, x, y):
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    return (np.asarray(x) - x0) / (x1 - x0), (np.asarray(y) - y0) / (y1 - y0)


def free_corners(ax, runs, avoid, size):
    """Corners of ax (in axes fraction) ordered by how few trajectory points
    and special points (target, saddle) their size x size box would cover."""
    w, h = size
    corners = {"lower left": (0.015, 0.02), "upper left": (0.015, 0.98 - h),
               "lower right": (0.985 - w, 0.02), "upper right": (0.985 - w, 0.98 - h)}
    xs = np.concatenate([r["arc"]["x1"] for r in runs] + [np.array([p[0] for p in avoid])])
    ys = np.concatenate([r["arc"]["x2"] for r in runs] + [np.array([p[1] for p in avoid])])
    fx, fy = axes_fraction(ax, xs, ys)
    npts = sum(len(r["arc"]["x1"]) for r in runs)
    weight = np.ones(fx.size)
    weight[npts:] = 1e6  # never cover the target or the saddle
    scores = []
    for name, (cx, cy) in corners.items():
        inside = (fx > cx - 0.02) & (fx < cx + w + 0.02) & (fy > cy - 0.02) & (fy < cy + h + 0.02)
        scores.append((float(weight[inside].sum()), name, (cx, cy, w, h)))
    scores.sort(key=lambda s: s[0])
    return [s[2] for s in scores]


def relative_axis(axis, origin, half, name, scale, fontsize=7):
    """Ticks at origin + k * step, labelled k * step in units of a power of
    ten named in the axis label: a 1e-3 window at 0.6 reads better as -1..1
    than as 0.5995...  Origins below 1e-9 * scale count as 0."""
    if abs(origin) < 1e-9 * scale:
        origin = 0.0
    exp = math.floor(math.log10(half)) if half > 0 else 0
    unit = 10.0 ** exp
    step = next(m * unit for m in (0.5, 1, 2, 5, 10) if half / (m * unit) <= 2.5)
    k = math.floor(half / step)
    axis.set_major_locator(FixedLocator([origin + i * step for i in range(-k, k + 1)]))
    axis.set_major_formatter(FuncFormatter(
        lambda v, _: f"{(v - origin) / unit:.3g}".replace("-", "\u2212")))
    shifted = f"({name} - {origin:.6g})" if origin else name
    axis.set_label_text(f"${shifted}/10^{{{exp}}}$", fontsize=fontsize)
    axis.labelpad = 1


def draw_saddle_zoom(ax, rect, env, runs, styles, widths, sad, held):
    (x0, x1), (y0, y1) = saddle_window(env, held, sad)
    ins = ax.inset_axes(rect)
    # The held run last, on top: it is what the zoom is about.
    order = sorted(range(len(runs)), key=lambda i: runs[i] is held)
    for i in order:
        arc, (colour, ls) = runs[i]["arc"], styles[i]
        ins.plot(arc["x1"], arc["x2"], ls, color=colour, zorder=4 + (runs[i] is held),
                 lw=1.3 if runs[i] is held else 1.0)
    # Hollow saddle marker so that the held oscillation shows through it;
    # the arrows start beyond the oscillation.
    ins.plot(*sad["position"], "o", mfc="none", mec="k", mew=1.3, ms=7, zorder=8)
    half = 0.5 * (x1 - x0)
    draw_direction_arrows(ins, sad, 0.95 * half, lw=1.2, start=0.55, alpha=0.85)
    ins.set_xlim(x0, x1)
    ins.set_ylim(y0, y1)
    ins.set_aspect("equal")
    ins.set_facecolor("white")
    ins.tick_params(labelsize=6.5, pad=1.5)
    relative_axis(ins.xaxis, sad["position"][0], half, "x_1", diagonal(env))
    relative_axis(ins.yaxis, sad["position"][1], half, "x_2", diagonal(env))
    ins.set_title(f"zoom on the saddle {fmt_point(sad['position'], diagonal(env))}",
                  fontsize=8, pad=3)
    ax.indicate_inset_zoom(ins, edgecolor="0.25", alpha=0.8)
    return ins


def draw_held_timeseries(ax, rect, runs, styles, widths, sad, held):
    """x2(t) - saddle: the held run oscillates in a band of width ~eps while
    a run without noise from the same start escapes along the unstable
    direction."""
    ins = ax.inset_axes(rect)
    p = np.array(sad["position"], float)
    d = np.array(sad.get("unstable_direction", [0.0, 1.0]), float)
    d = d / (np.linalg.norm(d) or 1.0)
    arc = held["arc"]
    tail = slice(len(arc["t"]) // 2, None)
    proj = lambda a: (a["x1"] - p[0]) * d[0] + (a["x2"] - p[1]) * d[1]  # noqa: E731
    amp = max(float(np.abs(proj(arc)[tail]).max()), 1e-9 * float(np.abs(p).max() + 1))
    for run, (colour, ls), lw in zip(runs, styles, widths):
        ins.plot(run["arc"]["t"], proj(run["arc"]), ls, color=colour,
                 lw=0.9 if run is held else 1.2)
    ins.axhline(0.0, color="0.4", lw=0.7, ls=":")
    ins.set_ylim(-2.2 * amp, 2.2 * amp)
    ins.set_xlim(0, float(arc["t"][-1]))
    ins.set_facecolor("white")
    ins.tick_params(labelsize=6.5, pad=1.5)
    ins.locator_params(axis="x", nbins=5)
    ins.set_xlabel("$t$", fontsize=7, labelpad=1)
    axis = "x_2" if abs(d[1]) > 0.999 else ("x_1" if abs(d[0]) > 0.999 else "")
    k = 1 if axis == "x_1" else 2
    relative_axis(ins.yaxis, 0.0, 2.2 * amp, f"(x_{k} - s_{k})" if axis else "x_u", 1.0)
    ins.set_title(f"{held['summary']['name']}: held at the saddle $s$ for "
                  f"$t \leq$ {float(arc['t'][-1]):g}", fontsize=8, pad=3)
    return ins


def grouped_legend(fig, groups, anchor_y=0.0, fontsize=8):
    """One column per group (lists of (handle, label)), padded with blanks:
    matplotlib fills legend columns top to bottom."""
    groups = [g for g in groups if g]
    rows = max(len(g) for g in groups)
    blank = Line2D([], [], ls="", marker="")
    handles, labels = [], []
    for g in groups:
        g = g + [(blank, "")] * (rows - len(g))
        handles += [h for h, _ in g]
        labels += [lab for _, lab in g]
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, anchor_y),
               ncol=len(groups), fontsize=fontsize, frameon=False,
               columnspacing=1.5, handlelength=2.6)


def plot_figure4(env, grid, runs, out_dir, dpi):
    single = [r for r in runs if r["summary"]["controller"] == "single-barrier"]
    if grid is None and not single:
        note("figure4.png skipped: no sets.csv and no single-barrier runs")
        return
    if grid is None:
        note("figure4.png: sets.csv absent, drawing without level sets of V")
    if not single:
        note("figure4.png: no runs with controller 'single-barrier'")
    styles = run_styles(len(single), RUN_COLOURS)
    widths = run_widths(len(single))
    fig, ax = workspace_axes(env, width=11.0)
    frame(ax, env)
    level_items = []
    if grid is not None:
        levels = log_levels(grid["V"], n=18)
        if levels:
            norm = LogNorm(levels[0], levels[-1])
            # V = 0 at the target: masked, as LogNorm cannot place it.
            positive = np.ma.masked_where(~(grid["V"] > 0), grid["V"])
            cs = ax.contour(grid["x1"], grid["x2"], positive, levels=levels,
                            cmap=LEVEL_CMAP, norm=norm,
                            linewidths=0.7, zorder=2)
            cb = fig.colorbar(cs, ax=ax, fraction=0.03, pad=0.015)
            ticks = [m * 10.0 ** k for k in range(-4, 6) for m in (1, 2, 5)
                     if levels[0] <= m * 10.0 ** k <= levels[-1]]
            cb.set_ticks(ticks)
            cb.set_ticklabels([f"{t:g}" for t in ticks])
            cb.minorticks_off()
            cb.set_label("$V$ (eq. 11) on the level sets, log scale", fontsize=9)
            cb.ax.tick_params(labelsize=8)
            level_items.append((Line2D([], [], color=LEVEL_CMAP(0.5), lw=0.8),
                                f"level sets of $V$ ({len(levels)}, log-spaced)"))
        # The level through the saddle separates the ways around the obstacle.
        fin = grid["V"][np.isfinite(grid["V"])]
        sv = sorted({s["value"] for s in saddles(env) if "value" in s
                     and fin.size and fin.min() < s["value"] < fin.max()})
        if sv:
            ax.contour(grid["x1"], grid["x2"], np.ma.masked_invalid(grid["V"]),
                       levels=sv, colors="0.15", linewidths=1.0,
                       linestyles="--", zorder=2)
            level_items.append((Line2D([], [], color="0.15", lw=1.0, ls="--"),
                                "level of $V$ through the saddle ($V$ = "
                                + ", ".join(f"{v:.3g}" for v in sv) + ")"))
    rings = draw_obstacles(ax, env)
    annotate_tiny_obstacles(ax, env)
    draw_target(ax, env)
    run_items = []
    for run, (colour, ls), lw in zip(single, styles, widths):
        arc = run["arc"]
        ax.plot(arc["x1"], arc["x2"], ls, color=colour, lw=lw, zorder=6)
        run_items.append((Line2D([], [], color=colour, ls=ls, lw=lw),
                          run_label(run["summary"])))
    draw_starts(ax, single, [c for c, _ in styles])
    arrow = 0.045 * (env["hi"][0] - env["lo"][0])
    for sad in saddles(env):
        ax.plot(*sad["position"], ls="", zorder=9, **CP_STYLE["saddle"])
        draw_direction_arrows(ax, sad, arrow)
    symbol_items = [(h, h.get_label()) for h in obstacle_handles(rings, env) + [target_handle()]]
    symbol_items.append((Line2D([], [], color="0.3", marker=">", mec="white", ls="",
                                ms=10), "start"))
    if saddles(env):
        symbol_items += [
            (Line2D([], [], ls="", **CP_STYLE["saddle"]), "saddle point of $V$"),
            (Line2D([], [], color=STABLE_COLOUR, marker=">", ls="-", lw=1.6, ms=6),
             "stable direction (into the saddle)"),
            (Line2D([], [], color=UNSTABLE_COLOUR, marker=">", ls="-", lw=1.6, ms=6),
             "unstable direction (out of it)")]
    held = held_run(single, saddles(env)[0]) if saddles(env) and single else None
    if held is not None:  # the zooms are about the run held at the saddle
        sad = saddles(env)[0]
        # Insets in the corners that cover the fewest trajectory points.
        lx, ly = env["hi"][0] - env["lo"][0], env["hi"][1] - env["lo"][1]
        side = 0.46
        size = (side * min(1.0, ly / lx), side * min(1.0, lx / ly))
        avoid = [env["target"], sad["position"]]
        corners = free_corners(ax, single, avoid, size)
        zoom_rect = corners[0]
        draw_saddle_zoom(ax, with_label_room(zoom_rect), env, single, styles, widths,
                         sad, held)
        w, h = size[0] * 1.15, size[1] * 0.55
        rest = [c for c in free_corners(ax, single, avoid, (w, h))
                if not overlaps(c, zoom_rect)]
        if rest:
            draw_held_timeseries(ax, with_label_room(rest[0]), single, styles,
                                 widths, sad, held)
    ax.set_title(f"Example 5.2 / Figure 4 ({env['name']}): single-barrier "
                 f"controller $u = -\\nabla V(y)$", fontsize=11)
    fig.tight_layout()
    grouped_legend(fig, [run_items + level_items, symbol_items], anchor_y=0.02)
    save(fig, out_dir, "figure4.png", dpi)


def with_label_room(rect, left=0.06, bottom=0.07, top=0.035):
    """Shrink an inset's box (axes fraction) so that its tick labels, axis
    labels (left, bottom) and title stay inside the main axes."""
    x, y, w, h = rect
    return (x + left, y + bottom, w - left, h - bottom - top)


def overlaps(a, b):
    ax0, ay0, aw, ah = a
    bx0, by0, bw, bh = b
    return ax0 < bx0 + bw and bx0 < ax0 + aw and ay0 < by0 + bh and by0 < ay0 + ah


# --------------------------------------------------------------------------
# Figure 5: regions O_1, O_2, sets of mode 1, hybrid runs by mode
# --------------------------------------------------------------------------

def shade(ax, grid, h, colour):
    """Fill {h <= 0} (h may be +-inf)."""
    plot_common.shade(ax, grid, finite(h), colour, SET_ALPHA, zorder=1)


def boundary(ax, grid, h, colour, style, width):
    plot_common.boundary(ax, grid, finite(h), colour, style, width, zorder=2)


def hysteresis_text(runs):
    vals = {}
    for r in runs:
        h = r["summary"].get("hysteresis")
        if h:
            vals[(h["mu"], h["lambda"], h.get("gamma"))] = None
    if not vals:
        return ""
    parts = []
    for mu, lam, gamma in vals:
        s = f"$\\mu$ = {mu:g}, $\\lambda$ = {lam:g}"
        if is_num(gamma):
            s += f", $\\gamma$ = {gamma:g}"
        parts.append(s)
    return "; ".join(parts)


def plot_figure5(env, grid, runs, out_dir, dpi):
    hybrid = [r for r in runs if r["summary"]["controller"] == "hybrid"]
    if grid is None and not hybrid:
        note("figure5.png skipped: no sets.csv and no hybrid runs")
        return
    if grid is None:
        note("figure5.png: sets.csv absent, drawing without V_1, C_c^1, D_c^1")
    if not hybrid:
        note("figure5.png: no runs with controller 'hybrid'")
    fig, ax = workspace_axes(env, width=11.0)
    set_items = []
    if grid is not None:
        shade(ax, grid, grid["hC1"], C_COLOUR)
        shade(ax, grid, grid["hD1"], D_COLOUR)
        boundary(ax, grid, grid["hC1"], C_EDGE, "solid", 1.2)
        boundary(ax, grid, grid["hD1"], D_EDGE, "dashed", 1.2)
        levels = log_levels(grid["V1"], n=14)
        if levels:
            ax.contour(grid["x1"], grid["x2"], np.ma.masked_invalid(grid["V1"]),
                       levels=levels, colors="0.35", linewidths=0.55, zorder=2)
        c = Patch(fc=C_COLOUR, alpha=SET_ALPHA)
        d = Patch(fc=D_COLOUR, alpha=SET_ALPHA)
        set_items += [
            (c, "$C_c^1$: flows enabled ($h_{C1} \\leq 0$)"),
            (d, "$D_c^1$: jumps enabled ($h_{D1} \\leq 0$)"),
            ((c, d), "$C_c^1 \\cap D_c^1$ (overlap)"),
            (Line2D([], [], color=C_EDGE, lw=1.2), "$\\partial C_c^1$"),
            (Line2D([], [], color=D_EDGE, lw=1.2, ls="--"), "$\\partial D_c^1$"),
            (Line2D([], [], color="0.35", lw=0.6),
             f"level sets of $V_1$ ({len(levels)}, log-spaced)")]
    draw_wedges(ax, env, fill=True, label=True)
    set_items += list(zip(*wedge_handles(fill=True)))
    rings = draw_obstacles(ax, env)
    annotate_tiny_obstacles(ax, env)
    draw_target(ax, env)
    run_items = []
    dashes = ("-", "--", "-.", ":")
    markers = "o^sDv"
    for i, run in enumerate(hybrid):
        arc, s = run["arc"], run["summary"]
        ls, mk = dashes[i % len(dashes)], markers[i % len(markers)]
        mode_coloured_path(ax, arc, MODE_COLOURS, linewidths=1.8, linestyles=ls,
                           zorder=6, capstyle="round")
        # Starts larger than the jump marker: a jump at t = 0 is common.
        ax.plot(arc["x1"][0], arc["x2"][0], mk, color=MODE_COLOURS[arc["q"][0]],
                mec="white", ms=max(13 - 2 * i, 8), zorder=7 + i)
        jr = jump_rows(arc)
        ax.plot(arc["x1"][jr], arc["x2"][jr], "D", mfc="gold", mec="k",
                ms=5.5, mew=1.0, ls="", zorder=12)
        njump = len(jr)
        run_items.append((Line2D([], [], color="0.45", ls=ls, lw=1.8, marker=mk,
                                 mec="white", ms=8),
                          f"{run_label(s)}\n    $q_0$ = {arc['q'][0]}, "
                          f"{njump} jump{'s' if njump != 1 else ''}"))
    symbol_items = []
    if hybrid:
        symbol_items += [(Line2D([], [], color=MODE_COLOURS[q], lw=2.2),
                          f"trajectory while $q = {q}$") for q in MODES]
        symbol_items.append((Line2D([], [], marker="D", mfc="gold", mec="k", ms=6, ls=""),
                             "jump (mode switch)"))
        symbol_items.append((Line2D([], [], marker="o", color="0.45", mec="white", ms=9,
                                    ls=""), "start (marker per run, colour = $q_0$)"))
    symbol_items += [(h, h.get_label()) for h in obstacle_handles(rings, env) + [target_handle()]]
    frame(ax, env)
    hyst = hysteresis_text(hybrid)
    ax.set_title(f"Example 5.2 / Figure 5 ({env['name']}): hybrid controller"
                 + (f", {hyst}" if hyst else ""), fontsize=11)
    fig.tight_layout()
    grouped_legend(fig, [set_items, run_items, symbol_items], anchor_y=0.02)
    save(fig, out_dir, "figure5.png", dpi)


# --------------------------------------------------------------------------
# map.png: any environment
# --------------------------------------------------------------------------

def validity_text(env, width=110):
    if env["valid"]:
        return "hybrid construction: valid", "#2e7d32"
    lines = ["hybrid construction: refused"]
    for r in env["reasons"] or ["(no reason given)"]:
        lines += textwrap.wrap(r, width, initial_indent="- ", subsequent_indent="  ")
    return "\n".join(lines), "#b71c1c"


def label_starts(ax, env):
    """Starts as the paper's vehicle marker, each labelled.  Labels are
    placed greedily: the first candidate offset whose box stays inside the
    axes and clear of the labels and markers placed so far; labels of
    crowded starts get a leader line."""
    starts = env["starts"]
    if not starts:
        return
    for s in starts:
        ax.plot(*s["position"], ">", color="#1565c0", mec="white", ms=10, zorder=9)
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    ax_box = ax.get_window_extent(renderer)
    to_px = ax.transData.transform
    taken = []  # display-space boxes (x0, y0, x1, y1)
    r = 6 * fig.dpi / 72.0  # marker half-size in pixels
    # Other starts' markers count with a margin, so that a label does not
    # sit closer to a neighbour than to its own start.
    start_boxes = []
    for s in starts:
        x, y = to_px(s["position"])
        start_boxes.append((x - 2 * r, y - 2 * r, x + 2 * r, y + 2 * r))
    for tp in ([env["target"]] + [c["position"] for c in
                                  env["critical_points"]["single_barrier"]]):
        x, y = to_px(tp)
        taken.append((x - r, y - r, x + r, y + r))
    dirs = [(1, 0.6), (1, -1.6), (-1, 0.6), (-1, -1.6), (0, 1.6), (0, -2.8)]
    candidates = [(k * dx, k * dy) for k in (1, 2.5, 4) for dx, dy in dirs]
    for i, s in enumerate(starts):
        others = taken + [b for k, b in enumerate(start_boxes) if k != i]
        best = None
        for n, (dx, dy) in enumerate(candidates):
            ha = "left" if dx > 0 else ("right" if dx < 0 else "center")
            t = ax.annotate(s["name"], s["position"], xytext=(8 * dx, 6 * dy),
                            textcoords="offset points", ha=ha, va="center",
                            fontsize=8, color="#0d47a1", zorder=10,
                            bbox=dict(boxstyle="round,pad=0.1", fc="white",
                                      ec="none", alpha=0.8))
            bb = t.get_window_extent(renderer)
            box = (bb.x0, bb.y0, bb.x1, bb.y1)
            inside = (box[0] >= ax_box.x0 and box[2] <= ax_box.x1 and
                      box[1] >= ax_box.y0 and box[3] <= ax_box.y1)
            hits = sum(1 for o in others if box[0] < o[2] and o[0] < box[2] and
                       box[1] < o[3] and o[1] < box[3])
            score = hits + (0 if inside else 100) + 0.01 * n
            if best is None or score < best[0]:
                if best is not None:
                    best[1].remove()
                best = (score, t, box, n)
            else:
                t.remove()
            if hits == 0 and inside:
                break
        _, t, box, n = best
        if n >= len(dirs):  # pushed out of the first ring: add a leader line
            t.remove()
            dx, dy = candidates[n]
            ha = "left" if dx > 0 else ("right" if dx < 0 else "center")
            ax.annotate(s["name"], s["position"], xytext=(8 * dx, 6 * dy),
                        textcoords="offset points", ha=ha, va="center",
                        fontsize=8, color="#0d47a1", zorder=10,
                        bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none",
                                  alpha=0.8),
                        arrowprops=dict(arrowstyle="-", color="#0d47a1", lw=0.6,
                                        shrinkA=0, shrinkB=4))
        taken.append(box)


def plot_map(env, out_dir, dpi):
    fig, ax = workspace_axes(env, width=10.0)
    draw_bounds(ax, env)
    draw_wedges(ax, env, fill=False, lw=0.9)
    rings = draw_obstacles(ax, env)
    draw_target(ax, env, size=12)
    kinds = {}
    for c in env["critical_points"]["single_barrier"]:
        kinds[c["kind"]] = kinds.get(c["kind"], 0) + 1
        ax.plot(*c["position"], ls="", zorder=11, **CP_STYLE[c["kind"]])
    frame(ax, env, pad=0.02)
    wh, wl = wedge_handles(fill=False)
    handles = [Line2D([], [], color="k", lw=1.2)] + obstacle_handles(rings, env) + wh
    labels = ["workspace bounds"] + [h.get_label() for h in obstacle_handles(rings, env)] + wl
    handles.append(target_handle())
    labels.append("target")
    for kind in CP_KINDS:
        if kind in kinds:
            handles.append(Line2D([], [], ls="", **CP_STYLE[kind]))
            labels.append(f"{kind} of $V$ ({kinds[kind]})")
    if env["starts"]:
        handles.append(Line2D([], [], marker=">", color="#1565c0", mec="white",
                              ls="", ms=10))
        labels.append("start")
    title = f"Environment {env['name']}"
    if env["file"]:
        title += f"  ({env['file']})"
    ax.set_title(title, fontsize=11)
    text, colour = validity_text(env)
    ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.01, 1.0),
              fontsize=8, borderaxespad=0.0)
    fig.tight_layout()
    label_starts(ax, env)  # after the layout: placement is in display space
    # The validity box goes under the axes, left-aligned with them.
    # Under the x-axis label, left-aligned with the axes (positions are
    # final after the layout, and bbox_inches="tight" only crops).
    fig.canvas.draw()
    label_box = ax.xaxis.label.get_window_extent(fig.canvas.get_renderer())
    y = ax.transAxes.inverted().transform((0.0, label_box.y0 - 10 * fig.dpi / 72))[1]
    ax.text(0.0, y, text, transform=ax.transAxes, ha="left", va="top",
            fontsize=8.5, color=colour, family="monospace",
            bbox=dict(boxstyle="round,pad=0.4", fc="white", ec=colour))
    save(fig, out_dir, "map.png", dpi)


# --------------------------------------------------------------------------

def parse_args(argv):
    return make_parser(
        PROG,
        description="Plot Example 5.2's Figures 4 and 5 and a map of the "
                    "environment from a result directory into RESULT_DIR/figures/.",
        epilog="Required: env.json (hybridbench check-env --json). Optional: "
               "sets.csv (hybridbench sets), runs/<name>/{arc.csv,summary.json}.",
        dir_help="directory with env.json (and sets.csv, runs/)").parse_args(argv)


def run(args):
    result_dir = args.result_dir
    check_result_dir(result_dir)
    # A 3-D map (check-env's JSON has dimension 3): its 3-D view and section (plot_3d.py).
    raw = read_json(result_dir / "env.json")
    if plot_3d.is_3d(raw):
        env = plot_3d.load_env3d(result_dir / "env.json", raw)
        plot_3d.plot_map3d(env, figures_dir(result_dir), args.dpi)
        return
    # Load everything before drawing so a malformed input fails fast (and
    # plot_common.main renames the figures into place only when all are drawn).
    env = load_env(result_dir / "env.json", raw)
    sets_path = result_dir / "sets.csv"
    grid = load_sets(sets_path, SETS_COLUMNS) if present(sets_path) else None
    runs = load_runs(result_dir, load_run)
    if grid is None:
        note(f"{sets_path} absent: no level sets or C/D shading")
    out_dir = figures_dir(result_dir)
    plot_figure4(env, grid, runs, out_dir, args.dpi)
    plot_figure5(env, grid, runs, out_dir, args.dpi)
    plot_map(env, out_dir, args.dpi)


def main(argv=None):
    return plot_common.main(PROG, parse_args, run, argv)


if __name__ == "__main__":
    sys.exit(main())
