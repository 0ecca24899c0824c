"""Helpers shared by the plotting scripts in results/ (plot_example51.py,
plot_env.py, plot_suite.py and their module plot_3d.py); not a script itself.

It holds what the scripts do the same way:

  - the command line: the RESULT_DIR / --dpi parser and main(), which runs
    a script and turns every InputError (and every OSError) into ONE line on
    stderr, "PROG: FILE: reason", under 200 characters, with exit status 2
    (error_line); note() for "PROG: note: ..." on stderr, printed once the
    run has succeeded;
  - the one reader of input files (read_text: missing, dangling symlink, a
    directory, unreadable, not UTF-8, NUL bytes), and on top of it CSV files
    with their header and rows (read_csv, read_rows, read_numeric_csv, cells
    parsed by cell_float / cell_int naming line and column), JSON files
    (read_json: no NaN, no Infinity) and typed keys (need), the grid of
    sets.csv, the runs/<name>/ directories with their arc.csv and
    summary.json; every error raises InputError(file, reason);
  - output written under temporary names and renamed into place only when
    the whole script succeeded (save, write_text), so that a failure leaves
    no half-written figure or report;
  - drawing helpers: the flow / jump set colours, shading and boundaries of
    {h <= 0}, the mode-coloured trajectory, jump rows, run styles.

Importing it selects matplotlib's headless Agg backend, so import it before
matplotlib.pyplot.  The scripts run on Debian's /usr/bin/python3
(matplotlib 3.6, numpy).
"""

import argparse
import csv
import io
import json
import math
import os
import stat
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

ERROR_STATUS = 2  # exit status of every bad-input error
MAX_LINE = 199    # an error line is shorter than 200 characters
PATH_ROOM = 80    # a longer file name keeps its end: ".../suite/trials.csv"
VALUE_ROOM = 40   # a value quoted in a reason
# The map loader's range (environments/map_limits.hpp): coordinates within
# +-1e6 m, sizes (radii, lengths) up to 2e6 m.
MAX_COORDINATE, MAX_SIZE = 1e6, 2e6


class InputError(Exception):
    """A missing or malformed input: `path` names the file (or the option),
    `reason` says what is wrong, with line and column where they apply."""

    def __init__(self, path, reason):
        super().__init__(f"{path}: {reason}")
        self.path, self.reason = str(path), str(reason)


# --------------------------------------------------------------------------
# Error lines
# --------------------------------------------------------------------------

def printable(text):
    """text on one line: newlines, control characters and undecodable bytes
    of file names escaped."""
    return "".join(c if c.isprintable() else ascii(c)[1:-1] for c in text)


def clip(text, room):
    text = printable(text)
    return text if len(text) <= room else text[:room - 3] + "..."


def clip_path(path, room=PATH_ROOM):
    text = printable(str(path))
    return text if len(text) <= room else "..." + text[-(room - 3):]


def shown(value, room=VALUE_ROOM):
    """A value quoted in a reason: its repr, clipped."""
    return clip(repr(value), room)


def error_line(prog, exc):
    """The one stderr line of an InputError: "PROG: FILE: reason"."""
    return clip(f"{prog}: {clip_path(exc.path)}: {exc.reason}", MAX_LINE)


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

_NOTES = []  # "PROG: note: ..." lines, printed when the script succeeds


def note(prog, msg):
    """A remark for stderr (a figure skipped, an optional input absent),
    printed at the end of a successful run; a failed run prints its error
    line alone."""
    _NOTES.append(f"{prog}: note: {msg}")


class Parser(argparse.ArgumentParser):
    """argparse, with its errors on one line (not usage + error) and exit 2."""

    def error(self, message):
        self.exit(ERROR_STATUS, clip(f"{self.prog}: {message}", MAX_LINE) + "\n")


def dpi_value(text):
    try:
        dpi = int(text, 10)
    except ValueError:
        dpi = 0
    if not 10 <= dpi <= 1200:
        raise argparse.ArgumentTypeError(f"must be an integer in 10..1200, got {shown(text)}")
    return dpi


