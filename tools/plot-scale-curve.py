#!/usr/bin/env python3
"""The scale curve of docs/performance.md as an SVG figure (no plotting library needed).

Reads what tools/scale-curve.sh prints (lines "5x  485 takes  wall 5.30 s  cpu 2.99 s  peak 56 MiB
clips.bin 113 MiB"; the thread lines are ignored) and draws two panels against the number of
takes, on log-log axes: time (CPU seconds, user + system, and wall seconds) and peak resident
memory, with the 1 GiB bound. A dotted line through the largest run shows growth proportional to
the takes (slope 1 on these axes).

    tools/scale-curve.sh build 1 5 20 104 | tee scale.txt
    tools/plot-scale-curve.py scale.txt docs/images/scale-curve.svg
    rsvg-convert -o scale-curve.png docs/images/scale-curve.svg   # to look at it
"""
import math
import re
import sys

ROW = re.compile(r"^(\d+)x\s+(\d+) takes\s+wall\s+([\d.]+) s\s+cpu\s+([\d.]+) s\s+peak\s+([\d.]+) MiB")


def read_rows(path):
    rows = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = ROW.match(line.strip())
            if m:
                rows.append(tuple(float(g) for g in m.groups()))
    if len(rows) < 2:
        sys.exit(f"{path}: fewer than two scale rows (expected tools/scale-curve.sh output)")
    return sorted(rows, key=lambda r: r[1])


def log_ticks(lo, hi):
    """1, 2 and 5 times the powers of ten between lo and hi."""
    ticks = []
    for e in range(math.floor(math.log10(lo)), math.ceil(math.log10(hi)) + 1):
        for m in (1, 2, 5):
            v = m * 10.0 ** e
            if lo <= v <= hi:
                ticks.append(v)
    return ticks


def label(v):
    return f"{v:,.0f}" if v >= 1 else f"{v:g}"


def panel(x0, y0, w, h, title, ylabel, xs, series, yrange, guide=None):
    """Log-log axes. series: list of (label, colour, ys, dashed)."""
    out = []
    xlo, xhi = 50.0, 20000.0
    ylo, yhi = yrange
    sx = lambda x: x0 + w * (math.log10(x) - math.log10(xlo)) / (math.log10(xhi) - math.log10(xlo))
    sy = lambda y: y0 + h - h * (math.log10(y) - math.log10(ylo)) / (math.log10(yhi) - math.log10(ylo))
    out.append(f'<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#444"/>')
    out.append(f'<text x="{x0 + w / 2}" y="{y0 - 12}" text-anchor="middle" font-size="15" '
               f'font-weight="bold">{title}</text>')
    for t in log_ticks(xlo, xhi):
        out.append(f'<line x1="{sx(t):.1f}" y1="{y0}" x2="{sx(t):.1f}" y2="{y0 + h}" stroke="#eee"/>')
        out.append(f'<text x="{sx(t):.1f}" y="{y0 + h + 18}" text-anchor="middle" font-size="12">{label(t)}</text>')
    for t in log_ticks(ylo, yhi):
        out.append(f'<line x1="{x0}" y1="{sy(t):.1f}" x2="{x0 + w}" y2="{sy(t):.1f}" stroke="#eee"/>')
        out.append(f'<text x="{x0 - 8}" y="{sy(t) + 4:.1f}" text-anchor="end" font-size="12">{label(t)}</text>')
    out.append(f'<text x="{x0 + w / 2}" y="{y0 + h + 40}" text-anchor="middle" font-size="13">'
               f'takes analysed, each with its mirrored copy (log scale)</text>')
    out.append(f'<text transform="translate({x0 - 55},{y0 + h / 2}) rotate(-90)" '
               f'text-anchor="middle" font-size="13">{ylabel} (log scale)</text>')
    if guide:
        value, text = guide
        out.append(f'<line x1="{x0}" y1="{sy(value):.1f}" x2="{x0 + w}" y2="{sy(value):.1f}" '
                   f'stroke="#c00" stroke-dasharray="6 4"/>')
        out.append(f'<text x="{x0 + w - 8}" y="{sy(value) - 6:.1f}" text-anchor="end" font-size="12" '
                   f'fill="#c00">{text}</text>')
    legend_y = y0 + 18
    for text, colour, ys, dashed in series:
        # Linear growth: proportional to the takes, through the largest run.
        slope = ys[-1] / xs[-1]
        out.append(f'<line x1="{sx(xlo):.1f}" y1="{sy(max(ylo, slope * xlo)):.1f}" x2="{sx(xhi):.1f}" '
                   f'y2="{sy(min(yhi, slope * xhi)):.1f}" stroke="{colour}" stroke-opacity="0.4" '
                   f'stroke-dasharray="2 3"/>')
        points = " ".join(f"{sx(x):.1f},{sy(y):.1f}" for x, y in zip(xs, ys))
        dash = ' stroke-dasharray="8 4"' if dashed else ""
        out.append(f'<polyline points="{points}" fill="none" stroke="{colour}" stroke-width="2"{dash}/>')
        for x, y in zip(xs, ys):
            out.append(f'<circle cx="{sx(x):.1f}" cy="{sy(y):.1f}" r="4" fill="{colour}"/>')
            out.append(f'<text x="{sx(x) - 7:.1f}" y="{sy(y) + 4:.1f}" text-anchor="end" font-size="11" '
                       f'fill="{colour}">{y:,.2f}</text>' if y < 10 else
                       f'<text x="{sx(x) - 7:.1f}" y="{sy(y) + 4:.1f}" text-anchor="end" font-size="11" '
                       f'fill="{colour}">{y:,.0f}</text>')
        out.append(f'<line x1="{x0 + 12}" y1="{legend_y}" x2="{x0 + 36}" y2="{legend_y}" stroke="{colour}" '
                   f'stroke-width="2"{dash}/>')
        out.append(f'<text x="{x0 + 42}" y="{legend_y + 4}" font-size="12">{text}</text>')
        legend_y += 18
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: tools/plot-scale-curve.py SCALE_OUTPUT.txt FIGURE.svg")
    rows = read_rows(sys.argv[1])
    takes = [r[1] for r in rows]
    wall = [r[2] for r in rows]
    cpu = [r[3] for r in rows]
    peak = [r[4] for r in rows]
    width, height = 1100, 460
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
             f'viewBox="0 0 {width} {height}" font-family="DejaVu Sans, sans-serif">',
             f'<rect width="{width}" height="{height}" fill="white"/>']
    parts += panel(90, 50, 400, 320, "Time of stepgraph analyze", "seconds", takes,
                   [("CPU (user + system)", "#1f5fa8", cpu, False),
                    ("wall (shared, loaded machine)", "#777", wall, True)],
                   (0.2, max(max(cpu), max(wall)) * 3))
    parts += panel(640, 50, 400, 320, "Peak resident memory", "MiB", takes,
                   [("peak RSS", "#2a8a3a", peak, False)], (10.0, 3000.0),
                   guide=(1024.0, "1 GiB bound"))
    parts.append(f'<text x="{width / 2}" y="{height - 14}" text-anchor="middle" font-size="12" fill="#555">'
                 f'dotted: growth proportional to the takes, through the largest run</text>')
    parts.append("</svg>")
    with open(sys.argv[2], "w", encoding="utf-8") as f:
        f.write("\n".join(parts) + "\n")


if __name__ == "__main__":
    main()
