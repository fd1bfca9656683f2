#!/usr/bin/env python3
"""A flat instruction profile of the robot firmware on its target: robot.elf on QEMU's mps2-an386
under -icount shift=0,sleep=on against pioneer-sim (the apartment world), as
benchmarks/firmware_measure.py runs it, with QEMU's log of every translation block it executes.

  firmware_profile.py --sim pioneer-sim --world apartment.world --qemu qemu-system-arm
                      --elf robot.elf --nm arm-none-eabi-nm [--seconds 10] [--out report.txt]
                      [--json profile.json] [--top 40] [--sort cycle|all] [--timeout 300]
                      [--log qemu.log] [--sim-arg=--seed --sim-arg=1]
  firmware_profile.py --elf robot.elf --nm arm-none-eabi-nm --from-log qemu.log [...]

robot.elf may be the plain build (-DBORG_FIRMWARE_MEASURE=OFF) or the measured one; the profile is of
that image. QEMU runs with -d in_asm,exec,nochain -D <log>: at each translation it lists the block
("IN:", then one "0x<address>:" line per instruction) and, chaining being off, it prints a "Trace"
line (its host address, pc and symbol) for every block it executes. The log goes to a temporary file
in /dev/shm (about 20 MB per host second, removed at the end; --log keeps it, --from-log profiles a
kept one again) and is read in blocks, never whole. A block's executions times its instructions,
each counted in the function its address is in (arm-none-eabi-nm -S --defined-only, named with -C;
__aeabi_dsub, which falls into __aeabi_dadd, is one function with it), are that function's
instructions; its calls are the executions of a block at its entry. Two corrections: a block QEMU
stopped before it ran ("Stopped execution of TB chain before") is not counted, and one rewound at an
I/O access under icount ("cpu_io_recompile: rewound execution of TB to <address>") counts only the
instructions before it.

The window: from the wake-up with the first SIP (the first call of arcos::decode_sip: the link just
connected) for --seconds of emulated time, counted as SysTick interrupts (1 kHz), or to QEMU's exit
(--seconds 0: the whole task); QEMU and pioneer-sim are stopped once the log holds it. A wake-up is
the firmware's work from one call of board::wait_for_interrupt to the next; the one that decoded a
SIP (the update, perception, the tick) and the one after it (the cycle's commands) are the control
cycle's, the others are polls. Every figure is per SIP (the firmware's control cycle, 10 Hz), split
into cycle and polls. For the costliest soft-float helpers the report lists their callers (the
function that ran just before the helper's entry) and the instructions per call. Groups: libgcc's
soft-float double helpers (__aeabi_d*, __aeabi_f*, __adddf3 ...), the other libgcc/newlib code (by
the link map, robot.map beside the elf: the archive each function came from), borg::body::arcos,
borg::body, the rest of borg:: (the graph), main (with what is inlined into it), and board/firmware
(the board, the handlers, format.cpp's vsnprintf, the application's functions).

Logging every block makes QEMU several times slower while pioneer-sim keeps real time: emulated time
runs behind the host's while the firmware is busy, so a SIP cycle here has fewer than 100 SysTicks
and fewer polls than in a real-time run (the report says how many). The work of a control cycle and
of one poll is not affected; the polls per SIP are. pioneer-sim's handshake and idle timeouts are
turned off (the start-up is slow under the log; the firmware keeps its own). Every process is bounded
by --timeout and stopped on every path.
"""
import argparse
import bisect
import json
import os
import re
import select
import signal
import subprocess
import sys
import tempfile
import time

# The process reader of the firmware tests (tests/firmware/qemu_run.py).
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "firmware"))
from qemu_run import proc_lines  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from firmware_measure import fail, nested_names, tool  # noqa: E402

SHIFT = 0
SYSTICK_HZ = 1000  # board::init: SysTick at 1 kHz
SIP_FUNCTION = "borg::body::arcos::decode_sip("
SYSTICK_FUNCTION = "SysTick_Handler"
WAKE_FUNCTION = "board::wait_for_interrupt()"
CALLEES, CALLERS = 6, 6  # the callers listed: of this many soft-float helpers, this many each
GROUPS = ("libgcc soft-float (double helpers)", "other libgcc/newlib", "borg::body::arcos", "borg::body",
          "borg:: (graph and the rest)", "main", "board/firmware", "outside any symbol")
