#!/usr/bin/python3
"""Runs tools/plot.py on the fixtures in tests/plot/data/ and checks what it writes.

Usage: check_plots.py SOURCE_DIR OUTPUT_DIR [figures|errors]

figures: every subcommand writes its figure, 800 px wide at the default dpi, with enough ink and
colours to be a plot rather than a blank or an error page; SVG and PDF by extension; the pure
helpers (cell parsing, outlines, labels, the heat map's grid) agree with values read here
independently of plot.py.
errors: a missing file, a missing column and a point that is not there each give one line on
stderr and exit code 2.
Prints "N passed, N failed" and exits non-zero on any failure.
"""

import csv
import importlib.util
import math
import os
import subprocess
import sys

sys.dont_write_bytecode = True  # importing tools/plot.py must not write into the source tree
SOURCE_DIR, OUTPUT_DIR = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
KIND = sys.argv[3] if len(sys.argv) > 3 else "figures"
PLOT = os.path.join(SOURCE_DIR, "tools", "plot.py")
DATA = os.path.join(SOURCE_DIR, "tests", "plot", "data")

passed, failed = 0, 0


def check(condition, what):
    global passed, failed
    if condition:
        passed += 1
    else:
        failed += 1
        print(f"FAILED: {what}")
    return condition


def run(*args):
    return subprocess.run([sys.executable, PLOT, *args], capture_output=True, text=True, timeout=300)


def data(*parts):
    return os.path.join(DATA, *parts)


def out(name):
    return os.path.join(OUTPUT_DIR, name)


def check_png(path, min_height=400, min_colours=40):
    import matplotlib.image
    import numpy as np

    image = matplotlib.image.imread(path)
    height, width = image.shape[:2]
    rgb = np.round(image[:, :, :3] * 255).astype(np.int32)
    ink = float(np.mean(rgb.min(axis=2) < 200))  # share of pixels that are not near white
    colours = len(np.unique(rgb.reshape(-1, 3) @ np.array([65536, 256, 1])))
    check(width == 800, f"{path}: 800 px wide at 100 dpi, got {width}")
    check(height >= min_height, f"{path}: at least {min_height} px high, got {height}")
    check(0.02 < ink < 0.9, f"{path}: between 2% and 90% of the pixels drawn, got {ink:.1%}")
    check(colours >= min_colours, f"{path}: at least {min_colours} colours (a plot, not a blank), got {colours}")
    return rgb


def red_pixels(rgb):
    """Pixels of the slipped colour #d62728, give or take antialiasing."""
    import numpy as np

    return int(np.sum((abs(rgb[:, :, 0] - 0xD6) < 12) & (abs(rgb[:, :, 1] - 0x27) < 12) & (abs(rgb[:, :, 2] - 0x28) < 12)))


def figure(name, *args, expect_red=None, expect_text=None):
    path = out(name)
    if os.path.exists(path):
        os.remove(path)
    result = run(*args, "--out", path)
    if not check(result.returncode == 0, f"{name}: exit code 0, got {result.returncode}: {result.stderr.strip()}"):
        return
    if not check(os.path.isfile(path) and os.path.getsize(path) > 5000, f"{name}: written and larger than 5 kB"):
        return
    if name.endswith(".png"):
        rgb = check_png(path)
        if expect_red is not None:
            red = red_pixels(rgb)
            check((red > 50) == expect_red, f"{name}: slipped crossings drawn red: expected "
                                            f"{'some' if expect_red else 'no'} red pixels, got {red}")
    elif name.endswith(".svg"):
        with open(path, encoding="utf-8") as stream:
            text = stream.read()
        check("<svg" in text and text.rstrip().endswith("</svg>"), f"{name}: a complete SVG document")
        # The SVG keeps each text as a comment beside its glyphs: no label may show math markup.
        check("mathdefault" not in text and "$" not in text, f"{name}: no text shows math markup")
        if expect_text is not None:
            check(f"<!-- {expect_text}" in text, f"{name}: a text {expect_text!r}")
    elif name.endswith(".pdf"):
        with open(path, "rb") as stream:
            content = stream.read()
        check(content.startswith(b"%PDF") and b"%%EOF" in content[-64:], f"{name}: a complete PDF document")


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as stream:
        return list(csv.DictReader(stream))


