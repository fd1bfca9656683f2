#!/usr/bin/env python3
"""Count guards: measures borg's costs as counts (not times) and compares
each figure with its limit in thresholds.json.

    check_counts.py [--what runtime build] --counts BORG_COUNTS
                    --borg-gen BORG_GEN [--gxx g++] [--clangxx clang++]
                    [--thresholds FILE] [--update] [--json OUT]

runtime: borg-counts under valgrind's callgrind, one process per region,
    each twice (the second time with the environment, hence the stack,
    shifted): instructions per tick, start, stop, and what grab's start and
    finish add to a steady tick. The two runs must count the same.
build: the scaling graph of N = 10 and N = 100 (scaling/make_scaling.py,
    borg-gen, scaling/build_cost_tick.cpp as build_cost.py compiles it):
    the functions g++ -O2 defines in the object (nm: text symbols, weak
    ones included) and the template instantiations clang counts
    (-ftime-trace, every event: InstantiateClass + InstantiateFunction),
    at N = 100 and per behavior ((N=100 - N=10) / 90).

Prints a table; exits 1 if a figure is over its limit, saying which, by
how much and what to look at. --update writes the figures measured now into
thresholds.json, each limit recomputed from its margin (default +15 %).
What each figure counts exactly: benchmarks/counts/README.md.
"""
import argparse
import json
import math
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
BENCH = os.path.dirname(HERE)
ROOT = os.path.dirname(BENCH)
DEFAULT_THRESHOLDS = os.path.join(HERE, "thresholds.json")
DEFAULT_MARGIN = 0.15
ABOUT = ("The count guards' figures (benchmarks/counts/README.md): measured is the figure recorded by "
         "check_counts.py --update, limit = measured * (1 + margin), rounded up; a figure over its limit fails "
         "the test. Recorded in the gcc Release build (recorded_with).")

REGIONS = ["calibration", "tick", "tick_with_writes", "tick_without_writes", "start", "stop",
           "grab_start", "grab_finish"]

CALLGRIND = ["valgrind", "--tool=callgrind", "--instr-atstart=no", "--collect-atstart=no"]


def profile_hint(region):
    return (f"profile it: valgrind --tool=callgrind --instr-atstart=no --collect-atstart=no "
            f"--callgrind-out-file=cg.out BORG_COUNTS --region {region} && callgrind_annotate cg.out")


BUILD_HINT = ("see which functions grew: nm -C --defined-only on the objects; count cc1plus's instructions "
              "(benchmarks/README.md, 'Compile time and memory'); clang's -ftime-trace in chrome://tracing or Perfetto")

# figure -> (part, unit, what it means when over its limit, what to do)
FIGURES = {
    "tick": ("runtime", "instructions per tick",
             "the steady walk_and_grab tick (borg-bench's loop: writes every 4th tick, the tick, the loop) is slower",
             profile_hint("tick")),
    "tick_with_writes": ("runtime", "instructions per step",
                         "a steady step that writes the six keys and ticks is slower (the memory's writes or the tick)",
                         profile_hint("tick_with_writes")),
    "tick_without_writes": ("runtime", "instructions per step",
                            "a steady step that only ticks is slower (the tick itself)",
                            profile_hint("tick_without_writes")),
    "start": ("runtime", "instructions per start",
              "exec.start({}) of walk_and_grab is slower (the root's start: choosing, building its state)",
              profile_hint("start")),
    "stop": ("runtime", "instructions per stop",
             "exec.stop() of the running graph (walk_and_grab, grab, approach) is slower",
             profile_hint("stop")),
    "grab_start": ("runtime", "instructions more than a steady step",
                   "starting the child grab (and its child approach, in the same tick) costs more",
                   profile_hint("grab_start")),
    "grab_finish": ("runtime", "instructions more than a steady step",
                    "grab's finish (and what follows in that tick: walk_to_kitchen's start) costs more",
                    profile_hint("grab_finish")),
    "gxx_functions_n100": ("build", "functions in the object",
                           "g++ -O2 defines more functions for the scaling graph of N = 100: the build costs more",
                           BUILD_HINT),
    "gxx_functions_per_behavior": ("build", "functions per behavior",
                                   "each behavior makes g++ -O2 define more functions: the build grows faster with the graph",
                                   BUILD_HINT),
    "clang_instantiations_n100": ("build", "template instantiations",
                                  "clang instantiates more templates for the scaling graph of N = 100: the build costs more",
                                  BUILD_HINT),
    "clang_instantiations_per_behavior": ("build", "instantiations per behavior",
                                          "each behavior makes clang instantiate more templates: the build grows faster with the graph",
                                          BUILD_HINT),
}


class Fatal(Exception):
    """A problem to report in one message, without a traceback."""


