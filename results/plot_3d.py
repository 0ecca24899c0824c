"""Figures of 3-D maps for plot_suite.py (and check-env's 3-D JSON); not a
script itself.

  trajectories3d_<env>.png  the selected arcs of every contender in a 3-D view
                            (matplotlib's mplot3d), obstacles drawn as
                            surfaces, the saddles of the single-barrier V as
                            white circles, the target as a cross; one panel
                            per noise model and eps.
  section3d_<env>.png       the plane through the target and the first saddle
                            (spanned by target -> saddle and the saddle's first
                            unstable direction), sampled by the C++ report
                            (envs/<env>.json "section"): the obstacles' cut,
                            the single-barrier V's level sets with the saddle,
                            and for each mode q the hybrid controller's flow
                            set C_c^q and jump set D_c^q computed from V_1, V_2
                            and (mu, lambda) as Figures 4 and 5 of the paper
                            draw them in the plane, with the saddle starts'
                            arcs projected onto the plane.

Every input is checked by load_env3d (InputError naming the file and key).
Runs on Debian's /usr/bin/python3 (matplotlib 3.6, numpy).
"""

import math
import warnings

import numpy as np
from matplotlib.lines import Line2D
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: F401  (registers 3d)

import plot_common
from plot_common import (C_COLOUR, D_COLOUR, C_EDGE, D_EDGE, MAX_COORDINATE, MAX_SIZE,
                         InputError, is_coordinate, is_num, is_size, read_json, shown)

# The section's grids mark the outside of the workspace as NaN; contour() says so once per call.
warnings.filterwarnings("ignore", message="Warning: converting a masked element to nan.")

OBSTACLE_FACE, OBSTACLE_EDGE = "0.6", "0.25"
WALL_FACE = "#b2abd2"
SADDLE_STYLE = dict(marker="o", mfc="white", mec="k", mew=1.4, ms=8)


def _vec(v, n, path, key):
    if not (isinstance(v, list) and len(v) == n and all(is_coordinate(x) for x in v)):
        raise InputError(path, f"key '{key}' is not a list of {n} numbers in "
                         f"[-{MAX_COORDINATE:g}, {MAX_COORDINATE:g}]")
    return np.array(v, float)


def _get(obj, key, path, where, kind=dict):
    """obj[key] (an empty `kind` when absent or null), checked to be a `kind`."""
    v = obj.get(key)
    if v is None:
        return kind()
    if not isinstance(v, kind):
        what = "an object" if kind is dict else "a list"
        raise InputError(path, f"key '{where}{key}' is not {what}")
    return v


def _size(o, key, path, where):
    v = o.get(key)
    if not is_size(v):
        raise InputError(path, f"key '{where}{key}' must be a number in (0, {MAX_SIZE:g}], "
                         f"got {shown(v)}")
    return float(v)


def _obstacle(o, path, where):
    """One 3-D obstacle, with the fields draw_obstacle uses checked."""
    if not isinstance(o, dict) or o.get("type") not in (
            "sphere", "box", "cylinder", "capsule", "mesh"):
        raise InputError(path, f"key '{where}type' is not a 3-D obstacle type")
    out = {"type": o["type"], "name": o.get("name"),
           "center": _vec(o.get("center"), 3, path, f"{where}center"),
           "quaternion": _vec(o.get("quaternion"), 4, path, f"{where}quaternion")}
    if not np.linalg.norm(out["quaternion"]) > 0:
        raise InputError(path, f"key '{where}quaternion' is zero")
    kind = o["type"]
    if kind in ("sphere", "cylinder", "capsule"):
        out["radius"] = _size(o, "radius", path, where)
    if kind in ("cylinder", "capsule"):
        out["length"] = _size(o, "length", path, where)
    if kind == "box":
        out["half_extents"] = _vec(o.get("half_extents"), 3, path, f"{where}half_extents")
    if kind == "mesh":
        verts = _get(o, "vertices", path, where, list)
        out["vertices"] = [_vec(v, 3, path, f"{where}vertices[{i}]") for i, v in enumerate(verts)]
        tris = _get(o, "triangles", path, where, list)
        for i, t in enumerate(tris):
            if not (isinstance(t, list) and len(t) == 3 and
                    all(isinstance(k, int) and 0 <= k < len(verts) for k in t)):
                raise InputError(path, f"key '{where}triangles[{i}]' is not 3 vertex indices")
        out["triangles"] = tris
    return out


