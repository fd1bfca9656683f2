#!/usr/bin/env python3
"""Runs borg-bench briefly and checks what it reports, not how fast:

    check_bench.py BORG_BENCH --sizes 10 100 1000 [--counted]

Every benchmark borg-bench is meant to have must be there (borg, the
same-semantics baseline and the bare one, for walk_and_grab and each
scaling N), none may have failed, every borg benchmark must report
allocs_per_tick (and, with --counted, 0 of them), and each scaling
benchmark must run N instances.
"""
import argparse
import json
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bench")
    ap.add_argument("--sizes", type=int, nargs="+", required=True)
    ap.add_argument("--counted", action="store_true", help="allocations are counted: require 0 per tick")
    a = ap.parse_args()
    try:
        out = subprocess.run([a.bench, "--benchmark_format=json", "--benchmark_min_time=0.01"],
                             capture_output=True, text=True)
    except OSError as e:
        sys.exit(f"check_bench: cannot run {a.bench}: {e.strerror}")
    if out.returncode != 0:
        sys.exit(f"check_bench: {a.bench} exited with {out.returncode}:\n{out.stderr}")
    try:
        rows = {b["name"]: b for b in json.loads(out.stdout)["benchmarks"]}
    except (ValueError, KeyError) as e:
        sys.exit(f"check_bench: {a.bench} did not print benchmark JSON ({e}):\n{out.stdout[:2000]}")
    kinds = ("borg", "same_semantics", "bare")
    expected = [f"BM_tick_walk_and_grab_{k}" for k in kinds]
    for n in a.sizes:
        expected += [f"BM_tick_scaling_{k}/{n}" for k in kinds]
    problems = []
    for name in expected:
        b = rows.get(name)
        if b is None:
            problems.append(f"{name}: missing")
            continue
        if b.get("error_occurred"):
            problems.append(f"{name}: {b.get('error_message')}")
        if "_borg" in name:
            if "allocs_per_tick" not in b:
                problems.append(f"{name}: no allocs_per_tick counter")
            elif a.counted and b["allocs_per_tick"] != 0:
                problems.append(f"{name}: {b['allocs_per_tick']} allocations per tick")
        if "/" in name and b.get("instances") != int(name.rsplit("/", 1)[1]):
            problems.append(f"{name}: runs {b.get('instances')} instances")
    extra = sorted(set(rows) - set(expected))
    if problems:
        sys.exit("check_bench: " + "; ".join(problems))
    print(f"check_bench: {len(expected)} benchmarks, all present and running" + (f" (also: {', '.join(extra)})" if extra else ""))


if __name__ == "__main__":
    main()
