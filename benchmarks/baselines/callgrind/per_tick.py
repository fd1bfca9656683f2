#!/usr/bin/env python3
"""Instructions per iteration of one function, counted by callgrind:

    per_tick.py FUNCTION K1 K2 -- PROGRAM [ARGS...]

runs `PROGRAM ARGS... K1` and `PROGRAM ARGS... K2` under valgrind's
callgrind, counting only inside FUNCTION (--toggle-collect, its exact name
as callgrind shows it, e.g. "run_same(unsigned long)"), and prints
(count(K2) - count(K1)) / (K2 - K1): what one more iteration costs, setup
and teardown cancelled out.
"""
import re
import shutil
import subprocess
import sys
import tempfile


def main():
    args = sys.argv[1:]
    if len(args) < 5 or args[3] != "--":
        sys.exit("usage: per_tick.py FUNCTION K1 K2 -- PROGRAM [ARGS...]")
    fn = args[0]
    try:
        k1, k2 = int(args[1]), int(args[2])
    except ValueError:
        sys.exit(f"per_tick.py: K1 and K2 must be whole numbers, not '{args[1]}' and '{args[2]}'")
    if not 0 <= k1 < k2:
        sys.exit(f"per_tick.py: need 0 <= K1 < K2, not {k1} and {k2}")
    for tool in ("valgrind", "callgrind_annotate"):
        if shutil.which(tool) is None:
            sys.exit(f"per_tick.py: {tool} not found (Debian package valgrind)")
    cmd = args[4:]

    def count(k):
        with tempfile.NamedTemporaryFile(prefix="per_tick.", suffix=".callgrind") as out:
            run = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out.name}",
                                  f"--toggle-collect={fn}", *cmd, str(k)], capture_output=True, text=True)
            if run.returncode != 0:
                sys.exit(f"per_tick.py: {' '.join(cmd)} {k} failed under valgrind ({run.returncode}):\n{run.stderr[-2000:]}")
            text = subprocess.run(["callgrind_annotate", out.name], capture_output=True, text=True).stdout
        m = re.search(r"([\d,]+)\s+(?:\([^)]*\)\s+)?PROGRAM TOTALS", text)
        if m is None:
            sys.exit(f"per_tick.py: no PROGRAM TOTALS in callgrind's output for K = {k}")
        return int(m.group(1).replace(",", ""))

    a, b = count(k1), count(k2)
    if a == b:
        sys.exit(f"per_tick.py: nothing counted in '{fn}' (is it the exact name callgrind shows?)")
    print(f"{(b - a) / (k2 - k1):.1f}")


if __name__ == "__main__":
    main()
