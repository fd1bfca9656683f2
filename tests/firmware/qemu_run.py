#!/usr/bin/env python3
"""firmware.qemu_*: robot.elf on QEMU's mps2-an386 against pioneer-sim over TCP.

  qemu_run.py --case task|noise|sim_gone --sim pioneer-sim --world apartment.world
              --qemu qemu-system-arm --elf robot.elf [--timeout 300]

task:     pioneer-sim --report-on-exit; QEMU must exit 0 (the firmware says DONE), and the
          simulator's report must put the cup within 0.6 m of the kitchen (2.0, 4.5), held.
noise:    the same with pioneer-sim --noise 0.01 (one byte in a hundred it sends replaced).
sim_gone: pioneer-sim is killed (SIGKILL) while the robot drives to the table; the firmware
          must say sip_lost on its console, exit 3, within 3 s of emulated time after the
          last SIP (the sip_lost line's "for N s" plus the time to its exit line), and have
          sent no motion command after the stop.
Every process is bounded by a timeout and killed on every path; exit status 0 is a pass.
"""
import argparse
import math
import os
import re
import signal
import subprocess
import sys
import threading
import time

KITCHEN = (2.0, 4.5)


class proc_lines:
    """A process whose stdout and stderr are read line by line in a thread."""

    def __init__(self, name, argv):
        self.name = name
        self.argv = argv
        self.lines = []
        self.cond = threading.Condition()
        self.p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True, errors="replace")
        self.thread = threading.Thread(target=self._read, daemon=True)
        self.thread.start()

    def _read(self):
        for line in self.p.stdout:
            with self.cond:
                self.lines.append(line.rstrip("\n"))
                self.cond.notify_all()
        with self.cond:
            self.cond.notify_all()

    def wait_line(self, pattern, timeout):
        """The first match of pattern in a line within timeout s, or None."""
        rx = re.compile(pattern)
        deadline = time.monotonic() + timeout
        with self.cond:
            seen = 0
            while True:
                for line in self.lines[seen:]:
                    m = rx.search(line)
                    if m:
                        return m
                seen = len(self.lines)
                left = deadline - time.monotonic()
                if left <= 0 or (self.p.poll() is not None and not self.thread.is_alive()):
                    return None
                self.cond.wait(min(left, 0.2))

    def wait(self, timeout):
        try:
            return self.p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            return None

    def text(self):
        self.thread.join(timeout=5)
        with self.cond:
            return "\n".join(self.lines)

    def kill(self):
        if self.p.poll() is None:
            self.p.kill()
            self.p.wait(timeout=10)