SOFT_FLOAT = re.compile(r"^__(aeabi_(c?[df]\w*|\w*2[df]\w*)|[a-z]*(df|sf)[a-z]*\d?)$")


def archive_ranges(map_file):
    """[(start, end, archive member)] of the link map's input sections that came from an archive (.a)."""
    ranges = []
    in_map = False
    with open(map_file, errors="replace") as f:
        for line in f:
            if line.startswith("Linker script and memory map"):
                in_map = True
                continue
            if not in_map:
                continue
            m = re.search(r"0x([0-9a-fA-F]+)\s+0x([0-9a-fA-F]+)\s+(\S+\.a\([^)]*\))\s*$", line)
            if m and int(m.group(2), 16) > 0:
                start = int(m.group(1), 16)
                ranges.append((start, start + int(m.group(2), 16), m.group(3)))
    ranges.sort()
    return ranges


def in_ranges(ranges, starts, addr):
    i = bisect.bisect_right(starts, addr) - 1
    return i >= 0 and ranges[i][0] <= addr < ranges[i][1]


def group_of(mangled, demangled, addr, archives, starts):
    if SOFT_FLOAT.match(mangled):
        return GROUPS[0]
    if mangled == "main":
        return GROUPS[5]
    names, _ = nested_names(mangled)
    if names[:1] == ["borg"]:
        if names[1:2] == ["body"]:
            return GROUPS[2] if names[2:3] == ["arcos"] else GROUPS[3]
        return GROUPS[4]
    if names[:1] == ["std"] or (not names and archives is not None and in_ranges(archives, starts, addr)):
        return GROUPS[1]
    if not names and archives is None and not re.search(r"_Handler$|^v?snprintf$", mangled):
        return GROUPS[1]  # no link map: a C function not known to be the firmware's is the runtime's
    return GROUPS[6]


class functions:
    """The image's functions by address: nm -S --defined-only, and -C for their names."""

    def __init__(self, nm, elf, map_file):
        plain = tool([nm, "-S", "--defined-only", "-p", elf]).splitlines()
        nice = tool([nm, "-S", "-C", "--defined-only", "-p", elf]).splitlines()
        if len(plain) != len(nice):
            fail(f"{nm} listed {len(plain)} symbols of {elf} and {len(nice)} with -C")
        self.archives = archive_ranges(map_file) if map_file else None
        starts = [r[0] for r in self.archives] if self.archives else []
        by_addr = {}
        for p, c in zip(plain, nice):
            pf, cf = p.split(None, 3), c.split(None, 3)
            if len(pf) >= 3 and len(pf[1]) == 1:  # no size: "address type name"
                pf, cf = [pf[0], ""] + p.split(None, 2)[1:], [cf[0], ""] + c.split(None, 2)[1:]
            if len(pf) != 4 or len(cf) != 4 or pf[0] != cf[0]:
                fail(f"cannot read {nm}'s lines '{p}' / '{c}'")
            if pf[2] not in "tTwW":
                continue
            addr = int(pf[0], 16) & ~1
            size = int(pf[1], 16) if pf[1] else 0
            e = by_addr.setdefault(addr, {"size": 0, "names": []})
            e["size"] = max(e["size"], size)
            e["names"].append((pf[3], cf[3]))
        if not by_addr:
            fail(f"{elf} has no function symbols ({nm} -S --defined-only)")
        # One function with two entry points (__aeabi_dsub falls into __aeabi_dadd: both end at the same
        # address): one entry of the profile, entered at either address.
        addrs = sorted(by_addr)
        self.entries = {}
        for a in addrs:
            e = by_addr[a]
            e["entries"] = [a]
        keep = []
        for a in addrs:
            e = by_addr[a]
            if keep and e["size"]:
                o = by_addr[keep[-1]]
                if o["size"] and keep[-1] < a < keep[-1] + o["size"] == a + e["size"]:
                    o["names"] += e["names"]
                    o["entries"].append(a)
                    continue
            keep.append(a)
        self.addr = keep
        self.end, self.name, self.mangled, self.group = [], [], [], []
        for i, a in enumerate(self.addr):
            e = by_addr[a]
            for x in e["entries"]:
                self.entries[x] = i
            # Aliases (__aeabi_dadd and __adddf3): the __aeabi_ name first, the others in parentheses.
            names = sorted(e["names"], key=lambda n: (not n[0].startswith("__aeabi_"), n[0]))
            nxt = self.addr[i + 1] if i + 1 < len(self.addr) else a + max(e["size"], 2)
            self.end.append(a + e["size"] if e["size"] else nxt)
            shown = names[0][1] + (f" ({', '.join(n[1] for n in names[1:])})" if len(names) > 1 else "")
            self.name.append(shown)
            self.mangled.append(names[0][0])
            self.group.append(group_of(names[0][0], names[0][1], a, self.archives, starts))
        self.unknown = len(self.addr)  # the index of "outside any symbol"
        self.name.append("(outside any symbol)")
        self.mangled.append("")
        self.group.append(GROUPS[7])
        self.cache = {}

    def at(self, addr):
        """The index of the function holding addr (the innermost of overlapping ones), or self.unknown."""
        f = self.cache.get(addr)
        if f is not None:
            return f
        i = bisect.bisect_right(self.addr, addr) - 1
        f = self.unknown
        for j in range(i, max(i - 16, -1), -1):
            if self.addr[j] <= addr < self.end[j]:
                f = j
                break
        self.cache[addr] = f
        return f