def make_parser(prog, description, epilog, dir_help):
    """Parser for `PROG [--dpi DPI] RESULT_DIR`."""
    p = Parser(prog=prog, description=description, epilog=epilog)
    p.add_argument("result_dir", metavar="RESULT_DIR", type=Path, help=dir_help)
    p.add_argument("--dpi", type=dpi_value, default=150,
                   help="PNG resolution, 10..1200 (default 150)")
    return p


def main(prog, parse_args, run, argv=None):
    """Parse and run; the outputs written by run() are renamed into place
    when it returns.  An InputError, or an OSError (an unwritable figures/,
    a full disk), is reported as one line on stderr, "PROG: FILE: reason",
    with exit status 2; other exceptions (bugs) keep their traceback.
    Either way the temporary files are removed."""
    args = parse_args(argv)
    try:
        run(args)
        _commit()
        for line in _NOTES:
            print(line, file=sys.stderr)
    except (InputError, OSError) as exc:
        _discard()
        if isinstance(exc, OSError):
            exc = InputError(exc.filename or args.result_dir, exc.strerror or str(exc))
        print(error_line(prog, exc), file=sys.stderr)
        return ERROR_STATUS
    except BaseException:
        _discard()
        raise
    return 0


def check_result_dir(result_dir):
    if not os.path.lexists(result_dir):
        raise InputError(result_dir, "missing")
    if not result_dir.is_dir():
        raise InputError(result_dir, "not a directory")


def figures_dir(result_dir):
    """RESULT_DIR/figures/, created if needed."""
    out_dir = result_dir / "figures"
    if os.path.lexists(out_dir) and not out_dir.is_dir():
        raise InputError(out_dir, "exists and is not a directory")
    out_dir.mkdir(exist_ok=True)
    return out_dir


# --------------------------------------------------------------------------
# Output: temporary files, renamed into place at the end
# --------------------------------------------------------------------------

_PENDING = []  # (temporary file, final file) of this run


def _staged(path):
    """A temporary name next to path, renamed to path when the script succeeds."""
    tmp = path.with_name(f".{path.name}.tmp")
    _PENDING.append((tmp, path))
    return tmp


def _commit():
    for tmp, path in _PENDING:
        os.replace(tmp, path)
        print(f"wrote {path}")
    _PENDING.clear()


def _discard():
    for tmp, _ in _PENDING:
        try:
            tmp.unlink()
        except OSError:
            pass
    _PENDING.clear()


def write_text(path, text):
    """Write a text output (UTF-8), renamed into place at the end."""
    _staged(path).write_text(text, encoding="utf-8")


# --------------------------------------------------------------------------
# Input: the one reader, CSV and JSON on top of it
# --------------------------------------------------------------------------

def present(path):
    """Whether an optional input is there (a dangling symlink is, and then
    fails to read, rather than passing for an absent file)."""
    return os.path.lexists(path)