def slipped_count(point):
    return sum(1 for row in read_csv(data("oblique", "field.csv")) if row["point"] == str(point) and row["slipped"] == "1")


def figures():
    os.makedirs(OUTPUT_DIR, exist_ok=True)
    oblique, bed = data("oblique"), data("oblique", "bed.csv")
    # oblique/ has points with slipped crossings, normal/ (a normal load) none: red pixels must
    # appear in the one and not in the other. Which point slips is read from field.csv here.
    slipping = next(p for p in range(24) if slipped_count(p) > 0)
    figure("deformed.png", "deformed", oblique, "--point", str(slipping), "--bed", bed)
    figure("deformed-nobed.png", "deformed", data("oblique"), "--scale", "1")
    figure("slipmap.png", "slipmap", oblique, "--point", str(slipping), "--bed", bed, "--arrows", expect_red=True)
    figure("slipmap-nobed.png", "slipmap", oblique, "--point", str(slipping), expect_red=True)
    figure("slipmap-normal.png", "slipmap", data("normal"), "--bed", data("map", "bed.csv"), expect_red=False)
    figure("deformed-normal.png", "deformed", data("normal"), "--bed", data("map", "bed.csv"))
    figure("deformed-head.png", "deformed", data("head"), "--bed", data("head", "bed.csv"))
    figure("slipmap-head.png", "slipmap", data("head"), "--bed", data("head", "bed.csv"), "--arrows", expect_red=True)
    figure("curves.png", "curves", data("tension"))
    figure("curves-label.png", "curves", data("tension"), "--label-by", "scene.mains.tension_N",
           "--where", "scene.load.at={\"main\":8,\"cross\":8}")
    figure("curves-oblique.png", "curves", oblique, "--label-by", "scene.mains.diameter_mm")
    figure("series-tension.png", "series", data("tension"), "--x", "scene.mains.tension_N", "--y",
           "stiffness_N_per_mm", "--group", "scene.load.at")
    figure("series-diameter.png", "series", oblique, "--x", "scene.mains.diameter_mm", "--y", "slipped",
           "--group", "scene.friction.mu", "--where", "scene.load.force_N=100")
    figure("series-failed.png", "series", oblique, "--x", "scene.friction.mu", "--y", "max_slide_mm")
    figure("heatmap.png", "heatmap", data("map"), "--bed", data("map", "bed.csv"))
    figure("heatmap-nobed.png", "heatmap", data("map"), "--value", "deflection_mm")
    figure("heatmap-sparse.png", "heatmap", data("tension"), "--bed", data("tension", "bed.csv"),
           "--where", "scene.mains.tension_N=200")
    figure("heatmap-head.png", "heatmap", data("head"), "--bed", data("head", "bed.csv"))
    figure("workprecision.png", "workprecision", data("converge.csv"))
    # Log axes labelled as text (10 with a superscript exponent), not as math markup.
    figure("workprecision.svg", "workprecision", data("converge.csv"), expect_text="10\u207b")
    # A study where every setting is exact (no in-plane motion): a figure that says so.
    with open(data("converge.csv"), encoding="utf-8") as f:
        header, *rows = f.read().splitlines()
    error = header.split(",").index("error")
    with open(out("exact.csv"), "w", encoding="utf-8") as f:
        f.write(header + "\n")
        for row in rows:
            fields = row.split(",")
            fields[error] = "0"
            f.write(",".join(fields) + "\n")
    figure("workprecision-exact.svg", "workprecision", out("exact.csv"), expect_text="no setting has a positive error")
    figure("heatmap-head.svg", "heatmap", data("head"), "--bed", data("head", "bed.csv"))
    figure("curves.pdf", "curves", data("tension"))

    # A wider figure at a higher dpi keeps its layout: twice the pixels.
    path = out("series-200dpi.png")
    result = run("series", data("tension"), "--x", "scene.mains.tension_N", "--y", "stiffness_lb_per_in",
                 "--out", path, "--dpi", "200")
    if check(result.returncode == 0, f"--dpi 200: exit code 0, got {result.returncode}: {result.stderr.strip()}"):
        import matplotlib.image
        check(matplotlib.image.imread(path).shape[1] == 1600, "--dpi 200: 1600 px wide")

    helpers()


