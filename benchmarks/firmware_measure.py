#!/usr/bin/env python3
"""The robot firmware measured on its target: robot.elf built with -DBORG_FIRMWARE_MEASURE=ON, run on
QEMU's mps2-an386 under -icount shift=0,sleep=on (1 ns of emulated time per instruction; while the
core sleeps in WFI emulated time follows the host's, as pioneer-sim does) against pioneer-sim, and
its image read with arm-none-eabi-nm and -size. Prints the table of benchmarks/README.md.

  firmware_measure.py --sim pioneer-sim --world apartment.world --qemu qemu-system-arm
                      --elf robot.elf --nm arm-none-eabi-nm --size arm-none-eabi-size
                      [--check] [--targets] [--timeout 300] [--sim-arg=--noise --sim-arg=0.01]
                      [--append '--tick-hz 20']

The firmware prints its counts of the core clock at exit ("measure: ..." lines, firmware/measure.hpp);
under icount a count of the 25 MHz clock is 1e9 / 25e6 / 2^shift = 40 instructions, the resolution of
every per-cycle figure. --check exits 1 unless the task was done, the image has no heap (no
allocator symbol; the link refuses one anyway), the stack's high-water mark stayed below its
capacity and every figure was measured. --targets exits 1 unless, beyond that, every target of
benchmarks/README.md is met (not yet the case: see there):
  the worst control cycle (graph tick + every body update of the cycle) < 20,000 instructions,
  borg's flash (namespace borg and the generated namespace robot) < 24 KiB,
  borg's RAM (its objects and the deepest stack of its calls) < 8 KiB.
Every process is bounded by a timeout and killed on every path.
"""
import argparse
import os
import re
import subprocess
import sys
import time

# The process reader of the firmware tests (tests/firmware/qemu_run.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "firmware"))
from qemu_run import proc_lines  # noqa: E402

SHIFT = 0
WORST_CYCLE_LIMIT = 20_000  # instructions
FLASH_LIMIT = 24 * 1024
RAM_LIMIT = 8 * 1024
STM32F4_HZ = 168e6
# The firmware's objects of borg types (firmware/robot/main.cpp): the executive, the Pioneer
# connection and the body controller. Their symbols are the application's (an anonymous namespace),
# their contents borg's.
BORG_OBJECTS = ("exec", "conn", "ctl")
HEAP_SYMBOLS = ("malloc", "_malloc_r", "calloc", "_calloc_r", "realloc", "_realloc_r", "free", "_free_r",
                "memalign", "_memalign_r", "aligned_alloc", "posix_memalign", "_sbrk", "_sbrk_r",
                "_Znwj", "_Znaj", "_ZnwjRKSt9nothrow_t", "_ZnajRKSt9nothrow_t", "_ZnwjSt11align_val_t",
                "_ZnajSt11align_val_t")


def fail(msg, out=""):
    print(f"FAIL: {msg}")
    if out:
        print(out)
    sys.exit(1)


def run(a):
    """Runs the task; returns (QEMU's exit status, its console, pioneer-sim's output)."""
    sim = qemu = None
    try:
        sim = proc_lines("pioneer-sim", [a.sim, "--port", "0", "--world", a.world, "--report-on-exit"] + a.sim_arg)
        m = sim.wait_line(r"listening on 127\.0\.0\.1:(\d+)", 10)
        if not m:
            fail("pioneer-sim did not say 'listening on 127.0.0.1:PORT' within 10 s", sim.text())
        qemu = proc_lines("qemu", ["timeout", str(int(a.timeout)), a.qemu, "-M", "mps2-an386", "-nographic", "-monitor",
                           "none", "-icount", f"shift={SHIFT},sleep=on", "-semihosting-config",
                           "enable=on,target=native", "-serial", f"tcp:127.0.0.1:{m.group(1)}", "-kernel", a.elf] +
                           (["-append", a.append] if a.append else []))
        try:
            rc = qemu.p.wait(timeout=a.timeout + 10)
        except subprocess.TimeoutExpired:
            fail(f"QEMU did not exit within {a.timeout + 10:.0f} s", qemu.text())
        return rc, qemu.text(), sim.text()
    finally:
        for p in (qemu, sim):
            if p is not None:
                p.kill()