class profile:
    """Reads QEMU's -d in_asm,exec,nochain log line by line and counts each block's executions, per wake-up
    of the firmware (from one call of board::wait_for_interrupt to the next): a wake-up that decoded a SIP
    and the one after it (which sends the cycle's commands) are the control cycle's, the others are polls."""

    CYCLE, POLLS = 0, 1

    def __init__(self, fns, sip_entries, tick_entries, wake_entries, seconds):
        self.fns = fns
        self.ticks_wanted = int(round(seconds * SYSTICK_HZ)) if seconds > 0 else None
        self.entry_kind = {a: "sip" for a in sip_entries}
        self.entry_kind.update({a: "tick" for a in tick_entries})
        self.entry_kind.update({a: "wake" for a in wake_entries})
        self.blocks = []  # per block: its instruction addresses
        self.acc = ([], [])  # per category, per block: executions in the window
        self.rewound = ({}, {})  # per category: (block, first instruction not executed) -> times
        self.tid = {}  # QEMU's host address of a block -> its index
        self.kind = {}  # block -> "sip" | "tick" | "wake" when it starts one of those functions
        self.pending = None  # the instructions of the block being listed (IN:)
        self.last = None  # the block that ran last
        self.cur, self.cur_rew = [], []  # the wake-up under way: blocks executed, rewinds
        self.cur_calls = []  # the wake-up under way: (function entered, the function it was entered from)
        self.calls = ({}, {})  # per category: (function, caller) -> entries
        self.entry_fn = []  # per block: the function it starts, or None
        self.pushed = False  # the last block's execution was counted as a call
        self.last_fn = []  # per block: the function of its last instruction
        self.cur_sips = self.cur_ticks = 0
        self.prev_sip = False  # the last wake-up decoded a SIP
        self.open = False  # the window has begun (a SIP was seen)
        self.done = False  # the window is over
        self.sips = self.ticks = 0  # in the window
        self.wakeups = [0, 0]  # per category
        self.unknown_blocks = 0  # Trace lines of a block never listed
        self.stopped = 0
        self.rewinds = 0

    def line(self, ln):
        c = ln[:1]
        if c == b"T":  # Trace 0: 0x7f8ab4000100 [00800408/00007c7c/00000110/ff020200] Reset_Handler
            if not ln.startswith(b"Trace "):
                return
            f = ln.split(b" ", 3)
            if len(f) < 4:
                return
            ptr = f[2]
            if self.pending is not None:
                t = self.new_block(ptr)
            else:
                t = self.tid.get(ptr)
                if t is None:
                    self.unknown_blocks += 1
                    self.last = None
                    return
            k = self.kind.get(t)
            if k is not None:
                if k == "wake":
                    self.close_wakeup()
                    if self.done:
                        return
                elif k == "sip":
                    self.cur_sips += 1
                    self.open = True
                else:
                    self.cur_ticks += 1
            self.cur.append(t)
            e = self.entry_fn[t]
            self.pushed = False
            if e is not None:
                caller = self.last_fn[self.last] if self.last is not None else self.fns.unknown
                if caller != e:  # not a fall-through from one entry point into another (__aeabi_cdrcmple)
                    self.cur_calls.append((e, caller))
                    self.pushed = True
            self.last = t
        elif c == b"0":  # 0x0000b29c:  4684       mov      ip, r0
            if self.pending is not None and ln.startswith(b"0x"):
                k = ln.find(b":")
                if k > 2:
                    self.pending.append(int(ln[2:k], 16))
        elif c == b"I":
            if ln.startswith(b"IN:"):
                self.pending = []
        elif c == b"S":  # Stopped execution of TB chain before 0x7f7118003b40 [00007d0c] Reset_Handler
            if ln.startswith(b"Stopped execution of TB chain before "):
                t = self.tid.get(ln.split(b" ")[6])
                if t is not None and self.cur and self.cur[-1] == t:
                    self.cur.pop()
                    if self.pushed:
                        self.cur_calls.pop()
                        self.pushed = False
                    self.stopped += 1
                    k = self.kind.get(t)
                    if k == "sip":
                        self.cur_sips -= 1
                    elif k == "tick":
                        self.cur_ticks -= 1
                    self.last = None
        elif c == b"c":  # cpu_io_recompile: rewound execution of TB to 00007a44
            if ln.startswith(b"cpu_io_recompile: rewound execution of TB to ") and self.last is not None:
                addr = int(ln.rsplit(b" ", 1)[1], 16)
                ins = self.blocks[self.last]
                if addr in ins:
                    self.cur_rew.append((self.last, ins.index(addr)))

    def new_block(self, ptr):
        t = len(self.blocks)
        ins = self.pending
        self.pending = None
        self.blocks.append(ins)
        self.acc[0].append(0)
        self.acc[1].append(0)
        self.tid[ptr] = t
        self.entry_fn.append(self.fns.entries.get(ins[0]) if ins else None)
        self.last_fn.append(self.fns.at(ins[-1]) if ins else self.fns.unknown)
        if ins and ins[0] in self.entry_kind:
            self.kind[t] = self.entry_kind[ins[0]]
        return t

    def close_wakeup(self):
        """The wake-up under way ended (the firmware waits for an interrupt again): counts it if in the window."""
        sip = self.cur_sips > 0
        if self.open:
            cat = self.CYCLE if sip or self.prev_sip else self.POLLS
            a = self.acc[cat]
            for t in self.cur:
                a[t] += 1
            r = self.rewound[cat]
            for key in self.cur_rew:
                r[key] = r.get(key, 0) + 1
            self.rewinds += len(self.cur_rew)
            c = self.calls[cat]
            for key in self.cur_calls:
                c[key] = c.get(key, 0) + 1
            self.wakeups[cat] += 1
            self.sips += self.cur_sips
            self.ticks += self.cur_ticks
            if self.ticks_wanted is not None and self.ticks >= self.ticks_wanted:
                self.done = True
        self.prev_sip = sip
        self.cur, self.cur_rew, self.cur_calls = [], [], []
        self.cur_sips = self.cur_ticks = 0

    def result(self):
        """Per category, per function: (instructions, calls) in the window."""
        n = len(self.fns.name)
        out = []
        for cat in (self.CYCLE, self.POLLS):
            ins, calls = [0] * n, [0] * n
            a = self.acc[cat]
            for t, blk in enumerate(self.blocks):
                e = a[t]
                if e <= 0 or not blk:
                    continue
                for addr in blk:
                    ins[self.fns.at(addr)] += e
            for (f, _), times in self.calls[cat].items():
                calls[f] += times
            for (t, k), times in self.rewound[cat].items():
                for addr in self.blocks[t][k:]:
                    ins[self.fns.at(addr)] -= times
            out.append((ins, calls))
        return out


