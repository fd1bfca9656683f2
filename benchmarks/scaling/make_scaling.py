#!/usr/bin/env python3
"""Writes the scaling benchmark's behavior graph for N instances.

    make_scaling.py N --namespace NS --config OUT.config --cpp OUT.hpp
                    [--shape tree|wide|chain] [--timeout SECONDS] [--baseline-form auto|straight|loop]

The graph has N distinct behaviors node_0 .. node_{N-1}, node_0 at the root,
in one of three shapes (all N instances run at once):
  tree   node_i's children are node_{4i+1} .. node_{4i+4} (those below N), the default;
  wide   node_0 has one implementation with the N-1 children node_1 .. node_{N-1}, each a leaf;
  chain  node_i's only child is node_{i+1}: N deep.
Each behavior has a postcondition, an exception and a timeout over a memory
of 8 float and 8 bool keys; each child has a precondition, by the same rules
in every shape. In steady state (the values OUT.hpp's perception writes) no
postcondition and no exception holds, so every instance keeps running and
every tick evaluates all of them.

OUT.config goes to borg-gen. OUT.hpp holds, for namespace NS:
  - the implementation types borg-gen's header names (empty structs: the
    tick measured is the executive's, not user code);
  - NS::perceive(memory, i, t): the memory values of tick i, written at t;
    NS::write_sensor / NS::write_flag(memory, k, value, t): key k by number;
  - NS::same_semantics_graph: the same graph with borg's semantics exactly
    (freshness, never-written keys, timeouts once per attempt, children in
    declared order; tests/baselines checks it against borg's executive), as
    fast as plain C++ gets it: each condition is a conjunction of "atoms"
    (one key compared with a constant inside m.isnow), evaluated once per
    tick into a bitset (each key's freshness as borg's memory computes
    it), and each node tested against its masks, in index
    order: straight-line code with the masks as constants up to N = 256, a
    loop over a table of nodes above (whose code stays in the instruction
    cache); timeouts are deadlines computed at the start; a tick that
    cannot change anything (nothing written, no status changed by the last
    one, no deadline passed) does nothing;
  - NS::bare_graph: the if-chain written first, one function per node, on
    the raw latest values (no freshness, no time stamps; timeouts kept).
  A file that defines BORG_SCALING_NO_HAND_GRAPH before including OUT.hpp
  does without the two baselines (build_cost_tick.cpp: the build cost of a
  borg program alone).
"""
import argparse
import math
import os
import sys
import tempfile

FANOUT = 4
FLOATS = 8
BOOLS = 8
FRESHNESS = 0.5
TIMEOUT = 1.0e6
SHAPES = ("tree", "wide", "chain")
STRAIGHT_UP_TO = 256  # the same-semantics graph's straight-line tick up to this N, a loop over its table above


def children(i, n, shape):
    if shape == "tree":
        return [c for c in range(FANOUT * i + 1, FANOUT * i + FANOUT + 1) if c < n]
    if shape == "wide":
        return list(range(1, n)) if i == 0 else []
    return [i + 1] if i + 1 < n else []  # chain


def parent(c, shape):
    if shape == "tree":
        return (c - 1) // FANOUT
    if shape == "wide":
        return 0
    return c - 1  # chain


# Every condition is a function of the node's index, so the config and the
# hand-written graphs say the same thing. Keys: sensor.kK (float), flag.kK (bool).
def post_keys(i):
    return i % FLOATS, (3 * i + 1) % BOOLS


def exception_keys(i):
    return (5 * i + 2) % BOOLS, (7 * i + 3) % FLOATS


def precondition_key(i):
    return (11 * i + 5) % FLOATS


def shape_text(shape):
    return {"tree": f"a tree of fan-out {FANOUT}",
            "wide": "node_0 with every other node its child",
            "chain": "a chain, each node the only child of the one before"}[shape]


