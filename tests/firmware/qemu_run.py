#!/usr/bin/env python3
"""firmware.qemu_*: robot.elf on QEMU's mps2-an386 against pioneer-sim over TCP.

  qemu_run.py --case CASE --sim pioneer-sim --world apartment.world
              --qemu qemu-system-arm --elf robot.elf [--timeout 300]

task:     pioneer-sim --report-on-exit; QEMU must exit 0 (the firmware says DONE), and the
          simulator's report must put the cup within 0.6 m of the kitchen (2.0, 4.5), held.
noise:    the same with pioneer-sim --noise 0.01 (one byte in a hundred it sends replaced).
sim_gone: pioneer-sim is killed (SIGKILL) while the robot drives to the table; the firmware
          must say sip_lost on its console, exit 3, within 3 s of emulated time after the
          last SIP (the sip_lost line's "for N s" plus the time to its exit line), and have
          sent no motion command after the stop.
cut_mid_sip:  pioneer-sim --cut-mid-sip 50 (SIP 50 of the session sent half, then the connection
          closed; 5 s after OPEN, while the robot drives to the table: the simulator's last VEL
          or RVEL before the cut must be non-zero): the firmware must say sip_lost, exit 3 within
          3 s of emulated time after the last complete SIP, and have sent no motion command after
          the stop (as sim_gone). The simulator's cut line and its report must come.
cut_at_grip:  pioneer-sim --cut-after-command GRIPPER:2, the gripper's close (GRIPPER 2, the
          second GRIPPER the firmware sends, after the open): the firmware is mid-grab
          (closegripper started); the same checks.
cut_in_handshake: pioneer-sim --cut-after-command SYNC2 (no reply to SYNC2, the connection
          closed): the firmware must exit 2 with a 'FAILED: cannot connect: ...' line saying why,
          within the connection's connect_timeout (15 s) + 1 s of emulated time (its link line's
          t=) and 15 s + 20 s of host time.
rate_5hz: QEMU -append "--tick-hz 5": the task done as in task; the first console line says
          5 Hz, and the ticks are at most 5 a second of the task (+1).
rate_sim_50ms: pioneer-sim --cycle-ms 50, the firmware's default pacing (after each SIP): the
          task done as in task.
bad_tick_rate: QEMU -append "--tick-hz 1000" (the serial port on nothing: no simulator): exit 4
          with the console line naming --tick-hz 1000, before any connection attempt.
Every process is bounded by a timeout and killed on every path (each in its own process group,
the group killed); exit status 0 is a pass.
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
CUT_SIP = 50            # cut_mid_sip: 5 s after OPEN, the robot on its way to the table
HANDSHAKE_LIMIT = 15.0  # pioneer_connection's connect_timeout


class proc_lines:
    """A process whose stdout and stderr are read line by line in a thread."""

    def __init__(self, name, argv):
        self.name = name
        self.argv = argv
        self.lines = []
        self.cond = threading.Condition()
        # Its own process group, killed whole: `timeout qemu-system-arm ...` killed
        # alone would leave QEMU running.
        self.p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True, errors="replace", start_new_session=True)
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
        try:
            os.killpg(self.p.pid, signal.SIGKILL)  # the group: what the process started too
        except ProcessLookupError:
            pass
        if self.p.poll() is None:
            self.p.wait(timeout=10)


def fail(msg, *procs):
    print(f"FAIL: {msg}")
    for p in procs:
        if p is not None:
            print(f"---- {p.name} ({' '.join(p.argv)}):\n{p.text()}")
    sys.exit(1)


def check_lost(qemu, out):
    """The firmware lost the link: exit 3 within 3 s (emulated) of the last SIP, no motion after the stop."""
    rc = qemu.p.returncode
    if rc != 3:
        fail(f"QEMU's exit status is {rc}, not 3 (link lost)", qemu)
    lost = re.search(r"t= *([0-9.]+) s +link +sip_lost: no SIP from \S+ for ([0-9.]+) s", out)
    if not lost:
        fail("the console has no 'link     sip_lost: no SIP from ... for N s' line", qemu)
    ex = re.search(r"t= *([0-9.]+) s +exit 3: (\d+) motion commands sent after the stop", out)
    if not ex:
        fail("the console has no 'exit 3: N motion commands sent after the stop' line", qemu)
    emulated = float(lost.group(2)) + float(ex.group(1)) - float(lost.group(1))
    print(f"emulated time from the last SIP to the exit: {emulated:.2f} s")
    if emulated > 3.0:
        fail(f"the firmware exited {emulated:.2f} s (emulated) after the last SIP: more than 3 s", qemu)
    if int(ex.group(2)) != 0:
        fail(f"{ex.group(2)} motion commands went out after the stop", qemu)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", choices=["task", "noise", "sim_gone", "cut_mid_sip", "cut_at_grip", "cut_in_handshake",
                                       "rate_5hz", "rate_sim_50ms", "bad_tick_rate"], required=True)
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
    sim_argv += {"cut_mid_sip": ["--cut-mid-sip", str(CUT_SIP), "--log-commands"],
                 "cut_at_grip": ["--cut-after-command", "GRIPPER:2", "--log-commands"],
                 "cut_in_handshake": ["--cut-after-command", "SYNC2", "--log-commands"],
                 "rate_sim_50ms": ["--cycle-ms", "50"]}.get(a.case, [])
    append = {"rate_5hz": ["-append", "--tick-hz 5"], "bad_tick_rate": ["-append", "--tick-hz 1000"]}.get(a.case, [])
    sim = qemu = None
    try:
        serial = "null"
        if a.case != "bad_tick_rate":
            sim = proc_lines("pioneer-sim", sim_argv)
            m = sim.wait_line(r"listening on 127\.0\.0\.1:(\d+)", 10)
            if not m:
                fail("pioneer-sim did not say 'listening on 127.0.0.1:PORT' within 10 s", sim)
            serial = f"tcp:127.0.0.1:{int(m.group(1))}"
        qemu_argv = ["timeout", str(int(a.timeout)), a.qemu, "-M", "mps2-an386", "-nographic", "-monitor", "none",
                     "-semihosting-config", "enable=on,target=native", "-serial", serial,
                     "-kernel", a.elf, *append]
        started = time.monotonic()
        qemu = proc_lines("qemu", qemu_argv)

        if a.case == "bad_tick_rate":
            rc = qemu.wait(30)
            if rc is None:
                fail("QEMU did not exit within 30 s with --tick-hz 1000", qemu)
            out = qemu.text()
            print(out)
            if rc != 4:
                fail(f"QEMU's exit status is {rc}, not 4 (the command line refused)", qemu)
            if not re.search(r"--tick-hz 1000 is not 0 .*1 to 100 Hz", out):
                fail("the console has no line saying --tick-hz 1000 is not 0 nor 1 to 100 Hz", qemu)
            if re.search(r"^robot: fetch_cup|link +connect", out, re.M):
                fail("the firmware went on to the task with a refused command line", qemu)
            print("PASS")
            return

        if a.case == "cut_in_handshake":
            rc = qemu.wait(HANDSHAKE_LIMIT + 20)
            host = time.monotonic() - started
            if rc is None:
                fail(f"QEMU did not exit within {HANDSHAKE_LIMIT + 20:.0f} s of a handshake cut at SYNC2", qemu, sim)
            out = qemu.text()
            print(out)
            if rc != 2:
                fail(f"QEMU's exit status is {rc}, not 2 (the handshake failed)", qemu, sim)
            why = re.search(r"^FAILED: cannot connect: (.+)$", out, re.M)
            if not why or not why.group(1).strip():
                fail("the console has no 'FAILED: cannot connect: <why>' line", qemu)
            link = re.search(r"t= *([0-9.]+) s +link +failed: (.+)$", out, re.M)
            if not link:
                fail("the console has no 'link     failed: ...' line", qemu)
            emulated = float(link.group(1))
            print(f"handshake failure: {why.group(1)}; at {emulated:.1f} s emulated, QEMU ran {host:.1f} s")
            if emulated > HANDSHAKE_LIMIT + 1:
                fail(f"the handshake failed {emulated:.1f} s (emulated) after start: more than "
                     f"{HANDSHAKE_LIMIT + 1:.0f} s", qemu)
            if sim.wait(10) is None:
                fail("pioneer-sim did not stop after its cut", sim)
            if not re.search(r"fault: cut the link right after SYNC2 \(its receipt 1", sim.text()):
                fail("pioneer-sim has no 'fault: cut the link right after SYNC2' line", sim)
            print("PASS")
            return

        if a.case in ("cut_mid_sip", "cut_at_grip"):
            if a.case == "cut_mid_sip":
                cut = sim.wait_line(rf"fault: cut the link mid-SIP {CUT_SIP}: its first (\d+) of (\d+) bytes", 60)
            else:
                cut = sim.wait_line(r"fault: cut the link right after GRIPPER (\d+)", 120)
            if not cut:
                fail("pioneer-sim did not cut the link", qemu, sim)
            rc = qemu.wait(30)
            if rc is None:
                fail("QEMU did not exit within 30 s of the cut", qemu, sim)
            if sim.wait(10) is None:
                fail("pioneer-sim did not stop after its cut", sim)
            out, log = qemu.text(), sim.text()
            print(out)
            before = log[:log.index("fault: cut the link")]
            print("pioneer-sim:", next(l for l in log.splitlines() if "fault: cut the link" in l))
            if a.case == "cut_mid_sip":
                motion = re.findall(r"<- (VEL|RVEL) (-?\d+)", before)
                if not motion or all(v == "0" for _, v in motion[-2:]):
                    fail(f"the robot was not driving at the cut (last VEL/RVEL: {motion[-2:]})", sim)
                if not re.search(r"start +to_table", out) or re.search(r"finish +to_table", out):
                    fail("the cut did not come while the robot drove to the table", qemu)
                print(f"cut mid-SIP {CUT_SIP}: {cut.group(1)} of {cut.group(2)} bytes sent; the last VEL/RVEL "
                      f"before it: {motion[-2:]}")
            else:
                if cut.group(1) != "2":
                    fail(f"the second GRIPPER was GRIPPER {cut.group(1)}, not the close (2)", sim)
                if not re.search(r"start +closegripper", out):
                    fail("the firmware had not started closegripper at the cut", qemu)
            check_lost(qemu, out)
            if not re.search(r"report: object cup at", log):
                fail("pioneer-sim's report did not come after the cut", sim)
            print("PASS")
            return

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
            check_lost(qemu, out)
            print(f"host: {time.monotonic() - killed:.2f} s from the kill to QEMU's exit")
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
        if a.case == "rate_5hz":
            if not re.search(r"^robot: .*ticked at 5 Hz", out, re.M):
                fail("the first console line does not say the behaviors are ticked at 5 Hz", qemu)
            done = re.search(r"^DONE after (\d+) ticks, ([0-9.]+) s", out, re.M)
            ticks, seconds = int(done.group(1)), float(done.group(2))
            print(f"{ticks} ticks in {seconds:.1f} s: {ticks / seconds:.2f} Hz")
            if ticks > 5 * (seconds + 0.05) + 1:  # the task's seconds are printed to 0.1 s
                fail(f"{ticks} ticks in {seconds:.1f} s: more than 5 Hz", qemu)

        sim.p.send_signal(signal.SIGTERM)
        if sim.wait(10) is None:
            fail("pioneer-sim did not stop within 10 s of SIGTERM", sim)
        report = sim.text()
        if a.case == "rate_sim_50ms" and not re.search(r"SIP every 50 ms", report):
            fail("pioneer-sim does not say it sends a SIP every 50 ms", sim)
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