def read_text(path):
    """The whole file as text; InputError when it is missing, a dangling
    symlink, a directory or not a regular file, unreadable, not UTF-8, or
    holds a NUL byte."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise InputError(path, "dangling symlink" if os.path.islink(path)
                         else "missing") from None
    except OSError as exc:
        raise InputError(path, f"cannot read ({exc.strerror})") from None
    if stat.S_ISDIR(mode):
        raise InputError(path, "is a directory, not a file")
    if not stat.S_ISREG(mode):
        raise InputError(path, "not a regular file")
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise InputError(path, f"cannot read ({exc.strerror})") from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data.count(b"\n", 0, exc.start) + 1
        raise InputError(path, f"line {line}: not UTF-8 (byte 0x{data[exc.start]:02x})") \
            from None
    if "\0" in text:
        line = text.count("\n", 0, text.index("\0")) + 1
        raise InputError(path, f"line {line}: NUL byte (a binary file?)")
    return text


def read_csv(path, columns=()):
    """A CSV file whose header holds `columns` -> (header, [(line number,
    fields)]), every row with as many fields as the header; blank lines are
    skipped.  Cells stay text: parse them with cell_float / cell_int."""
    reader = csv.reader(io.StringIO(read_text(path), newline=""))
    try:
        header = next(reader, None)
        if header is None:
            raise InputError(path, "empty file")
        header = [h.strip() for h in header]
        if not any(header):
            raise InputError(path, "line 1: empty header")
        missing = [c for c in columns if c not in header]
        if missing:
            plural = "s" if len(missing) > 1 else ""
            more = f" and {len(missing) - 4} more" if len(missing) > 4 else ""
            raise InputError(path, f"line 1: header lacks column{plural} "
                             f"{', '.join(missing[:4])}{more}")
        twice = [c for c in columns if header.count(c) > 1]
        if twice:
            raise InputError(path, f"line 1: header has column {shown(twice[0])} twice")
        rows = []
        for fields in reader:
            if not fields:
                continue  # a blank line (e.g. a trailing one) is no row
            if len(fields) != len(header):
                raise InputError(path, f"line {reader.line_num}: {len(fields)} fields, "
                                 f"header has {len(header)}")
            rows.append((reader.line_num, fields))
    except csv.Error as exc:
        raise InputError(path, f"line {reader.line_num}: malformed CSV ({exc})") from None
    return header, rows


def read_rows(path, columns):
    """CSV with a header containing `columns` -> [(line number, {column:
    text})] (see read_csv)."""
    header, rows = read_csv(path, columns)
    return [(n, dict(zip(header, fields))) for n, fields in rows]


def read_numeric_csv(path, columns, optional=(), finite=()):
    """Numeric CSV -> {column: float array} of `columns` and of those of
    `optional` the header has; other columns are ignored.  'inf' / '-inf' /
    'nan' are accepted (sets.csv uses them) except in the `finite` columns.
    Key "line" holds each row's line number, for messages (row_error)."""
    header, rows = read_csv(path, columns)
    if not rows:
        raise InputError(path, "no data rows")
    out = {"line": np.array([n for n, _ in rows])}
    for col in list(columns) + [c for c in optional if c in header]:
        i = header.index(col)
        try:
            out[col] = np.array([float(fields[i]) for _, fields in rows])
        except ValueError:
            for n, fields in rows:
                try:
                    float(fields[i])
                except ValueError:
                    raise InputError(path, f"line {n}: column '{col}': malformed number "
                                     f"{shown(fields[i].strip())}") from None
    for col in finite:
        row_error(path, out, ~np.isfinite(out[col]), f"column '{col}': non-finite value")
    return out


def row_error(path, table, bad, reason):
    """InputError naming the first row of read_numeric_csv's `table` where
    the boolean array `bad` holds, if any."""
    if np.any(bad):
        raise InputError(path, f"line {table['line'][np.argmax(bad)]}: {reason}")


def _json_constant(name):
    raise ValueError(f"{name} is not a JSON number")


def _json_float(text):
    val = float(text)
    if not math.isfinite(val):
        raise ValueError(f"number {clip(text, VALUE_ROOM)} is out of range")
    return val


def _json_int(text):
    if len(text) > 300:
        raise ValueError(f"integer {clip(text, VALUE_ROOM)} is out of range")
    return int(text)


def read_json(path):
    """A JSON file, every number in it finite (no NaN, no Infinity)."""
    text = read_text(path)
    try:
        return json.loads(text, parse_constant=_json_constant, parse_float=_json_float,
                          parse_int=_json_int)
    except json.JSONDecodeError as exc:
        raise InputError(path, f"line {exc.lineno}, column {exc.colno}: malformed JSON "
                         f"({exc.msg})") from None
    except ValueError as exc:
        raise InputError(path, f"malformed JSON ({exc})") from None
    except RecursionError:
        raise InputError(path, "malformed JSON (nested too deeply)") from None


