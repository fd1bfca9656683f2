#!/usr/bin/env python3
"""A borg-gen that fails in one way (BORG_FAKE_MODE), for selftest.py.

Runs the real borg-gen ($BORG_REAL_GEN) with the same arguments, then:
  broken-header   appends a line that does not compile to the header
  aborting-graph  appends a static initializer that aborts the program
  unplaced-error  prints an error without FILE:LINE:COL and exits with status 1
  crash           dies of SIGSEGV
  hang            sleeps for a minute
"""
import os
import signal
import subprocess
import sys
import time

mode = os.environ["BORG_FAKE_MODE"]
if mode == "crash":
    os.kill(os.getpid(), signal.SIGSEGV)
if mode == "hang":
    time.sleep(60)
if mode == "unplaced-error":
    sys.stderr.write("borg-gen: error: something went wrong somewhere\n1 error in x.config; nothing written\n")
    sys.exit(1)
status = subprocess.call([os.environ["BORG_REAL_GEN"]] + sys.argv[1:])
if status != 0:
    sys.exit(status)
header = sys.argv[sys.argv.index("-o") + 1]
with open(header, "a", encoding="utf-8") as f:
    if mode == "broken-header":
        f.write("\nstatic_assert(false, \"broken on purpose by the self-test\");\n")
    elif mode == "aborting-graph":
        f.write("\n#include <cstdlib>\ninline const int borg_random_selftest_abort = (std::abort(), 0);\n")
    else:
        sys.exit("fake_borg_gen.py: unknown BORG_FAKE_MODE " + mode)
