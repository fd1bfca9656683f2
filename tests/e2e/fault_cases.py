#!/usr/bin/env python3
"""End-to-end fault cases: the demo as a user runs it against pioneer-sim.

    fault_cases.py --fetch-cup EXE --sim EXE --world FILE [--logs DIR] [--limit S] [--noise-seed N] CASE TRANSPORT

runs `fetch_cup --robot tcp:127.0.0.1:PORT` (TRANSPORT tcp) or
`fetch_cup --robot serial:PATH` (TRANSPORT pty, the simulator serving over
a pseudo-terminal with `pioneer-sim --pty PATH`) against a separate
pioneer-sim process, does something to the link, and checks what both
sides print. Every line of both processes is timestamped as it is read
(time.monotonic(), one reader thread per pipe) and kept in DIR/CASE.TRANSPORT.log.

Cases:
  complete   the task completes (exit 0, DONE); the simulator saw the session
             open and the client's CLOSE.
  freeze     once the robot drives, the simulator is stopped (SIGSTOP) 50 ms
             after a SIP for 3 s, then continued: the client reports sip_lost
             within 2.1 s of that SIP, the first motion commands the simulator
             reads after it resumes are STOP, VEL 0 and RVEL 0, and the client
             stops its behaviors and exits with status 3.
  kill       once the robot drives, the simulator is killed (SIGKILL): the
             client reports the link closed, stops its behaviors and exits
             with status 3 within 3 s of the kill.
  noise      pioneer-sim --noise 0.01 (bytes it sends corrupted): the task
             completes and the client's link stats show the corruption.
  noise_in   pioneer-sim --noise-in 0.005 (bytes it receives corrupted): the
             task completes (a command the client sends once and never again,
             such as ENABLE 1 or GRIPPER, may be lost: then it does not).
  cut_mid_sip  (tcp only) pioneer-sim --cut-mid-sip 50: SIP 50 of the session (5 s in,
             the robot driving to the table) is sent half, then the connection is
             closed: the client reports the link lost (closed), stops its behaviors
             and exits with status 3 within 3 s of the simulator's cut line, with
             no motion command read by the simulator after the cut.
  silent     a server that accepts (a pty nobody reads) and never answers: the
             client fails naming the address and "no answer to SYNC0 after 5
             tries" within 5 x 1 s and a margin.
  reconnect  (tcp only) fetch_cup --reconnect; the simulator is killed while
             the robot drives and a new one started on the same port 2 s
             later: the client is connected again within 1 s of the new
             server's "listening" line and the task completes.

Each case prints what it measured ("measured: ...") and ends with "PASS" and
exit status 0, or "FAIL: <why>" and exit status 1 (2 for bad arguments).
Every process runs in its own process group with a timeout and is killed
in a finally block; a group that outlives its process is a failure.
Standard library only.
"""

import argparse
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

# ------------------------------------------------------------------ limits (seconds)

TASK_LIMIT = 150.0        # the task takes ~46 s of real time; a loaded machine may double it
START_LIMIT = 10.0        # a process prints its first useful line
DRIVE_AFTER_START = 2.0   # "driving" = the demo's first start line plus this
FREEZE_DELAY = 0.05       # SIGSTOP this long after a SIP line (mid-cycle)
FREEZE_LENGTH = 3.0
SIP_LOST_LIMIT = 2.1      # the task's limit: sip_lost within this of the last SIP
EXIT_AFTER_LOSS = 3.0     # the task's limit: exit within this of a kill
FAIL_EXIT_STATUS = 3      # the demo's exit status on a lost robot
SYNC_TRIES, SYNC_TIMEOUT = 5, 1.0   # pioneer_connection's defaults (documented)
SILENT_MARGIN = 2.5       # process start-up, world loading, a loaded machine
RECONNECT_GAP = 2.0       # the new server starts this long after the kill
RECONNECT_LIMIT = 1.0     # the task's limit: connected again within this of "listening"