def config_text(n, shape, timeout):
    out = [
        f"# The scaling benchmark's graph: {n} behaviors, {shape_text(shape)} (shape {shape}).",
        "# Written by benchmarks/scaling/make_scaling.py; do not edit.",
        "",
        "[memory]",
        f"freshness = {FRESHNESS}",
    ]
    out += [f'"sensor.k{k}" = "float"' for k in range(FLOATS)]
    out += [f'"flag.k{k}" = "bool"' for k in range(BOOLS)]
    for i in range(n):
        s, f = post_keys(i)
        ef, es = exception_keys(i)
        out += [
            "",
            f"[node_{i}]",
            f'postcondition = "m.isnow(sensor.k{s} > 100.0 and flag.k{f} == true)"',
            f'exception     = "m.isnow(flag.k{ef} == true and sensor.k{es} < 0.0)"',
            f"timeout       = {timeout!r}",
        ]
        kids = children(i, n, shape)
        if kids:
            out.append(f"[node_{i}.implementations.node_{i}_impl]")
            out.append("children = [")
            for c in kids:
                p = precondition_key(c)
                out.append(f'  {{ name = "c{c}", behavior = "node_{c}", precondition = "m.isnow(sensor.k{p} >= 0.0)" }},')
            out.append("]")
        else:
            out.append(f'implementations = ["node_{i}_impl"]')
    return "\n".join(out) + "\n"


# The atoms of the same-semantics graph: bit a of a tick's bitset says that
# atom a holds (the key fresh and its value compared true).
def atom_gt100(k):
    return k


def atom_lt0(k):
    return FLOATS + k


def atom_ge0(k):
    return 2 * FLOATS + k


def atom_flag(k):
    return 3 * FLOATS + k


ATOMS = 3 * FLOATS + BOOLS
assert ATOMS <= 32, "a node's masks are 32-bit"


def masks(i):
    s, f = post_keys(i)
    ef, es = exception_keys(i)
    post = (1 << atom_gt100(s)) | (1 << atom_flag(f))
    exception = (1 << atom_flag(ef)) | (1 << atom_lt0(es))
    pre = 1 << atom_ge0(precondition_key(i))
    return post, exception, pre