def markers(addrs):
    """The bytes of a Trace line's pc field for each address: "/0000a58c/"."""
    return [b"/%08x/" % a for a in addrs]


def stop(p):
    """Ends a process started here: SIGTERM (timeout passes it on to QEMU), then SIGKILL."""
    if p is None or p.p.poll() is not None:
        return
    p.p.send_signal(signal.SIGTERM)
    try:
        p.p.wait(timeout=5)
    except subprocess.TimeoutExpired:
        p.p.kill()
        p.p.wait(timeout=10)


def run(a, log, sip_entries, tick_entries):
    """Runs the firmware with its log in the file log until QEMU exits or the log holds the window (its
    SysTicks after the first SIP, counted roughly as the log grows); returns (QEMU's status or None, its
    console, pioneer-sim's output, host seconds)."""
    sim = qemu = None
    started = time.monotonic()
    deadline = started + a.timeout
    sip_m, tick_m = markers(sip_entries), markers(tick_entries)
    want = int(a.seconds * SYSTICK_HZ) + 20 if a.seconds > 0 else None  # a margin: the count here is rough
    try:
        sim = proc_lines("pioneer-sim", [a.sim, "--port", "0", "--world", a.world, "--handshake-timeout", "0",
                                         "--idle-timeout", "0"] + a.sim_arg)
        m = sim.wait_line(r"listening on 127\.0\.0\.1:(\d+)", 10)
        if not m:
            fail("pioneer-sim did not say 'listening on 127.0.0.1:PORT' within 10 s", sim.text())
        qemu = proc_lines("qemu", ["timeout", str(int(a.timeout)), a.qemu, "-M", "mps2-an386", "-nographic",
                                   "-monitor", "none", "-icount", f"shift={SHIFT},sleep=on", "-semihosting-config",
                                   "enable=on,target=native", "-serial", f"tcp:127.0.0.1:{m.group(1)}",
                                   "-d", "in_asm,exec,nochain", "-D", log, "-kernel", a.elf])
        f = None
        tail = b""
        began = False
        ticks = 0
        while qemu.p.poll() is None:
            if time.monotonic() > deadline:
                fail(f"QEMU did not reach the end of the window within --timeout {a.timeout:.0f} s (host); "
                     f"a smaller --seconds?", qemu.text())
            time.sleep(0.5)
            if want is None:
                continue
            if f is None:
                if not os.path.exists(log):
                    continue
                f = open(log, "rb")
            data = f.read()
            if not data:
                continue
            chunk = tail + data
            tail = chunk[-9:]  # shorter than a marker: none is counted twice
            if not began:
                at = min((i for i in (chunk.find(s) for s in sip_m) if i >= 0), default=-1)
                if at < 0:
                    continue
                began = True
                chunk = chunk[at:]
            ticks += sum(chunk.count(t) for t in tick_m)
            if ticks >= want:
                break
        if f is not None:
            f.close()
        rc = qemu.p.poll()
        stop(qemu)
        return rc, qemu.text(), sim.text(), time.monotonic() - started
    finally:
        stop(qemu)
        stop(sim)


