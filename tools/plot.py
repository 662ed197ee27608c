#!/usr/bin/python3
"""Figures from the CSV files of a stringbed run.

Usage: tools/plot.py SUBCOMMAND ... --out FILE   (FILE ends in .png, .svg or .pdf)

  deformed DIR [--point N] [--bed bed.csv] [--scale 10]   the deformed bed in 3-D (Figure 11)
  slipmap DIR [--point N] [--bed bed.csv] [--arrows]      slipped crossings red, held blue (Figure 12)
  curves DIR [--label-by PATH]                            force-deflection curves (Figures 8, 13)
  series DIR --x PATH --y COLUMN [--group PATH]           an output against a swept parameter (Figures 9, 14)
  heatmap DIR [--bed bed.csv] [--value COLUMN]            one value per loaded crossing over the head
  workprecision TABLE.csv                                 error against CPU time, one line per method

DIR is the output directory of `stringbed run` (points.csv, field.csv, curve.csv, manifest.json).
A missing file or column, or a point or value that is not there, is reported on one line and
the exit code is 2. docs/plots.md describes each figure.

Needs Debian's python3-matplotlib and python3-numpy, installed for /usr/bin/python3 (tools/setup.sh).
"""

import argparse
import csv
import difflib
import json
import math
import os
import re
import sys
import warnings

PROGRAM = "plot.py"

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.tri
    from matplotlib.patches import Polygon
except ImportError as missing:  # pragma: no cover - depends on the machine
    print(f"{PROGRAM}: error: {missing.name} is not available to {sys.executable}; install "
          "python3-matplotlib and python3-numpy (tools/setup.sh) and run with /usr/bin/python3",
          file=sys.stderr)
    sys.exit(2)


class PlotError(Exception):
    """Bad input: reported as one line, exit code 2."""


# ----------------------------------------------------------------------------------------------
# Tables

POINT_KEY_COLUMNS = ("point", "parameter_hash")
FIRST_RESULT_COLUMN = "status"
FIELD_COLUMNS = ("point", "main", "cross", "x_mm", "y_mm", "ux_mm", "uy_mm", "uz_mm", "slipped")
CURVE_COLUMNS = ("point", "step", "force_N", "deflection_mm")
BED_COLUMNS = ("family", "index", "position_mm", "begin_mm", "end_mm")
WORK_PRECISION_COLUMNS = ("method", "setting", "error", "wall_ms")


class Table:
    """A CSV file read whole: its header and its rows as dicts (cells as text)."""

    def __init__(self, path, header, rows, lines):
        self.path = path
        self.header = header
        self.rows = rows
        self.lines = lines  # 1-based line of each row, for messages

    def has(self, column):
        return column in self.header

    def require(self, *columns):
        for column in columns:
            if column not in self.header:
                near = difflib.get_close_matches(column, self.header, n=1)
                hint = f'; did you mean "{near[0]}"?' if near else f" (columns: {', '.join(self.header)})"
                raise PlotError(f'{self.path}: no column "{column}"{hint}')

    def number(self, index, column):
        """The cell as a float; NaN for an empty cell."""
        cell = self.rows[index][column]
        if cell == "":
            return math.nan
        try:
            return float(cell)
        except ValueError:
            raise PlotError(f'{self.path}:{self.lines[index]}: column "{column}": expected a number, '
                            f'got "{cell}"') from None

    def integer(self, index, column):
        value = self.number(index, column)
        if not math.isfinite(value) or value != int(value):
            raise PlotError(f'{self.path}:{self.lines[index]}: column "{column}": expected an integer, '
                            f'got "{self.rows[index][column]}"')
        return int(value)


def read_table(path, required=()):
    """Reads an RFC 4180 file with a header line; checks that `required` columns are present."""
    if os.path.isdir(path):
        raise PlotError(f"{path}: a folder, expected a CSV file")
    if not os.path.isfile(path):
        raise PlotError(f"{path}: no such file")
    try:
        with open(path, newline="", encoding="utf-8") as stream:
            reader = csv.reader(stream, strict=True)
            records = []
            for record in reader:
                records.append((reader.line_num, record))
    except (csv.Error, UnicodeDecodeError) as error:
        raise PlotError(f"{path}: not a CSV file: {error}") from None
    if not records or not records[0][1]:
        raise PlotError(f"{path}: empty file, expected a header line")
    header = records[0][1]
    rows, lines = [], []
    for line, record in records[1:]:
        if not record:
            continue
        if len(record) != len(header):
            raise PlotError(f"{path}:{line}: {len(record)} fields, the header has {len(header)}")
        rows.append(dict(zip(header, record)))
        lines.append(line)
    table = Table(path, header, rows, lines)
    table.require(*required)
    return table


def swept_columns(points):
    """The swept parameters of points.csv: the columns between parameter_hash and status."""
    header = points.header
    if FIRST_RESULT_COLUMN not in header:
        return []
    start = max((header.index(c) + 1 for c in POINT_KEY_COLUMNS if c in header), default=0)
    return header[start:header.index(FIRST_RESULT_COLUMN)]


def filter_rows(points, conditions):
    """Row indices of points.csv whose cells match every PATH=VALUE in `conditions`."""
    selected = list(range(len(points.rows)))
    for condition in conditions or []:
        if "=" not in condition:
            raise PlotError(f'--where "{condition}": expected PATH=VALUE')
        path, wanted = condition.split("=", 1)
        points.require(path)
        selected = [i for i in selected if same_cell(points.rows[i][path], wanted)]
        if not selected:
            values = sorted({row[path] for row in points.rows})
            raise PlotError(f'{points.path}: no point has {path}={wanted} (values: {", ".join(values)})')
    return selected


def same_cell(cell, wanted):
    if cell == wanted:
        return True
    try:
        return float(cell) == float(wanted)
    except ValueError:
        pass
    try:
        return json.loads(cell) == json.loads(wanted)
    except ValueError:
        return False


def read_manifest_config(directory):
    """The "config" object of DIR/manifest.json, or {} when the file is absent or unreadable."""
    path = os.path.join(directory, "manifest.json")
    try:
        with open(path, encoding="utf-8") as stream:
            manifest = json.load(stream)
    except (OSError, ValueError):
        return {}
    config = manifest.get("config") if isinstance(manifest, dict) else None
    if isinstance(config, dict):
        return config
    name = manifest.get("config_name") if isinstance(manifest, dict) else None
    return {"name": name} if isinstance(name, str) else {}


def scene_name(directory):
    """The config's name from DIR/manifest.json, else the directory's name."""
    name = read_manifest_config(directory).get("name")
    if isinstance(name, str) and name:
        return name
    return os.path.basename(os.path.normpath(directory)) or directory


# ----------------------------------------------------------------------------------------------
# Names and units

