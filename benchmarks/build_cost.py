#!/usr/bin/env python3
"""Measures what a behavior graph costs to build, for graphs of N behaviors
(the scaling benchmark's, benchmarks/scaling/make_scaling.py):

  - borg-gen: wall time and peak memory to write the header;
  - each compiler: wall time and peak memory to compile a file that holds
    only the graph's executive, its start and its tick
    (scaling/build_cost_tick.cpp), and the size of that object (`size`).

    build_cost.py --borg-gen build/release/generator/borg-gen \\
                  [--sizes 10 100 1000] [--compilers g++ clang++] [--flags=-O2] [--json out.json]

Prints a Markdown table. Peak memory is the largest resident set of the
process and its children (os.wait4), so the compiler proper is counted,
not only its driver.
"""
import argparse
import json
import os
import shlex
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def run_measured(cmd):
    """Runs cmd; returns (seconds, peak MiB, stderr text). Exits on failure."""
    start = time.monotonic()
    with tempfile.TemporaryFile() as err:
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err)
        _, status, usage = os.wait4(proc.pid, 0)
        seconds = time.monotonic() - start
        err.seek(0)
        text = err.read().decode(errors="replace")
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        sys.exit(f"build_cost: {shlex.join(cmd)} failed ({code}):\n{text[-4000:]}")
    return seconds, usage.ru_maxrss / 1024.0, text


def object_size(path):
    out = subprocess.run(["size", path], capture_output=True, text=True, check=True).stdout.splitlines()
    text, data, bss = (int(x) for x in out[1].split()[:3])
    return {"text": text, "data": data, "bss": bss}


def main():
    ap = argparse.ArgumentParser(description="Build cost of borg graphs of N behaviors.")
    ap.add_argument("--borg-gen", required=True, help="the borg-gen program")
    ap.add_argument("--sizes", type=int, nargs="+", default=[10, 100, 1000])
    ap.add_argument("--compilers", nargs="+", default=["g++", "clang++"])
    ap.add_argument("--flags", default="-O2", help="compiler flags (default -O2)")
    ap.add_argument("--json", help="also write the results here")
    a = ap.parse_args()
    if not os.access(a.borg_gen, os.X_OK):
        sys.exit(f"build_cost: {a.borg_gen} is not an executable borg-gen")
    rows = []
    with tempfile.TemporaryDirectory(prefix="borg-build-cost.") as work:
        for n in a.sizes:
            ns = f"scaling_{n}"
            config = os.path.join(work, f"{ns}.config")
            graph = os.path.join(work, f"{ns}_graph.hpp")
            header = os.path.join(work, f"{ns}.hpp")
            subprocess.run([sys.executable, os.path.join(HERE, "scaling", "make_scaling.py"), str(n),
                            "--namespace", ns, "--config", config, "--cpp", graph], check=True)
            gen_s, gen_mib, _ = run_measured([a.borg_gen, config, "-o", header, "--namespace", ns])
            with open(header) as f:
                header_lines = sum(1 for _ in f)
            row = {"n": n, "borg_gen_s": round(gen_s, 3), "borg_gen_mib": round(gen_mib, 1),
                   "header_lines": header_lines, "compilers": {}}
            for cxx in a.compilers:
                obj = os.path.join(work, f"{ns}.{os.path.basename(cxx)}.o")
                cmd = [cxx, "-std=c++20", *shlex.split(a.flags), "-I", os.path.join(ROOT, "include"), "-I", work,
                       f"-DBORG_SCALING_NAMESPACE={ns}", f'-DBORG_SCALING_HEADER="{ns}.hpp"',
                       f'-DBORG_SCALING_GRAPH="{ns}_graph.hpp"', "-c",
                       os.path.join(HERE, "scaling", "build_cost_tick.cpp"), "-o", obj]
                s, mib, _ = run_measured(cmd)
                row["compilers"][cxx] = {"compile_s": round(s, 2), "peak_mib": round(mib), **object_size(obj)}
                print(f"build_cost: N={n} {cxx}: {s:.1f} s, {mib:.0f} MiB", file=sys.stderr)
            rows.append(row)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"flags": a.flags, "rows": rows}, f, indent=2)
    head = ["N", "borg-gen s", "header lines"]
    for cxx in a.compilers:
        head += [f"{cxx} s", f"{cxx} peak MiB", f"{cxx} tick .text KiB"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for r in rows:
        cells = [str(r["n"]), f'{r["borg_gen_s"]:.2f}', str(r["header_lines"])]
        for cxx in a.compilers:
            c = r["compilers"][cxx]
            cells += [f'{c["compile_s"]:.1f}', str(c["peak_mib"]), f'{c["text"] / 1024:.0f}']
        print("| " + " | ".join(cells) + " |")
    print(f"\n(flags: {a.flags})")


if __name__ == "__main__":
    main()
