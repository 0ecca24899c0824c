"""Helpers shared by the plotting scripts in results/ (plot_example51.py,
plot_env.py and plot_suite.py); not a script itself.

It holds what the scripts do the same way:

  - the command line: the RESULT_DIR / --dpi parser, main() with its one-line
    "PROG: error: ..." report, note() for "PROG: note: ..." on stderr;
  - input loading and validation, raising InputError with a message that
    names the file (and key): CSV headers and all-numeric CSVs, JSON files
    and typed keys (need), the grid of sets.csv, the runs/<name>/ directories
    with their arc.csv and summary.json;
  - CSV rows read as text (read_rows) and cells parsed with errors that
    name file, line and column (cell_float, cell_int);
  - drawing helpers: the flow / jump set colours, shading and boundaries of
    {h <= 0}, the mode-coloured trajectory, jump rows, run styles, and
    saving a figure.

Importing it selects matplotlib's headless Agg backend, so import it before
matplotlib.pyplot.  The scripts run on Debian's /usr/bin/python3
(matplotlib 3.6, numpy).
"""

import argparse
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: never try to open a display

import matplotlib.pyplot as plt  # noqa: E402  (must follow use("Agg"))
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

MODES = (1, 2)  # the logic variable q of both examples
ARC_COLUMNS = ("t", "j", "x1", "x2", "q", "y1", "y2", "e1", "e2")

# Flow / jump sets are blue and orange, so that their overlap reads as a
# third (brown) colour; everything drawn on top avoids those two hues.
C_COLOUR, D_COLOUR = "#3b75af", "#ef8a3c"
C_EDGE, D_EDGE = "#1f4e79", "#b35806"


class InputError(Exception):
    """A required input is missing or malformed; the message names the file."""


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

def note(prog, msg):
    print(f"{prog}: note: {msg}", file=sys.stderr)


def make_parser(prog, description, epilog, dir_help):
    """Parser for `PROG [--dpi DPI] RESULT_DIR`."""
    p = argparse.ArgumentParser(prog=prog, description=description, epilog=epilog)
    p.add_argument("result_dir", metavar="RESULT_DIR", type=Path, help=dir_help)
    p.add_argument("--dpi", type=int, default=150, help="PNG resolution (default 150)")
    return p


def main(prog, parse_args, run, argv=None, status=1, prefix="error: "):
    """Parse, run, and report an InputError as one line on stderr,
    "PROG: PREFIX<message>", returning `status` (plot_suite.py uses exit 2
    and no prefix, so that its line reads "plot_suite: FILE: reason")."""
    args = parse_args(argv)
    try:
        run(args)
    except InputError as exc:
        print(f"{prog}: {prefix}{exc}", file=sys.stderr)
        return status
    return 0


def check_result_dir(result_dir):
    if not result_dir.is_dir():
        raise InputError(f"{result_dir}: not a directory")


def figures_dir(result_dir):
    """RESULT_DIR/figures/, created if needed."""
    out_dir = result_dir / "figures"
    out_dir.mkdir(exist_ok=True)
    return out_dir


# --------------------------------------------------------------------------
# Input loading and validation
# --------------------------------------------------------------------------

def read_header(path, columns=()):
    """The CSV's column names, checked to include `columns`."""
    if not path.is_file():
        raise InputError(f"{path}: missing")
    with path.open(newline="") as f:
        header = next(csv.reader(f), None)
    if not header:
        raise InputError(f"{path}: empty file")
    header = [h.strip() for h in header]
    missing = [c for c in columns if c not in header]
    if missing:
        raise InputError(f"{path}: header lacks column(s) {', '.join(missing)}")
    return header


def read_numeric_csv(path, columns):
    """All-numeric CSV -> {column: float array}; extra columns are ignored.
    'inf' / '-inf' / 'nan' are accepted (sets.csv uses them)."""
    header = read_header(path, columns)
    try:
        # loadtxt (C parser in numpy >= 1.23) because arcs can be long.
        data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2,
                          usecols=[header.index(c) for c in columns])
    except ValueError as exc:
        raise InputError(f"{path}: malformed numeric data ({exc})") from None
    if data.shape[0] == 0:
        raise InputError(f"{path}: no data rows")
    return {c: data[:, i] for i, c in enumerate(columns)}


