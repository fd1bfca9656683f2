#!/usr/bin/env python3
"""Measures what a behavior graph costs to build, for graphs of N behaviors
in each shape of the scaling benchmark (benchmarks/scaling/make_scaling.py:
tree, wide, chain):

  - borg-gen: wall time and peak memory to write the header;
  - each compiler: wall time and peak memory to compile a file that holds
    only the graph's executive, its start and its tick
    (scaling/build_cost_tick.cpp), and the size of that object (`size`).

    build_cost.py --borg-gen build/release/generator/borg-gen \\
                  [--shapes tree wide chain] [--sizes 10 100 1000] [--compilers g++ clang++]
                  [--flags=-O2] [--runs K] [--json out.json]

Prints a Markdown table, one row per shape and N. With --runs K > 1 each
graph is generated and compiled K times and a time or peak is the median
of the runs with their range (min–max). Peak memory is the largest resident
set of the process and its children (os.wait4), so the compiler proper is
counted, not only its driver. A compile that fails is reported (shape, N,
compiler, its first error lines) and marked FAILED in the table; the other
rows go on, and the exit status is 1.
"""
import argparse
import json
import os
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHAPES = ("tree", "wide", "chain")


class Failed(Exception):
    """A command that failed: what it was, and the first lines that say why."""

    def __init__(self, what, lines):
        super().__init__(what)
        self.what = what
        self.lines = lines


def first_error_lines(text, count=8):
    lines = text.splitlines()
    errors = [i for i, line in enumerate(lines) if "error" in line or "fatal" in line]
    start = errors[0] if errors else max(0, len(lines) - count)
    if errors and start > 0 and "In file included from" not in lines[start]:
        start = max(0, start - 1)  # the line naming the function or instantiation, if any
    return lines[start:start + count]


def run_measured(cmd, what):
    """Runs cmd; returns (seconds, peak MiB). Raises Failed if it cannot be run or fails."""
    start = time.monotonic()
    with tempfile.TemporaryFile() as err:
        try:
            proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err)
        except OSError as e:
            raise Failed(what, [f"cannot run {cmd[0]}: {e.strerror}"]) from None
        _, status, usage = os.wait4(proc.pid, 0)
        seconds = time.monotonic() - start
        err.seek(0)
        text = err.read().decode(errors="replace")
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        how = f"exit status {code}" if code > 0 else f"killed by signal {-code}"
        raise Failed(what, [f"{shlex.join(cmd)}: {how}"] + first_error_lines(text))
    return seconds, usage.ru_maxrss / 1024.0


def object_size(path):
    out = subprocess.run(["size", path], capture_output=True, text=True)
    lines = out.stdout.splitlines()
    if out.returncode != 0 or len(lines) < 2:
        return None
    text, data, bss = (int(x) for x in lines[1].split()[:3])
    return {"text": text, "data": data, "bss": bss}


def summary(values):
    """median, min, max of a list of numbers."""
    return {"median": statistics.median(values), "min": min(values), "max": max(values)}


def cell(s, fmt, runs):
    if s is None:
        return "FAILED"
    if runs == 1:
        return format(s["median"], fmt)
    return f'{format(s["median"], fmt)} ({format(s["min"], fmt)}–{format(s["max"], fmt)})'


def measure(a, work, shape, n):
    """One row: borg-gen and each compiler on the graph of `n` behaviors in `shape`, a.runs times."""
    ns = f"scaling_{shape}_{n}"
    config = os.path.join(work, f"{ns}.config")
    graph = os.path.join(work, f"{ns}_graph.hpp")
    header = os.path.join(work, f"{ns}.hpp")
    row = {"shape": shape, "n": n, "compilers": {}, "failures": []}
    gen_s, gen_mib = [], []
    try:
        out = subprocess.run([sys.executable, os.path.join(HERE, "scaling", "make_scaling.py"), str(n), "--shape", shape,
                              "--namespace", ns, "--config", config, "--cpp", graph], capture_output=True, text=True)
        if out.returncode != 0:
            raise Failed("make_scaling.py", first_error_lines(out.stderr))
        for _ in range(a.runs):
            s, mib = run_measured([a.borg_gen, config, "-o", header, "--namespace", ns], "borg-gen")
            gen_s.append(s)
            gen_mib.append(mib)
    except Failed as f:
        report_failure(row, shape, n, f.what, f.lines)
        row["borg_gen_s"] = None
        for cxx in a.compilers:
            row["compilers"][cxx] = None
        return row
    row["borg_gen_s"] = summary(gen_s)
    row["borg_gen_mib"] = summary(gen_mib)
    with open(header) as f:
        row["header_lines"] = sum(1 for _ in f)
    for cxx in a.compilers:
        obj = os.path.join(work, f"{ns}.{os.path.basename(cxx)}.o")
        cmd = [cxx, "-std=c++20", *shlex.split(a.flags), "-I", os.path.join(ROOT, "include"), "-I", work,
               f"-DBORG_SCALING_NAMESPACE={ns}", f'-DBORG_SCALING_HEADER="{ns}.hpp"',
               f'-DBORG_SCALING_GRAPH="{ns}_graph.hpp"', "-c",
               os.path.join(HERE, "scaling", "build_cost_tick.cpp"), "-o", obj]
        secs, mibs = [], []
        try:
            for k in range(a.runs):
                s, mib = run_measured(cmd, cxx)
                secs.append(s)
                mibs.append(mib)
                print(f"build_cost: {shape} N={n} {cxx} run {k + 1}/{a.runs}: {s:.1f} s, {mib:.0f} MiB", file=sys.stderr)
        except Failed as f:
            report_failure(row, shape, n, f.what, f.lines)
            row["compilers"][cxx] = None
            continue
        row["compilers"][cxx] = {"compile_s": summary(secs), "peak_mib": summary(mibs), "runs_s": secs,
                                 "runs_mib": mibs, "size": object_size(obj)}
    return row