def run(cmd, what, env=None, cwd=None):
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd)
    except OSError as e:
        raise Fatal(f"{what}: cannot run {cmd[0]}: {e}")
    if out.returncode != 0:
        raise Fatal(f"{what}: {shlex.join(cmd)} exited with {out.returncode}:\n{(out.stderr or out.stdout)[-4000:]}")
    return out


def need_program(path, what, package):
    found = shutil.which(path) if path else None
    if not found:
        raise Fatal(f"{what} was not found ('{path}' on PATH): install the Debian package {package} "
                    f"(scripts/setup installs it)")
    return found


def first_line_of(cmd):
    try:
        out = subprocess.run(cmd, capture_output=True, text=True)
        return (out.stdout or out.stderr).strip().splitlines()[0]
    except (OSError, IndexError):
        return "unknown"


# ------------------------------------------------------------ runtime


def callgrind_total(path):
    try:
        with open(path) as f:
            for line in f:
                if line.startswith("totals:") or line.startswith("summary:"):
                    return int(line.split()[1])
    except (OSError, ValueError, IndexError) as e:
        raise Fatal(f"callgrind's output {path} could not be read: {e}")
    raise Fatal(f"callgrind's output {path} has no totals: line")


def count_region(program, region, work, pad):
    """Runs borg-counts under callgrind collecting `region`; returns (instructions, borg-counts' JSON)."""
    out_file = os.path.join(work, f"callgrind.{region}.{pad}")
    env = dict(os.environ)
    if pad:  # shifts the stack: a count that depends on addresses shows up as a difference
        env["BORG_COUNTS_PAD"] = "x" * pad
    cmd = CALLGRIND + [f"--callgrind-out-file={out_file}", program, "--region", region]
    out = run(cmd, f"region {region}", env=env)
    try:
        report = json.loads(out.stdout)
        tally = report["regions"][region]
        events, toggles = int(tally["events"]), int(tally["toggles"])
    except (ValueError, KeyError, TypeError) as e:
        raise Fatal(f"region {region}: borg-counts did not print its JSON report ({e}):\n{out.stdout[:2000]}")
    if toggles == 0 or events == 0:
        raise Fatal(f"region {region}: borg-counts counted no event (events {events}, toggles {toggles})")
    return callgrind_total(out_file), report


def measure_runtime(program):
    need_program("valgrind", "valgrind", "valgrind")
    if not (os.path.isfile(program) and os.access(program, os.X_OK)):
        raise Fatal(f"borg-counts: {program} is not an executable (build the target borg-counts)")
    raw = {}
    with tempfile.TemporaryDirectory(prefix="borg-counts.") as work:
        for region in REGIONS:
            runs = [count_region(program, region, work, pad) for pad in (0, 3001)]
            (a, report), (b, _) = runs
            if a != b:
                raise Fatal(f"region {region} is not deterministic: {a} then {b} instructions in two runs of the same "
                            f"program (something in it depends on time, randomness or addresses)")
            tally = report["regions"][region]
            raw[region] = {"instructions": a, "events": tally["events"], "toggles": tally["toggles"]}
            grab = report.get("grab", {})
    overhead = raw["calibration"]["instructions"] / raw["calibration"]["toggles"]  # the toggles and an empty call

    def per_event(region):
        r = raw[region]
        return (r["instructions"] - overhead * r["toggles"]) / r["events"]

    figures = {name: per_event(name) for name in ("tick", "tick_with_writes", "tick_without_writes", "start", "stop")}
    base = lambda wrote: figures["tick_with_writes" if wrote else "tick_without_writes"]
    figures["grab_start"] = per_event("grab_start") - base(grab.get("start_writes", True))
    figures["grab_finish"] = per_event("grab_finish") - base(grab.get("finish_writes", False))
    notes = [f"toggles and an empty call: {overhead:g} instructions per event, taken off every figure",
             f"grab started in scenario step {grab.get('start_step')} (a step {'with' if grab.get('start_writes') else 'without'} writes), "
             f"finished in step {grab.get('finish_step')} (a step {'with' if grab.get('finish_writes') else 'without'} writes"
             f"{'; walk_to_kitchen started in it' if grab.get('walk_to_kitchen_started_with_finish') else ''})"]
    return {k: round(v, 1) for k, v in figures.items()}, notes


# ------------------------------------------------------------ build

TEXT_TYPES = set("TtWwi")  # text symbols, weak ones, indirect functions


def count_functions(obj):
    out = run(["nm", "--defined-only", "-P", obj], "nm").stdout
    n = 0
    for line in out.splitlines():
        fields = line.split()
        if len(fields) >= 2 and fields[1] in TEXT_TYPES:
            n += 1
    return n


def count_instantiations(trace):
    try:
        with open(trace) as f:
            events = json.load(f)["traceEvents"]
    except (OSError, ValueError, KeyError) as e:
        raise Fatal(f"clang's -ftime-trace output {trace} could not be read: {e}")
    classes = sum(1 for e in events if e.get("name") == "InstantiateClass")
    functions = sum(1 for e in events if e.get("name") == "InstantiateFunction")
    return classes, functions