def read_json(path):
    if not path.is_file():
        raise InputError(f"{path}: missing")
    try:
        with path.open() as f:
            return json.load(f)
    except (OSError, ValueError) as exc:
        raise InputError(f"{path}: malformed JSON ({exc})") from None


def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def is_point(v):
    return (isinstance(v, list) and len(v) == 2 and all(is_num(c) for c in v)
            and all(math.isfinite(c) for c in v))


KINDS = {  # kind name for need() -> check of the value
    "num": is_num,
    "str": lambda v: isinstance(v, str),
    "bool": lambda v: isinstance(v, bool),
    "dict": lambda v: isinstance(v, dict),
    "list": lambda v: isinstance(v, list),
    "point": is_point,
    "outline": lambda v: (isinstance(v, list) and len(v) >= 3 and
                          all(is_point(p) for p in v)),
    "mode": lambda v: v in MODES,
}


def need(obj, key, kind, path, where=""):
    """Fetch obj[key] and check it is of `kind` (a key of KINDS), so errors
    name file and key; `where` prefixes the key in messages ('bounds.')."""
    label = f"{where}{key}"
    if not isinstance(obj, dict) or key not in obj:
        raise InputError(f"{path}: missing key '{label}'")
    val = obj[key]
    if not KINDS[kind](val):
        shown = repr(val)
        if len(shown) > 60:
            shown = shown[:57] + "..."
        raise InputError(f"{path}: key '{label}' has bad value {shown}")
    return val


def read_rows(path, columns):
    """CSV with a header containing `columns` -> [(line number, {column:
    text})], every row checked to have as many fields as the header.  Cells
    stay text: parse them with cell_float / cell_int, which name the line."""
    header = read_header(path, columns)
    rows = []
    with path.open(newline="") as f:
        reader = csv.reader(f)
        next(reader)
        for lineno, fields in enumerate(reader, start=2):
            if not fields:
                continue  # a blank line (e.g. a trailing one) is no row
            if len(fields) != len(header):
                raise InputError(f"{path}: line {lineno}: {len(fields)} fields, "
                                 f"header has {len(header)}")
            rows.append((lineno, dict(zip(header, fields))))
    return rows


def _cell(row, col, path, lineno, optional):
    text = row[col].strip()
    if not text and not optional:
        raise InputError(f"{path}: line {lineno}: column '{col}' is empty")
    return text


def cell_float(row, col, path, lineno, optional=False, finite=True, minimum=None):
    """Cell as a float (None when empty and `optional`); InputError naming
    file, line and column when it is not a number, not finite (if
    `finite`) or below `minimum`."""
    text = _cell(row, col, path, lineno, optional)
    if not text:
        return None
    try:
        val = float(text)
    except ValueError:
        raise InputError(f"{path}: line {lineno}: column '{col}': malformed "
                         f"number {text!r}") from None
    if finite and not math.isfinite(val):
        raise InputError(f"{path}: line {lineno}: column '{col}': non-finite "
                         f"value {text!r}")
    if minimum is not None and val < minimum:
        raise InputError(f"{path}: line {lineno}: column '{col}': {text} is "
                         f"below {minimum:g}")
    return val


def cell_int(row, col, path, lineno, optional=False, minimum=None):
    """Cell as an int (decimal digits only; None when empty and `optional`)."""
    text = _cell(row, col, path, lineno, optional)
    if not text:
        return None
    try:
        val = int(text, 10)
    except ValueError:
        raise InputError(f"{path}: line {lineno}: column '{col}': malformed "
                         f"integer {text!r}") from None
    if minimum is not None and val < minimum:
        raise InputError(f"{path}: line {lineno}: column '{col}': {text} is "
                         f"below {minimum}")
    return val


def load_sets(path, columns):
    """sets.csv (with `columns`) -> dict of 2-D arrays indexed [x2, x1]."""
    t = read_numeric_csv(path, columns)
    if not np.all(np.isfinite(t["x1"]) & np.isfinite(t["x2"])):
        raise InputError(f"{path}: non-finite grid coordinates")
    x1u, x2u = np.unique(t["x1"]), np.unique(t["x2"])
    if x1u.size < 2 or x2u.size < 2 or x1u.size * x2u.size != t["x1"].size:
        raise InputError(f"{path}: rows do not form a full regular grid "
                         f"({x1u.size} x1 values x {x2u.size} x2 values, "
                         f"{t['x1'].size} rows)")
    # Sort instead of trusting the row order (documented as x2 outer, x1
    # inner); then verify every grid node appears exactly once.
    order = np.lexsort((t["x1"], t["x2"]))
    grid = {k: v[order].reshape(x2u.size, x1u.size) for k, v in t.items()}
    if not (np.all(grid["x1"] == x1u[None, :]) and
            np.all(grid["x2"] == x2u[:, None])):
        raise InputError(f"{path}: grid has duplicated or missing nodes")
    return grid