def helpers():
    spec = importlib.util.spec_from_file_location("plot", PLOT)
    plot = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plot)

    check(plot.parse_load_at("[8,10]") == (8, 10), "parse_load_at: [main, cross]")
    check(plot.parse_load_at('{"cross":10,"main":8}') == (8, 10), "parse_load_at: an object, keys in any order")
    check(plot.parse_load_at('"centre"') is None and plot.parse_load_at("[8]") is None,
          "parse_load_at: a named position or a short list is no crossing")
    check(plot.label("scene.mains.tension_N") == "mains tension (N)", "label: unit from the name's suffix")
    check(plot.label("scene.bed.main_spacing_mm") == "bed main spacing (mm)", "label: _mm")
    check(plot.label("stiffness_N_per_mm").endswith("(N/mm)"), "label: N/mm before N")
    check(plot.describe_points([0, 1, 2, 3, 5, 7, 8]) == "0-3, 5, 7-8", "describe_points: runs")

    # A rectangle's frame is the box of its string ends, corners included.
    rectangle = plot.Bed(data("map", "bed.csv"))
    check(sorted(rectangle.outline()) == [(0.0, 0.0), (0.0, 132.0), (108.0, 0.0), (108.0, 132.0)],
          f"outline of the 8x10 rectangle: its four corners, got {rectangle.outline()}")
    # A head's outline passes through every string end, in order around the centre: a convex polygon
    # whose signed area is positive and close to the strung area of 100 sq in.
    head = plot.Bed(data("head", "bed.csv"))
    outline = head.outline()
    check(len(outline) == 2 * (16 + 19), f"head outline through all 70 string ends, got {len(outline)}")
    area = 0.5 * sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(outline, outline[1:] + outline[:1]))
    check(0.95 * 64516 < area < 64516, f"head outline area just under 100 sq in (64516 mm^2), got {area:.0f}")
    cross_products = [(x1 - x0) * (y2 - y1) - (y1 - y0) * (x2 - x1) for (x0, y0), (x1, y1), (x2, y2) in
                      zip(outline, outline[1:] + outline[:1], outline[2:] + outline[:2])]
    check(all(c >= -1e-9 for c in cross_products), "head outline is convex (every turn to the left)")

    # The heat map's grid holds each point's value at its own main and cross (not transposed):
    # checked against points.csv read here.
    points = plot.read_points(data("map"), ["stiffness_N_per_mm"])
    values, failed_crossings = plot.heatmap_values(points, "stiffness_N_per_mm", range(len(points.rows)))
    rows = read_csv(data("map", "points.csv"))
    check(len(values) == len(rows) == 80 and not failed_crossings, "heat map: one value per point of the 8x10 map")
    check(all(math.isclose(values[(int(r["scene.load.at.main"]), int(r["scene.load.at.cross"]))],
                           float(r["stiffness_N_per_mm"])) for r in rows), "heat map: value at (main, cross)")
    points = plot.read_points(data("head"), ["stiffness_N_per_mm"])
    values, failed_crossings = plot.heatmap_values(points, "stiffness_N_per_mm", range(len(points.rows)))
    failed_rows = [r for r in read_csv(data("head", "points.csv")) if r["status"] != "ok"]
    check(failed_crossings == {plot.parse_load_at(r["scene.load.at"]) for r in failed_rows} and len(failed_rows) == 1,
          f"heat map: the failed point is marked, not coloured, got {failed_crossings}")

    # The series averages only where other swept parameters vary, and skips failed points.
    points = plot.read_points(data("oblique"), ["scene.mains.diameter_mm", "slipped"])
    groups, numeric, _, skipped, repeats = plot.series_data(
        points, "scene.mains.diameter_mm", "slipped", "scene.friction.mu", plot.filter_rows(points, ["scene.load.force_N=100"]))
    check(numeric and repeats == 1 and not skipped and len(groups) == 3 and all(len(s) == 4 for _, s in groups),
          "series: at force 100 N, 3 friction lines of 4 diameters, one point each, none failed")
    every = plot.series_data(points, "scene.mains.diameter_mm", "slipped", None, range(len(points.rows)))
    failures = sum(1 for r in read_csv(data("oblique", "points.csv")) if r["status"] != "ok")
    check(sum(every[3].values()) == failures > 0, f"series: the {failures} failed points are counted as skipped")

    # Cell edges are midpoints, with half a gap beyond the outer centres.
    check(plot.cell_edges([10.0, 20.0, 40.0]) == [5.0, 15.0, 30.0, 50.0], "cell_edges")

    # The loaded crossing of a named position ("top"): from the load_main and load_cross columns
    # the run writes, which the swept value alone does not give.
    named = os.path.join(OUTPUT_DIR, "named-load")
    os.makedirs(named, exist_ok=True)
    with open(os.path.join(named, "points.csv"), "w", encoding="utf-8") as f:
        f.write('point,parameter_hash,scene.load.at,status,load_main,load_cross\n'
                '0,0000000000000000,"""top""",ok,8,16\n')
    points = plot.read_points(named, ["load_main"])
    crossing = plot.load_crossing(points, 0, {"scene": {"load": {"at": "centre"}}})
    check(crossing == (8, 16), f"load_crossing: a named position's crossing from load_main and load_cross, got {crossing}")