UNIT_SUFFIXES = (("_N_per_mm", "N/mm"), ("_lb_per_in", "lb/in"), ("_mm", "mm"), ("_N", "N"),
                 ("_deg", "deg"), ("_ms", "ms"))

KNOWN_LABELS = {
    "stiffness_N_per_mm": "out-of-plane stiffness (N/mm)",
    "stiffness_lb_per_in": "out-of-plane stiffness (lb/in)",
    "deflection_mm": "deflection at the load (mm)",
    "max_slide_mm": "largest slide of a crossing (mm)",
    "slipped": "slipped crossings",
    "crossings": "crossings",
    "increments": "load increments",
    "factorizations": "factorizations",
    "solves": "solves",
    "stiffness_error": "estimated stiffness error (relative)",
    "deflection_error": "estimated deflection error (relative)",
    "residual": "residual (relative)",
    "condition": "condition estimate",
    "wall_ms": "wall time (ms)",
    "cpu_ms": "CPU time per point (ms)",
    "force_N": "force (N)",
    "error": "error",
    "scene.load.at": "loaded crossing",
    "scene.load.at.main": "loaded main",
    "scene.load.at.cross": "loaded cross",
    "scene.friction.mu": "friction coefficient \u03bc",
    "scene.model.alpha": "stiffness coefficient \u03b1",
}


def split_unit(name):
    """("mains.tension", "N") for "scene.mains.tension_N"; the unit is "" when the name has none."""
    stem = name[len("scene."):] if name.startswith("scene.") else name
    for suffix, unit in UNIT_SUFFIXES:
        if stem.endswith(suffix):
            return stem[:-len(suffix)], unit
    return stem, ""


def label(name):
    """An axis label with its unit: "mains tension (N)" for scene.mains.tension_N."""
    if name in KNOWN_LABELS:
        return KNOWN_LABELS[name]
    stem, unit = split_unit(name)
    words = stem.replace(".", " ").replace("_", " ")
    return f"{words} ({unit})" if unit else words


def parse_load_at(cell):
    """(main, cross) from a scene.load.at cell: [main, cross] or {"main": m, "cross": c}; else None."""
    try:
        value = json.loads(cell)
    except (ValueError, TypeError):
        return None
    if isinstance(value, list) and len(value) == 2 and all(isinstance(v, int) for v in value):
        return value[0], value[1]
    if isinstance(value, dict) and isinstance(value.get("main"), int) and isinstance(value.get("cross"), int):
        return value["main"], value["cross"]
    return None


def value_text(path, cell):
    """A swept value as a legend entry: "200 N", "main 8, cross 10", "0.2"."""
    if path == "scene.load.at":
        crossing = parse_load_at(cell)
        if crossing:
            return f"main {crossing[0]}, cross {crossing[1]}"
    _, unit = split_unit(path)
    return f"{cell} {unit}" if unit and cell != "" else (cell if cell != "" else "(none)")


def point_description(points, index, paths):
    """"mu 0.2, mains diameter 1.3 mm" for the swept paths of one row."""
    parts = []
    for path in paths:
        stem, _ = split_unit(path)
        name = KNOWN_LABELS.get(path, stem.replace(".", " ").replace("_", " "))
        parts.append(f"{name} {value_text(path, points.rows[index][path])}")
    return ", ".join(parts)


def where_text(conditions):
    """"load force 100 N" for --where scene.load.force_N=100: what a filtered figure shows."""
    parts = []
    for condition in conditions or []:
        path, value = condition.split("=", 1)
        stem, _ = split_unit(path)
        parts.append(f"{KNOWN_LABELS.get(path, stem.replace('.', ' ').replace('_', ' '))} {value_text(path, value)}")
    return ", ".join(parts)


def as_numbers(cells):
    """The cells as floats when every one is a number, else None."""
    try:
        return [float(c) for c in cells]
    except ValueError:
        return None


# ----------------------------------------------------------------------------------------------
# The bed

class Bed:
    """The strings of a bed file: family -> {index: (position_mm, begin_mm, end_mm)}."""

    def __init__(self, path):
        table = read_table(path, BED_COLUMNS)
        self.path = path
        self.mains, self.crosses = {}, {}
        for i, row in enumerate(table.rows):
            family = row["family"]
            if family not in ("main", "cross"):
                raise PlotError(f'{path}:{table.lines[i]}: column "family": expected main or cross, '
                                f'got "{family}"')
            strings = self.mains if family == "main" else self.crosses
            strings[table.integer(i, "index")] = (table.number(i, "position_mm"),
                                                  table.number(i, "begin_mm"), table.number(i, "end_mm"))
        if not self.mains or not self.crosses:
            raise PlotError(f"{path}: expected at least one main and one cross")

    def crossings(self):
        """How many crossings lie inside the frame: a main and a cross that each reach the other."""
        return sum(1 for x, y0, y1 in self.mains.values() for y, x0, x1 in self.crosses.values()
                   if y0 < y < y1 and x0 < x < x1)

    def check_counts(self, counts, source):
        """Refuses a bed file of another scene: its crossings must be one of `counts`, those of
        `source` ("the points of FILE", "point N of FILE")."""
        counts = sorted(set(counts))
        if counts and self.crossings() not in counts:
            have = " or ".join(str(n) for n in counts)
            raise PlotError(f"{self.path}: a bed of {self.crossings()} crossings, but {source} "
                            f"{'have' if source.startswith('the points') else 'has'} {have} (the bed of another scene?)")

    def check_field(self, field, source):
        """Refuses a bed file whose strings do not pass through the field's crossings."""
        self.check_counts([len(field.nodes)], source)
        for (main, cross), node in sorted(field.nodes.items()):
            x = self.mains.get(main, (math.nan,))[0]
            y = self.crosses.get(cross, (math.nan,))[0]
            if not (abs(x - node[0]) <= 1e-6 and abs(y - node[1]) <= 1e-6):  # mm
                raise PlotError(f"{self.path}: main {main} and cross {cross} do not cross at ({node[0]:g}, "
                                f"{node[1]:g}) mm, as in {source} (the bed of another scene?)")

    def segments(self):
        """Each string as ((x0, y0), (x1, y1)), mains then crosses."""
        mains = [((p, b), (p, e)) for p, b, e in self.mains.values()]
        crosses = [((b, p), (e, p)) for p, b, e in self.crosses.values()]
        return mains, crosses

    def string_ends(self, family, index):
        """The two ends of a string in the plane, or None when the bed has no such string."""
        strings = self.mains if family == "main" else self.crosses
        if index not in strings:
            return None
        p, b, e = strings[index]
        return ((p, b), (p, e)) if family == "main" else ((b, p), (e, p))

    def outline(self):
        """The frame as a closed polygon [(x, y), ...] through the string ends.

        When every main shares its begin and end, and every cross too, the frame is the
        rectangle they span (the string ends alone would cut its corners). Otherwise the ends are
        joined in order of their angle about the centre of their bounding box, which traces a
        convex outline such as a racket head.
        """
        mains, crosses = list(self.mains.values()), list(self.crosses.values())
        if len({(b, e) for _, b, e in mains}) == 1 and len({(b, e) for _, b, e in crosses}) == 1:
            y0, y1 = mains[0][1], mains[0][2]
            x0, x1 = crosses[0][1], crosses[0][2]
            return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
        ends = [(p, b) for p, b, _ in mains] + [(p, e) for p, _, e in mains]
        ends += [(b, p) for p, b, _ in crosses] + [(e, p) for p, _, e in crosses]
        xs, ys = [x for x, _ in ends], [y for _, y in ends]
        cx, cy = 0.5 * (min(xs) + max(xs)), 0.5 * (min(ys) + max(ys))
        unique = sorted(set(ends), key=lambda q: math.atan2(q[1] - cy, q[0] - cx))
        return unique