def report_failure(row, shape, n, what, lines):
    row["failures"].append({"what": what, "lines": lines})
    print(f"build_cost: FAILED: shape {shape}, N = {n}, {what}:", file=sys.stderr)
    for line in lines:
        print(f"    {line}", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description="Build cost of borg graphs of N behaviors.")
    ap.add_argument("--borg-gen", required=True, help="the borg-gen program")
    ap.add_argument("--shapes", nargs="+", default=list(SHAPES), choices=SHAPES, help="graph shapes (default: all three)")
    ap.add_argument("--sizes", type=int, nargs="+", default=[10, 100, 1000])
    ap.add_argument("--compilers", nargs="+", default=["g++", "clang++"])
    ap.add_argument("--flags", default="-O2", help="compiler flags (default -O2)")
    ap.add_argument("--runs", type=int, default=1, help="runs of each measurement (default 1); K > 1: median and range")
    ap.add_argument("--json", help="also write the results here")
    a = ap.parse_args()
    if not (os.path.isfile(a.borg_gen) and os.access(a.borg_gen, os.X_OK)):
        sys.exit(f"build_cost: --borg-gen {a.borg_gen} is not an executable file")
    if a.runs < 1:
        sys.exit(f"build_cost: --runs must be at least 1, not {a.runs}")
    bad = [n for n in a.sizes if n < 1]
    if bad:
        sys.exit(f"build_cost: --sizes: {bad[0]} is not a positive number of behaviors")
    for cxx in a.compilers:
        if shutil.which(cxx) is None:
            sys.exit(f"build_cost: --compilers: {cxx} is not a program found on PATH")
    if shutil.which("size") is None:
        print("build_cost: `size` not found: the object sizes are left out", file=sys.stderr)
    rows = []
    try:
        with tempfile.TemporaryDirectory(prefix="borg-build-cost.") as work:
            for shape in a.shapes:
                for n in a.sizes:
                    rows.append(measure(a, work, shape, n))
    except KeyboardInterrupt:
        sys.exit("build_cost: interrupted")
    if a.json:
        try:
            with open(a.json, "w") as f:
                json.dump({"flags": a.flags, "runs": a.runs, "rows": rows}, f, indent=2)
        except OSError as e:
            print(f"build_cost: cannot write {a.json}: {e.strerror}", file=sys.stderr)
    head = ["shape", "N", "borg-gen s", "header lines"]
    for cxx in a.compilers:
        head += [f"{cxx} s", f"{cxx} peak MiB", f"{cxx} tick .text KiB"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        cells = [r["shape"], str(r["n"]), cell(r["borg_gen_s"], ".2f", a.runs), str(r.get("header_lines", "-"))]
        for cxx in a.compilers:
            c = r["compilers"].get(cxx)
            if c is None:
                cells += ["FAILED", "FAILED", "-"]
                continue
            size = c["size"]
            cells += [cell(c["compile_s"], ".1f", a.runs), cell(c["peak_mib"], ".0f", a.runs),
                      f'{size["text"] / 1024:.0f}' if size else "-"]
        print("| " + " | ".join(cells) + " |")
    print(f"\n(flags: {a.flags}; " + (f"median (min–max) of {a.runs} runs)" if a.runs > 1 else "one run)"))
    failures = [(r["shape"], r["n"], f["what"]) for r in rows for f in r["failures"]]
    if failures:
        print("\nFAILED: " + "; ".join(f"{s} N = {n} ({w})" for s, n, w in failures))
        sys.exit(1)


if __name__ == "__main__":
    main()