def _grid(section, key, nv, nu, path):
    rows = section.get(key)
    if not (isinstance(rows, list) and len(rows) == nv):
        raise InputError(path, f"key 'section.{key}' is not {nv} rows")
    out = np.full((nv, nu), np.nan)
    for j, r in enumerate(rows):
        if not (isinstance(r, list) and len(r) == nu):
            raise InputError(path, f"key 'section.{key}[{j}]' is not {nu} values")
        for i, v in enumerate(r):
            if v is not None:
                if not is_num(v):
                    raise InputError(path, f"key 'section.{key}[{j}][{i}]' is not a number")
                out[j, i] = v
    return out


def _axis(s, key, path):
    v = _get(s, key, path, "section.", list)
    if len(v) < 3 or not all(is_coordinate(x) for x in v):
        raise InputError(path, f"key 'section.{key}' is not a list of >= 3 coordinates")
    return np.array(v, float)


def is_3d(raw):
    return isinstance(raw, dict) and raw.get("dimension") == 3


def load_env3d(path, raw=None):
    """A 3-D map report (experiment/env_report3d.hpp) as a dict of arrays;
    `raw` is the file's JSON when the caller has read it already."""
    e = read_json(path) if raw is None else raw
    if not is_3d(e):
        raise InputError(path, "not a 3-D map report (dimension != 3)")
    b = _get(e, "bounds", path, "")
    env = {"name": e["name"] if isinstance(e.get("name"), str) else path.stem,
           "dimension": 3,
           "lo": _vec(b.get("lo"), 3, path, "bounds.lo"),
           "hi": _vec(b.get("hi"), 3, path, "bounds.hi"),
           "target": _vec(e.get("target"), 3, path, "target"),
           "obstacles": [_obstacle(o, path, f"obstacles[{i}].")
                         for i, o in enumerate(_get(e, "obstacles", path, "", list))],
           "walls": _get(e, "walls", path, ""),
           "starts": []}
    if not np.all(env["hi"] > env["lo"]):
        raise InputError(path, "key 'bounds' is empty (hi must exceed lo)")
    hyst = _get(e, "hysteresis", path, "")
    env["hysteresis"] = {"mu": 2.0, "lambda": 0.7}  # when the report has none
    for k in env["hysteresis"]:
        if k in hyst:
            env["hysteresis"][k] = _size(hyst, k, path, "hysteresis.")
    for i, st in enumerate(_get(e, "starts", path, "", list)):
        if isinstance(st, dict):
            env["starts"].append({"name": st.get("name"), "position": _vec(
                st.get("position"), 3, path, f"starts[{i}].position")})
    cps = _get(_get(e, "critical_points", path, ""), "single_barrier", path,
               "critical_points.", list)
    env["saddles"] = [_vec(c.get("position"), 3, path, f"critical_points.single_barrier[{i}]"
                           ".position")
                      for i, c in enumerate(cps)
                      if isinstance(c, dict) and c.get("kind") == "saddle"]
    s = e.get("section")
    env["section"] = None
    if isinstance(s, dict):
        axes = _get(s, "axes", path, "section.", list)
        if len(axes) != 2:
            raise InputError(path, "key 'section.axes' is not two axes")
        u, v = _axis(s, "u", path), _axis(s, "v", path)
        env["section"] = {
            "origin": _vec(s.get("origin"), 3, path, "section.origin"),
            "a": _vec(axes[0], 3, path, "section.axes[0]"),
            "b": _vec(axes[1], 3, path, "section.axes[1]"),
            "u": u, "v": v,
            **{k: _grid(s, k, v.size, u.size, path) for k in ("V", "V_1", "V_2", "clearance")}}
    return env


