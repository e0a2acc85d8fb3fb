#!/usr/bin/env python3
"""Plot ocular_gaussian_bench's speed/accuracy trade as an SVG (standard library only).

Reads the JSON lines of ocular_gaussian_bench (bench/gaussian_bench.cpp) and draws, for the
"sas_like" preset of the "gaussian_area" rows: x = density + mesh time (s, log scale), y =
|relative mesh-area error| against the exact SAS (log scale); one polyline per structure and
mesher (vdb = ref's OpenVDB path, rt = OpenCL), each point labelled by its grid spacing H.
A second panel shows the same areas against the finest vdb mesh of each structure: the
grid's own error, without the (much larger) model error of the Gaussian surface vs the SAS.

usage: plot_gaussian.py RESULTS.jsonl [-o OUT.svg]   (default: RESULTS with .svg)
"""
import argparse
import json
import math
import os
import sys
from xml.sax.saxutils import escape

COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"]


def load(path):
    rows = []
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError as e:
                sys.exit(f"{path}:{n}: not JSON: {e}")
    return rows


def area_rows(rows):
    return [r for r in rows if r.get("bench") == "gaussian_area" and r.get("preset") == "sas_like"
            and "skipped" not in r]


def label_of(r):
    return f"{r['structure']} ({r.get('atoms', '?')} atoms)"


def series_vs_sas(rows):
    """{(structure, mesher): [(t, |err|, H, negative), ...]}, H descending: error vs exact SAS."""
    out = {}
    for r in area_rows(rows):
        for mesher in ("vdb", "rt"):
            t, e = r.get(f"{mesher}_total_s"), r.get(f"{mesher}_rel_err")
            if t is None or e is None or not (t > 0) or not math.isfinite(e) or e == 0:
                continue
            out.setdefault((label_of(r), mesher), []).append((float(t), abs(float(e)), float(r["H"]), e < 0))
    for v in out.values():
        v.sort(key=lambda p: -p[2])
    return out


def series_vs_finest(rows):
    """The same, but the error against the finest-H vdb mesh of the same structure (the grid's
    own discretization error, without the model error of the Gaussian surface vs the SAS)."""
    rs = area_rows(rows)
    finest = {}
    for r in rs:
        a = r.get("vdb_area_A2")
        if a is not None and math.isfinite(a) and a > 0:
            k = label_of(r)
            if k not in finest or r["H"] < finest[k][0]:
                finest[k] = (r["H"], a)
    out = {}
    for r in rs:
        k = label_of(r)
        if k not in finest:
            continue
        for mesher in ("vdb", "rt"):
            t, a = r.get(f"{mesher}_total_s"), r.get(f"{mesher}_area_A2")
            if t is None or a is None or not (t > 0) or not math.isfinite(a):
                continue
            e = (a - finest[k][1]) / finest[k][1]
            if e == 0:
                continue
            out.setdefault((k, mesher), []).append((float(t), abs(e), float(r["H"]), e < 0))
    for v in out.values():
        v.sort(key=lambda p: -p[2])
    return out


def log_range(values):
    lo, hi = min(values), max(values)
    a, b = math.floor(math.log10(lo)), math.ceil(math.log10(hi))
    if a == b:
        b += 1
    return a, b


def fmt_pow(e):
    return f"{10.0 ** e:g}" if -3 <= e <= 3 else f"1e{e}"


