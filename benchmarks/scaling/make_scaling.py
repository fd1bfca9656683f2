#!/usr/bin/env python3
"""Writes the scaling benchmark's behavior graph for N instances.

    make_scaling.py N --namespace NS --config OUT.config --cpp OUT.hpp

The graph is a tree of N distinct behaviors, node_0 at the root and node_i's
children node_{4i+1} .. node_{4i+4} (those below N), so that all N
instances run at once. Each behavior has a postcondition, an exception and
a timeout over a memory of 8 float and 8 bool keys; each child has a
precondition. In steady state (the values OUT.hpp's perception writes) no
postcondition and no exception holds, so every instance keeps running and
every tick evaluates all of them.

OUT.config goes to borg-gen. OUT.hpp holds, for namespace NS:
  - the implementation types borg-gen's header names (empty structs: the
    tick measured is the executive's, not user code);
  - NS::perceive(memory, i, t): the memory values of tick i, written at t;
  - NS::hand_graph: the same graph written as plain C++ (arrays of states,
    one function per node, if chains), with the same freshness rule and the
    same order of work per tick as borg's executive (postcondition, timeout,
    exceptions, children in declared order). A file that defines
    BORG_SCALING_NO_HAND_GRAPH before including OUT.hpp does without it
    (build_cost_tick.cpp: the build cost of a borg program alone).
"""
import argparse
import os
import sys
import tempfile

FANOUT = 4
FLOATS = 8
BOOLS = 8
FRESHNESS = 0.5
TIMEOUT = 1.0e6


def children(i, n):
    return [c for c in range(FANOUT * i + 1, FANOUT * i + FANOUT + 1) if c < n]


# Every condition is a function of the node's index, so the config and the
# hand-written graph say the same thing. Keys: sensor.kK (float), flag.kK (bool).
def post_keys(i):
    return i % FLOATS, (3 * i + 1) % BOOLS


def exception_keys(i):
    return (5 * i + 2) % BOOLS, (7 * i + 3) % FLOATS


def precondition_key(i):
    return (11 * i + 5) % FLOATS


def config_text(n):
    out = [
        f"# The scaling benchmark's graph: {n} behaviors in a tree of fan-out {FANOUT}.",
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
            f"timeout       = {TIMEOUT}",
        ]
        kids = children(i, n)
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


def cpp_text(n, ns):
    out = [
        f"// The scaling benchmark's graph for {n} instances, namespace {ns}.",
        "// Written by benchmarks/scaling/make_scaling.py; do not edit.",
        "#pragma once",
        "",
        "#include <array>",
        "#include <cstdint>",
        "#include <limits>",
        "",
    ]
    out += [f"struct {ns}::node_{i}_impl {{}};" for i in range(n)]
    out += [
        "",
        f"namespace {ns} {{",
        "",
        f"inline constexpr int instance_count = {n};",
        "",
        "/// The memory values at tick i: sensors between 0 and 49, flags",
        "/// alternating every 4 ticks. No postcondition or exception of the",
        "/// graph holds on them; every precondition does.",
        "constexpr double sensor_value(std::uint64_t i, std::uint64_t k) noexcept { return static_cast<double>((i + 7 * k) % 50); }",
        "constexpr bool flag_value(std::uint64_t i, std::uint64_t k) noexcept { return ((i / 4 + k) % 2) == 0; }",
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
        "#ifndef BORG_SCALING_NO_HAND_GRAPH  // (build_cost_tick.cpp measures a borg program alone)",
        "",
        "/// The same graph by hand: one state per node, one function per node.",
        "struct hand_graph {",
        "    enum class st : std::uint8_t { idle, running, finished, stopped };",
        "    struct fact_d { double value = 0; double at = -std::numeric_limits<double>::infinity(); bool written = false; };",
        "    struct fact_b { bool value = false; double at = -std::numeric_limits<double>::infinity(); bool written = false; };",
        f"    std::array<fact_d, {FLOATS}> sensor{{}};",
        f"    std::array<fact_b, {BOOLS}> flag{{}};",
        "    double now = 0;",
        f"    std::array<st, {n}> state{{}};",
        f"    std::array<bool, {n}> failed{{}};",
        f"    std::array<bool, {n}> timed_out{{}};",
        f"    std::array<double, {n}> started{{}};",
        "",
        f"    bool fresh_s(int k) const {{ return sensor[k].written && now - sensor[k].at <= {FRESHNESS}; }}",
        f"    bool fresh_f(int k) const {{ return flag[k].written && now - flag[k].at <= {FRESHNESS}; }}",
        "    void start_root() { state[0] = st::running; started[0] = now; }",
        "    void perceive(std::uint64_t i, double t) {",
        f"        for (std::uint64_t k = 0; k < {FLOATS}; ++k) sensor[k] = {{sensor_value(i, k), t, true}};",
        f"        for (std::uint64_t k = 0; k < {BOOLS}; ++k) flag[k] = {{flag_value(i, k), t, true}};",
        "    }",
        "    int running() const { int n = 0; for (st s : state) n += s == st::running; return n; }",
        "    void tick() { tick_0(); }",
        "",
    ]
    # stop_i: stop running children depth first, then the node.
    for i in range(n):
        kids = children(i, n)
        body = "".join(f" stop_{c}();" for c in kids)
        out.append(f"    void stop_{i}() {{ if (state[{i}] != st::running) return;{body} state[{i}] = st::stopped; }}")
    out.append("")
    for i in range(n):
        s, f = post_keys(i)
        ef, es = exception_keys(i)
        kids = children(i, n)
        out += [
            f"    void tick_{i}() {{",
            f"        if (state[{i}] != st::running) return;",
            f"        if (fresh_s({s}) && fresh_f({f}) && sensor[{s}].value > 100.0 && flag[{f}].value) {{",
        ]
        out += [f"            stop_{c}();" for c in kids]
        out += [
            f"            state[{i}] = st::finished;",
            "            return;",
            "        }",
            f"        if (now - started[{i}] > {TIMEOUT} && !timed_out[{i}]) {{ timed_out[{i}] = true; failed[{i}] = true; }}",
            f"        if (fresh_f({ef}) && fresh_s({es}) && flag[{ef}].value && sensor[{es}].value < 0.0) failed[{i}] = true;",
        ]
        for c in kids:
            p = precondition_key(c)
            out += [
                f"        if (state[{c}] == st::idle) {{",
                f"            if (fresh_s({p}) && sensor[{p}].value >= 0.0) {{ state[{c}] = st::running; started[{c}] = now; tick_{c}(); }}",
                "        } else {",
                f"            tick_{c}();",
                "        }",
            ]
        out.append("    }")
    out += ["};", "", "#endif  // BORG_SCALING_NO_HAND_GRAPH", "", f"}}  // namespace {ns}", ""]
    return "\n".join(out)


def write_atomically(path, text):
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=".make_scaling.")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("n", type=int, help="number of behaviors (instances), at least 1")
    ap.add_argument("--namespace", required=True, help="the C++ namespace borg-gen is given")
    ap.add_argument("--config", required=True, help="where to write the behaviors.config")
    ap.add_argument("--cpp", required=True, help="where to write the implementations and the hand-written graph")
    a = ap.parse_args()
    if a.n < 1:
        sys.exit(f"make_scaling.py: N must be at least 1, not {a.n}")
    if not a.namespace.isidentifier():
        sys.exit(f"make_scaling.py: '{a.namespace}' is not a C++ namespace name")
    write_atomically(a.config, config_text(a.n))
    write_atomically(a.cpp, cpp_text(a.n, a.namespace))


if __name__ == "__main__":
    main()
