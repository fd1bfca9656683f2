#!/usr/bin/env python3
"""The random-config runner reports what it must (run by CTest as random_configs.selftest).

    selftest.py BORG_GEN [run.py options...]

A plain config must compile and tick with the real borg-gen; with a
borg-gen broken in each way of fake_borg_gen.py, run.py must exit with
status 1 and name the failure.
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
RUN = os.path.join(os.path.dirname(HERE), "run.py")
PLAIN = os.path.join(HERE, "plain.config")
FAKE = os.path.join(HERE, "fake_borg_gen.py")

# mode -> what the summary must say
EXPECTED = {
    "broken-header": "does not compile",
    "aborting-graph": "fails when run",
    "unplaced-error": "borg-gen reports an error without a place",
    "crash": "borg-gen crashes",
    "hang": "borg-gen hangs",
}


def run(borg_gen, extra, env=None):
    cmd = [sys.executable, RUN, "--config", PLAIN, "--borg-gen", borg_gen, "--jobs", "1", "--gen-timeout", "5"] + extra
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    return p.returncode, p.stdout + p.stderr


def main():
    real, extra = sys.argv[1], sys.argv[2:]
    problems = 0
    status, out = run(real, extra)
    if status != 0 or "1 compiled and ticked, 0 failed" not in out:
        print("FAIL: the plain config does not compile and tick with %s (status %d):\n%s" % (real, status, out))
        problems += 1
    else:
        print("ok: the plain config compiles and ticks")
    for mode, expected in EXPECTED.items():
        env = dict(os.environ, BORG_FAKE_MODE=mode, BORG_REAL_GEN=real)
        status, out = run(FAKE, extra, env)
        if status != 1 or expected not in out or "1 failed" not in out:
            print("FAIL: with a borg-gen that does '%s', run.py exits with %d and does not report '%s':\n%s"
                  % (mode, status, expected, out))
            problems += 1
        else:
            print("ok: %s is reported as '%s'" % (mode, expected))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