def fail(msg, *procs):
    print(f"FAIL: {msg}")
    for p in procs:
        if p is not None:
            print(f"---- {p.name} ({' '.join(p.argv)}):\n{p.text()}")
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", choices=["task", "noise", "sim_gone"], required=True)
    ap.add_argument("--sim", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--qemu", required=True)
    ap.add_argument("--elf", required=True)
    ap.add_argument("--timeout", type=float, default=300)
    a = ap.parse_args()
    for f in (a.sim, a.world, a.elf):
        if not os.path.exists(f):
            fail(f"{f} does not exist (build pioneer-sim, and robot.elf with firmware_footprint or scripts/firmware)")

    sim_argv = [a.sim, "--port", "0", "--world", a.world, "--report-on-exit"]
    if a.case == "noise":
        sim_argv += ["--noise", "0.01"]
    sim = qemu = None
    try:
        sim = proc_lines("pioneer-sim", sim_argv)
        m = sim.wait_line(r"listening on 127\.0\.0\.1:(\d+)", 10)
        if not m:
            fail("pioneer-sim did not say 'listening on 127.0.0.1:PORT' within 10 s", sim)
        port = int(m.group(1))
        qemu_argv = ["timeout", str(int(a.timeout)), a.qemu, "-M", "mps2-an386", "-nographic", "-monitor", "none",
                     "-semihosting-config", "enable=on,target=native", "-serial", f"tcp:127.0.0.1:{port}",
                     "-kernel", a.elf]
        started = time.monotonic()
        qemu = proc_lines("qemu", qemu_argv)

        if a.case == "sim_gone":
            # Mid-run: to_table started and the simulator enabled the motors (the robot drives).
            if not qemu.wait_line(r"start +to_table", 30):
                fail("the firmware did not start to_table within 30 s", qemu, sim)
            if not sim.wait_line(r"motors enabled", 30):
                fail("pioneer-sim did not enable the motors within 30 s", qemu, sim)
            sim.kill()
            killed = time.monotonic()
            rc = qemu.wait(30)
            if rc is None:
                fail("QEMU did not exit within 30 s of pioneer-sim's death", qemu, sim)
            out = qemu.text()
            print(out)
            if rc != 3:
                fail(f"QEMU's exit status is {rc}, not 3 (link lost)", qemu)
            lost = re.search(r"t= *([0-9.]+) s +link +sip_lost: no SIP from \S+ for ([0-9.]+) s", out)
            if not lost:
                fail("the console has no 'link     sip_lost: no SIP from ... for N s' line", qemu)
            ex = re.search(r"t= *([0-9.]+) s +exit 3: (\d+) motion commands sent after the stop", out)
            if not ex:
                fail("the console has no 'exit 3: N motion commands sent after the stop' line", qemu)
            emulated = float(lost.group(2)) + float(ex.group(1)) - float(lost.group(1))
            print(f"emulated time from the last SIP to the exit: {emulated:.2f} s "
                  f"(host: {time.monotonic() - killed:.2f} s from the kill to QEMU's exit)")
            if emulated > 3.0:
                fail(f"the firmware exited {emulated:.2f} s (emulated) after the last SIP: more than 3 s", qemu)
            if int(ex.group(2)) != 0:
                fail(f"{ex.group(2)} motion commands went out after the stop", qemu)
            print("PASS")
            return

        rc = qemu.wait(a.timeout + 10)
        if rc is None:
            fail(f"QEMU did not exit within {a.timeout + 10:.0f} s", qemu, sim)
        host_seconds = time.monotonic() - started
        out = qemu.text()
        print(out)
        if rc != 0:
            fail(f"QEMU's exit status is {rc}, not 0 (124: timeout; 1: the task failed; 3: the link was lost)", qemu, sim)
        if not re.search(r"^DONE after", out, re.M):
            fail("exit status 0 but no DONE line on the console", qemu)
        sim.p.send_signal(signal.SIGTERM)
        if sim.wait(10) is None:
            fail("pioneer-sim did not stop within 10 s of SIGTERM", sim)
        report = sim.text()
        robot = re.search(r"report: robot at x (-?[0-9.]+) m, y (-?[0-9.]+) m", report)
        cup = re.search(r"report: object cup at x (-?[0-9.]+) m, y (-?[0-9.]+) m, (held|not held)", report)
        if not robot or not cup:
            fail("pioneer-sim's report has no robot or no cup line", sim)
        cx, cy = float(cup.group(1)), float(cup.group(2))
        off = math.hypot(cx - KITCHEN[0], cy - KITCHEN[1])
        print(f"simulator: robot at ({robot.group(1)}, {robot.group(2)}), cup at ({cx:.2f}, {cy:.2f}) {cup.group(3)}, "
              f"{off:.2f} m from the kitchen {KITCHEN}; QEMU ran {host_seconds:.1f} s")
        if off >= 0.6:
            fail(f"the cup is {off:.2f} m from the kitchen (at most 0.6 m)", sim)
        if cup.group(3) != "held":
            fail("the cup is not in the gripper", sim)
        print("PASS")
    finally:
        for p in (qemu, sim):
            if p is not None:
                p.kill()


if __name__ == "__main__":
    main()
