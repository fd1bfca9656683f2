#!/usr/bin/env python3
"""The documentation checker's own test: check_docs.py passes every block of
fixtures/good.md, and reports in fixtures/bad.md exactly the problems its
expect comments name, each at its line.

Usage: test_check_docs.py --root DIR --borg-gen EXE --work DIR --cxx COMPILER [--cxxflag=FLAG]...
(the arguments of check_docs.py, passed through).
"""

from __future__ import annotations

import pathlib
import re
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
EXPECT = re.compile(r"^<!-- (?P<kind>expect|expect-detail): @(?P<anchor>directive|fence)(?:\+(?P<offset>\d+))?"
                    r"(?::(?P<column>\d+))? (?P<text>.*) -->$")


def run(arguments: list[str], fixture: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(HERE / "check_docs.py"), *arguments, str(HERE / "fixtures" / fixture)],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def expectations(path: pathlib.Path) -> list[tuple[str, int, str | None, str]]:
    """(kind, line, column, text) of every expect comment, its anchor resolved."""
    lines = path.read_text(encoding="utf-8").split("\n")
    out = []
    for n, line in enumerate(lines):
        m = EXPECT.match(line.strip())
        if not m:
            continue
        if m["anchor"] == "directive":
            target = next(k for k in range(n + 1, len(lines)) if lines[k].strip().startswith("<!-- check:"))
        else:
            target = next(k for k in range(n + 1, len(lines)) if lines[k].lstrip().startswith(("```", "~~~")))
        out.append((m["kind"], target + 1 + int(m["offset"] or 0), m["column"], m["text"]))
    return out


def main() -> int:
    arguments = sys.argv[1:]
    failures = 0

    good = run(arguments, "good.md")
    if good.returncode != 0 or "8 code blocks of" not in good.stdout:
        print("FAIL: fixtures/good.md must pass with its 8 blocks checked; check_docs.py said:\n" + good.stdout)
        failures += 1

    bad = run(arguments, "bad.md")
    output = bad.stdout.split("\n")
    if bad.returncode != 1:
        print(f"FAIL: fixtures/bad.md must fail with status 1, got {bad.returncode}")
        failures += 1
    wanted = expectations(HERE / "fixtures" / "bad.md")
    problems = 0
    for kind, line, column, text in wanted:
        where = f"bad.md:{line}:" + (f"{column}:" if column else "")
        if kind == "expect":
            problems += 1
            where = f"bad.md:{line}: error: "
        if not any(where in o and text in o for o in output):
            print(f"FAIL: no '{where}... {text}' in the output")
            failures += 1
    reported = sum(1 for o in output if re.search(r"bad\.md:\d+: error: ", o))
    if reported != problems:
        print(f"FAIL: {reported} problems reported, {problems} expected")
        failures += 1
    if f"{problems} problems in the code blocks of" not in bad.stdout:
        print(f"FAIL: the summary must count {problems} problems")
        failures += 1
    if failures:
        print("check_docs.py on fixtures/bad.md said:\n" + bad.stdout)
        return 1
    print(f"check_docs.py: fixtures/good.md passes, fixtures/bad.md gets its {problems} problems at their lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
