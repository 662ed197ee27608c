#!/usr/bin/env python3
"""Checks the committed results of a reference config that runs the paper's incremental scheme on
a rectangular bed under an oblique load (configs/reference/specimen-oblique.json) against a
second implementation of that scheme, written from the paper's equations and the conventions of
docs/model.md alone: dense matrices and numpy's LAPACK solver, sharing no code with the engine.
Under an oblique load nothing has a closed form, so this is what makes those numbers known to be
right and not only unchanged.

Each row must agree: the status; for a collapsed segment the length the message gives (to its
six digits); otherwise stiffness, deflection and largest slide to 1e-12 relative (they agree to
about 6e-16 on specimen-oblique) and the
number of slipped crossings exactly.

Usage: check_paper_scheme.py CONFIG RESULTS_DIR
"""
import csv
import json
import math
import pathlib
import re
import sys

import numpy as np

RTOL = 1e-12


def rectangle(bed):
    """Segments of a rectangular bed as (i, j, length, family); i, j node indices or None for
    a grommet, i at the smaller coordinate along the string. Node (m, c) is (m-1)*C + (c-1)."""
    m_count, c_count = bed["mains"], bed["crosses"]
    sx, sy = bed["main_spacing_mm"], bed["cross_spacing_mm"]
    mx, my = bed.get("margin_x_mm", sx), bed.get("margin_y_mm", sy)

    def node(m, c):
        return (m - 1) * c_count + (c - 1)

    segments = []
    for m in range(1, m_count + 1):  # a main runs along y through crosses 1..C
        ends = [None] + [node(m, c) for c in range(1, c_count + 1)] + [None]
        lengths = [my] + [sy] * (c_count - 1) + [my]
        segments += [(ends[k], ends[k + 1], lengths[k], "main") for k in range(c_count + 1)]
    for c in range(1, c_count + 1):  # a cross runs along x through mains 1..M
        ends = [None] + [node(m, c) for m in range(1, m_count + 1)] + [None]
        lengths = [mx] + [sx] * (m_count - 1) + [mx]
        segments += [(ends[k], ends[k + 1], lengths[k], "cross") for k in range(m_count + 1)]
    return m_count * c_count, segments, node


def paper_scheme(scene):
    """The paper's scheme: `increments` equal load steps, each solving K du = dF with K_x and K_z
    assembled at the state at the start of the step (forward Euler). Loads in the x-z plane:
    u_y stays zero, so the y system is not needed and the mains keep their lengths."""
    bed = scene["bed"]
    n, segments, node = rectangle(bed)
    t_main = scene.get("mains", {}).get("tension_N", 200.0)
    t_cross = scene.get("crosses", {}).get("tension_N", 200.0)
    d_main = scene.get("mains", {}).get("diameter_mm", 1.3)
    d_cross = scene.get("crosses", {}).get("diameter_mm", 1.3)
    friction = scene.get("friction", {})
    mu = friction.get("mu", 0.2)
    slip = friction.get("slip_mm", 0.2)
    post = friction.get("post_slip_mm", 100.0)
    alpha = scene.get("model", {}).get("alpha", 0.6)
    load = scene["load"]
    theta = math.radians(load.get("angle_deg", 0.0))
    f_x, f_z = load["force_N"] * math.sin(theta), load["force_N"] * math.cos(theta)
    loaded = node(load["at"]["main"], load["at"]["cross"])
    steps = scene["solver"]["increments"]

    # Eq. (5): the normal force at a crossing from the initial lengths of its four segments,
    # with the mean of the two diameters; Eq. (4): f_max = mu f_N.
    normal = np.zeros(n)
    diameter = 0.5 * (d_main + d_cross)
    for i, j, length, family in segments:
        tension = t_cross if family == "cross" else t_main
        for v in (i, j):
            if v is not None:
                normal[v] += diameter / 2 * tension / length
    f_max = mu * normal

    def current_length(u_x, i, j, length, family):
        if family == "main":
            return length  # u_y = 0
        return length - (u_x[i] if i is not None else 0.0) + (u_x[j] if j is not None else 0.0)

    u_x, u_z = np.zeros(n), np.zeros(n)
    for step in range(1, steps + 1):
        k_z, k_x = np.zeros((n, n)), np.zeros((n, n))
        # Eq. (9): the friction tangent, elastic up to slip_mm.
        tangent = f_max / np.where(np.abs(u_x) <= slip, slip, post)
        for i, j, length, family in segments:
            tension = t_cross if family == "cross" else t_main
            lbar = current_length(u_x, i, j, length, family)
            # Eq. (1): out-of-plane springs alpha T / Lbar on every segment.
            spring = alpha * tension / lbar
            for a, b in ((i, j), (j, i)):
                if a is not None:
                    k_z[a, a] += spring
                    if b is not None:
                        k_z[a, b] -= spring
            if family == "main":
                # Eq. (3): the mains' lateral springs T_y / Lbar in the x system.
                lateral = t_main / lbar
                for a, b in ((i, j), (j, i)):
                    if a is not None:
                        k_x[a, a] += lateral
                        if b is not None:
                            k_x[a, b] -= lateral
            else:
                # Eq. (2): friction along a cross, row i: K_i du_i - K_j du_j (and j likewise).
                for a, b in ((i, j), (j, i)):
                    if a is not None:
                        k_x[a, a] += tangent[a]
                        if b is not None:
                            k_x[a, b] -= tangent[b]
        load_x, load_z = np.zeros(n), np.zeros(n)
        load_x[loaded], load_z[loaded] = f_x / steps, f_z / steps
        u_x = u_x + np.linalg.solve(k_x, load_x)
        u_z = u_z + np.linalg.solve(k_z, load_z)
        shortest = min(current_length(u_x, i, j, length, family) for i, j, length, family in segments)
        if shortest <= 0.0:
            return {"status": "collapsed_segment", "shortest": shortest, "step": step}
    return {
        "status": "ok",
        "stiffness_N_per_mm": f_z / u_z[loaded],
        "deflection_mm": u_z[loaded],
        "max_slide_mm": float(np.max(np.abs(u_x))),
        "slipped": int(np.sum(np.abs(u_x) > slip)),
    }