# --------------------------------------------------------------------------
# 3-D obstacles
# --------------------------------------------------------------------------

def rotation(q):
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _surface(ax, pts, shape, colour, alpha):
    X, Y, Z = (pts[:, k].reshape(shape) for k in range(3))
    ax.plot_surface(X, Y, Z, color=colour, alpha=alpha, linewidth=0, shade=True)


def _box_faces(h):
    c = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * h
    idx = ((0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5))
    return c, idx


def draw_obstacle(ax, o, colour=OBSTACLE_FACE, alpha=0.55):
    c = np.array(o["center"], float)
    R = rotation(np.array(o["quaternion"], float))
    kind = o["type"]
    if kind == "sphere" or kind == "capsule" or kind == "cylinder":
        r = o["radius"]
        half = 0.5 * o.get("length", 0.0)
        th, ph = np.meshgrid(np.linspace(0, 2 * np.pi, 24), np.linspace(0, np.pi, 13))
        if kind == "sphere":
            local = np.stack([r * np.cos(th) * np.sin(ph), r * np.sin(th) * np.sin(ph),
                              r * np.cos(ph)], -1).reshape(-1, 3)
        elif kind == "cylinder":
            zz = np.linspace(-half, half, 13)[:, None] * np.ones_like(th)
            local = np.stack([r * np.cos(th), r * np.sin(th), zz], -1).reshape(-1, 3)
        else:  # capsule: a sphere split at its equator and pulled apart by the length
            zs = r * np.cos(ph)
            zz = zs + np.where(zs >= 0, half, -half)
            local = np.stack([r * np.cos(th) * np.sin(ph), r * np.sin(th) * np.sin(ph),
                              zz], -1).reshape(-1, 3)
        _surface(ax, c + local @ R.T, th.shape, colour, alpha)
        return
    if kind == "box":
        corners, idx = _box_faces(np.array(o["half_extents"], float))
        world = c + corners @ R.T
        faces = [[world[i] for i in f] for f in idx]
    else:  # mesh
        v = np.array(o["vertices"], float).reshape(-1, 3)
        world = c + v @ R.T
        faces = [[world[i] for i in t] for t in o["triangles"]]
    ax.add_collection3d(Poly3DCollection(faces, facecolor=colour, edgecolor=OBSTACLE_EDGE,
                                         linewidths=0.2, alpha=alpha))


def frame3d(ax, env):
    lo, hi = env["lo"], env["hi"]
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_zlim(lo[2], hi[2])
    ax.set_box_aspect(tuple(hi - lo))
    ax.set_xlabel("x (m)", fontsize=8)
    ax.set_ylabel("y (m)", fontsize=8)
    ax.set_zlabel("z (m)", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.view_init(elev=24, azim=-62)


def draw_map3d(ax, env):
    for o in env["obstacles"]:
        draw_obstacle(ax, o)
    for s in env["saddles"]:
        ax.plot([s[0]], [s[1]], [s[2]], ls="", zorder=7, **SADDLE_STYLE)
    t = env["target"]
    ax.plot([t[0]], [t[1]], [t[2]], "x", color="k", ms=10, mew=2.5)
    frame3d(ax, env)


def plot_trajectories3d(env_name, env, arcs, keys, colours, contenders, outcome_style,
                        out_dir, dpi, metadata, safe_name):
    import matplotlib.pyplot as plt
    ncols = min(len(keys), 2 if len(keys) <= 4 else 3)
    nrows = math.ceil(len(keys) / ncols)
    fig = plt.figure(figsize=(6.2 * ncols, 5.2 * nrows + 0.8))
    for k, (noise, eps) in enumerate(keys):
        ax = fig.add_subplot(nrows, ncols, k + 1, projection="3d")
        draw_map3d(ax, env)
        sel = [a for a in arcs if a["noise"] == noise and a["eps"] == eps]
        for a in sel:
            c = colours.get(a["contender"], "0.3")
            ax.plot(a["x1"], a["x2"], a["x3"], "-", color=c, lw=1.6, alpha=0.9)
            ax.plot([a["x1"][0]], [a["x2"][0]], [a["x3"][0]], "o", color="k", ms=2.5)
            ax.plot([a["x1"][-1]], [a["x2"][-1]], [a["x3"][-1]], ls="", color=c, mec="k",
                    mew=0.6, **outcome_style(a["outcome"]))
        ax.set_title(f"noise {noise}, $\\varepsilon$ = {eps:g} "
                     f"({len({a['start'] for a in sel})} start(s))", fontsize=10)
    drawn = {a["contender"] for a in arcs}
    handles = [Line2D([], [], color=colours.get(c, "0.3"), lw=2, label=c)
               for c in contenders if c in drawn]
    handles += [Line2D([], [], ls="", label="saddle of V", **SADDLE_STYLE),
                Line2D([], [], marker="x", color="k", ls="", mew=2, label="target")]
    fig.suptitle(f"{env_name}: trajectories in 3-D of every contender from the same starts",
                 fontsize=12)
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 5), fontsize=8,
               frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    name = f"trajectories3d_{safe_name(env_name)}.png"
    plot_common.save(fig, out_dir, name, dpi, metadata)
    return name