def same_semantics_text(n, shape, timeout, form):
    rows = []
    for i in range(n):
        post, exception, pre = masks(i)
        kids = children(i, n, shape)
        first, end = (kids[0], kids[-1] + 1) if kids else (0, 0)
        assert kids == list(range(first, end)), "the children of a node are consecutive in every shape"
        rows.append(f"        {{0x{post:x}u, 0x{exception:x}u, 0x{pre:x}u, {parent(i, shape) if i else 0}u, {first}u, {end}u}},")
    return [
        "/// The same graph with borg's semantics exactly (see make_scaling.py).",
        "/// Atoms, bit a of a tick's bitset: m.isnow(sensor.kK > 100.0) is bit K,",
        f"/// m.isnow(sensor.kK < 0.0) bit {FLOATS} + K, m.isnow(sensor.kK >= 0.0) bit {2 * FLOATS} + K,",
        f"/// m.isnow(flag.kK == true) bit {3 * FLOATS} + K. A condition is the conjunction of its",
        "/// mask's atoms. Nodes are numbered parents first (a parent's index is",
        "/// below its children's), so one loop in index order ticks every parent",
        "/// before its children, as borg's depth-first tick does; no condition reads",
        "/// a sibling's status, so the order among the others does not matter.",
        "struct same_semantics_graph {",
        "    enum class st : std::uint8_t { idle, running, finished, stopped };",
        f"    static constexpr std::uint32_t n = {n};",
        f"    static constexpr double freshness = {FRESHNESS!r};",
        f"    static constexpr double timeout = {timeout!r};",
        "    static constexpr double never = borg_baselines::never;",
        "    static constexpr double forever = borg_baselines::forever;",
        "    /// A node: its conditions' masks, its parent, its children first .. end - 1.",
        "    struct node {",
        "        std::uint32_t post, exception, precondition;",
        "        std::uint32_t parent, first_child, end_child;",
        "    };",
        f"    static constexpr std::array<node, n> nodes{{{{",
        *rows,
        "    }};",
        "",
        "    // memory: the latest values and their stamps (never: not written, never fresh)",
        f"    std::array<double, {FLOATS}> sensor{{}};",
        f"    std::array<bool, {BOOLS}> flag{{}};",
        f"    std::array<double, {FLOATS}> sensor_at = [] {{ std::array<double, {FLOATS}> a{{}}; a.fill(never); return a; }}();",
        f"    std::array<double, {BOOLS}> flag_at = [] {{ std::array<double, {BOOLS}> a{{}}; a.fill(never); return a; }}();",
        "    // instances",
        "    std::array<st, n> status{};",
        "    std::array<bool, n> failed_{};",
        "    std::array<double, n> deadline{};  // the timeout: fails once now > deadline",
        "    double now = 0;",
        "    double earliest_deadline = forever;  // at most the smallest deadline of a running instance",
        "    bool ticked = false;",
        "    bool dirty = true;  // written, or a status changed, since the last full tick",
        "    bool root_clock_at_first_tick = false;",
        "",
        "    /// A write, as borg's memory: a NaN is refused (the old value and stamp stay).",
        "    void write_sensor(std::uint32_t k, double v, double t) noexcept {",
        "        if (v != v) return;",
        "        sensor[k] = v;",
        "        sensor_at[k] = t;",
        "        dirty = true;",
        "    }",
        "    void write_flag(std::uint32_t k, bool v, double t) noexcept {",
        "        flag[k] = v;",
        "        flag_at[k] = t;",
        "        dirty = true;",
        "    }",
        "    void perceive(std::uint64_t i, double t) noexcept {",
        f"        for (std::uint32_t k = 0; k < {FLOATS}; ++k) write_sensor(k, sensor_value(i, k), t);",
        f"        for (std::uint32_t k = 0; k < {BOOLS}; ++k) write_flag(k, flag_value(i, k), t);",
        "    }",
        "",
        "    /// Starts node_0 (a run in progress is stopped first); the others are idle again.",
        "    void start() noexcept {",
        "        stop();",
        "        status.fill(st::idle);",
        "        failed_.fill(false);",
        "        begin(0);",
        "        root_clock_at_first_tick = !ticked;  // as borg's executive: the root's clock starts at the first tick",
        "    }",
        "    void stop() noexcept {",
        "        if (status[0] != st::running) return;",
        "        end(0, st::stopped);",
        "    }",
        "",
        "    /// One tick at t: a first tick at NaN is skipped, an earlier time (or NaN) is no time passing.",
        "    void tick(double t) noexcept {",
        "        if (!ticked) {",
        "            if (t != t) return;",
        "            ticked = true;",
        "            now = t;",
        "            if (root_clock_at_first_tick) {",
        "                deadline[0] = borg_baselines::last_within(now, timeout);",
        "                earliest_deadline = deadline[0] < earliest_deadline ? deadline[0] : earliest_deadline;",
        "                root_clock_at_first_tick = false;",
        "            }",
        "        } else if (t >= now) {",
        "            now = t;",
        "        }",
        "        if (status[0] != st::running) return;",
        "        // Between two writes a condition can only turn false, which changes nothing (a",
        "        // postcondition or precondition that held changed a status already, an exception",
        "        // set its flag already): with nothing written, no status changed by the last",
        "        // tick and no deadline passed, this tick would change nothing.",
        "        if (!dirty && now <= earliest_deadline) return;",
        "        full_tick();",
        "    }",
        "",
        "    [[nodiscard]] st status_of(std::uint32_t i) const noexcept { return status[i]; }",
        "    [[nodiscard]] bool failed(std::uint32_t i) const noexcept { return failed_[i]; }",
        "    [[nodiscard]] int running() const noexcept { int r = 0; for (st s : status) r += s == st::running; return r; }",
        "",
        "    void full_tick() noexcept {",
        "        const double t = now;",
        "        // the atoms: m.isnow's freshness as borg's memory computes it, and the value compared",
        "        std::uint64_t holds = 0;",
        f"        for (std::uint32_t k = 0; k < {FLOATS}; ++k) {{",
        "            const bool fresh = t - sensor_at[k] <= freshness;",
        "            const double v = sensor[k];",
        f"            holds |= std::uint64_t{{fresh && v > 100.0}} << ({atom_gt100(0)} + k) | std::uint64_t{{fresh && v < 0.0}} << ({atom_lt0(0)} + k) |",
        f"                     std::uint64_t{{fresh && v >= 0.0}} << ({atom_ge0(0)} + k);",
        "        }",
        f"        for (std::uint32_t k = 0; k < {BOOLS}; ++k)",
        f"            holds |= std::uint64_t{{flag[k] && t - flag_at[k] <= freshness}} << ({atom_flag(0)} + k);",
        "        const bool timeouts_due = t > earliest_deadline;",
        "        double earliest = timeouts_due ? forever : earliest_deadline;",
        "        dirty = false;",
        *(["        // each node in index order, its masks constants",
           *[f"        step({i}, {parent(i, shape) if i else 0}u, 0x{masks(i)[0]:x}u, 0x{masks(i)[1]:x}u, 0x{masks(i)[2]:x}u, holds, t, timeouts_due, earliest);"
             for i in range(n)]] if form == "straight" else
          ["        // each node in index order, its masks from the table",
           "        for (std::uint32_t i = 0; i < n; ++i) {",
           "            const node& d = nodes[i];",
           "            step(i, d.parent, d.post, d.exception, d.precondition, holds, t, timeouts_due, earliest);",
           "        }"]),
        "        earliest_deadline = earliest;",
        "    }",
        "",
        "    /// borg's steps for node i, if it runs (an idle child of a running parent starts",
        "    /// when its precondition holds, and is ticked).",
        "#if defined(__GNUC__)",
        "    __attribute__((always_inline))",
        "#endif",
        "    inline void step(std::uint32_t i, std::uint32_t parent, std::uint32_t post, std::uint32_t exception,",
        "                     std::uint32_t precondition, std::uint64_t holds, double t, bool timeouts_due, double& earliest) noexcept {",
        "        if (status[i] != st::running) {",
        "            if (i == 0 || status[i] != st::idle || status[parent] != st::running || (holds & precondition) != precondition)",
        "                return;",
        "            begin(i);",
        "            earliest = deadline[i] < earliest ? deadline[i] : earliest;",
        "        }",
        "        if ((holds & post) == post) {",
        "            end(i, st::finished);",
        "            return;",
        "        }",
        "        if (timeouts_due) {",
        "            if (t > deadline[i]) {",
        "                failed_[i] = true;",
        "                deadline[i] = forever;  // once per attempt",
        "            }",
        "            earliest = deadline[i] < earliest ? deadline[i] : earliest;",
        "        }",
        "        if ((holds & exception) == exception) failed_[i] = true;  // no node stops on its exception",
        "    }",
        "",
        "    void begin(std::uint32_t i) noexcept {",
        "        status[i] = st::running;",
        "        failed_[i] = false;",
        "        deadline[i] = borg_baselines::last_within(now, timeout);",
        "        earliest_deadline = deadline[i] < earliest_deadline ? deadline[i] : earliest_deadline;",
        "        dirty = true;",
        "    }",
        "    /// Ends a run: its running children are stopped first (theirs before them).",
        "    void end(std::uint32_t i, st how) noexcept {",
        "        for (std::uint32_t c = nodes[i].first_child; c < nodes[i].end_child; ++c)",
        "            if (status[c] == st::running) end(c, st::stopped);",
        "        status[i] = how;",
        "        dirty = true;",
        "    }",
        "};",
    ]