def parse(log, prof):
    """Feeds the log to prof line by line, in blocks of 4 MiB, until its end or the window's."""
    rest = b""
    with open(log, "rb") as f:
        while not prof.done:
            data = f.read(4 << 20)
            if not data:
                break
            lines = (rest + data).split(b"\n")
            rest = lines.pop()
            for ln in lines:
                prof.line(ln)
                if prof.done:
                    break


def fmt(v, sips):
    return f"{v / sips:,.0f}"


def main():
    ap = argparse.ArgumentParser(description="A flat instruction profile of robot.elf on QEMU (see the top of "
                                 "this file).")
    for k in ("sim", "world", "qemu"):
        ap.add_argument("--" + k, help="required unless --from-log")
    for k in ("elf", "nm"):
        ap.add_argument("--" + k, required=True)
    ap.add_argument("--map", help="the link map (default: robot.map beside the elf); without one, C functions "
                    "are grouped by their names")
    ap.add_argument("--seconds", type=float, default=10.0,
                    help="emulated seconds to profile from the first SIP (SysTicks / 1000); 0: to QEMU's exit")
    ap.add_argument("--timeout", type=float, default=300, help="host seconds at most for the run")
    ap.add_argument("--top", type=int, default=40, help="functions listed (default 40)")
    ap.add_argument("--sort", choices=("cycle", "all"), default="cycle",
                    help="order the functions by their instructions in the control cycle (default) or in all")
    ap.add_argument("--out", help="also write the text report to this file")
    ap.add_argument("--json", help="write the whole profile (every function) as JSON to this file")
    ap.add_argument("--log", help="keep QEMU's log in this file (it is large: about 20 MB per host second); "
                    "by default a temporary file in /dev/shm, removed at the end")
    ap.add_argument("--from-log", help="do not run: profile this log of an earlier run (--log) of the same elf")
    ap.add_argument("--sim-arg", action="append", default=[], help="an argument for pioneer-sim (repeatable)")
    a = ap.parse_args()
    if not a.from_log:
        for k in ("sim", "world", "qemu"):
            if not getattr(a, k):
                fail(f"--{k} is required (unless --from-log)")
    for f in [a.elf] + ([a.from_log] if a.from_log else [a.sim, a.world]):
        if not os.path.exists(f):
            fail(f"{f} does not exist")
    if a.seconds < 0 or a.timeout <= 0 or a.top <= 0:
        fail("--seconds must be >= 0, --timeout and --top > 0")
    map_file = a.map if a.map else os.path.splitext(a.elf)[0] + ".map"
    if not os.path.exists(map_file):
        if a.map:
            fail(f"--map {a.map} does not exist")
        print(f"note: no link map {map_file}: C functions are grouped by their names")
        map_file = None

    fns = functions(a.nm, a.elf, map_file)
    entries = {}
    for what, prefix in (("sip", SIP_FUNCTION), ("tick", SYSTICK_FUNCTION), ("wake", WAKE_FUNCTION)):
        entries[what] = [fns.addr[i] for i in range(len(fns.addr)) if fns.name[i].startswith(prefix)
                         and "::{lambda" not in fns.name[i]]
        if not entries[what]:
            fail(f"{a.elf} has no function {prefix}...: inlined or renamed? ({SIP_FUNCTION} counts the SIPs, "
                 f"{SYSTICK_FUNCTION} the emulated milliseconds, {WAKE_FUNCTION} the wake-ups)")
    rc = console = None
    host = 0.0
    if a.from_log:
        log = a.from_log
    else:
        log_dir = "/dev/shm" if os.path.isdir("/dev/shm") and os.access("/dev/shm", os.W_OK) else None
        log = a.log or os.path.join(tempfile.mkdtemp(prefix="firmware_profile.", dir=log_dir), "qemu.log")
    prof = profile(fns, entries["sip"], entries["tick"], entries["wake"], a.seconds)
    try:
        if not a.from_log:
            rc, console, simout, host = run(a, log, entries["sip"], entries["tick"])
            if not os.path.exists(log):
                fail(f"QEMU wrote no log {log} (exit status {rc})", console)
        parse(log, prof)
    finally:
        if not a.from_log and not a.log and os.path.exists(log):
            os.unlink(log)
            os.rmdir(os.path.dirname(log))
    if not prof.blocks or all(not b for b in prof.blocks):
        fail(f"the log {log} has no translated blocks with instruction lines (in_asm): not a log of "
             f"-d in_asm,exec,nochain of QEMU 7.2?")
    if prof.sips == 0:
        fail("no SIP was decoded in the log (decode_sip never ran): did the firmware connect?",
             (console or "") + ("\n" + simout if console is not None else ""))
    (cyc, cyc_calls), (pol, pol_calls) = prof.result()
    sips = prof.sips
    total_c, total_p = sum(cyc), sum(pol)
    total = total_c + total_p
    alls = [c + p for c, p in zip(cyc, pol)]
    calls = [c + p for c, p in zip(cyc_calls, pol_calls)]
    how = f"{a.seconds:g} s of emulated time" if prof.done else "to the end of the log (QEMU's exit)"
    out = [f"robot.elf profile: {a.elf}",
           f"QEMU mps2-an386 -icount shift={SHIFT},sleep=on -d in_asm,exec,nochain against pioneer-sim; "
           f"window: from the first SIP, {how}"]
    if console is not None:
        out.append(f"host: {host:.1f} s for the run; QEMU's exit status: "
                   f"{'none (stopped at the end of the window)' if rc is None else rc}")
    cw, pw = prof.wakeups
    out += [f"window: {sips} SIPs (calls of decode_sip), {prof.ticks} SysTicks = {prof.ticks / SYSTICK_HZ:.2f} s "
            f"emulated; {cw + pw} wake-ups ({cw} of the control cycle, {pw} polls)",
            f"per SIP: {prof.ticks / sips:.1f} SysTicks (100 in real time: QEMU's log makes the firmware's busy "
            f"time slow and pioneer-sim keeps real time, so a SIP cycle here has fewer SysTicks and polls), "
            f"{pw / sips:.1f} polls",
            f"instructions in the window: {total:,}; per SIP {total / sips:,.0f}: the control cycle "
            f"{total_c / sips:,.0f} (the wake-up that decoded the SIP: update, perception, tick; and the next: the "
            f"commands), the polls {total_p / sips:,.0f} ({total_p / max(pw, 1):,.0f} per poll)",
            f"log: {len(prof.blocks):,} blocks translated; corrections: {prof.stopped} blocks stopped before they "
            f"ran, {prof.rewinds} rewound at an I/O access; {prof.unknown_blocks} executions of unlisted blocks",
            ""]
    key = cyc if a.sort == "cycle" else alls
    order = sorted(range(len(key)), key=lambda i: (-key[i], -alls[i]))
    out.append(f"top {a.top} functions by instructions per SIP {'in the control cycle' if a.sort == 'cycle' else ''}"
               f" (cycle: the SIP's wake-up and the next; polls: the other wake-ups; calls: entries per SIP)")
    out.append(f"{'cycle':>8} {'polls':>8} {'all':>8} {'share':>6} {'calls':>6}  {'group':<34}  function")
    for i in order[:a.top]:
        if alls[i] <= 0:
            break
        name = fns.name[i] if len(fns.name[i]) <= 110 else fns.name[i][:107] + "..."
        out.append(f"{fmt(cyc[i], sips):>8} {fmt(pol[i], sips):>8} {fmt(alls[i], sips):>8} "
                   f"{100 * alls[i] / total:5.1f}% {calls[i] / sips:6.1f}  {fns.group[i]:<34}  {name}")
    out.append("")
    out.append("groups, instructions per SIP")
    out.append(f"{'cycle':>8} {'polls':>8} {'all':>8} {'share':>6}  group")
    gc, gp = {g: 0 for g in GROUPS}, {g: 0 for g in GROUPS}
    for i in range(len(alls)):
        gc[fns.group[i]] += cyc[i]
        gp[fns.group[i]] += pol[i]
    for g in GROUPS:
        out.append(f"{fmt(gc[g], sips):>8} {fmt(gp[g], sips):>8} {fmt(gc[g] + gp[g], sips):>8} "
                   f"{100 * (gc[g] + gp[g]) / total:5.1f}%  {g}")
    out.append(f"{fmt(total_c, sips):>8} {fmt(total_p, sips):>8} {fmt(total, sips):>8} 100.0%  total")
    soft = [i for i in order if fns.group[i] == GROUPS[0] and alls[i] > 0][:CALLEES]
    if soft:
        out += ["", f"callers of the {len(soft)} costliest soft-float helpers: calls per SIP, cycle / polls "
                "(the function executed just before the helper's entry)"]
        for i in soft:
            by = {}
            for cat in (0, 1):
                for (f, caller), times in prof.calls[cat].items():
                    if f == i:
                        by.setdefault(caller, [0, 0])[cat] += times
            out.append(f"  {fns.name[i]}: {cyc_calls[i] / sips:,.1f} / {pol_calls[i] / sips:,.1f}, "
                       f"{alls[i] / max(calls[i], 1):,.0f} instructions a call")
            for caller, (c, p) in sorted(by.items(), key=lambda kv: -sum(kv[1]))[:CALLERS]:
                name = fns.name[caller] if len(fns.name[caller]) <= 100 else fns.name[caller][:97] + "..."
                out.append(f"    {c / sips:8.1f} {p / sips:8.1f}  {name}")
    if console is not None:
        out += ["", "the firmware's console:"] + ["  " + ln for ln in console.splitlines()]
    text = "\n".join(out)
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text + "\n")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"elf": a.elf, "sips": sips, "systicks": prof.ticks, "wakeups_cycle": cw, "wakeups_polls": pw,
                       "qemu_status": rc, "instructions": {"cycle": total_c, "polls": total_p, "all": total},
                       "groups": {g: {"cycle": gc[g], "polls": gp[g]} for g in GROUPS},
                       "functions": [{"name": fns.name[i], "mangled": fns.mangled[i], "group": fns.group[i],
                                      "address": fns.addr[i] if i < len(fns.addr) else None, "cycle": cyc[i],
                                      "polls": pol[i], "calls_cycle": cyc_calls[i], "calls_polls": pol_calls[i]}
                                     for i in order if alls[i] > 0]}, f, indent=1)


if __name__ == "__main__":
    main()