def load_arc(path):
    """arc.csv of one run: q in MODES (as int), j never decreasing."""
    arc = read_numeric_csv(path, ARC_COLUMNS)
    if not np.all(np.isin(arc["q"], MODES)):
        raise InputError(f"{path}: column q has values outside {{1, 2}}")
    if np.any(np.diff(arc["j"]) < 0):
        raise InputError(f"{path}: jump counter j decreases")
    arc["q"] = arc["q"].astype(int)
    return arc


def load_summary(path):
    """summary.json of one run, with the keys every figure uses."""
    s = read_json(path)
    for key in ("name", "controller", "noise", "outcome"):
        need(s, key, "str", path)
    need(s, "eps", "num", path)
    return s


def load_run(run_dir):
    return {"summary": load_summary(run_dir / "summary.json"),
            "arc": load_arc(run_dir / "arc.csv")}


def load_runs(result_dir, load_run=load_run):
    """Every subdirectory of runs/ is one run; an absent runs/ means none."""
    runs_dir = result_dir / "runs"
    if not runs_dir.is_dir():
        return []
    return [load_run(d) for d in sorted(runs_dir.iterdir()) if d.is_dir()]


# --------------------------------------------------------------------------
# Drawing helpers
# --------------------------------------------------------------------------

def shade(ax, grid, h, colour, alpha, **kwargs):
    """Fill {h <= 0}; contourf needs a finite lower level."""
    lo = np.nanmin(h)
    if lo < 0:
        ax.contourf(grid["x1"], grid["x2"], h, levels=[lo - 1.0, 0.0],
                    colors=[colour], alpha=alpha, antialiased=True, **kwargs)


def boundary(ax, grid, h, colour, style, width, **kwargs):
    """The curve {h = 0}, when h changes sign on the grid."""
    if np.nanmin(h) < 0 < np.nanmax(h):
        ax.contour(grid["x1"], grid["x2"], h, levels=[0.0], colors=[colour],
                   linestyles=[style], linewidths=width, **kwargs)


def jump_rows(arc):
    """Indices of the post-jump rows (j increases there; x is unchanged)."""
    return np.flatnonzero(np.diff(arc["j"]) > 0) + 1


def mode_coloured_path(ax, arc, mode_colours, **kwargs):
    """Trajectory coloured by mode: one polyline per stretch of constant q
    (per-point segments would antialias into a washed-out line), each running
    up to the first point of the next stretch, so the coloured pieces join
    without gaps.  kwargs go to the LineCollection."""
    pts = np.column_stack([arc["x1"], arc["x2"]])
    cuts = np.flatnonzero(np.diff(arc["q"]) != 0) + 1
    starts = np.concatenate([[0], cuts])
    stops = np.concatenate([cuts, [len(pts)]])
    segs = [pts[a:min(b + 1, len(pts))] for a, b in zip(starts, stops)]
    colours = [mode_colours[q] for q in arc["q"][starts]]
    ax.add_collection(LineCollection(segs, colors=colours, **kwargs))


def run_styles(n, colours):
    """(colour, linestyle) per run; the linestyle changes each time the
    palette `colours` wraps so that runs stay distinguishable beyond its
    length."""
    dashes = ("-", "--", "-.", ":")
    k = len(colours)
    return [(colours[i % k], dashes[(i // k) % len(dashes)]) for i in range(n)]


def save(fig, out_dir, name, dpi, metadata=None):
    """Write out_dir/name; metadata={'Software': None} drops the matplotlib
    version from the PNG, so that the bytes depend on the data alone."""
    path = out_dir / name
    fig.savefig(path, dpi=dpi, bbox_inches="tight", metadata=metadata)
    plt.close(fig)
    print(f"wrote {path}")