def bare_text(n, shape, timeout):
    out = [
        "/// The if-chain written first: one function per node on the raw latest",
        "/// values (no freshness, no time stamps, a key not written reads 0 or",
        "/// false); statuses and timeouts kept.",
        "struct bare_graph {",
        "    enum class st : std::uint8_t { idle, running, finished, stopped };",
        f"    std::array<double, {FLOATS}> sensor{{}};",
        f"    std::array<bool, {BOOLS}> flag{{}};",
        "    double now = 0;",
        f"    std::array<st, {n}> state{{}};",
        f"    std::array<bool, {n}> failed{{}};",
        f"    std::array<double, {n}> started{{}};",
        "",
        "    void write_sensor(std::uint32_t k, double v) noexcept { sensor[k] = v; }",
        "    void write_flag(std::uint32_t k, bool v) noexcept { flag[k] = v; }",
        "    void perceive(std::uint64_t i) noexcept {",
        f"        for (std::uint32_t k = 0; k < {FLOATS}; ++k) write_sensor(k, sensor_value(i, k));",
        f"        for (std::uint32_t k = 0; k < {BOOLS}; ++k) write_flag(k, flag_value(i, k));",
        "    }",
        "    void start() noexcept { stop(); state.fill(st::idle); failed.fill(false); state[0] = st::running; started[0] = now; }",
        "    void stop() noexcept { stop_0(); }",
        "    void tick(double t) noexcept { now = t; tick_0(); }",
        "    int running() const noexcept { int r = 0; for (st s : state) r += s == st::running; return r; }",
        "",
    ]
    for i in range(n):
        body = "".join(f" stop_{c}();" for c in children(i, n, shape))
        out.append(f"    void stop_{i}() noexcept {{ if (state[{i}] != st::running) return;{body} state[{i}] = st::stopped; }}")
    out.append("")
    for i in range(n):
        s, f = post_keys(i)
        ef, es = exception_keys(i)
        kids = children(i, n, shape)
        out += [
            f"    void tick_{i}() noexcept {{",
            f"        if (state[{i}] != st::running) return;",
            f"        if (sensor[{s}] > 100.0 && flag[{f}]) {{",
        ]
        out += [f"            stop_{c}();" for c in kids]
        out += [
            f"            state[{i}] = st::finished;",
            "            return;",
            "        }",
            f"        if (now - started[{i}] > {timeout!r}) failed[{i}] = true;",
            f"        if (flag[{ef}] && sensor[{es}] < 0.0) failed[{i}] = true;",
        ]
        for c in kids:
            p = precondition_key(c)
            out += [
                f"        if (state[{c}] == st::idle && sensor[{p}] >= 0.0) {{ state[{c}] = st::running; failed[{c}] = false; started[{c}] = now; }}",
                f"        tick_{c}();",
            ]
        out.append("    }")
    out.append("};")
    return out