def parse_measure(console):
    """The firmware's measure lines: {name: (n, mean, max, at)} in counts, the clock, the stack."""
    m = re.search(r"^measure: (\d+) control cycles, counts of the (\d+) Hz core clock", console, re.M)
    if not m:
        fail("the console has no 'measure: N control cycles' line: is robot.elf built with "
             "-DBORG_FIRMWARE_MEASURE=ON?", console)
    cycles, hz = int(m.group(1)), int(m.group(2))
    series = {}
    for m in re.finditer(r"^measure: (cycle|call) (\w+) n (\d+) mean ([0-9.]+) max (\d+) at ([0-9.]+) s$", console,
                         re.M):
        series[m.group(2)] = (int(m.group(3)), float(m.group(4)), int(m.group(5)), float(m.group(6)))
    for k in ("protocol", "polls", "perceive", "tick", "trace", "user", "graph", "control", "busy", "sip_update",
              "other_update"):
        if k not in series:
            fail(f"the console has no 'measure: ... {k} n N mean M max X at T s' line", console)
    s = re.search(r"^measure: stack high_water (\d+) capacity (\d+) bytes$", console, re.M)
    if not s:
        fail("the console has no 'measure: stack high_water N capacity M bytes' line", console)
    b = re.search(r"^measure: stack borg connect (\d+) update (\d+) tick (\d+) observer_entry (\d+) "
                  r"tick_printing (\d+) window (\d+) bytes$", console, re.M)
    if not b:
        fail("the console has no 'measure: stack borg connect C update U tick T observer_entry O tick_printing P "
             "window W bytes' line", console)
    borg_stack = {k: int(b.group(i + 1)) for i, k in enumerate(("connect", "update", "tick", "observer",
                                                                 "tick_printing", "window"))}
    back = re.search(r"^measure: clock backwards (\d+)$", console, re.M)
    if not back:
        fail("the console has no 'measure: clock backwards N' line", console)
    if int(back.group(1)) != 0:
        fail(f"the board's clock went back {back.group(1)} times during the run (board::cycles() must be monotonic)",
             console)
    return cycles, hz, series, int(s.group(1)), int(s.group(2)), borg_stack