# --------------------------------------------------------------------------
# The section through target and saddle, with C_c^q and D_c^q
# --------------------------------------------------------------------------

def project(section, pts):
    d = pts - section["origin"]
    return d @ section["a"], d @ section["b"]


def _levels(V, n=14):
    f = V[np.isfinite(V)]
    if f.size == 0:
        return []
    lo, hi = max(f.min(), 1e-6), np.percentile(f, 97)
    return np.unique(np.geomspace(lo, max(hi, lo * 1.01), n))


def _obstacle_cut(ax, s):
    U, W = np.meshgrid(s["u"], s["v"])
    ax.contourf(U, W, np.where(np.isfinite(s["clearance"]), s["clearance"], np.nan),
                levels=[-1e9, 0], colors=[OBSTACLE_FACE], zorder=3)
    ax.contour(U, W, s["clearance"], levels=[0], colors=[OBSTACLE_EDGE], linewidths=1.0, zorder=3)


def _mark(ax, env, s):
    tu, tv = project(s, env["target"][None, :])
    ax.plot(tu, tv, "x", color="k", ms=10, mew=2.5, zorder=8)
    for p in env["saddles"]:
        pu, pv = project(s, p[None, :])
        ax.plot(pu, pv, ls="", zorder=8, **SADDLE_STYLE)
    ax.set_aspect("equal")
    ax.set_xlabel("along target → saddle (m)", fontsize=8)
    ax.set_ylabel("along the saddle's unstable direction (m)", fontsize=8)
    ax.tick_params(labelsize=7)


def _arcs(ax, s, arcs, colours, scale):
    for a in arcs:
        pts = np.stack([a["x1"], a["x2"], a["x3"]], -1)
        u, v = project(s, pts)
        ax.plot(u, v, "-", color=colours.get(a["contender"], "0.3"), lw=1.2, alpha=0.9,
                zorder=6)