def is_num(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def is_coordinate(v):
    return is_num(v) and abs(v) <= MAX_COORDINATE


def is_size(v):
    return is_num(v) and 0 < v <= MAX_SIZE


def is_point(v):
    return isinstance(v, list) and len(v) == 2 and all(is_coordinate(c) for c in v)


KINDS = {  # kind name for need() -> check of the value
    "num": is_num,
    "size": is_size,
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
    if not isinstance(obj, dict):
        raise InputError(path, f"key '{where.rstrip('.') or '(top)'}' is not an object")
    if key not in obj:
        raise InputError(path, f"missing key '{label}'")
    val = obj[key]
    if not KINDS[kind](val):
        raise InputError(path, f"key '{label}' has bad value {shown(val)}")
    return val


def _cell(row, col, path, lineno, optional):
    text = row[col].strip()
    if not text and not optional:
        raise InputError(path, f"line {lineno}: column '{col}' is empty")
    return text


def cell_float(row, col, path, lineno, optional=False, finite=True, minimum=None,
               maximum=None):
    """Cell as a float (None when empty and `optional`); InputError naming
    file, line and column when it is not a number, not finite (if
    `finite`), below `minimum` or above `maximum`."""
    text = _cell(row, col, path, lineno, optional)
    if not text:
        return None
    try:
        val = float(text)
    except ValueError:
        raise InputError(path, f"line {lineno}: column '{col}': malformed number "
                         f"{shown(text)}") from None
    if finite and not math.isfinite(val):
        raise InputError(path, f"line {lineno}: column '{col}': non-finite value "
                         f"{shown(text)}")
    if minimum is not None and val < minimum:
        raise InputError(path, f"line {lineno}: column '{col}': {clip(text, VALUE_ROOM)} is "
                         f"below {minimum:g}")
    if maximum is not None and val > maximum:
        raise InputError(path, f"line {lineno}: column '{col}': {clip(text, VALUE_ROOM)} is "
                         f"above {maximum:g}")
    return val


def cell_int(row, col, path, lineno, optional=False, minimum=None):
    """Cell as an int (ASCII decimal digits, an optional minus sign; None
    when empty and `optional`)."""
    text = _cell(row, col, path, lineno, optional)
    if not text:
        return None
    digits = text[1:] if text.startswith("-") else text
    if not (digits.isascii() and digits.isdigit() and len(digits) <= 30):
        raise InputError(path, f"line {lineno}: column '{col}': malformed integer "
                         f"{shown(text)}")
    val = int(text)
    if minimum is not None and val < minimum:
        raise InputError(path, f"line {lineno}: column '{col}': {text} is below {minimum}")
    return val


def load_sets(path, columns):
    """sets.csv (with `columns`) -> dict of 2-D arrays indexed [x2, x1]."""
    t = read_numeric_csv(path, columns, finite=("x1", "x2"))
    x1u, x2u = np.unique(t["x1"]), np.unique(t["x2"])
    if x1u.size < 2 or x2u.size < 2 or x1u.size * x2u.size != t["x1"].size:
        raise InputError(path, "rows do not form a full regular grid "
                         f"({x1u.size} x1 values x {x2u.size} x2 values, "
                         f"{t['x1'].size} rows)")
    # Sort instead of trusting the row order (documented as x2 outer, x1
    # inner); then verify every grid node appears exactly once.
    order = np.lexsort((t["x1"], t["x2"]))
    grid = {k: t[k][order].reshape(x2u.size, x1u.size) for k in columns}
    if not (np.all(grid["x1"] == x1u[None, :]) and
            np.all(grid["x2"] == x2u[:, None])):
        raise InputError(path, "grid has duplicated or missing nodes")
    return grid


def load_arc(path, finite=("t", "j")):
    """arc.csv of one run: q in MODES (as int), j never decreasing, the
    `finite` columns finite."""
    arc = read_numeric_csv(path, ARC_COLUMNS, finite=finite)
    row_error(path, arc, ~np.isin(arc["q"], MODES), "column 'q': not 1 or 2")
    row_error(path, arc, np.diff(arc["j"], prepend=arc["j"][0]) < 0,
              "column 'j': the jump counter decreases")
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
    """Write out_dir/name (renamed into place when the script succeeds);
    metadata={'Software': None} drops the matplotlib version from the PNG,
    so that the bytes depend on the data alone."""
    path = out_dir / name
    fig.savefig(_staged(path), format=path.suffix.lstrip("."), dpi=dpi, bbox_inches="tight",
                metadata=metadata)
    plt.close(fig)