def tool(argv):
    """The output of a tool (nm, size) that must succeed."""
    try:
        r = subprocess.run(argv, capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as e:
        fail(f"{' '.join(argv)} could not run: {e}")
    if r.returncode != 0:
        fail(f"{' '.join(argv)} failed: {r.stderr.strip()}")
    return r.stdout


def nested_names(mangled):
    """The leading source names of a mangled C++ name and what follows them
    (_ZN4borg4body5arcos... -> ([borg, body, arcos], ...)); ([], "") for a C name, (["std"], ...) for std."""
    if not mangled.startswith("_Z"):
        return [], ""
    s = mangled[2:]
    while s[:2] in ("GV", "Th", "Tv") or s[:1] in ("Z", "L"):  # guard variables, local entities, internal linkage
        s = s[2:] if s[:2] in ("GV", "Th", "Tv") else s[1:]
    if s.startswith("N"):
        s = s[1:]
        while s[:1] in ("K", "V", "r", "R", "O"):
            s = s[1:]
    if s.startswith("St"):
        return ["std"], s[2:]
    names = []
    while len(names) < 3:
        m = re.match(r"L?(\d+)", s)  # L: a name with internal linkage
        if not m:
            break
        n = int(m.group(1))
        names.append(s[m.end():m.end() + n])
        s = s[m.end() + n:]
    return names, s


def owner(mangled):
    """Which part of the program a symbol belongs to, from its mangled name."""
    names, rest = nested_names(mangled)
    if not names or names[0] == "std":
        return "runtime"  # C (newlib, libgcc, the start-up code's handlers) and the C++ library
    first = names[0]
    if first == "borg":
        return "borg"
    if first == "robot":
        # The implementations are the application's code, declared in the generated namespace.
        return "application" if len(names) > 1 and names[1] in IMPLEMENTATIONS else "generated"
    if first == "_GLOBAL__N_1":
        whole_object = len(names) == 2 and rest == "E"  # (anonymous namespace)::conn itself, not a member
        return "borg objects" if whole_object and names[1] in BORG_OBJECTS else "application"
    if first in ("board", "firmware"):
        return "board"
    return "application"


IMPLEMENTATIONS = set()  # the implementation types the generated header declares (the application's code)


def read_implementations(elf):
    """The names of `struct X;  // implements B` in the header generated beside robot.elf."""
    header = os.path.join(os.path.dirname(os.path.abspath(elf)), "robot_generated", "behaviors.hpp")
    try:
        with open(header, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        fail(f"cannot read the generated header {header} (the implementations' names): {e}")
    names = set(re.findall(r"^struct (\w+);\s+// implements ", text, re.M))
    if not names:
        fail(f"{header} declares no implementation ('struct X;  // implements B'): borg-gen's output changed")
    return names


def footprint(a):
    """Bytes per owner and kind (text, rodata, data, bss), from nm -S; the whole image from size -A."""
    IMPLEMENTATIONS.update(read_implementations(a.elf))
    out = tool([a.nm, "-S", "--defined-only", a.elf])
    groups = {}
    heap = []
    names = set()
    for line in out.splitlines():
        f = line.split()
        if len(f) == 4:
            _, size, kind, name = f
            names.add(name)
            k = {"t": "text", "w": "text", "r": "rodata", "d": "data", "b": "bss"}.get(kind.lower())
            if k is None:
                continue
            g = groups.setdefault(owner(name), {"text": 0, "rodata": 0, "data": 0, "bss": 0})
            g[k] += int(size, 16)
        elif len(f) >= 2:
            names.add(f[-1])
    for h in HEAP_SYMBOLS:
        if h in names:
            heap.append(h)
    for o in BORG_OBJECTS:
        if f"_ZN12_GLOBAL__N_1{len(o)}{o}E" not in names:
            fail(f"{a.elf} has no object (anonymous namespace)::{o}: firmware/robot/main.cpp changed; "
                 f"update BORG_OBJECTS in {sys.argv[0]}")
    image = {"text": 0, "rodata": 0, "data": 0, "bss": 0, "other": 0}
    for line in tool([a.size, "-A", "-d", a.elf]).splitlines():
        m = re.match(r"^(\.\S*)\s+(\d+)\s+(\d+)", line)
        if not m:
            continue
        name, n = m.group(1), int(m.group(2))
        for k in ("text", "rodata", "data", "bss"):
            if name.startswith("." + k):
                image[k] += n
                break
        else:
            if re.match(r"^\.(isr_vector|init_array|preinit_array|ARM\.exidx|ARM\.extab)", name):
                image["other"] += n
    return groups, image, heap


def main():
    ap = argparse.ArgumentParser()
    for k in ("sim", "world", "qemu", "elf", "nm", "size"):
        ap.add_argument("--" + k, required=True)
    ap.add_argument("--timeout", type=float, default=300)
    ap.add_argument("--check", action="store_true",
                    help="exit 1 unless the task was done with no heap, the stack within its capacity, every figure measured")
    ap.add_argument("--targets", action="store_true", help="--check, and exit 1 unless every target is met")
    ap.add_argument("--sim-arg", action="append", default=[], help="an argument for pioneer-sim (repeatable)")
    ap.add_argument("--append", default="", help="the firmware's command line (QEMU -append), e.g. '--tick-hz 20'")
    a = ap.parse_args()
    for f in (a.sim, a.world, a.elf):
        if not os.path.exists(f):
            fail(f"{f} does not exist")

    groups, image, heap = footprint(a)
    started = time.monotonic()
    rc, console, simout = run(a)
    host = time.monotonic() - started
    print(console)
    if rc != 0:
        fail(f"QEMU's exit status is {rc}, not 0 (the task was not done; 124: timeout)", simout)
    cycles, hz, series, stack, stack_cap, borg_stack = parse_measure(console)
    per_count = 1e9 / hz / 2 ** SHIFT  # instructions per count under icount

    def ins(counts):
        return counts * per_count

    def at168(instructions):
        return f"{instructions / STM32F4_HZ * 1e6:.1f} us"

    print(f"\nrobot.elf on QEMU mps2-an386, -icount shift={SHIFT},sleep=on, against pioneer-sim "
          f"(host {host:.1f} s): {cycles} control cycles; 1 count of the {hz / 1e6:g} MHz SysTick = "
          f"{per_count:g} instructions (the resolution); at 168 MHz, 1 instruction per cycle assumed\n")
    print(f"| per control cycle | mean (instructions) | max (instructions) | max at | max at 168 MHz |")
    print(f"|---|---|---|---|---|")
    rows = [("graph: exec.tick without its trace output and the implementations' code", "graph"), ("protocol: a SIP's update and the one after "
            "the tick before (decode, memory, commands)", "protocol"), ("polls: the other updates (bytes apart from the SIP's, the link's timers)", "polls"),
            ("perception (firmware/robot)", "perceive"),
            ("the implementations' update and on_start (firmware/robot, inside the tick)", "user"),
            ("trace lines (printer: vsnprintf, console)", "trace"),
            ("busy: everything not asleep in WFI", "busy")]
    for label, k in rows:
        n, mean, mx, at = series[k]
        print(f"| {label} | {ins(mean):,.0f} | {ins(mx):,.0f} | {at:.2f} s | {at168(ins(mx))} |")
    _, control_mean, control_max, control_at = series["control"]
    worst_ins = ins(control_max)
    print(f"| **control cycle: graph + protocol + polls** | {ins(control_mean):,.0f} | {worst_ins:,.0f} | {control_at:.2f} s | "
          f"{at168(worst_ins)} |")
    for label, k in (("one update that decoded a SIP", "sip_update"), ("one other update", "other_update")):
        n, mean, mx, at = series[k]
        print(f"| {label} ({n} calls) | {ins(mean):,.0f} | {ins(mx):,.0f} | {at:.2f} s | {at168(ins(mx))} |")

    def flash(g):
        return g["text"] + g["rodata"] + g["data"]

    def ram(g):
        return g["data"] + g["bss"]

    zero = {"text": 0, "rodata": 0, "data": 0, "bss": 0}
    print(f"\n| bytes | .text | .rodata | .data | .bss | flash | RAM |")
    print(f"|---|---|---|---|---|---|---|")
    for o in ("borg", "generated", "borg objects", "board", "application", "runtime"):
        g = groups.get(o, zero)
        print(f"| {o} | {g['text']} | {g['rodata']} | {g['data']} | {g['bss']} | {flash(g)} | {ram(g)} |")
    img_flash = image["text"] + image["rodata"] + image["data"] + image["other"]
    img_ram = image["data"] + image["bss"]
    print(f"| whole image (size -A) | {image['text']} | {image['rodata']} | {image['data']} | {image['bss']} | "
          f"{img_flash} | {img_ram} + stack |")
    # The initial values of borg's objects (.data: constant-initialized) are in flash too.
    borg_flash = sum(flash(groups.get(o, zero)) for o in ("borg", "generated", "borg objects"))
    borg_state = sum(ram(groups.get(o, zero)) for o in ("borg", "generated", "borg objects"))
    borg_stack_max = max(borg_stack["connect"], borg_stack["update"], borg_stack["tick"], borg_stack["observer"])
    print(f"\nstack high-water mark: {stack} bytes of {stack_cap} (the whole program's: the console's formatting "
          f"included)")
    print(f"borg's stack, per call (painted below the caller's frame): the handshake {borg_stack['connect']}, "
          f"the deepest update {borg_stack['update']}, "
          f"tick without trace output {borg_stack['tick']}, borg's frames above the observer "
          f"{borg_stack['observer']} (a tick whose printer ran: {borg_stack['tick_printing']}, vsnprintf included) "
          f"bytes: {borg_stack_max}")

    checks = [
        ("worst control cycle (graph + protocol + polls)", worst_ins, WORST_CYCLE_LIMIT, "instructions"),
        ("borg flash (borg:: + robot:: .text, .rodata, .data; its objects' .data)", borg_flash, FLASH_LIMIT, "bytes"),
        ("borg RAM (its objects and statics + its stack's high water)", borg_state + borg_stack_max, RAM_LIMIT,
         "bytes"),
    ]
    print(f"\n| target | measured | limit | met? |")
    print(f"|---|---|---|---|")
    ok = True
    for label, v, limit, unit in checks:
        met = v < limit
        ok &= met
        print(f"| {label} | {v:,.0f} {unit} | < {limit:,} | {'yes' if met else 'NO'} |")
    print(f"| no heap in the image | {', '.join(heap) if heap else 'no allocator symbol'} | none | "
          f"{'NO' if heap else 'yes'} |")
    print(f"(borg RAM: state {borg_state} + stack {borg_stack_max})")
    if a.check or a.targets:
        if heap:
            fail(f"the image has a heap: {', '.join(heap)}")
        if not (0 < stack < stack_cap):
            fail(f"the stack's high-water mark {stack} is not within its capacity {stack_cap}")
        if max(borg_stack["connect"], borg_stack["update"], borg_stack["tick"]) >= borg_stack["window"]:
            fail(f"borg's stack filled the painted window ({borg_stack}): it is not measured")
        if not (worst_ins > 0 and borg_flash > 0 and borg_state > 0 and borg_stack_max > 0):
            fail("a figure was not measured (0)")
    if a.targets and not ok:
        fail("a target is not met (above)")
    if a.check or a.targets:
        print("PASS")


if __name__ == "__main__":
    main()