# ----------------------------------------------------------------------------------------------
# Points and fields

def read_points(directory, required=()):
    return read_table(os.path.join(directory, "points.csv"),
                      ("point", FIRST_RESULT_COLUMN) + tuple(required))


def optional_points(directory):
    path = os.path.join(directory, "points.csv")
    return read_table(path, ("point",)) if os.path.isfile(path) else None


def row_of_point(points, point):
    if points is None:
        return None
    for i in range(len(points.rows)):
        if points.integer(i, "point") == point:
            return i
    return None


def describe_points(numbers):
    """"0-3, 5, 7-8" for a sorted list of integers."""
    runs, start = [], None
    for k, n in enumerate(numbers):
        if start is None:
            start = n
        if k + 1 == len(numbers) or numbers[k + 1] != n + 1:
            runs.append(str(start) if start == n else f"{start}-{n}")
            start = None
    return ", ".join(runs)


def load_crossing(points, index, config):
    """(main, cross) of the point's load: its swept columns over the manifest's base scene."""
    at = ((config.get("scene") or {}).get("load") or {}).get("at")
    main = at.get("main") if isinstance(at, dict) else None
    cross = at.get("cross") if isinstance(at, dict) else None
    if points is not None and index is not None:
        row = points.rows[index]
        # The crossing the load resolved to, whatever form scene.load.at takes ("centre", a point).
        if row.get("load_main") and row.get("load_cross"):
            return points.integer(index, "load_main"), points.integer(index, "load_cross")
        if row.get("scene.load.at"):
            crossing = parse_load_at(row["scene.load.at"])
            main, cross = crossing if crossing else (None, None)
        if row.get("scene.load.at.main"):
            main = points.integer(index, "scene.load.at.main")
        if row.get("scene.load.at.cross"):
            cross = points.integer(index, "scene.load.at.cross")
    if isinstance(main, int) and isinstance(cross, int):
        return main, cross
    return None


class Field:
    """The crossings of one point from field.csv."""

    def __init__(self, directory, point):
        table = read_table(os.path.join(directory, "field.csv"), FIELD_COLUMNS)
        self.path = table.path
        available = sorted({table.integer(i, "point") for i in range(len(table.rows))})
        if not available:
            raise PlotError(f"{table.path}: no rows below the header")
        if point is None:
            point = available[0]
        if point not in available:
            raise PlotError(f"{table.path}: no rows for point {point} (points with a field: "
                            f"{describe_points(available)})")
        self.point = point
        self.nodes = {}
        for i in range(len(table.rows)):
            if table.integer(i, "point") != point:
                continue
            key = (table.integer(i, "main"), table.integer(i, "cross"))
            self.nodes[key] = tuple(table.number(i, c) for c in ("x_mm", "y_mm", "ux_mm", "uy_mm", "uz_mm")) + (
                table.integer(i, "slipped") != 0,)

    def strings(self, family):
        """{index: [(main, cross), ...]} in order along each string of the family."""
        position = 0 if family == "main" else 1
        strings = {}
        for key in self.nodes:
            strings.setdefault(key[position], []).append(key)
        for keys in strings.values():
            keys.sort(key=lambda k: k[1 - position])
        return strings

    def spacing(self):
        """The smallest distance between neighbouring crossings along a string (mm)."""
        gaps = []
        for family in ("main", "cross"):
            for keys in self.strings(family).values():
                for a, b in zip(keys, keys[1:]):
                    gaps.append(math.hypot(self.nodes[a][0] - self.nodes[b][0], self.nodes[a][1] - self.nodes[b][1]))
        positive = [g for g in gaps if g > 0]
        return min(positive) if positive else 1.0


# ----------------------------------------------------------------------------------------------
# Figures

FIGURE_WIDTH_IN = 8.0  # 800 px at the default 100 dpi: a README's width, text at its own size
MAX_DPI = 4000.0  # 32,000 px across: below matplotlib's limit of 2^16 pixels a side

plt.rcParams.update({
    "font.size": 11, "axes.titlesize": 12, "axes.labelsize": 11, "legend.fontsize": 9.5,
    "xtick.labelsize": 10, "ytick.labelsize": 10, "figure.dpi": 100, "savefig.dpi": 100,
    "svg.hashsalt": "stringbed", "path.simplify": False,
    # Names from folders, tables and swept values may hold a '$': text is text, never math.
    "text.parse_math": False,
})

# A name in a script the font lacks (a folder named in CJK) draws as boxes; matplotlib's warning
# for each glyph would break the one line a run prints on stderr.
warnings.filterwarnings("ignore", message=r"Glyph \d+ .* missing from")
warnings.filterwarnings("ignore", message=r"Matplotlib currently does not support .* natively")

SUPERSCRIPTS = str.maketrans("0123456789-+", "\u2070\u00b9\u00b2\u00b3\u2074\u2075\u2076\u2077\u2078\u2079\u207b\u207a")


class LogTickLabels(matplotlib.ticker.LogFormatterSciNotation):
    """A log axis's labels as matplotlib places them (10^-3, 2 x 10^-3), written as text: with
    text.parse_math off, its own labels would show their math markup."""

    def __call__(self, x, pos=None):
        text = super().__call__(x, pos)
        match = re.fullmatch(r"\$\\mathdefault\{(?:(.+?)\\times)?(10|\d+)\^\{(.+?)\}\}\$", text)
        if match is None:
            return text.replace("$", "").replace("\\mathdefault{", "").replace("}", "")
        mantissa, base, exponent = match.groups()
        return (f"{mantissa}\u00d7" if mantissa else "") + base + exponent.translate(SUPERSCRIPTS)