def measure_build(borg_gen, gxx, clangxx):
    if not (borg_gen and os.path.isfile(borg_gen) and os.access(borg_gen, os.X_OK)):
        raise Fatal(f"borg-gen: {borg_gen} is not an executable (build the target borg-gen)")
    gxx = need_program(gxx, "g++", "g++")
    clangxx = need_program(clangxx, "clang++", "clang")
    need_program("nm", "nm", "binutils")
    source = os.path.join(BENCH, "scaling", "build_cost_tick.cpp")
    counts = {}
    with tempfile.TemporaryDirectory(prefix="borg-counts-build.") as work:
        for n in (10, 100):
            ns = f"scaling_{n}"
            config = os.path.join(work, f"{ns}.config")
            header = os.path.join(work, f"{ns}.hpp")
            run([sys.executable, os.path.join(BENCH, "scaling", "make_scaling.py"), str(n), "--namespace", ns,
                 "--config", config, "--cpp", os.path.join(work, f"{ns}_graph.hpp")], "make_scaling.py")
            run([borg_gen, config, "-o", header, "--namespace", ns], "borg-gen")
            common = ["-std=c++20", "-I", os.path.join(ROOT, "include"), "-I", work,
                      f"-DBORG_SCALING_NAMESPACE={ns}", f'-DBORG_SCALING_HEADER="{ns}.hpp"',
                      f'-DBORG_SCALING_GRAPH="{ns}_graph.hpp"', "-c", source]
            gobj = os.path.join(work, f"{ns}.gxx.o")
            run([gxx, "-O2", *common, "-o", gobj], f"g++ N={n}")
            # every instantiation is an event at granularity 0 (the default, 500 us, would drop the short ones)
            cobj = os.path.join(work, f"{ns}.clang.o")
            run([clangxx, "-O0", "-ftime-trace", "-ftime-trace-granularity=0", *common, "-o", cobj], f"clang++ N={n}")
            classes, functions = count_instantiations(os.path.join(work, f"{ns}.clang.json"))
            counts[n] = {"functions": count_functions(gobj), "classes": classes, "function_instantiations": functions}
    c10, c100 = counts[10], counts[100]
    inst = lambda c: c["classes"] + c["function_instantiations"]
    figures = {
        "gxx_functions_n100": c100["functions"],
        "gxx_functions_per_behavior": round((c100["functions"] - c10["functions"]) / 90, 1),
        "clang_instantiations_n100": inst(c100),
        "clang_instantiations_per_behavior": round((inst(c100) - inst(c10)) / 90, 1),
    }
    notes = [f"g++ -O2 functions: N=10 {c10['functions']}, N=100 {c100['functions']}",
             f"clang instantiations: N=10 {c10['classes']} classes + {c10['function_instantiations']} functions, "
             f"N=100 {c100['classes']} classes + {c100['function_instantiations']} functions"]
    return figures, notes, {"gxx": "g++ " + first_line_of([gxx, "-dumpfullversion"]),
                            "clangxx": "clang++ " + first_line_of([clangxx, "-dumpversion"])}


# ------------------------------------------------------------ thresholds


def limit_of(measured, margin):
    """measured * (1 + margin): whole for a whole count, else to 0.1 up."""
    if isinstance(measured, int):
        return int(math.floor(measured * (1 + margin)))
    return round(math.ceil(measured * (1 + margin) * 10) / 10, 1)


def load_thresholds(path, must_exist):
    if not os.path.exists(path):
        if must_exist:
            raise Fatal(f"{path} does not exist: write it with check_counts.py --update")
        return {"about": ABOUT, "figures": {}, "recorded_with": {}}
    try:
        with open(path) as f:
            data = json.load(f)
    except json.JSONDecodeError as e:
        raise Fatal(f"{path}:{e.lineno}:{e.colno}: not valid JSON: {e.msg}")
    except OSError as e:
        raise Fatal(f"{path}: cannot be read: {e}")
    if not isinstance(data, dict) or not isinstance(data.get("figures"), dict):
        raise Fatal(f"{path}: expected an object with a \"figures\" object")
    for name, entry in data["figures"].items():
        if not isinstance(entry, dict):
            raise Fatal(f"{path}: figures.{name}: expected an object with measured, limit and margin")
        for key in ("measured", "limit", "margin"):
            value = entry.get(key)
            if not isinstance(value, (int, float)) or isinstance(value, bool):
                raise Fatal(f"{path}: figures.{name}.{key}: missing or not a number")
    data.setdefault("recorded_with", {})
    return data