# The demo's lines.
LINK_RE = re.compile(r"^t=\s*(-?[\d.]+)\s*s\s+link\s+(\w+)\s*:\s*(.*)$")
EVENT_RE = re.compile(r"^t=\s*(-?[\d.]+)\s*s\s+(start|finish|stop)\s+(\S+)")
FAILED_LINK_RE = re.compile(r"FAILED:\s*the link to the robot is\s+(\w+)\s*:\s*(.*)$")
DONE_RE = re.compile(r"^DONE\b")
STATS_RE = re.compile(r"link stats:")
# The simulator's lines.
SIM_LINE_RE = re.compile(r"^\[\s*(-?[\d.]+)\]\s+(.*)$")
LISTENING_RE = re.compile(r"listening on (\S+):(\d+)")
SIP_RE = re.compile(r"->\s*SIP\b")
# What the simulator says of a session that went wrong (its watchdog, its timeouts, a lost socket).
SIM_FAULT_RE = re.compile(r"watchdog: no packet|client dropped|connection lost|output queue full|resumed after")
COMMAND_RE = re.compile(r"<-\s*([A-Z][A-Z0-9_]*)(?:\s+(-?\d+))?")


class CaseFailed(Exception):
    pass


class Timeout(Exception):
    pass


def check(cond, why):
    if not cond:
        raise CaseFailed(why)


# ------------------------------------------------------------------ processes and their lines


class Line:
    __slots__ = ("t", "who", "stream", "text")

    def __init__(self, t, who, stream, text):
        self.t, self.who, self.stream, self.text = t, who, stream, text


class Journal:
    """Every line of every process, in the order read, with the time read."""

    def __init__(self, t0, path):
        self.t0 = t0
        self.lines = []
        self.cond = threading.Condition()
        self.file = open(path, "w", encoding="utf-8") if path else None

    def add(self, who, stream, text):
        t = time.monotonic()
        with self.cond:
            self.lines.append(Line(t, who, stream, text))
            if self.file:
                self.file.write(f"{t - self.t0:9.3f} {who:<8} {stream} | {text}\n")
                self.file.flush()
            self.cond.notify_all()

    def note(self, text):
        """A line of the harness itself, on stdout and in the log."""
        t = time.monotonic()
        print(f"[{t - self.t0:8.3f}] {text}", flush=True)
        if self.file:
            with self.cond:
                self.file.write(f"{t - self.t0:9.3f} harness  - | {text}\n")
                self.file.flush()

    def rel(self, t):
        return t - self.t0

    def wait_for(self, pred, timeout, what, start=0, alive=None):
        """The first line from index `start` with pred(line), within `timeout` s.

        `alive` (a Proc) ends the wait early, with a failure, when it exits."""
        deadline = time.monotonic() + timeout
        i = start
        with self.cond:
            while True:
                while i < len(self.lines):
                    if pred(self.lines[i]):
                        return i, self.lines[i]
                    i += 1
                if alive is not None and alive.finished():
                    # its last lines may still be in the pipes
                    alive.join_readers(1.0)
                    while i < len(self.lines):
                        if pred(self.lines[i]):
                            return i, self.lines[i]
                        i += 1
                    raise CaseFailed(f"{what}: {alive.name} exited (status {alive.proc.returncode}) before it")
                left = deadline - time.monotonic()
                if left <= 0:
                    raise CaseFailed(f"{what}: not within {timeout:.1f} s")
                self.cond.wait(min(left, 0.05))

    def of(self, who, stream=None, since=None, until=None):
        with self.cond:
            return [l for l in self.lines
                    if l.who == who and (stream is None or l.stream == stream)
                    and (since is None or l.t >= since) and (until is None or l.t < until)]

    def close(self):
        if self.file:
            self.file.close()
            self.file = None