def cpp_text(n, ns, shape, timeout, form):
    out = [
        f"// The scaling benchmark's graph for {n} instances, {shape_text(shape)}, namespace {ns}.",
        "// Written by benchmarks/scaling/make_scaling.py; do not edit.",
        "#pragma once",
        "",
        "#include <array>",
        "#include <cstdint>",
        "",
    ]
    out += [f"struct {ns}::node_{i}_impl {{}};" for i in range(n)]
    out += [
        "",
        f"namespace {ns} {{",
        "",
        f"inline constexpr int instance_count = {n};",
        f'inline constexpr const char* shape = "{shape}";',
        "",
        "/// The memory values at tick i: sensors between 0 and 49, flags",
        "/// alternating every 4 ticks. No postcondition or exception of the",
        "/// graph holds on them; every precondition does.",
        "constexpr double sensor_value(std::uint64_t i, std::uint64_t k) noexcept { return static_cast<double>((i + 7 * k) % 50); }",
        "constexpr bool flag_value(std::uint64_t i, std::uint64_t k) noexcept { return ((i / 4 + k) % 2) == 0; }",
        "",
        "/// Key sensor.kK / flag.kK of borg's memory by its number K.",
        "template <class Memory>",
        "void write_sensor(Memory& m, std::uint32_t k, double v, double t) {",
        "    switch (k) {",
    ]
    out += [f"        case {k}: m.write(mem::sensor_k{k}, v, t); break;" for k in range(FLOATS)]
    out += [
        "        default: break;",
        "    }",
        "}",
        "template <class Memory>",
        "void write_flag(Memory& m, std::uint32_t k, bool v, double t) {",
        "    switch (k) {",
    ]
    out += [f"        case {k}: m.write(mem::flag_k{k}, v, t); break;" for k in range(BOOLS)]
    out += [
        "        default: break;",
        "    }",
        "}",
        "",
        "/// Perception into borg's memory at time t.",
        "template <class Memory>",
        "void perceive(Memory& m, std::uint64_t i, double t) {",
    ]
    out += [f"    m.write(mem::sensor_k{k}, sensor_value(i, {k}), t);" for k in range(FLOATS)]
    out += [f"    m.write(mem::flag_k{k}, flag_value(i, {k}), t);" for k in range(BOOLS)]
    out += [
        "}",
        "",
        f"}}  // namespace {ns}",
        "",
        "#ifndef BORG_SCALING_NO_HAND_GRAPH  // (build_cost_tick.cpp measures a borg program alone)",
        "",
        '#include "baselines/time_bound.hpp"  // borg_baselines::last_within (benchmarks/ on the include path)',
        "",
        f"namespace {ns} {{",
        "",
    ]
    out += same_semantics_text(n, shape, timeout, form)
    out.append("")
    out += bare_text(n, shape, timeout)
    out += ["", f"}}  // namespace {ns}", "", "#endif  // BORG_SCALING_NO_HAND_GRAPH", ""]
    return "\n".join(out)