def plot_section3d(env_name, env, arcs, colours, contenders, out_dir, dpi, metadata, safe_name):
    import matplotlib.pyplot as plt
    s = env["section"]
    if s is None:
        return None
    mu, lam = env["hysteresis"]["mu"], env["hysteresis"]["lambda"]
    U, W = np.meshgrid(s["u"], s["v"])
    fig, axes = plt.subplots(1, 3, figsize=(17, 5.4))
    ax = axes[0]
    _obstacle_cut(ax, s)
    ax.contour(U, W, s["V"], levels=_levels(s["V"]), colors="0.35", linewidths=0.6, zorder=2)
    _arcs(ax, s, [a for a in arcs if a["contender"] == "single-barrier"], colours, 1)
    _mark(ax, env, s)
    ax.set_title("single-barrier V: level sets, saddle, its arcs", fontsize=10)
    for q, ax in ((1, axes[1]), (2, axes[2])):
        Vq, Vo = s[f"V_{q}"], s[f"V_{3 - q}"]
        finite_q, finite_o = np.isfinite(Vq), np.isfinite(Vo)
        # D_c^q = {V_q >= (mu - lambda) V_q'}, C_c^q = {V_q <= mu V_q'} (two modes), with
        # V = +inf inside W_q: there the mode must jump (D) and cannot flow (not C).
        inD = np.where(finite_q & finite_o, Vq >= (mu - lam) * Vo, ~finite_q & finite_o)
        inC = np.where(finite_q & finite_o, Vq <= mu * Vo, finite_q)
        ok = np.isfinite(s["clearance"]) & (s["clearance"] > 0)
        ax.contourf(U, W, np.where(ok, inC, np.nan).astype(float), levels=[0.5, 1.5],
                    colors=[C_COLOUR], alpha=0.3, zorder=1)
        ax.contourf(U, W, np.where(ok, inD, np.nan).astype(float), levels=[0.5, 1.5],
                    colors=[D_COLOUR], alpha=0.3, zorder=1)
        ax.contour(U, W, np.where(ok, inC, np.nan).astype(float), levels=[0.5], colors=[C_EDGE],
                   linewidths=1.2, zorder=2)
        ax.contour(U, W, np.where(ok, inD, np.nan).astype(float), levels=[0.5], colors=[D_EDGE],
                   linewidths=1.2, linestyles="--", zorder=2)
        ax.contour(U, W, Vq, levels=_levels(Vq), colors="0.45", linewidths=0.5, zorder=2)
        ax.contourf(U, W, np.where(ok & ~finite_q, 1.0, np.nan), levels=[0.5, 1.5],
                    colors=[WALL_FACE], zorder=3)
        _obstacle_cut(ax, s)
        _arcs(ax, s, [a for a in arcs if a["contender"] == "hybrid"], colours, 1)
        _mark(ax, env, s)
        ax.set_title(f"mode q = {q}: $C_c^{q}$ (blue), $D_c^{q}$ (orange), wall $W_{q}$ (violet)",
                     fontsize=10)
    handles = [Line2D([], [], color=colours.get(c, "0.3"), lw=2, label=c)
               for c in contenders if c in ("hybrid", "single-barrier")]
    handles += [Line2D([], [], ls="", label="saddle of V", **SADDLE_STYLE)]
    fig.suptitle(f"{env_name}: the section through the target and the saddle "
                 f"($\\mu$ = {mu:g}, $\\lambda$ = {lam:g})", fontsize=12)
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 0.95))
    name = f"section3d_{safe_name(env_name)}.png"
    plot_common.save(fig, out_dir, name, dpi, metadata)
    return name


def plot_map3d(env, out_dir, dpi, metadata=None):
    """map.png of a 3-D map: the obstacles in a 3-D view (the blocking walls W_q, which reach
    beyond the workspace, only in the section figure), the saddles of V, the target and the
    named starts; and, beside it, the section through the
    target and the saddle with V's level sets (section.png draws C_c^q and D_c^q)."""
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(13, 5.6))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    draw_map3d(ax, env)
    for s in env.get("starts", []):
        p = s["position"]
        ax.plot([p[0]], [p[1]], [p[2]], ">", color="#1565c0", ms=7)
    ax.set_title(f"Environment {env['name']} (3-D): {len(env['obstacles'])} obstacle(s), "
                 f"{len(env['saddles'])} saddle(s) of V", fontsize=10)
    s = env["section"]
    if s is not None:
        ax2 = fig.add_subplot(1, 2, 2)
        _obstacle_cut(ax2, s)
        U, W = np.meshgrid(s["u"], s["v"])
        ax2.contour(U, W, s["V"], levels=_levels(s["V"]), colors="0.35", linewidths=0.6)
        _mark(ax2, env, s)
        ax2.set_title("section through the target and the saddle: level sets of V", fontsize=10)
    fig.tight_layout()
    plot_common.save(fig, out_dir, "map.png", dpi, metadata)
    if s is not None:
        plot_section3d(env["name"], env, [], {}, [], out_dir, dpi, metadata,
                       lambda n: "".join(c if c.isalnum() or c in "-_." else "_" for c in n))