class Proc:
    """A process in its own process group, its stdout and stderr read by threads."""

    def __init__(self, journal, name, argv, echo=True):
        self.journal, self.name = journal, name
        journal.note(f"{name}: {' '.join(argv)}")
        self.started = time.monotonic()
        self.proc = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, start_new_session=True)
        self.pgid = self.proc.pid
        self.exited_at = None
        self.readers = [threading.Thread(target=self._read, args=(self.proc.stdout, "o", echo), daemon=True),
                        threading.Thread(target=self._read, args=(self.proc.stderr, "e", True), daemon=True)]
        for r in self.readers:
            r.start()

    def _read(self, pipe, stream, echo):
        for raw in iter(pipe.readline, b""):
            text = raw.decode("utf-8", "replace").rstrip("\r\n")
            self.journal.add(self.name, stream, text)
            if echo:
                t = time.monotonic()
                print(f"[{self.journal.rel(t):8.3f}] {self.name:<6}{'!' if stream == 'e' else '|'} {text}", flush=True)
        pipe.close()

    def finished(self):
        if self.proc.poll() is not None:
            if self.exited_at is None:
                self.exited_at = time.monotonic()
            return True
        return False

    def wait(self, timeout, what):
        """The exit status within `timeout` s (polled, so the exit time is close)."""
        deadline = time.monotonic() + timeout
        while not self.finished():
            if time.monotonic() >= deadline:
                raise CaseFailed(f"{what}: {self.name} still running after {timeout:.1f} s")
            time.sleep(0.01)
        self.join_readers(2.0)
        return self.proc.returncode

    def join_readers(self, timeout):
        end = time.monotonic() + timeout
        for r in self.readers:
            r.join(max(0.0, end - time.monotonic()))

    def signal(self, sig):
        os.killpg(self.pgid, sig)

    def cleanup(self):
        """Kills the group; True if something of it was still there after its process exited."""
        leftover = False
        if self.proc.poll() is None:
            try:
                os.killpg(self.pgid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                pass
        else:
            # the process is gone: anything left in its group is a leftover
            try:
                os.killpg(self.pgid, 0)
                leftover = True
                os.killpg(self.pgid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        self.join_readers(2.0)
        return leftover


# ------------------------------------------------------------------ the case runner


class Run:
    def __init__(self, args):
        self.args = args
        self.t0 = time.monotonic()
        log = None
        if args.logs:
            os.makedirs(args.logs, exist_ok=True)
            log = os.path.join(args.logs, f"{args.case}.{args.transport}.log")
        self.journal = Journal(self.t0, log)
        self.log_path = log
        self.procs = []
        self.tmp = tempfile.mkdtemp(prefix="borg-e2e-")
        self.measured = []
        self.cleanups = []

    def note(self, text):
        self.journal.note(text)

    def measure(self, text):
        self.measured.append(text)
        self.note(f"measured: {text}")

    # ---- processes

    def start(self, name, argv, echo=True):
        p = Proc(self.journal, name, argv, echo)
        self.procs.append(p)
        return p

    def start_sim(self, name="sim", extra=(), port=0):
        """pioneer-sim with the demo's world, on a free port or a pty; returns (proc, robot argument)."""
        argv = [self.args.sim, "--world", self.args.world, *extra]
        if self.args.transport == "tcp":
            argv += ["--port", str(port)]
            p = self.start(name, argv, echo=False)
            _, line = self.journal.wait_for(
                lambda l: l.who == name and LISTENING_RE.search(l.text), START_LIMIT, f"{name}'s 'listening on' line",
                alive=p)
            m = LISTENING_RE.search(line.text)
            p.listening_at = line.t
            self.note(f"{name}: {line.text}")
            return p, f"tcp:{m.group(1)}:{m.group(2)}", int(m.group(2))
        path = os.path.join(self.tmp, f"{name}.pty")
        argv += ["--pty", path]
        p = self.start(name, argv, echo=False)
        deadline = time.monotonic() + START_LIMIT
        while not os.path.exists(path):
            if p.finished():
                p.join_readers(1.0)
                raise CaseFailed(f"{name} exited (status {p.proc.returncode}) before serving on {path}: "
                                 + " / ".join(l.text for l in self.journal.of(name, "e")[-3:]))
            check(time.monotonic() < deadline, f"{name} did not create {path} within {START_LIMIT:.0f} s")
            time.sleep(0.01)
        p.listening_at = time.monotonic()
        self.note(f"{name}: serving on {path} -> {os.path.realpath(path)}")
        return p, f"serial:{path}", None

    def start_client(self, robot, extra=()):
        return self.start("client", [self.args.fetch_cup, "--robot", robot, *extra])

    # ---- what the client printed

    def client_text(self, stream=None):
        return [l.text for l in self.journal.of("client", stream)]

    def link_lines(self, since=None):
        out = []
        for l in self.journal.of("client", "o", since=since):
            m = LINK_RE.match(l.text)
            if m:
                out.append((l, m.group(2), m.group(3)))
        return out

    def wait_driving(self, client):
        """Returns once the robot drives: the demo's first start line plus DRIVE_AFTER_START."""
        _, first = self.journal.wait_for(lambda l: l.who == "client" and EVENT_RE.match(l.text)
                                         and EVENT_RE.match(l.text).group(2) == "start",
                                         START_LIMIT + SYNC_TRIES * SYNC_TIMEOUT, "the demo's first start line",
                                         alive=client)
        until = first.t + DRIVE_AFTER_START
        while time.monotonic() < until:
            check(not client.finished(), f"the client exited (status {client.proc.returncode}) before driving")
            time.sleep(0.01)
        return first

    def running_behaviors(self, until):
        """Behaviors started and neither finished nor stopped before `until`."""
        running = []
        for l in self.journal.of("client", "o", until=until):
            m = EVENT_RE.match(l.text)
            if not m:
                continue
            name = m.group(3)
            if m.group(2) == "start":
                running.append(name)
            elif name in running:
                running.remove(name)
        return running

    def require_stops(self, running, since, why):
        stopped = set()
        for l in self.journal.of("client", "o", since=since):
            m = EVENT_RE.match(l.text)
            if m and m.group(2) in ("stop", "finish"):
                stopped.add(m.group(3))
        missing = [b for b in running if b not in stopped]
        check(running, f"no behavior was running at the {why}")
        check(not missing, f"after the {why} these running behaviors got no stop line: {', '.join(missing)}")
        self.measure(f"behaviors stopped after the {why}: {', '.join(running)}")

    def require_failed_exit(self, client, status_words, limit, since, why):
        code = client.wait(limit, f"the client's exit after the {why}")
        took = client.exited_at - since
        self.measure(f"the client exited with status {code} {took:.2f} s after the {why}")
        check(code == FAIL_EXIT_STATUS, f"the client's exit status is {code}, not {FAIL_EXIT_STATUS} (a lost robot)")
        failed = [FAILED_LINK_RE.search(t) for t in self.client_text()]
        failed = [m for m in failed if m]
        check(failed, "no 'FAILED: the link to the robot is <status>: <message>' line")
        check(failed[-1].group(1) in status_words,
              f"the FAILED line names the link {failed[-1].group(1)}, not {' or '.join(status_words)}")
        check(failed[-1].group(2).strip(), "the FAILED line has no message")
        return took

    def require_done(self, client, limit):
        code = client.wait(limit, "the task")
        took = client.exited_at - client.started
        self.measure(f"the client exited with status {code} after {took:.1f} s")
        check(code == 0, f"the client's exit status is {code}, not 0")
        check(any(DONE_RE.match(t) for t in self.client_text("o")), "no DONE line")
        return took

    def link_stats(self):
        """The numbers of the client's `link stats:` line, by name (loosely: '<words> <number>')."""
        lines = [t for t in self.client_text("o") if STATS_RE.search(t)]
        check(lines, "no 'link stats:' line")
        text = lines[-1].split("link stats:", 1)[1]
        stats = {}
        for part in re.split(r"[,;]", text):
            m = re.match(r"\s*([A-Za-z][A-Za-z _-]*?)\s+(\d+)\b", part)
            if m:
                stats[m.group(1).strip().lower()] = int(m.group(2))
        self.note(f"link stats: {stats}")
        return stats

    def sim_commands(self, name, since=None):
        """(line, command, value) for every command the simulator logged."""
        out = []
        for l in self.journal.of(name, "o", since=since):
            m = SIM_LINE_RE.match(l.text)
            if not m:
                continue
            c = COMMAND_RE.search(m.group(2))
            if c:
                out.append((l, c.group(1), None if c.group(2) is None else int(c.group(2))))
        return out

    def require_clean_session(self, name):
        texts = [l.text for l in self.journal.of(name, "o")]
        check(any("session open" in t for t in texts), f"{name} never said 'session open'")
        check(any("client sent CLOSE" in t for t in texts), f"{name} never said 'client sent CLOSE' (no clean goodbye)")
        bad = [t for t in texts if SIM_FAULT_RE.search(t)]
        check(not bad, f"{name} saw a fault in a clean run: {bad[0] if bad else ''}")
        self.measure(f"{name}: session open and closed by the client's CLOSE")

    # ---- the end

    def finish(self, ok, why=""):
        leftovers = []
        for p in self.procs:
            if p.cleanup():
                leftovers.append(p.name)
        for c in self.cleanups:
            try:
                c()
            except OSError:
                pass
        shutil.rmtree(self.tmp, ignore_errors=True)
        if leftovers and ok:
            ok, why = False, f"processes left in the groups of: {', '.join(leftovers)}"
        for m in self.measured:
            print(f"measured: {m}")
        if self.log_path:
            print(f"log of both processes: {self.log_path}")
        if ok:
            print(f"PASS {self.args.case}.{self.args.transport}", flush=True)
        else:
            # the simulator's last lines help to see what it saw
            for p in self.procs:
                if p.name.startswith("sim"):
                    tail = self.journal.of(p.name)[-15:]
                    if tail:
                        print(f"--- the last lines of {p.name}:")
                        for l in tail:
                            print(f"  [{self.journal.rel(l.t):8.3f}] {l.text}")
            print(f"FAIL {self.args.case}.{self.args.transport}: {why}", flush=True)
        self.journal.close()
        return 0 if ok else 1


# ------------------------------------------------------------------ the cases


def case_complete(run):
    sim, robot, _ = run.start_sim()
    client = run.start_client(robot)
    run.require_done(client, TASK_LIMIT)
    # the simulator has printed the goodbye by the time the client is gone; give its pipe a moment
    run.journal.wait_for(lambda l: l.who == "sim" and "client sent CLOSE" in l.text, 2.0,
                         "the simulator's 'client sent CLOSE' line")
    run.require_clean_session("sim")


def case_freeze(run):
    sim, robot, _ = run.start_sim(extra=["--log-sips", "--log-commands"])
    client = run.start_client(robot)
    run.wait_driving(client)
    # Stop the server ~50 ms after a SIP (mid-cycle), not at a random moment.
    i, sip = run.journal.wait_for(lambda l: l.who == "sim" and SIP_RE.search(l.text), 2.0, "a '-> SIP' line",
                                  start=len(run.journal.lines), alive=sim)
    time.sleep(max(0.0, sip.t + FREEZE_DELAY - time.monotonic()))
    sim.signal(signal.SIGSTOP)
    t_stop = time.monotonic()
    run.note(f"SIGSTOP sim ({(t_stop - sip.t) * 1000:.0f} ms after the SIP line)")
    # the last SIP the server printed before the stop (a later one may have been read meanwhile)
    sips = [l for l in run.journal.of("sim", "o", until=t_stop) if SIP_RE.search(l.text)]
    last_sip = sips[-1]
    running = run.running_behaviors(until=t_stop)
    time.sleep(FREEZE_LENGTH)
    t_cont = time.monotonic()
    sim.signal(signal.SIGCONT)
    run.note("SIGCONT sim")

    lost = [x for x in run.link_lines(since=t_stop) if x[1] == "sip_lost"]
    if not lost:
        # the client may print it late, or not at all: wait a little (bounded) before failing
        run.journal.wait_for(lambda l: l.who == "client" and LINK_RE.match(l.text)
                             and LINK_RE.match(l.text).group(2) == "sip_lost", 2.0,
                             "the client's 'link sip_lost' line", start=0)
        lost = [x for x in run.link_lines(since=t_stop) if x[1] == "sip_lost"]
    check(lost, "no 'link sip_lost' line after the server stopped")
    l_lost, _, message = lost[0]
    delay = l_lost.t - last_sip.t
    run.measure(f"last SIP before the stop -> client's 'link sip_lost': {delay:.3f} s (limit {SIP_LOST_LIMIT} s)")
    check(message.strip(), "the sip_lost line has no message")
    check(delay <= SIP_LOST_LIMIT, f"sip_lost came {delay:.3f} s after the last SIP, more than {SIP_LOST_LIMIT} s")

    # What the server reads after it resumes: the commands queued while it was stopped.
    # Accepted before the three stops: PULSE (the keep-alive, sent every cycle
    # whatever the link's state) and ENABLE (the motors' power, not a motion;
    # a client giving up sends ENABLE 0). Anything else before STOP, VEL 0 and
    # RVEL 0 have all come is a stale command the robot would act on.
    wanted = {("STOP", None), ("VEL", 0), ("RVEL", 0)}
    try:
        run.journal.wait_for(lambda l: l.who == "sim" and l.t >= t_cont and COMMAND_RE.search(l.text)
                             and COMMAND_RE.search(l.text).group(1) not in ("PULSE", "ENABLE"), 3.0,
                             "a command logged by the server after it resumed", alive=sim)
        deadline = time.monotonic() + 2.0
        while time.monotonic() < deadline:
            seen = {(c, v if c != "STOP" else None) for _, c, v in run.sim_commands("sim", since=t_cont)}
            if wanted <= seen:
                break
            time.sleep(0.02)
    except CaseFailed:
        pass
    after = run.sim_commands("sim", since=t_cont)
    first = []
    for _, c, v in after:
        if c in ("PULSE", "ENABLE"):
            continue
        first.append((c, v))
        if len(first) == 3:
            break
    shown = ", ".join(f"{c}{'' if v is None else ' ' + str(v)}" for _, c, v in after[:8])
    run.measure(f"the server's first commands after it resumed: {shown or '(none)'}")
    got = {(c, None if c == "STOP" else v) for c, v in first}
    check(len(first) == 3 and got == wanted,
          "the first motion commands after the resume are not STOP, VEL 0 and RVEL 0 "
          f"(got: {', '.join(f'{c} {v}' if v is not None else c for c, v in first) or 'none'})")

    run.require_stops(running, l_lost.t, "loss of SIPs")
    run.require_failed_exit(client, ("sip_lost", "closed"), FREEZE_LENGTH + 10.0, t_stop, "server's stop")


def case_kill(run):
    sim, robot, _ = run.start_sim()
    client = run.start_client(robot)
    run.wait_driving(client)
    running = run.running_behaviors(until=time.monotonic())
    sim.signal(signal.SIGKILL)
    t_kill = time.monotonic()
    run.note("SIGKILL sim")
    _, l_closed = run.journal.wait_for(lambda l: l.who == "client" and l.t >= t_kill and LINK_RE.match(l.text)
                                       and LINK_RE.match(l.text).group(2) != "connected", EXIT_AFTER_LOSS,
                                       "the client's link status after the kill", alive=client)
    m = LINK_RE.match(l_closed.text)
    run.measure(f"kill -> client's 'link {m.group(2)}': {l_closed.t - t_kill:.3f} s")
    check(m.group(2) == "closed", f"the client said the link is {m.group(2)}, not closed, after the server died")
    check(m.group(3).strip(), "the closed line has no message")
    run.require_failed_exit(client, ("closed",), EXIT_AFTER_LOSS + 5.0, t_kill, "kill")
    took = client.exited_at - t_kill
    check(took <= EXIT_AFTER_LOSS, f"the client exited {took:.2f} s after the kill, more than {EXIT_AFTER_LOSS} s")
    run.require_stops(running, l_closed.t, "kill")


def case_noise(run, flag, fraction):
    seed = [] if run.args.noise_seed is None else ["--noise-seed", str(run.args.noise_seed)]
    sim, robot, _ = run.start_sim(extra=[flag, str(fraction), *seed, "--log-commands"])  # in the log, for a failure
    client = run.start_client(robot)
    run.require_done(client, TASK_LIMIT)
    stats = run.link_stats()
    seen = {k: v for k, v in stats.items() if "checksum" in k or "resync" in k or "length" in k or "dropped" in k}
    run.measure(f"client decoder stats with {flag} {fraction}: {seen}")
    if flag == "--noise":
        check(sum(seen.values()) > 0, f"the client's link stats show no corruption ({seen}) under {flag} {fraction}")


CUT_SIP = 50  # cut_mid_sip: 5 s after OPEN


def case_cut_mid_sip(run):
    sim, robot, _ = run.start_sim(extra=["--cut-mid-sip", str(CUT_SIP), "--log-commands"])
    client = run.start_client(robot)
    _, cut = run.journal.wait_for(lambda l: l.who == "sim" and "fault: cut the link mid-SIP" in l.text,
                                  START_LIMIT + CUT_SIP * 0.1 + 10.0, "the simulator's cut line", alive=client)
    run.measure(f"the simulator: {SIM_LINE_RE.match(cut.text).group(2)}")
    running = run.running_behaviors(until=cut.t)
    check(any(b == "to_table" for b in running), f"the cut came when the robot was not driving to the table "
                                                 f"(running: {', '.join(running) or 'nothing'})")
    motion = [(c, v) for _, c, v in run.sim_commands("sim", since=None) if c in ("VEL", "RVEL")]
    check(motion and any(v for _, v in motion[-2:]), f"the robot was not moving at the cut (last: {motion[-2:]})")
    _, l_lost = run.journal.wait_for(lambda l: l.who == "client" and l.t >= cut.t and LINK_RE.match(l.text)
                                     and LINK_RE.match(l.text).group(2) != "connected", EXIT_AFTER_LOSS,
                                     "the client's link status after the cut", alive=client)
    m = LINK_RE.match(l_lost.text)
    run.measure(f"cut -> client's 'link {m.group(2)}': {l_lost.t - cut.t:.3f} s")
    check(m.group(3).strip(), "the link line has no message")
    run.require_failed_exit(client, ("closed", "sip_lost"), EXIT_AFTER_LOSS + 5.0, cut.t, "cut")
    took = client.exited_at - cut.t
    check(took <= EXIT_AFTER_LOSS, f"the client exited {took:.2f} s after the cut, more than {EXIT_AFTER_LOSS} s")
    run.require_stops(running, l_lost.t, "cut")
    code = sim.wait(5.0, "the simulator's stop after its cut")
    check(code == 0, f"the simulator's exit status after the cut is {code}, not 0")
    after = [(c, v) for l, c, v in run.sim_commands("sim", since=cut.t) if l.t > cut.t]
    check(not after, f"the simulator read commands after its cut: {after[:5]}")


def case_silent(run):
    if run.args.transport == "tcp":
        server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        server.bind(("127.0.0.1", 0))
        server.listen(1)
        port = server.getsockname()[1]
        address = f"127.0.0.1:{port}"
        robot = f"tcp:{address}"
        accepted = []

        def accept():
            try:
                conn, _ = server.accept()
                accepted.append(conn)  # kept open, never read, never written
            except OSError:
                pass

        threading.Thread(target=accept, daemon=True).start()

        def close_all():
            server.close()
            for c in accepted:
                c.close()

        run.cleanups.append(close_all)
        run.note(f"a silent server on {address}")
    else:
        master, slave = os.openpty()  # the master is never read
        address = os.path.join(run.tmp, "silent.pty")
        os.symlink(os.ttyname(slave), address)
        robot = f"serial:{address}"
        run.cleanups.append(lambda: os.close(master))
        run.cleanups.append(lambda: os.close(slave))
        run.note(f"a silent pty at {address} -> {os.ttyname(slave)}")
    bound = SYNC_TRIES * SYNC_TIMEOUT + SILENT_MARGIN
    client = run.start_client(robot)
    code = client.wait(bound + 10.0, "the client against a silent robot")
    took = client.exited_at - client.started
    err = "\n".join(run.client_text())
    run.measure(f"the client exited with status {code} after {took:.2f} s (bound {bound:.1f} s)")
    check(code != 0, "the client's exit status is 0 against a robot that never answers")
    check(address in err, f"the client's error does not name {address}")
    check(f"no answer to SYNC0 after {SYNC_TRIES} tries" in err,
          f"the client's error does not say 'no answer to SYNC0 after {SYNC_TRIES} tries'")
    check(took <= bound, f"the client took {took:.2f} s, more than {bound:.1f} s")


def case_reconnect(run):
    sim, robot, port = run.start_sim()
    client = run.start_client(robot, ["--reconnect"])
    run.wait_driving(client)
    sim.signal(signal.SIGKILL)
    t_kill = time.monotonic()
    run.note("SIGKILL sim")
    time.sleep(RECONNECT_GAP)
    sim2, _, _ = run.start_sim("sim2", port=port)
    t_listen = sim2.listening_at
    _, l_conn = run.journal.wait_for(lambda l: l.who == "client" and l.t >= t_kill and LINK_RE.match(l.text)
                                     and LINK_RE.match(l.text).group(2) == "connected", RECONNECT_LIMIT + 5.0,
                                     "the client's 'link connected' line after the new server listens",
                                     alive=client)
    delay = l_conn.t - t_listen
    run.measure(f"new server's 'listening' -> client's 'link connected': {delay:.3f} s (limit {RECONNECT_LIMIT} s)")
    check(delay <= RECONNECT_LIMIT, f"connected again {delay:.3f} s after the new server listened, "
                                    f"more than {RECONNECT_LIMIT} s")
    statuses = [s for _, s, _ in run.link_lines(since=t_kill)]
    run.measure(f"link statuses after the kill: {' -> '.join(statuses)}")
    run.require_done(client, TASK_LIMIT)


CASES = {
    "complete": (case_complete, ("tcp", "pty")),
    "freeze": (case_freeze, ("tcp", "pty")),
    "kill": (case_kill, ("tcp", "pty")),
    "noise": (lambda run: case_noise(run, "--noise", 0.01), ("tcp", "pty")),
    "noise_in": (lambda run: case_noise(run, "--noise-in", 0.005), ("tcp", "pty")),
    "silent": (case_silent, ("tcp", "pty")),
    "cut_mid_sip": (case_cut_mid_sip, ("tcp",)),
    "reconnect": (case_reconnect, ("tcp",)),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fetch-cup", required=True)
    ap.add_argument("--sim", required=True)
    ap.add_argument("--world", required=True)
    ap.add_argument("--logs", default="")
    ap.add_argument("--limit", type=float, default=200.0, help="the whole case, seconds")
    ap.add_argument("--noise-seed", type=int, default=None,
                    help="pioneer-sim's --noise-seed in the noise cases (default: pioneer-sim's own)")
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("transport", choices=("tcp", "pty"))
    args = ap.parse_args()
    fn, transports = CASES[args.case]
    if args.transport not in transports:
        ap.error(f"case {args.case} runs over {' and '.join(transports)} only, not {args.transport}")
    for path, what in ((args.fetch_cup, "--fetch-cup"), (args.sim, "--sim"), (args.world, "--world")):
        if not os.path.exists(path):
            ap.error(f"{what}: {path} does not exist")

    def on_alarm(signum, _frame):
        raise Timeout(f"the case took more than {args.limit:.0f} s" if signum == signal.SIGALRM
                      else f"stopped by signal {signum}")

    signal.signal(signal.SIGALRM, on_alarm)
    signal.signal(signal.SIGTERM, on_alarm)
    signal.signal(signal.SIGINT, on_alarm)
    signal.setitimer(signal.ITIMER_REAL, args.limit)
    run = Run(args)
    ok, why = False, "did not finish"
    try:
        fn(run)
        ok, why = True, ""
    except (CaseFailed, Timeout) as e:
        why = str(e)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        status = run.finish(ok, why)
    return status


if __name__ == "__main__":
    sys.exit(main())