def write_atomically(path, text):
    directory = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(dir=directory, prefix=".make_scaling.")
    except OSError as e:
        sys.exit(f"make_scaling.py: cannot write {path}: {e.strerror} ({directory})")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as e:
        os.unlink(tmp)
        sys.exit(f"make_scaling.py: cannot write {path}: {e.strerror}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("n", type=int, help="number of behaviors (instances), at least 1")
    ap.add_argument("--namespace", required=True, help="the C++ namespace borg-gen is given")
    ap.add_argument("--config", required=True, help="where to write the behaviors.config")
    ap.add_argument("--cpp", required=True, help="where to write the implementations and the hand-written graphs")
    ap.add_argument("--shape", default="tree", choices=SHAPES, help="the graph's shape (default tree)")
    ap.add_argument("--baseline-form", default="auto", choices=("auto", "straight", "loop"),
                    help="the same-semantics graph's tick: straight-line code per node, or one loop over a table "
                         f"of nodes (default auto: straight-line up to N = {STRAIGHT_UP_TO}, faster there; the loop "
                         "above, whose code stays in the instruction cache)")
    ap.add_argument("--timeout", type=float, default=TIMEOUT,
                    help=f"every behavior's timeout in seconds (default {TIMEOUT:g}: none passes in a benchmark)")
    a = ap.parse_args()
    if a.n < 1:
        sys.exit(f"make_scaling.py: N must be at least 1, not {a.n}")
    if a.n >= 2**32:
        sys.exit(f"make_scaling.py: N must be below 2^32, not {a.n}")
    if not a.namespace.isidentifier():
        sys.exit(f"make_scaling.py: '{a.namespace}' is not a C++ namespace name")
    if not (a.timeout > 0 and math.isfinite(a.timeout)):
        sys.exit(f"make_scaling.py: --timeout must be a positive number of seconds, not {a.timeout!r}")
    write_atomically(a.config, config_text(a.n, a.shape, a.timeout))
    form = a.baseline_form if a.baseline_form != "auto" else ("straight" if a.n <= STRAIGHT_UP_TO else "loop")
    write_atomically(a.cpp, cpp_text(a.n, a.namespace, a.shape, a.timeout, form))


if __name__ == "__main__":
    main()