def errors():
    os.makedirs(OUTPUT_DIR, exist_ok=True)
    cases = [
        ("a missing directory", ["curves", data("no-such-run")], "curve.csv"),
        ("a missing field.csv", ["deformed", data("map")], "field.csv"),
        ("a missing bed file", ["slipmap", data("oblique"), "--bed", data("no-bed.csv")], "no-bed.csv"),
        ("a missing result column", ["series", data("tension"), "--x", "scene.mains.tension_N", "--y", "stiffnes"],
         '"stiffnes"'),
        ("a missing swept column", ["series", data("tension"), "--x", "scene.mains.tension", "--y", "slipped"],
         "scene.mains.tension"),
        ("a point without a field", ["slipmap", data("oblique"), "--point", "999"], "999"),
        ("no load-position sweep", ["heatmap", data("oblique")], "scene.load.at.main"),
        ("a heat map with two points per crossing", ["heatmap", data("tension")], "--where"),
        ("a table without the columns", ["workprecision", data("map", "points.csv")], '"method"'),
        ("a folder for a table", ["workprecision", data("map")], "a folder, expected a CSV file"),
        ("errors but no times", ["workprecision", out("untimed.csv")], "no row with both a positive error and a positive"),
        ("an unknown output type", ["curves", data("tension"), "--out", out("curves.jpg")], ".png"),
        ("a --where value no point has", ["series", data("tension"), "--x", "scene.mains.tension_N", "--y", "slipped",
                                          "--where", "scene.mains.tension_N=1"], "150"),
        ("an --out under a file", ["curves", data("tension"), "--out", os.path.join(out("a-file"), "curves.png")], "a file stands"),
        ("an --out that is a folder", ["curves", data("tension"), "--out", out("a-folder.png")], "a-folder.png"),
        ("a dpi beyond matplotlib's image size", ["curves", data("tension"), "--dpi", "100000"], "at most 4000"),
        ("an infinite exaggeration", ["deformed", data("oblique"), "--scale", "inf"], "--scale inf"),
        ("another scene's bed file", ["heatmap", data("map"), "--bed", data("head", "bed.csv")],
         "a bed of 300 crossings, but the points of"),
        ("another scene's bed file for a field", ["slipmap", data("oblique"), "--bed", data("head", "bed.csv")],
         "has 120"),
        ("another scene's bed file, same size", ["deformed", data("oblique"), "--bed", out("shifted-bed.csv")],
         "do not cross at"),
        ("a negative arrow scale", ["slipmap", data("oblique"), "--arrows", "--arrow-scale", "-1"], "--arrow-scale"),
        ("an --out that is only a suffix", ["curves", data("tension"), "--out", out(".svg")], "a name before its suffix"),
        ("an --out of dots and a suffix", ["curves", data("tension"), "--out", out("..svg")], "a name before its suffix"),
        ("no --out", ["curves", data("tension")], "--out"),
        ("an option's bad value", ["slipmap", data("oblique"), "--point", "x"], "--point"),
    ]
    # A study whose errors are all positive but whose times are all 0: not an exact study.
    with open(data("converge.csv"), encoding="utf-8") as f:
        header, *rows = f.read().splitlines()
    columns = header.split(",")
    with open(out("untimed.csv"), "w", encoding="utf-8") as f:
        f.write(header + "\n")
        for row in rows:
            fields = row.split(",")
            for name in ("wall_ms", "cpu_ms"):
                if name in columns:
                    fields[columns.index(name)] = "0"
            f.write(",".join(fields) + "\n")
    # The oblique scene's bed with every string 1 mm further on: as many crossings, elsewhere.
    with open(data("oblique", "bed.csv"), encoding="utf-8") as f:
        header, *rows = f.read().splitlines()
    with open(out("shifted-bed.csv"), "w", encoding="utf-8") as f:
        f.write(header + "\n")
        for row in rows:
            family, index, position, begin, end = row.split(",")
            f.write(f"{family},{index},{float(position) + 1.0},{begin},{end}\n")
    with open(out("a-file"), "w", encoding="utf-8") as f:
        f.write("a file, not a folder\n")
    os.makedirs(out("a-folder.png"), exist_ok=True)
    for what, args, named in cases:
        if "--out" not in args and what != "no --out":
            args = args + ["--out", out("error.png")]
        result = run(*args)
        lines = result.stderr.strip().splitlines()
        check(result.returncode == 2, f"{what}: exit code 2, got {result.returncode}")
        check(len(lines) == 1 and lines[0].startswith("plot.py: error: ") and named in lines[0],
              f"{what}: one line naming {named}, got {result.stderr.strip()!r}")
        check("Traceback" not in result.stderr, f"{what}: no traceback")

    # A write that fails part way (a file size limit, as a full disk would) leaves the earlier
    # figure as it was and no partial file, for each output type.
    import resource

    def limited():
        resource.setrlimit(resource.RLIMIT_FSIZE, (20 * 1024, 20 * 1024))

    for suffix in (".png", ".svg", ".pdf"):
        target = out("kept" + suffix)
        earlier = b"an earlier figure\n"
        with open(target, "wb") as f:
            f.write(earlier)
        result = subprocess.run([sys.executable, PLOT, "deformed", data("oblique"), "--out", target],
                                capture_output=True, text=True, timeout=300, preexec_fn=limited)
        lines = result.stderr.strip().splitlines()
        check(result.returncode == 2, f"a failed {suffix} write: exit code 2, got {result.returncode}")
        check(len(lines) == 1 and "cannot write it: File too large" in lines[0],
              f"a failed {suffix} write: one line with the reason, got {result.stderr.strip()!r}")
        with open(target, "rb") as f:
            check(f.read() == earlier, f"a failed {suffix} write: the earlier figure kept")
        check(not os.path.exists(out(".kept" + suffix + ".partial")), f"a failed {suffix} write: no partial file")

    # A folder's name holding '$' (the title without a manifest) and a swept value holding one
    # (a label) are text, not math that fails to parse.
    import shutil

    dollars = out("m$\\bad$")
    shutil.rmtree(dollars, ignore_errors=True)
    shutil.copytree(data("tension"), dollars)
    os.remove(os.path.join(dollars, "manifest.json"))
    result = run("curves", dollars, "--out", out("dollars.png"))
    check(result.returncode == 0 and not result.stderr.strip(),
          f"a '$' in a folder's name: the figure is written, got {result.returncode} {result.stderr.strip()!r}")

    # An --out that is a symbolic link is written through, as stringbed bed writes its file; a
    # link planted under the partial file's name is not.
    real = out("real.svg")
    for path in (real, out("link.svg")):
        if os.path.lexists(path):
            os.remove(path)
    with open(real, "w", encoding="utf-8") as f:
        f.write("earlier\n")
    os.symlink(real, out("link.svg"))
    result = run("curves", data("tension"), "--out", out("link.svg"))
    check(result.returncode == 0 and os.path.islink(out("link.svg")), "a linked --out: written, still a link")
    with open(real, encoding="utf-8") as f:
        check(f.read().startswith("<?xml"), "a linked --out: the figure is in the file it points to")
    outside = out("outside.png")
    planted = out(".planted.png.partial")
    for path in (outside, planted, out("planted.png")):
        if os.path.lexists(path):
            os.remove(path)
    os.symlink(outside, planted)
    result = run("curves", data("tension"), "--out", out("planted.png"))
    lines = result.stderr.strip().splitlines()
    check(result.returncode == 2 and len(lines) == 1 and "cannot write it" in lines[0],
          f"a planted partial link: one line and exit code 2, got {result.returncode} {result.stderr.strip()!r}")
    check(not os.path.lexists(outside) and not os.path.lexists(out("planted.png")),
          "a planted partial link: nothing written through it")


(figures if KIND == "figures" else errors)()
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