def set_path(document, dotted, value):
    parts = dotted.split(".")
    for part in parts[:-1]:
        document = document.setdefault(part, {})
    document[parts[-1]] = value


def main() -> int:
    config = json.loads(pathlib.Path(sys.argv[1]).read_text(encoding="utf-8"))
    results = pathlib.Path(sys.argv[2])
    if config["scene"]["bed"]["shape"] != "rectangle" or config["scene"]["solver"]["method"] != "paper":
        print("check_paper_scheme.py: the config must run the paper's scheme on a rectangle", file=sys.stderr)
        return 2
    with open(results / "points.csv", newline="", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    swept = [name for name in rows[0] if name.startswith("scene.")] if rows else []
    wrong = 0  # rows that disagree
    for row in rows:
        problems = 0
        scene = json.loads(json.dumps(config["scene"]))
        for path in swept:
            set_path(scene, path[len("scene."):], json.loads(row[path]))
        expected = paper_scheme(scene)
        where = f"point {row['point']} ({', '.join(f'{p}={row[p]}' for p in swept)})"
        if row["status"] != expected["status"]:
            print(f"{where}: status {row['status']}, the second implementation gives {expected['status']}", file=sys.stderr)
            wrong += 1
            continue
        if expected["status"] == "collapsed_segment":
            found = re.search(r"would be (\S+) mm long", row["message"])
            if not found or float(found.group(1)) != float(f"{expected['shortest']:.6g}"):
                print(f"{where}: message '{row['message']}', the second implementation's shortest segment is "
                      f"{expected['shortest']:.6g} mm after increment {expected['step']}", file=sys.stderr)
                wrong += 1
            continue
        for column in ("stiffness_N_per_mm", "deflection_mm", "max_slide_mm"):
            got, want = float(row[column]), expected[column]
            if not abs(got - want) <= RTOL * abs(want):
                print(f"{where}: {column} {got!r}, the second implementation gives {want!r} "
                      f"(relative difference {abs(got - want) / abs(want):.2e})", file=sys.stderr)
                problems += 1
        if int(row["slipped"]) != expected["slipped"]:
            print(f"{where}: slipped {row['slipped']}, the second implementation gives {expected['slipped']}", file=sys.stderr)
            problems += 1
        wrong += 1 if problems else 0
    if not rows:
        print(f"{results / 'points.csv'}: no rows", file=sys.stderr)
        return 1
    print(f"{len(rows) - wrong} of {len(rows)} rows of {results / 'points.csv'} agree with the second implementation")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
