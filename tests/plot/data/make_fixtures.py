#!/usr/bin/python3
"""Writes the fixtures of the plot test that no stringbed command writes yet.

The run directories normal/, oblique/, tension/ and map/ come from
`stringbed run CONFIG.json --out NAME` on the configs beside this file (summary.csv removed).
This script adds:

- NAME/bed.csv for oblique/, tension/ and map/, in the format of `stringbed bed`: main k at
  x = margin + (k - 1) * spacing from y = 0 to the frame, likewise the crosses, margin = spacing;
- head/: a 16x19 superellipse head (100 sq in, length/width 1.33, exponent 2.2, the spacings of
  the 16x19-100 preset in docs/rackets.md) with strings ending on the outline, and a made-up
  load-position sweep over it in the [main, cross] form of scene.load.at, one point failed, and
  a made-up field of the point loaded at the centre;
- converge.csv: a made-up work-precision table of two methods.

The made-up numbers only need to look like results; the test checks figures, not values.
Usage: python3 tests/plot/data/make_fixtures.py   (rewrites the files; deterministic)
"""

import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def write(path, lines):
    with open(os.path.join(HERE, path), "w", newline="", encoding="utf-8") as stream:
        stream.write("".join(line + "\n" for line in lines))


def rectangle_bed(mains, crosses, main_spacing_mm, cross_spacing_mm):
    width = 2 * main_spacing_mm + (mains - 1) * main_spacing_mm
    length = 2 * cross_spacing_mm + (crosses - 1) * cross_spacing_mm
    lines = ["family,index,position_mm,begin_mm,end_mm"]
    lines += [f"main,{k},{main_spacing_mm * k:g},0,{length:g}" for k in range(1, mains + 1)]
    lines += [f"cross,{k},{cross_spacing_mm * k:g},0,{width:g}" for k in range(1, crosses + 1)]
    return lines


def head():
    exponent, ratio, area_mm2 = 2.2, 1.33, 100 * 645.16
    shape = math.gamma(1 + 1 / exponent) ** 2 / math.gamma(1 + 2 / exponent)
    width = math.sqrt(area_mm2 / (ratio * shape))
    a, b = width / 2, ratio * width / 2
    mains = [a + (k - 7.5) * 12.189 for k in range(16)]
    crosses = [b + (k - 9.0) * 13.469 for k in range(19)]

    def half_chord(offset, half, other):
        return other * (1 - abs(offset / half) ** exponent) ** (1 / exponent)

    lines = ["family,index,position_mm,begin_mm,end_mm"]
    for k, x in enumerate(mains, 1):
        h = half_chord(x - a, a, b)
        lines.append(f"main,{k},{x:.6g},{b - h:.6g},{b + h:.6g}")
    for k, y in enumerate(crosses, 1):
        w = half_chord(y - b, b, a)
        lines.append(f"cross,{k},{y:.6g},{a - w:.6g},{a + w:.6g}")
    write("head/bed.csv", lines)

    header = ("point,parameter_hash,scene.load.at,status,message,stiffness_N_per_mm,stiffness_lb_per_in,"
              "deflection_mm,max_slide_mm,slipped,crossings,increments,factorizations,solves,stiffness_error,"
              "deflection_error,residual,condition,plan,wall_ms")
    rows, point = [header], 0
    for m, x in enumerate(mains, 1):
        for c, y in enumerate(crosses, 1):
            r = (abs((x - a) / a) ** exponent + abs((y - b) / b) ** exponent) ** (1 / exponent)
            if r >= 1:
                continue  # no crossing outside the outline
            cell = f"[{m},{c}]"
            if (m, c) == (1, 9):
                rows.append(f'{point},{point:016x},"{cell}",collapsed_segment,a slide exceeded a segment\'s length,'
                            ',,,,,,,,,,,,,xz-paper,1.5')
            else:
                k = 18.3 * (1 + 0.1 * r * r + 2.5 * r ** 10)
                rows.append(f'{point},{point:016x},"{cell}",ok,,{k:.6g},{k * 5.71015:.6g},{100 / k:.6g},0,0,300,1,1,2,'
                            f'0,0,1e-15,170,z-linear,0.5')
            point += 1
    write("head/points.csv", rows)

    # The field of the point loaded at the centre (main 8, cross 10): a dimple that vanishes on
    # the frame, crossings near the loaded main slid sideways.
    centre_point = next(k for k, row in enumerate(rows[1:]) if '"[8,10]"' in row)
    field = ["point,main,cross,x_mm,y_mm,ux_mm,uy_mm,uz_mm,slipped"]
    for m, x in enumerate(mains, 1):
        for c, y in enumerate(crosses, 1):
            r = (abs((x - a) / a) ** exponent + abs((y - b) / b) ** exponent) ** (1 / exponent)
            if r >= 1:
                continue
            d = math.hypot(x - mains[7], y - crosses[9])
            uz = 5.5 * math.exp(-d / 70) * (1 - r ** 2)
            slid = abs(x - mains[7]) < 20 and abs(y - crosses[9]) < 70
            ux = (1.5 if slid else 0.1) * math.exp(-abs(y - crosses[9]) / 50)
            field.append(f"{centre_point},{m},{c},{x:.6g},{y:.6g},{ux:.6g},0,{uz:.6g},{int(slid)}")
    write("head/field.csv", field)
    with open(os.path.join(HERE, "head/manifest.json"), "w", encoding="utf-8") as stream:
        json.dump({"tool": "stringbed", "config_name": "head-16x19-100", "config": {"name": "head-16x19-100"}},
                  stream, indent=2)
        stream.write("\n")


def converge():
    lines = ["method,setting,stiffness_N_per_mm,slipped,error,wall_ms"]
    for n in (10, 30, 100, 300, 1000):
        lines.append(f"paper,increments={n},{16.70 * (1 + 0.05 / n):.6g},{16 + 30 // n},{0.05 / n:.6g},{0.9 * n:.6g}")
    for tol in (1e-2, 1e-3, 1e-4, 1e-5, 1e-6):
        lines.append(f"adaptive,tolerance={tol:g},{16.70 * (1 + 0.3 * tol):.6g},16,{0.3 * tol:.6g},"
                     f"{40 * (1e-2 / tol) ** 0.25:.6g}")
    lines.append("adaptive,tolerance=0,16.70,16,0,900")  # the reference itself: no error to plot
    write("converge.csv", lines)


def main():
    os.makedirs(os.path.join(HERE, "head"), exist_ok=True)
    write("oblique/bed.csv", rectangle_bed(10, 12, 12.0, 12.0))
    write("tension/bed.csv", rectangle_bed(16, 16, 12.0, 12.0))
    write("map/bed.csv", rectangle_bed(8, 10, 12.0, 12.0))
    head()
    converge()


if __name__ == "__main__":
    main()