def log_axes(ax):
    """Both axes of `ax` logarithmic, labelled as text."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(LogTickLabels())
        axis.set_minor_formatter(LogTickLabels(labelOnlyBase=False))


OUTPUT_SUFFIXES = (".png", ".svg", ".pdf")
SLIPPED_COLOUR, HELD_COLOUR = "#d62728", "#1f77b4"
MAIN_COLOUR, CROSS_COLOUR = "#1f4e9c", "#c05a00"


def check_output(path):
    if not path.lower().endswith(OUTPUT_SUFFIXES):
        raise PlotError(f'--out "{path}": expected a file ending in .png, .svg or .pdf')
    if not os.path.splitext(os.path.basename(path))[1]:  # ".svg", "..svg": a name that is all suffix
        raise PlotError(f'--out "{path}": the file needs a name before its suffix ".{os.path.basename(path).lstrip(".")}"')


def write_figure(fig, target, path, dpi, metadata, suffix, no_follow=False):
    """fig into the file `target` (named `path` in messages); a failure to write is a PlotError.
    With `no_follow`, a symbolic link planted at `target` is refused rather than written through."""
    def cannot_write(error):
        return PlotError(f'--out "{path}": cannot write it: {error.strerror or error}')

    flags = os.O_WRONLY | os.O_CREAT | os.O_TRUNC | (os.O_NOFOLLOW if no_follow else 0)
    try:
        descriptor = os.open(target, flags, 0o644)
    except OSError as error:
        raise cannot_write(error) from None
    try:
        with os.fdopen(descriptor, "wb") as stream:
            fig.savefig(stream, dpi=dpi, metadata=metadata, format=suffix[1:])
    except OSError as error:  # a full disk
        raise cannot_write(error) from None
    except Exception as error:  # the PDF backend raises AttributeError while handling an OSError
        if isinstance(error.__context__, OSError):
            raise cannot_write(error.__context__) from None
        raise


def save(fig, path, dpi):
    """Writes the figure beside `path` as .NAME.partial and renames it into place once whole, as
    stringbed writes its files: a write that fails (a full disk) leaves no half-written figure
    and an earlier one as it was. A `path` that is a link, a pipe or a device is written through."""
    parent = os.path.dirname(os.path.abspath(path))
    suffix = os.path.splitext(path)[1].lower()
    metadata = {"Software": "stringbed tools/plot.py"} if suffix == ".png" else None
    if suffix == ".pdf":
        metadata = {"Creator": "stringbed tools/plot.py", "CreationDate": None}
    elif suffix == ".svg":
        metadata = {"Date": None}
    partial = os.path.join(parent, "." + os.path.basename(path) + ".partial")
    try:
        try:
            os.makedirs(parent, exist_ok=True)
        except FileExistsError:
            raise PlotError(f'--out "{path}": a file stands where its folder must be') from None
        except OSError as error:
            raise PlotError(f'--out "{path}": cannot create its folder: {error.strerror or error}') from None
        if os.path.isdir(path):
            raise PlotError(f'--out "{path}": cannot write it: Is a directory')
        if os.path.lexists(path) and (os.path.islink(path) or not os.path.isfile(path)):
            # A link, a pipe or a device is written through, not replaced, as stringbed bed does.
            write_figure(fig, path, path, dpi, metadata, suffix)
        else:
            done = False
            try:
                write_figure(fig, partial, path, dpi, metadata, suffix, no_follow=True)
                os.replace(partial, path)
                done = True
            finally:
                if not done:  # a failed write or an interrupt: no partial file is left
                    try:
                        os.remove(partial)
                    except OSError:
                        pass
    finally:
        plt.close(fig)
    print(f"{PROGRAM}: wrote {path}")


def note(fig, text):
    """A line of small print at the foot of the figure (kept clear of the axes by the layout)."""
    fig.supxlabel(text, x=0.01, ha="left", fontsize=9, color="#555555")


def plan_height(width_mm, length_mm, axes_width_in, extra_in=1.5):
    """Figure height (in) that gives a plan of the bed, drawn to scale, the width it needs."""
    ratio = length_mm / width_mm if width_mm > 0 else 1.0
    return min(9.5, max(4.5, axes_width_in * ratio + extra_in))


def plan_extent(points_xy):
    xs, ys = [x for x, _ in points_xy], [y for _, y in points_xy]
    return max(xs) - min(xs), max(ys) - min(ys)


def title_with(scene, what, detail=""):
    return f"{scene}: {what}" + (f"\n{detail}" if detail else "")


def draw_outline(ax, bed, label_text="frame", **style):
    outline = bed.outline()
    xs = [x for x, _ in outline] + [outline[0][0]]
    ys = [y for _, y in outline] + [outline[0][1]]
    ax.plot(xs, ys, color="black", linewidth=1.6, label=label_text, **style)


def mark_load(ax, field, crossing, three_d=False):
    if crossing is None or crossing not in field.nodes:
        return
    x, y, ux, uy, uz, _ = field.nodes[crossing]
    label_text = f"load (main {crossing[0]}, cross {crossing[1]})"
    if three_d:
        ax.scatter([x + ux], [y + uy], [uz], marker="v", s=90, color="black", label=label_text, depthshade=False)
    else:
        ax.scatter([x], [y], marker="+", s=160, linewidths=2.0, color="black", label=label_text, zorder=5)


def cmd_deformed(args):
    field = Field(args.dir, args.point)
    bed = Bed(args.bed) if args.bed else None
    if bed:
        bed.check_field(field, f"point {field.point} of {field.path}")
    points = optional_points(args.dir)
    index = row_of_point(points, field.point)
    config = read_manifest_config(args.dir)
    if not (0 < args.scale < math.inf):
        raise PlotError(f"--scale {args.scale}: must be a finite number > 0")

    fig = plt.figure(figsize=(FIGURE_WIDTH_IN, 6.4))
    ax = fig.add_subplot(projection="3d")
    for family, colour in (("main", MAIN_COLOUR), ("cross", CROSS_COLOUR)):
        strings = field.strings(family)
        for number, keys in sorted(strings.items()):
            xs = [field.nodes[k][0] + field.nodes[k][2] for k in keys]
            ys = [field.nodes[k][1] + field.nodes[k][3] for k in keys]
            zs = [field.nodes[k][4] for k in keys]
            ends = bed.string_ends(family, number) if bed else None
            if ends:  # the string is held at the frame: its ends do not move
                xs, ys, zs = [ends[0][0]] + xs + [ends[1][0]], [ends[0][1]] + ys + [ends[1][1]], [0.0] + zs + [0.0]
            ax.plot(xs, ys, zs, color=colour, linewidth=0.9,
                    label=("mains" if family == "main" else "crosses") if number == min(strings) else None)
    # A surface through the crossings (and the frame, held at z = 0), coloured by u_z, gives the
    # depth that lines alone lack; triangulated in the undeformed plane. The z axis reads u_z.
    nodes = list(field.nodes.values())
    frame = bed.outline() if bed else []
    plane_x = [n[0] for n in nodes] + [x for x, _ in frame]
    plane_y = [n[1] for n in nodes] + [y for _, y in frame]
    if len(plane_x) >= 3:
        try:
            triangles = matplotlib.tri.Triangulation(plane_x, plane_y).triangles
        except (RuntimeError, ValueError):  # collinear crossings: a single string, nothing to shade
            triangles = None
        if triangles is not None and len(triangles):
            ax.plot_trisurf([n[0] + n[2] for n in nodes] + [x for x, _ in frame],
                            [n[1] + n[3] for n in nodes] + [y for _, y in frame],
                            [n[4] for n in nodes] + [0.0] * len(frame), triangles=triangles,
                            cmap=args.cmap, alpha=0.55, linewidth=0, antialiased=True, shade=False)
    if bed:
        outline = frame + [frame[0]]
        ax.plot([x for x, _ in outline], [y for _, y in outline], [0.0] * len(outline), color="black",
                linewidth=1.4, label="frame")
    mark_load(ax, field, load_crossing(points, index, config), three_d=True)

    xs = [n[0] + n[2] for n in field.nodes.values()]
    ys = [n[1] + n[3] for n in field.nodes.values()]
    zs = [n[4] for n in field.nodes.values()] + [0.0]
    if bed:
        outline = bed.outline()
        xs += [x for x, _ in outline]
        ys += [y for _, y in outline]
    x_range, y_range = max(max(xs) - min(xs), 1e-9), max(max(ys) - min(ys), 1e-9)
    z_range = max(zs) - min(zs)
    # True millimetres on every axis; the box is stretched in z instead, so the ticks stay honest.
    ax.set_box_aspect((x_range, y_range, max(z_range * args.scale, 0.02 * max(x_range, y_range))), zoom=1.15)
    ax.view_init(elev=args.elev, azim=args.azim)
    ax.set_xlabel("x (mm)", labelpad=8)
    ax.set_ylabel("y (mm)", labelpad=8)
    ax.set_zlabel("u_z (mm)", labelpad=4)
    ax.zaxis.set_major_locator(matplotlib.ticker.MaxNLocator(3))
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, 0.98), frameon=False)
    detail = point_description(points, index, swept_columns(points)) if index is not None else ""
    scale_text = f"u_z exaggerated {args.scale:g} times" if args.scale != 1 else "u_z to scale"
    ax.set_title(title_with(scene_name(args.dir), f"deformed bed, point {field.point} ({scale_text})", detail))
    peak = max(field.nodes.values(), key=lambda n: abs(n[4]))
    note(fig, f"largest |u_z| {abs(peak[4]):.3g} mm; in-plane displacements to scale")
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.04, top=0.9)
    save(fig, args.out, args.dpi)


def cmd_slipmap(args):
    field = Field(args.dir, args.point)
    bed = Bed(args.bed) if args.bed else None
    if bed:
        bed.check_field(field, f"point {field.point} of {field.path}")
    points = optional_points(args.dir)
    index = row_of_point(points, field.point)
    config = read_manifest_config(args.dir)

    extent = plan_extent(bed.outline() if bed else [(n[0], n[1]) for n in field.nodes.values()])
    fig, ax = plt.subplots(figsize=(FIGURE_WIDTH_IN, plan_height(*extent, axes_width_in=4.6, extra_in=1.3)), layout="constrained")
    if bed:
        mains, crosses = bed.segments()
        for (x0, y0), (x1, y1) in mains + crosses:
            ax.plot([x0, x1], [y0, y1], color="#b0b0b0", linewidth=0.8, zorder=1)
        draw_outline(ax, bed, zorder=2)
    else:
        for family in ("main", "cross"):
            for keys in field.strings(family).values():
                ax.plot([field.nodes[k][0] for k in keys], [field.nodes[k][1] for k in keys],
                        color="#b0b0b0", linewidth=0.8, zorder=1)
    slipped = [n for n in field.nodes.values() if n[5]]
    held = [n for n in field.nodes.values() if not n[5]]
    size = max(20.0, min(60.0, 6000.0 / max(len(field.nodes), 1)))
    ax.scatter([n[0] for n in held], [n[1] for n in held], s=size, color=HELD_COLOUR, edgecolors="none",
               label=f"held ({len(held)})", zorder=3)
    if slipped:  # no red at all, not even in the legend, when nothing slipped
        ax.scatter([n[0] for n in slipped], [n[1] for n in slipped], s=size, color=SLIPPED_COLOUR,
                   edgecolors="none", label=f"slipped ({len(slipped)})", zorder=3)
    if args.arrows:
        largest = max(math.hypot(n[2], n[3]) for n in field.nodes.values())
        if largest > 0:
            factor = args.arrow_scale if args.arrow_scale else 0.9 * field.spacing() / largest
            ax.quiver([n[0] for n in field.nodes.values()], [n[1] for n in field.nodes.values()],
                      [n[2] * factor for n in field.nodes.values()], [n[3] * factor for n in field.nodes.values()],
                      angles="xy", scale_units="xy", scale=1.0, width=0.003, color="#333333", zorder=2.5,
                      label="in-plane displacement")
            note(fig, f"arrows: in-plane displacement drawn {factor:.3g} times; largest {largest:.3g} mm")
    mark_load(ax, field, load_crossing(points, index, config))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    detail = point_description(points, index, swept_columns(points)) if index is not None else ""
    ax.set_title(title_with(scene_name(args.dir),
                            f"slipped crossings, point {field.point}: {len(slipped)} of {len(field.nodes)}", detail))
    save(fig, args.out, args.dpi)


def distinct_paths(points, rows, numbers, paths):
    """The paths that vary among the points, less any that vary in step with an earlier one
    (zipped axes such as the tensions of mains and crosses): one of each is enough to tell."""
    kept, partitions = [], []
    for path in paths:
        cells = [points.rows[rows[n]][path] for n in numbers if n in rows]
        if len(set(cells)) < 2:
            continue
        partition = sorted(sorted(k for k, c in enumerate(cells) if c == value) for value in set(cells))
        if partition in partitions:
            continue
        kept.append(path)
        partitions.append(partition)
    return kept


def curve_labels(points, label_by, numbers):
    """{point: [cell of each path]} and the paths the curves are told apart by ([] for point numbers)."""
    if points is None:
        if label_by:
            raise PlotError(f"--label-by {label_by}: needs points.csv beside curve.csv")
        return {}, []
    rows = {points.integer(i, "point"): i for i in range(len(points.rows))}
    if label_by:
        points.require(label_by)
        paths = [label_by]
    else:
        paths = distinct_paths(points, rows, numbers, swept_columns(points))
    return {n: [points.rows[rows[n]][p] for p in paths] for n in numbers if n in rows}, paths


LINE_STYLES = ("-", "--", ":", "-.")


def cmd_curves(args):
    curve = read_table(os.path.join(args.dir, "curve.csv"), CURVE_COLUMNS)
    points = optional_points(args.dir)
    selected = None
    if args.where:
        if points is None:
            raise PlotError("--where: needs points.csv beside curve.csv")
        selected = {points.integer(i, "point") for i in filter_rows(points, args.where)}
    curves = {}
    for i in range(len(curve.rows)):
        n = curve.integer(i, "point")
        if selected is None or n in selected:
            curves.setdefault(n, []).append((curve.number(i, "step"), curve.number(i, "deflection_mm"),
                                             curve.number(i, "force_N")))
    if not curves:
        raise PlotError(f"{curve.path}: no curve" + (" for the selected points" if args.where else ""))
    numbers = sorted(curves)
    cells, paths = curve_labels(points, args.label_by, numbers)

    def text(n):
        if n not in cells or not paths:
            return f"point {n}"
        return ", ".join(value_text(p, c) for p, c in zip(paths, cells[n]))

    # Colour by the first path; with two, the second by line style when it has few values.
    first = [cells[n][0] if n in cells and paths else str(n) for n in numbers]
    first_values = list(dict.fromkeys(first))
    numeric = as_numbers(first_values) if paths and paths[0] != "scene.load.at" else None
    if numeric:
        first_values = [v for _, v in sorted(zip(numeric, first_values))]
    second_values = list(dict.fromkeys(cells[n][1] for n in numbers if n in cells)) if len(paths) == 2 else []
    by_style = 0 < len(second_values) <= len(LINE_STYLES)
    if len(first_values) <= 10:
        colours = [f"C{k}" for k in range(len(first_values))]
    elif numeric:  # along the colour bar: by value
        lo, hi = min(numeric), max(numeric)
        colours = [plt.get_cmap("viridis")((float(v) - lo) / (hi - lo)) for v in first_values]
    else:
        colours = [plt.get_cmap("viridis")(k / (len(first_values) - 1)) for k in range(len(first_values))]
    colour_bar = numeric is not None and len(first_values) > 10 and len(paths) == 1

    status = {}
    if points is not None:
        status = {points.integer(i, "point"): points.rows[i].get("status", "ok") for i in range(len(points.rows))}
    failed = [n for n in numbers if status.get(n, "ok") != "ok"]

    fig, ax = plt.subplots(figsize=(FIGURE_WIDTH_IN, 5.6), layout="constrained")
    named = set()
    for k, n in enumerate(numbers):
        samples = sorted(curves[n])
        style = {"marker": "o", "markersize": 3} if len(samples) <= 30 else {}
        if by_style and n in cells:
            style["linestyle"] = LINE_STYLES[second_values.index(cells[n][1])]
        colour = colours[first_values.index(first[k])]
        name = text(n)
        ax.plot([s[1] for s in samples], [s[2] for s in samples], color=colour, linewidth=1.5,
                alpha=0.45 if n in failed else 1.0,
                label=None if colour_bar or name in named else name, **style)
        named.add(name)
        if n in failed:  # the curve of a failed point stops where the point failed
            ax.plot([samples[-1][1]], [samples[-1][2]], marker="x", markersize=8, color=colour, linestyle="none")
    notes = []
    if failed:
        notes.append(f"{len(failed)} point{'s' if len(failed) != 1 else ''} failed before full load: "
                     "faint curves ending in \u00d7")
    if colour_bar:
        values = sorted(numeric)
        norm = matplotlib.colors.Normalize(values[0], values[-1])
        bar = fig.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap="viridis"), ax=ax)
        bar.set_label(label(paths[0]))
    elif len(named) <= 30:
        title = ", ".join(label(p) for p in paths) if paths else None
        ax.legend(title=title, loc="lower right", frameon=True, framealpha=0.9,
                  ncol=1 if len(named) <= 10 else 2, fontsize=9 if len(named) <= 10 else 8)
    else:
        notes.append(f"{len(named)} curves; too many to name (choose some with --where)")
    if notes:
        note(fig, "; ".join(notes))
    ax.set_xlabel(label("deflection_mm"))
    ax.set_ylabel(label("force_N"))
    if all(s[1] >= 0 and s[2] >= 0 for c in curves.values() for s in c):
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.set_title(title_with(scene_name(args.dir), "force against deflection at the loaded crossing",
                            where_text(args.where)))
    save(fig, args.out, args.dpi)


def series_data(points, x_path, y_column, group_path, selected):
    """Groups of (x, y) means from the ok rows, and what was left out.

    Returns (groups, x_numeric, categories, skipped, repeats): groups is a list of
    (group cell, [(x, y), ...]) in order of first appearance, x as a float or a category index;
    skipped maps each failure status to its count; repeats is the largest number of points
    averaged into one (x, group) value.
    """
    x_cells = [points.rows[i][x_path] for i in selected]
    x_numeric = as_numbers(x_cells) is not None
    categories = []
    for cell in x_cells:
        if cell not in categories:
            categories.append(cell)
    groups, skipped = {}, {}
    for i in selected:
        row = points.rows[i]
        if row["status"] != "ok":
            skipped[row["status"]] = skipped.get(row["status"], 0) + 1
            continue
        y = points.number(i, y_column)
        if not math.isfinite(y):
            skipped["no " + y_column] = skipped.get("no " + y_column, 0) + 1
            continue
        x = float(row[x_path]) if x_numeric else float(categories.index(row[x_path]))
        group = row[group_path] if group_path else ""
        groups.setdefault(group, {}).setdefault(x, []).append(y)
    repeats = max((len(ys) for g in groups.values() for ys in g.values()), default=0)
    ordered = [(g, sorted((x, sum(ys) / len(ys)) for x, ys in by_x.items())) for g, by_x in groups.items()]
    if group_path and all(as_numbers([g]) for g, _ in ordered):
        ordered.sort(key=lambda item: float(item[0]))
    return ordered, x_numeric, categories, skipped, repeats


def cmd_series(args):
    points = read_points(args.dir, [args.x, args.y] + ([args.group] if args.group else []))
    selected = filter_rows(points, args.where)
    groups, x_numeric, categories, skipped, repeats = series_data(points, args.x, args.y, args.group, selected)
    if not groups:
        raise PlotError(f"{points.path}: no ok point has a value of {args.y}")
    fig, ax = plt.subplots(figsize=(FIGURE_WIDTH_IN, 5.6), layout="constrained")
    for group, samples in groups:
        ax.plot([s[0] for s in samples], [s[1] for s in samples], marker="o", linewidth=1.6,
                label=value_text(args.group, group) if args.group else None)
    if not x_numeric:
        ax.set_xticks(range(len(categories)), [value_text(args.x, c) for c in categories],
                      rotation=30 if len(categories) > 4 else 0, ha="right" if len(categories) > 4 else "center")
    if args.group:
        ax.legend(title=label(args.group), frameon=False, loc="best")
    ax.set_xlabel(label(args.x))
    ax.set_ylabel(label(args.y))
    ax.grid(True, alpha=0.3)
    ax.set_title(title_with(scene_name(args.dir), f"{label(args.y).split(' (')[0]} against "
                                                  f"{label(args.x).split(' (')[0]}", where_text(args.where)))
    notes = []
    if skipped:
        total = sum(skipped.values())
        reasons = ", ".join(f"{count} {status}" for status, count in sorted(skipped.items()))
        notes.append(f"{total} point{'s' if total != 1 else ''} skipped ({reasons})")
        print(f"{PROGRAM}: note: {notes[-1]}", file=sys.stderr)
    if repeats > 1:
        notes.append(f"each value the mean of up to {repeats} points (other swept parameters vary; see --where)")
    if notes:
        note(fig, "; ".join(notes))
    save(fig, args.out, args.dpi)


def heatmap_values(points, value_column, selected):
    """{(main, cross): value} of the loaded crossings, and {(main, cross)} of those that failed."""
    has_pair = points.has("scene.load.at.main") and points.has("scene.load.at.cross")
    if not has_pair and not points.has("scene.load.at"):
        raise PlotError(f"{points.path}: no column scene.load.at.main and scene.load.at.cross, nor scene.load.at: "
                        "the heat map needs a sweep over the load position")
    values, failed, seen = {}, set(), {}
    for i in selected:
        row = points.rows[i]
        if has_pair:
            crossing = (points.integer(i, "scene.load.at.main"), points.integer(i, "scene.load.at.cross"))
        else:
            crossing = parse_load_at(row["scene.load.at"])
            if crossing is None:
                raise PlotError(f'{points.path}:{points.lines[i]}: column "scene.load.at": expected [main, cross] '
                                f'or {{"main": M, "cross": C}}, got "{row["scene.load.at"]}"')
        if crossing in seen:
            raise PlotError(f"{points.path}: points {seen[crossing]} and {row['point']} both load main {crossing[0]}, "
                            f"cross {crossing[1]}; choose one value of the other swept parameters with --where")
        seen[crossing] = row["point"]
        value = points.number(i, value_column) if row["status"] == "ok" else math.nan
        if math.isfinite(value):
            values[crossing] = value
        else:
            failed.add(crossing)
    return values, failed


def cell_edges(centres):
    """Edges of cells around sorted centres: midpoints, and half a gap beyond the outer ones."""
    if len(centres) == 1:
        return [centres[0] - 0.5, centres[0] + 0.5]
    mids = [0.5 * (a + b) for a, b in zip(centres, centres[1:])]
    return [centres[0] - (mids[0] - centres[0])] + mids + [centres[-1] + (centres[-1] - mids[-1])]


def cmd_heatmap(args):
    points = read_points(args.dir, [args.value])
    selected = filter_rows(points, args.where)
    values, failed = heatmap_values(points, args.value, selected)
    if not values:
        raise PlotError(f"{points.path}: no ok point has a value of {args.value}")
    bed = Bed(args.bed) if args.bed else None
    crossings = set(values) | failed
    if bed:
        for main, cross in crossings:
            if main not in bed.mains or cross not in bed.crosses:
                raise PlotError(f"{bed.path}: no main {main} or cross {cross}, loaded in {points.path}")
        if points.has("crossings"):
            bed.check_counts([points.integer(i, "crossings") for i in selected if points.rows[i]["crossings"]],
                             f"the points of {points.path}")
        x_of = {m: p for m, (p, _, _) in bed.mains.items()}
        y_of = {c: p for c, (p, _, _) in bed.crosses.items()}
        unit = "mm"
    else:
        # Every number between the first and the last, so each cell is one string wide.
        main_numbers, cross_numbers = [m for m, _ in crossings], [c for _, c in crossings]
        x_of = {m: float(m) for m in range(min(main_numbers), max(main_numbers) + 1)}
        y_of = {c: float(c) for c in range(min(cross_numbers), max(cross_numbers) + 1)}
        unit = ""
    mains = sorted(x_of, key=lambda m: x_of[m])
    crosses = sorted(y_of, key=lambda c: y_of[c])
    grid = np.full((len(crosses), len(mains)), np.nan)
    column_of = {m: k for k, m in enumerate(mains)}
    row_of = {c: k for k, c in enumerate(crosses)}
    for (main, cross), value in values.items():
        grid[row_of[cross], column_of[main]] = value

    extent = plan_extent(bed.outline() if bed else [(x_of[m], y_of[c]) for m, c in crossings])
    fig, ax = plt.subplots(figsize=(FIGURE_WIDTH_IN, plan_height(*extent, axes_width_in=6.0)), layout="constrained")
    mesh = ax.pcolormesh(cell_edges([x_of[m] for m in mains]), cell_edges([y_of[c] for c in crosses]),
                         np.ma.masked_invalid(grid), cmap=args.cmap, shading="flat", zorder=1)
    if bed:
        frame = Polygon(bed.outline(), closed=True, transform=ax.transData, facecolor="none", edgecolor="none")
        ax.add_patch(frame)
        mesh.set_clip_path(frame)
        segments = bed.segments()
        for (x0, y0), (x1, y1) in segments[0] + segments[1]:
            ax.plot([x0, x1], [y0, y1], color="0.6", linewidth=0.5, alpha=0.7, zorder=2)
        draw_outline(ax, bed, label_text=None, zorder=3)
    if failed:
        ax.scatter([x_of[m] for m, _ in failed], [y_of[c] for _, c in failed], marker="x", s=40, color="black",
                   zorder=4)
        note(fig, f"\u00d7: {len(failed)} loaded crossing{'s' if len(failed) != 1 else ''} whose point failed "
                  f"(no {args.value})")
    bar = fig.colorbar(mesh, ax=ax, shrink=0.9)
    bar.set_label(label(args.value))
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (mm)" if unit else "main")
    ax.set_ylabel("y (mm)" if unit else "cross")
    if not unit:
        ax.xaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
        ax.yaxis.set_major_locator(matplotlib.ticker.MaxNLocator(integer=True))
    lo = min(values, key=values.get)
    hi = max(values, key=values.get)
    detail = (f"{min(values.values()):.4g} at main {lo[0]}, cross {lo[1]}; "
              f"{max(values.values()):.4g} at main {hi[0]}, cross {hi[1]}")
    if args.where:
        detail = f"{where_text(args.where)}; {detail}"
    ax.set_title(title_with(scene_name(args.dir), f"{label(args.value).split(' (')[0]} at each loaded crossing",
                            detail))
    save(fig, args.out, args.dpi)


def cmd_workprecision(args):
    table = read_table(args.table, WORK_PRECISION_COLUMNS)
    # CPU time, when the table has it, is what a point costs whatever else the machine is doing.
    time_column = "cpu_ms" if "cpu_ms" in table.header else "wall_ms"
    methods, skipped, with_error = {}, 0, 0
    for i, row in enumerate(table.rows):
        error, wall = table.number(i, "error"), table.number(i, time_column)
        positive_error = math.isfinite(error) and error > 0
        with_error += positive_error
        if not (positive_error and math.isfinite(wall) and wall > 0):
            skipped += 1
            continue
        methods.setdefault(row["method"], []).append((wall, error, row["setting"]))
    if not table.rows:
        raise PlotError(f"{table.path}: no rows below the header")
    if not methods and with_error:
        raise PlotError(f"{table.path}: no row with both a positive error and a positive {time_column}")
    fig, ax = plt.subplots(figsize=(FIGURE_WIDTH_IN, 5.6), layout="constrained")
    if not methods:
        # A scene without in-plane motion is linear: every setting is exact but for rounding, and
        # an error of 0 has no place on a log axis. Said in the frame rather than refused.
        ax.text(0.5, 0.5, "no setting has a positive error: on this scene every one is exact\n"
                          "(no in-plane motion) or failed", transform=ax.transAxes, ha="center", va="center")
        ax.set_xticks([])
        ax.set_yticks([])
    for method, samples in methods.items():
        samples.sort()
        lines = ax.plot([s[0] for s in samples], [s[1] for s in samples], marker="o", linewidth=1.6, label=method)
        for wall, error, setting in samples:
            ax.annotate(setting, (wall, error), textcoords="offset points", xytext=(5, 4), fontsize=8.5,
                        color=lines[0].get_color())
    if methods:
        log_axes(ax)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(title="method", frameon=False)
    ax.set_xlabel(label(time_column))
    ax.set_ylabel("relative stiffness error")
    directory = os.path.dirname(os.path.abspath(args.table))
    scene = scene_name(directory) if os.path.isfile(os.path.join(directory, "manifest.json")) else \
        os.path.splitext(os.path.basename(args.table))[0]
    ax.set_title(title_with(scene, "work-precision (lower left is better)"))
    if skipped:
        note(fig, f"{skipped} row{'s' if skipped != 1 else ''} without a positive error or time left out")
    save(fig, args.out, args.dpi)


# ----------------------------------------------------------------------------------------------
# Command line

class Parser(argparse.ArgumentParser):
    """argparse with its errors on one line, as every other error of this script."""

    def error(self, message):
        print(f"{PROGRAM}: error: {' '.join(message.split())} (see {self.prog} --help)", file=sys.stderr)
        sys.exit(2)


def build_parser():
    parser = Parser(prog=PROGRAM, description="Figures from the CSV files of a stringbed run.")
    commands = parser.add_subparsers(dest="command", required=True, metavar="SUBCOMMAND")

    def add(name, function, help_text):
        command = commands.add_parser(name, help=help_text, description=help_text)
        command.set_defaults(function=function)
        command.add_argument("--out", required=True, metavar="FILE", help="figure to write: .png, .svg or .pdf")
        command.add_argument("--dpi", type=float, default=100.0, help="pixels per inch, at most 4000 (default 100: 800 px wide)")
        return command

    deformed = add("deformed", cmd_deformed, "the deformed bed of one point in 3-D, u_z exaggerated (field.csv)")
    slipmap = add("slipmap", cmd_slipmap, "slipped crossings red, held blue, of one point (field.csv)")
    for command in (deformed, slipmap):
        command.add_argument("dir", metavar="DIR", help="output directory of stringbed run")
        command.add_argument("--point", type=int, help="point number (default: the first point in field.csv)")
        command.add_argument("--bed", metavar="BED.csv", help="bed file (stringbed bed): strings to the frame")
    deformed.add_argument("--scale", type=float, default=10.0, help="exaggeration of u_z (default 10)")
    deformed.add_argument("--elev", type=float, default=28.0, help="view elevation, degrees (default 28)")
    deformed.add_argument("--azim", type=float, default=-60.0, help="view azimuth, degrees (default -60)")
    deformed.add_argument("--cmap", default="viridis", help="matplotlib colour map of u_z (default viridis)")
    slipmap.add_argument("--arrows", action="store_true", help="draw in-plane displacements as arrows")
    slipmap.add_argument("--arrow-scale", type=float, help="arrow length per mm of displacement (default: "
                                                            "the largest arrow 0.9 spacing long)")

    curves = add("curves", cmd_curves, "force-deflection curves of every point in curve.csv")
    curves.add_argument("dir", metavar="DIR", help="output directory of stringbed run")
    curves.add_argument("--label-by", metavar="PATH", help="swept parameter naming each curve "
                                                           "(default: the swept parameters that vary)")

    series = add("series", cmd_series, "an output of points.csv against a swept parameter")
    series.add_argument("dir", metavar="DIR", help="output directory of stringbed run")
    series.add_argument("--x", required=True, metavar="PATH", help="swept parameter along x")
    series.add_argument("--y", required=True, metavar="COLUMN", help="result column along y")
    series.add_argument("--group", metavar="PATH", help="swept parameter: one line per value")

    heatmap = add("heatmap", cmd_heatmap, "one value per loaded crossing over the head (load-position sweep)")
    heatmap.add_argument("dir", metavar="DIR", help="output directory of stringbed run")
    heatmap.add_argument("--bed", metavar="BED.csv", help="bed file (stringbed bed): positions and outline")
    heatmap.add_argument("--value", default="stiffness_N_per_mm", metavar="COLUMN",
                         help="result column (default stiffness_N_per_mm)")
    heatmap.add_argument("--cmap", default="viridis", help="matplotlib colour map (default viridis)")

    for command in (curves, series, heatmap):
        command.add_argument("--where", action="append", metavar="PATH=VALUE",
                             help="keep only the points with this swept value (repeatable)")

    work = add("workprecision", cmd_workprecision,
               "error against CPU time (cpu_ms; wall_ms in an older table), log-log, one line per method")
    work.add_argument("table", metavar="TABLE.csv", help="table of stringbed converge")
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        check_output(args.out)
        # matplotlib draws at most 2^16 pixels a side; the figures are 8 inches wide.
        if not (0 < args.dpi <= MAX_DPI):
            raise PlotError(f"--dpi {args.dpi}: must be > 0 and at most {MAX_DPI:g}")
        if getattr(args, "arrow_scale", None) is not None and not (0 < args.arrow_scale < math.inf):
            raise PlotError(f"--arrow-scale {args.arrow_scale}: must be a finite number > 0")
        if getattr(args, "cmap", None) is not None and args.cmap not in matplotlib.colormaps:
            near = difflib.get_close_matches(args.cmap, list(matplotlib.colormaps), n=1)
            raise PlotError(f'--cmap "{args.cmap}": not a matplotlib colour map'
                            + (f'; did you mean "{near[0]}"?' if near else ""))
        args.function(args)
    except PlotError as error:
        print(f"{PROGRAM}: error: {' '.join(str(error).split())}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