def panel(s, series, colors, ox, oy, pw, ph, title, ylabel):
    """Draws one log-log panel with its plot area at (ox, oy), size pw x ph."""
    ts = [p[0] for v in series.values() for p in v]
    es = [p[1] for v in series.values() for p in v]
    xa, xb = log_range(ts)
    ya, yb = log_range(es)

    def X(t):
        return ox + (math.log10(t) - xa) / (xb - xa) * pw

    def Y(e):
        return oy + ph - (math.log10(e) - ya) / (yb - ya) * ph

    s.append(f'<text x="{ox + pw / 2}" y="{oy - 12}" text-anchor="middle" font-size="13">{escape(title)}</text>')
    for e in range(xa, xb + 1):
        x = X(10.0 ** e)
        s.append(f'<line x1="{x:.1f}" y1="{oy}" x2="{x:.1f}" y2="{oy + ph}" stroke="#ddd"/>')
        s.append(f'<text x="{x:.1f}" y="{oy + ph + 18}" text-anchor="middle">{fmt_pow(e)}</text>')
        if e < xb:
            for k in range(2, 10):
                xm = X(k * 10.0 ** e)
                s.append(f'<line x1="{xm:.1f}" y1="{oy + ph}" x2="{xm:.1f}" y2="{oy + ph - 4}" stroke="#888"/>')
    for e in range(ya, yb + 1):
        y = Y(10.0 ** e)
        s.append(f'<line x1="{ox}" y1="{y:.1f}" x2="{ox + pw}" y2="{y:.1f}" stroke="#ddd"/>')
        s.append(f'<text x="{ox - 8}" y="{y + 4:.1f}" text-anchor="end">{fmt_pow(e)}</text>')
        if e < yb:
            for k in range(2, 10):
                ym = Y(k * 10.0 ** e)
                s.append(f'<line x1="{ox}" y1="{ym:.1f}" x2="{ox + 4}" y2="{ym:.1f}" stroke="#888"/>')
    s.append(f'<rect x="{ox}" y="{oy}" width="{pw}" height="{ph}" fill="none" stroke="black"/>')
    s.append(f'<text x="{ox + pw / 2}" y="{oy + ph + 40}" text-anchor="middle">'
             'density + mesh time (s, log scale)</text>')
    s.append(f'<text transform="translate({ox - 58},{oy + ph / 2}) rotate(-90)" text-anchor="middle">'
             f'{escape(ylabel)}</text>')
    for (name, mesher), pts in sorted(series.items()):
        color = colors[name]
        dash = "" if mesher == "vdb" else ' stroke-dasharray="6,4"'
        path = " ".join(f"{X(t):.1f},{Y(e):.1f}" for t, e, _, _ in pts)
        s.append(f'<polyline points="{path}" fill="none" stroke="{color}" stroke-width="1.8"{dash}/>')
        for t, e, h, neg in pts:
            x, y = X(t), Y(e)
            if mesher == "vdb":
                s.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="{color}"/>')
            else:
                s.append(f'<rect x="{x - 3.5:.1f}" y="{y - 3.5:.1f}" width="7" height="7" fill="white" '
                         f'stroke="{color}" stroke-width="1.5"/>')
            lab = f"{h:g}" + ("−" if neg else "")
            dy = -5 if mesher == "vdb" else 13
            s.append(f'<text x="{x + 6:.1f}" y="{y + dy:.1f}" font-size="10" fill="{color}">{lab}</text>')


def plot(rows, out_path, title):
    top, bottom = series_vs_sas(rows), series_vs_finest(rows)
    W, H = 940, 1000
    ox, pw, ph = 90, 560, 360
    names = sorted({k[0] for k in top} | {k[0] for k in bottom})
    colors = {n: COLORS[i % len(COLORS)] for i, n in enumerate(names)}
    s = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" '
         f'font-family="sans-serif" font-size="12">',
         f'<rect width="{W}" height="{H}" fill="white"/>',
         f'<text x="{W / 2}" y="24" text-anchor="middle" font-size="15">{escape(title)}</text>']
    panel(s, top, colors, ox, 70, pw, ph, "mesh area vs the exact SAS (Bondi radii + 1.4 \u00c5)",
          "|area \u2212 exact SAS| / exact SAS")
    if bottom:
        panel(s, bottom, colors, ox, 70 + ph + 110, pw, ph,
              "mesh area vs the finest vdb mesh of the same structure (grid error only)",
              "|area \u2212 finest vdb area| / finest")
    lx, ly = ox + pw + 25, 80
    for n in names:
        for mesher in ("vdb", "rt"):
            dash = "" if mesher == "vdb" else ' stroke-dasharray="6,4"'
            s.append(f'<line x1="{lx}" y1="{ly}" x2="{lx + 30}" y2="{ly}" stroke="{colors[n]}" '
                     f'stroke-width="1.8"{dash}/>')
            s.append(f'<text x="{lx + 36}" y="{ly + 4}">{escape(n)}, {mesher}</text>')
            ly += 18
    ly += 10
    for line in ("labels: grid spacing H (\u00c5);", "\u2212 after H: area below the reference",
                 "solid, dots: vdb (OpenVDB on the CPU)", "dashed, squares: rt (OpenCL)",
                 "preset sas_like: \u03b1 = (r + 1.4)/\u221a(2 ln 2), I = 0.5",
                 "(one atom's isosurface = its SAS sphere)", "time: density + mesh (vdb),",
                 "density + marching cubes (rt)"):
        s.append(f'<text x="{lx}" y="{ly}" font-size="11" fill="#444">{escape(line)}</text>')
        ly += 15
    s.append("</svg>")
    with open(out_path, "w", encoding="utf-8") as f:
        f.write("\n".join(s) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("-o", "--output")
    a = ap.parse_args()
    rows = load(a.results)
    if not series_vs_sas(rows):
        sys.exit(f"{a.results}: no sas_like gaussian_area rows with times and errors")
    out = a.output or os.path.splitext(a.results)[0] + ".svg"
    meta = next((r for r in rows if r.get("bench") == "meta"), {})
    title = "Gaussian surface (sas_like): mesh-area error vs exact SAS against time"
    if meta.get("date_utc"):
        title += f" — {meta['date_utc'][:10]}"
    plot(rows, out, title)
    print(f"wrote {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
