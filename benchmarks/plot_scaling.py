#!/usr/bin/env python3
"""Draws ns per tick against N for borg and its two hand-written baselines
(the same semantics, and the bare if-chain) from borg-bench's JSON, and
prints the Markdown table of benchmarks/README.md:

    borg-bench --benchmark_format=json --benchmark_repetitions=5 > bench.json
    plot_scaling.py bench.json -o docs/tick_scaling.svg

Log-log axes; one point per N (the median of the repetitions, or the single
run). Plain SVG, no plotting library needed. Each ratio (borg / a
baseline) is taken within the run, repetition by repetition, and its
median shown with its range.
"""
import argparse
import json
import math
import statistics
import sys

KINDS = (("borg", "borg", "#c0392b"),
         ("same_semantics", "same semantics by hand", "#2c3e50"),
         ("bare", "bare if-chain by hand", "#7f8c8d"))


def runs(rows, name):
    """The real times (ns) and allocs_per_tick of each repetition of benchmark `name`, in order."""
    out = []
    for b in rows:
        if b.get("run_name", b["name"]) != name or b.get("run_type") == "aggregate" or b.get("error_occurred"):
            continue
        factor = {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}.get(b.get("time_unit", "ns"))
        if factor is None or "real_time" not in b:
            raise ValueError(f"benchmark {name}: no real_time in ns, us, ms or s")
        out.append((b["real_time"] * factor, b.get("allocs_per_tick")))
    return out


def series(rows, prefix):
    """N -> the median real time (ns) of benchmark prefix/N."""
    names = sorted({b.get("run_name", b["name"]) for b in rows if b["name"].startswith(prefix + "/")})
    by_n = {}
    for name in names:
        try:
            n = int(name.split("/")[1].split("_")[0])
        except ValueError:
            continue
        by_n[n] = [t for t, _ in runs(rows, name)]
    return {n: statistics.median(v) for n, v in sorted(by_n.items()) if v}


def ratio_text(a, b):
    ratios = [x[0] / y[0] for x, y in zip(a, b) if y[0] > 0]
    if not ratios:
        return "-"
    return f"{statistics.median(ratios):.2f} ({min(ratios):.2f}–{max(ratios):.2f})"


def table(rows):
    graphs = [("walk_and_grab", "BM_tick_walk_and_grab_{}")]
    sizes = sorted(series(rows, "BM_tick_scaling_borg"))
    graphs += [(f"scaling N = {n}", "BM_tick_scaling_{}/" + str(n)) for n in sizes]
    lines = ["| graph | borg ns/tick | same semantics ns/tick | bare ns/tick | borg / same semantics (median, range) "
             "| borg / bare (median, range) | borg allocs/tick |",
             "|---|---|---|---|---|---|---|"]
    for label, pattern in graphs:
        b, s, h = (runs(rows, pattern.format(k)) for k in ("borg", "same_semantics", "bare"))
        if not b:
            continue
        med = lambda r: f"{statistics.median(x[0] for x in r):.1f}" if r else "-"
        allocs = max((x[1] or 0) for x in b)
        lines.append(f"| {label} | {med(b)} | {med(s)} | {med(h)} | {ratio_text(b, s)} | {ratio_text(b, h)} | {allocs:g} |")
    return "\n".join(lines)


def svg(data):
    w, h, left, right, top, bottom = 640, 400, 70, 200, 30, 50
    ns = sorted({n for d in data.values() for n in d})
    values = [v for d in data.values() for v in d.values()]
    x0, x1 = math.log10(min(ns)) - 0.15, math.log10(max(ns)) + 0.15
    if x1 - x0 < 0.5:
        x0, x1 = x0 - 0.5, x1 + 0.5
    y0, y1 = math.floor(math.log10(min(values))), math.ceil(math.log10(max(values)))
    if y1 == y0:
        y1 = y0 + 1
    px = lambda n: left + (math.log10(n) - x0) / (x1 - x0) * (w - left - right)
    py = lambda v: h - bottom - (math.log10(v) - y0) / (y1 - y0) * (h - top - bottom)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
           f'<rect width="{w}" height="{h}" fill="white"/>',
           f'<text x="{left}" y="18" font-size="14">borg-bench: ns per tick against N running behaviors</text>']
    for e in range(int(y0), int(y1) + 1):
        y = py(10 ** e)
        out.append(f'<line x1="{left}" y1="{y:.1f}" x2="{w - right}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{left - 8}" y="{y + 4:.1f}" text-anchor="end">{10 ** e:g}</text>')
    for n in ns:
        x = px(n)
        out.append(f'<line x1="{x:.1f}" y1="{top}" x2="{x:.1f}" y2="{h - bottom}" stroke="#eee"/>')
        out.append(f'<text x="{x:.1f}" y="{h - bottom + 18}" text-anchor="middle">{n}</text>')
    out.append(f'<text x="{(left + w - right) / 2:.0f}" y="{h - 10}" text-anchor="middle">N (instances running)</text>')
    out.append(f'<text x="16" y="{(top + h - bottom) / 2:.0f}" transform="rotate(-90 16 {(top + h - bottom) / 2:.0f})" '
               f'text-anchor="middle">ns per tick</text>')
    dy = 0
    for kind, label, color in KINDS:
        d = data.get(kind)
        if not d:
            continue
        pts = " ".join(f"{px(n):.1f},{py(v):.1f}" for n, v in d.items())
        out.append(f'<polyline points="{pts}" fill="none" stroke="{color}" stroke-width="2"/>')
        for n, v in d.items():
            out.append(f'<circle cx="{px(n):.1f}" cy="{py(v):.1f}" r="4" fill="{color}"/>')
            out.append(f'<text x="{px(n) + 7:.1f}" y="{py(v) - 6:.1f}" fill="{color}" font-size="11">{v:.0f}</text>')
        out.append(f'<line x1="{w - right + 15}" y1="{top + 20 + dy}" x2="{w - right + 40}" y2="{top + 20 + dy}" '
                   f'stroke="{color}" stroke-width="2"/>')
        out.append(f'<text x="{w - right + 46}" y="{top + 24 + dy}">{label}</text>')
        dy += 20
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("json")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    try:
        with open(a.json) as f:
            rows = json.load(f)["benchmarks"]
        data = {kind: series(rows, f"BM_tick_scaling_{kind}") for kind, _, _ in KINDS}
        text = table(rows)
    except OSError as e:
        sys.exit(f"plot_scaling: cannot read {a.json}: {e.strerror}")
    except (ValueError, KeyError, TypeError, IndexError) as e:
        sys.exit(f"plot_scaling: {a.json} is not borg-bench's JSON output ({e})")
    missing = [kind for kind, _, _ in KINDS if not data[kind]]
    if missing:
        sys.exit(f"plot_scaling: no BM_tick_scaling_{missing[0]}/N results in {a.json}")
    try:
        with open(a.output, "w") as f:
            f.write(svg(data))
    except OSError as e:
        sys.exit(f"plot_scaling: cannot write {a.output}: {e.strerror}")
    print(text)


if __name__ == "__main__":
    main()