def main():
    ap = argparse.ArgumentParser(description="Count guards: borg's costs as counts, against thresholds.json.")
    ap.add_argument("--what", nargs="+", choices=["runtime", "build"], default=["runtime", "build"])
    ap.add_argument("--counts", help="the borg-counts program (runtime)")
    ap.add_argument("--counts-missing", metavar="WHY", help="borg-counts could not be built (the runtime check fails, saying why)")
    ap.add_argument("--built-with", default="", help="the compiler that built borg-counts (recorded, compared)")
    ap.add_argument("--borg-gen", help="the borg-gen program (build)")
    ap.add_argument("--gxx", default="g++")
    ap.add_argument("--clangxx", default="clang++")
    ap.add_argument("--thresholds", default=DEFAULT_THRESHOLDS)
    ap.add_argument("--update", action="store_true", help="write the figures measured now and their limits")
    ap.add_argument("--json", help="also write the figures measured here")
    a = ap.parse_args()

    thresholds = load_thresholds(a.thresholds, must_exist=not a.update)
    measured, notes, recorded_with = {}, [], {}
    if "runtime" in a.what:
        if a.counts_missing:
            raise Fatal(f"borg-counts was not built: {a.counts_missing}. Install the Debian package valgrind "
                        f"(scripts/setup installs it) and configure the build again")
        if not a.counts:
            raise Fatal("--what runtime needs --counts BORG_COUNTS")
        figures, more = measure_runtime(a.counts)
        measured.update(figures)
        notes += more
        if a.built_with:
            recorded_with["runtime"] = a.built_with
    if "build" in a.what:
        if not a.borg_gen:
            raise Fatal("--what build needs --borg-gen BORG_GEN")
        figures, more, compilers = measure_build(a.borg_gen, a.gxx, a.clangxx)
        measured.update(figures)
        notes += more
        recorded_with.update(compilers)

    if a.json:
        with open(a.json, "w") as f:
            json.dump(measured, f, indent=2)

    recorded = thresholds["recorded_with"]
    for key, value in recorded_with.items():
        if key in recorded and recorded[key] != value and not a.update:
            notes.append(f"the thresholds were recorded with {key} '{recorded[key]}', this run used '{value}': "
                         f"figures may differ by that alone")

    over, stale, rows = [], [], []
    for name, value in measured.items():
        part, unit, meaning, hint = FIGURES[name]
        entry = thresholds["figures"].get(name)
        if a.update:
            margin = entry["margin"] if entry else DEFAULT_MARGIN
            thresholds["figures"][name] = {"measured": value, "limit": limit_of(value, margin), "margin": margin,
                                           "unit": unit}
            rows.append((name, value, entry["measured"] if entry else None, thresholds["figures"][name]["limit"], "updated"))
            continue
        if entry is None:
            over.append(f"{name}: no threshold in {a.thresholds}; add it with check_counts.py --update")
            rows.append((name, value, None, None, "NO LIMIT"))
            continue
        if value > entry["limit"]:
            over.append(f"{name}: {meaning}: it now costs {value:g} {unit}, over the limit of {entry['limit']:g} "
                        f"(recorded {entry['measured']:g}). {hint.replace('BORG_COUNTS', a.counts or 'borg-counts')}. "
                        f"If the change is meant, record it: check_counts.py --update")
            status = "OVER"
        elif value < entry["measured"] * (1 - entry["margin"]):
            stale.append(f"{name}: {value:g} {unit}, well under the recorded {entry['measured']:g}: "
                         f"check_counts.py --update tightens its limit")
            status = "ok (lower)"
        else:
            status = "ok"
        rows.append((name, value, entry["measured"], entry["limit"], status))

    print("| figure | measured | recorded | limit | |")
    print("|---|---|---|---|---|")
    fmt = lambda v: "-" if v is None else f"{v:g}"
    for name, value, rec, limit, status in rows:
        print(f"| {name} ({FIGURES[name][1]}) | {fmt(value)} | {fmt(rec)} | {fmt(limit)} | {status} |")
    for n in notes:
        print(f"note: {n}")
    for s in stale:
        print(f"note: {s}")

    if a.update:
        for key, value in recorded_with.items():
            recorded[key] = value
        thresholds["figures"] = dict(sorted(thresholds["figures"].items(), key=lambda kv: list(FIGURES).index(kv[0])
                                            if kv[0] in FIGURES else len(FIGURES)))
        with open(a.thresholds, "w") as f:
            json.dump(thresholds, f, indent=2)
            f.write("\n")
        print(f"check_counts: wrote {len(measured)} figures to {a.thresholds}")
        return 0
    if over:
        for o in over:
            print(f"check_counts: {o}", file=sys.stderr)
        return 1
    print(f"check_counts: {len(measured)} figures within their limits")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except Fatal as e:
        sys.exit(f"check_counts: {e}")
    except KeyboardInterrupt:
        sys.exit("check_counts: interrupted")
