#!/usr/bin/env python3
"""The random-config property test: what borg-gen accepts compiles and runs.

    run.py --seeds 1000-1999 --jobs 2              a long run over a seed range
    run.py --seeds 1-40 --regressions              the CI slice and the regression cases
    run.py --config some.config                    one config file (with the header comments
                                                    of a regression case)

For each seed, gen_config.py writes a random valid config and borg-gen
generates its header (namespace rc<seed>). A refusal is fine when borg-gen
exits with status 1 and every error names its place (FILE:LINE:COL: error:);
a crash, a hang, another exit status or an error without a place is a
failure. Every accepted config is compiled (batched, several configs to one
translation unit) with stub implementations and harness.hpp, by g++ and
clang++ in -std=c++20 and -std=gnu++20 with -Wall -Wextra -Wpedantic -Werror,
and its graph is started and ticked. A batch that fails is split up to find
the config that fails.

Each failing config is written to the findings directory (--findings) with
its first error in a comment, in the form of a regression case: copy it to
tests/random_configs/regressions/ (or pass --save-regressions) and every run
with --regressions tries it again. Exit status: 0 when nothing failed, 1 when
something did, 2 on a usage error.
"""

import argparse
import collections
import concurrent.futures
import glob
import os
import re
import shutil
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, HERE)
import gen_config  # noqa: E402

DEFAULT_REGRESSIONS = os.path.join(HERE, "regressions")
WARNINGS = ["-Wall", "-Wextra", "-Wpedantic", "-Werror"]
STATS = collections.defaultdict(list)  # compiler -> [(configs, seconds)], for the summary
STATS_LOCK = threading.Lock()


# --------------------------------------------------------------------- cases

class Case:
    """One config to try: from a seed or from a regression file."""

    def __init__(self, label, namespace, files, implementations, roots, seed=None, source=None):
        self.label = label                # "seed 12" or the regression file
        self.namespace = namespace
        self.files = files                # [(name, text)]
        self.implementations = implementations
        self.roots = roots
        self.seed = seed
        self.source = source
        self.header = None                # the generated header, once accepted
        self.outcome = None               # accepted / refused / failed
        self.detail = ""                  # the class of a refusal or a failure
        self.message = ""                 # the first error, for a failure
        self.accepted = False             # borg-gen wrote a header

    @property
    def stub_seed(self):
        return self.seed if self.seed is not None else sum(map(ord, self.namespace))


def case_of_seed(seed):
    cfg = gen_config.generate(seed)
    return Case("seed %d" % seed, cfg.namespace, cfg.files, cfg.implementations, cfg.roots, seed=seed)


META = re.compile(r"^# (namespace|implementations|roots|seed|file): ?(.*)$")


def case_of_file(path):
    """A regression case: a config whose header comments say what the runner needs."""
    with open(path, encoding="utf-8", newline="") as f:
        text = f.read()
    meta = {}
    for line in text.splitlines():
        m = META.match(line)
        if m and m.group(1) not in meta:
            meta[m.group(1)] = m.group(2).strip()
    if "namespace" not in meta or "roots" not in meta:
        raise ValueError("%s: a regression case needs '# namespace: NS' and '# roots: A B' comments" % path)
    files = [("behaviors.config", text)]
    # A second file of the case is kept beside it as <name>.<file>
    for extra in meta.get("file", "").split():
        with open(path[:-len(".config")] + "." + extra, encoding="utf-8", newline="") as f:
            files.append((extra, f.read()))
    seed = int(meta["seed"]) if meta.get("seed", "").isdigit() else None
    return Case(os.path.relpath(path), meta["namespace"], files, meta.get("implementations", "").split(),
                meta["roots"].split(), seed=seed, source=path)


def parse_seeds(spec):
    seeds = []
    for part in spec.split(","):
        part = part.strip()
        if not part:
            continue
        if "-" in part:
            a, b = part.split("-", 1)
            a, b = int(a), int(b)
            if b < a:
                raise ValueError("seed range %s goes backwards" % part)
            seeds.extend(range(a, b + 1))
        else:
            seeds.append(int(part))
    return seeds


# --------------------------------------------------------------------- borg-gen

ERROR_AT = re.compile(r"^(.+?):(\d+):(\d+): error: (.*)$")
SUMMARY = re.compile(r"^\d+ errors? in .*; nothing written$")


CONSEQUENCE = re.compile(r"^undeclared |has no parameter|has no child|^unknown type|names child|needs parameter|"
                         r"uses undeclared behavior")


def refusal_class(message):
    """A refusal's message without its names: the kind of refusal."""
    m = re.sub(r"'[^']*'", "'_'", message)
    m = re.sub(r"\"[^\"]*\"", '"_"', m)
    m = re.sub(r"\d+", "N", m)
    return m.split(";")[0].split(" (")[0].strip()


def run_borg_gen(case, args, work):
    d = os.path.join(work, case.namespace)
    os.makedirs(d, exist_ok=True)
    paths = []
    for name, text in case.files:
        p = os.path.join(d, name)
        with open(p, "w", encoding="utf-8", newline="") as f:
            f.write(text)
        paths.append(p)
    header = os.path.join(d, case.namespace + ".hpp")
    if os.path.exists(header):
        os.remove(header)
    cmd = [args.borg_gen] + paths + ["-o", header, "--namespace", case.namespace, "--max-errors", "0"]
    try:
        p = subprocess.run(cmd, capture_output=True, timeout=args.gen_timeout)
    except subprocess.TimeoutExpired:
        return fail(case, "borg-gen hangs", "borg-gen did not finish in %d s" % args.gen_timeout)
    err = p.stderr.decode("utf-8", "replace")
    if p.returncode < 0:
        return fail(case, "borg-gen crashes", "borg-gen was killed by signal %d\n%s" % (-p.returncode, err[-2000:]))
    if p.returncode == 0:
        if not os.path.exists(header):
            return fail(case, "borg-gen accepts but writes nothing", "exit status 0 and no %s" % header)
        case.header = header
        case.outcome = "accepted"
        case.accepted = True
        return case
    if p.returncode != 1:
        return fail(case, "borg-gen exits with status %d" % p.returncode, err[-2000:])
    errors, unplaced = [], []
    for line in err.splitlines():
        m = ERROR_AT.match(line)
        if m and m.group(1) in paths:
            errors.append(m.group(4))
        elif "error:" in line and not m:
            unplaced.append(line)
    if unplaced or not errors:
        return fail(case, "borg-gen reports an error without a place",
                    "\n".join(unplaced) if unplaced else "no FILE:LINE:COL: error: line in\n" + err[-2000:])
    if not SUMMARY.match(err.rstrip("\n").splitlines()[-1]):
        return fail(case, "borg-gen's error report does not end with its summary", err[-2000:])
    if os.path.exists(header):
        return fail(case, "borg-gen refuses but writes the header", err[-2000:])
    case.outcome = "refused"
    # The kind of refusal: the first error that is not a consequence of another
    # (a name refused makes its uses undeclared).
    primary = [e for e in errors if not CONSEQUENCE.search(e)]
    case.detail = refusal_class((primary or errors)[0])
    case.all_refusals = sorted({refusal_class(e) for e in errors})
    return case


def fail(case, detail, message):
    case.outcome = "failed"
    case.detail = detail
    case.message = message
    return case


# --------------------------------------------------------------------- compiling

def stub(case, name, index):
    """The implementation `name`: empty, or with hooks; which one depends on the seed.
    A hook named like the struct itself would be its constructor: left out."""
    kind = (case.stub_seed * 31 + index * 7) % 4
    members = []
    if kind == 2:
        members = [("update", "    void update(auto& ctx) {\n        if (ctx.elapsed() > 0.7) ctx.set_failed(\"stub gave up\");\n    }\n")]
    elif kind == 3:
        members = [("on_start", "    void on_start(auto& ctx) { (void)ctx.now(); }\n"),
                   ("update", "    void update(auto& ctx) { (void)ctx.params(); (void)ctx.elapsed(); }\n"),
                   ("on_stop", "    void on_stop(auto&) {}\n")]
    members = [text for member, text in members if member != name]
    qualified = "%s::%s" % (case.namespace, name)
    return "struct %s {%s};\n" % (qualified, ("\n" + "".join(members)) if members else "")


def translation_unit(cases, ticks):
    out = ["// Written by tests/random_configs/run.py: %s.\n" % ", ".join(c.label for c in cases)]
    for c in cases:
        out.append('#include "%s"\n' % os.path.basename(c.header))
    out.append('#include "harness.hpp"\n\n#include <cstdlib>\n\n')
    for c in cases:
        for i, name in enumerate(c.implementations):
            out.append(stub(c, name, i))
    out.append("\nint main(int argc, char** argv) {\n    const int only = argc > 1 ? std::atoi(argv[1]) : -1;\n"
               "    int problems = 0;\n")
    for i, c in enumerate(cases):
        for root in c.roots:
            out.append('    if (only < 0 || only == %d) problems += borg_random::run<%s::%s>("%s: %s", %d, %d);\n'
                       % (i, c.namespace, root, c.label, root, c.stub_seed, ticks))
    out.append("    return problems == 0 ? 0 : 1;\n}\n")
    return "".join(out)


def first_error(text):
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if re.search(r"\berror\b", line):
            return "\n".join(lines[i:i + 6])
    return "\n".join(lines[:6])


class Compiler:
    def __init__(self, cxx, std, link):
        self.cxx, self.std, self.link = cxx, std, link

    @property
    def name(self):
        return "%s -std=%s" % (os.path.basename(self.cxx), self.std)


def compile_cases(cases, compiler, args, work, tag):
    """Compiles `cases` as one translation unit; returns (ok, message, binary)."""
    d = os.path.join(work, "tu")
    os.makedirs(d, exist_ok=True)
    base = os.path.join(d, "%s_%s_%s" % (tag, os.path.basename(compiler.cxx).replace("+", "x"), compiler.std))
    src = base + ".cpp"
    with open(src, "w", encoding="utf-8") as f:
        f.write(translation_unit(cases, args.ticks))
    includes = ["-I" + args.include, "-I" + HERE] + sorted({"-I" + os.path.dirname(c.header) for c in cases})
    cmd = [compiler.cxx, "-std=" + compiler.std] + WARNINGS + ["-O0"] + includes
    if compiler.link:
        cmd += args.sanitize_flags + [src, "-o", base]
    else:
        cmd += ["-fsyntax-only", src]
    began = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, timeout=args.compile_timeout)
    except subprocess.TimeoutExpired:
        return False, "the compiler did not finish in %d s" % args.compile_timeout, None
    finally:
        with STATS_LOCK:
            STATS[compiler.name + (" (link)" if compiler.link else "")].append((len(cases), time.time() - began))
    if p.returncode != 0:
        return False, first_error(p.stderr.decode("utf-8", "replace")), None
    return True, "", base if compiler.link else None


def run_binary(binary, index, args):
    cmd = [binary] + ([str(index)] if index is not None else [])
    try:
        p = subprocess.run(cmd, capture_output=True, timeout=args.run_timeout)
    except subprocess.TimeoutExpired:
        return False, "the graph did not finish %d ticks in %d s" % (args.ticks, args.run_timeout)
    if p.returncode != 0:
        what = "killed by signal %d" % -p.returncode if p.returncode < 0 else "exit status %d" % p.returncode
        return False, "%s\n%s" % (what, p.stderr.decode("utf-8", "replace")[-2000:])
    return True, ""


def check_batch(batch, args, work, tag):
    """Compiles and runs a batch; splits it when something fails."""
    pending = list(batch)
    for compiler in args.compilers:
        if not pending:
            return
        ok, message, binary = compile_cases(pending, compiler, args, work, tag)
        if not ok and len(pending) > 1:
            # find the configs that fail alone; the others go on
            still = []
            for c in pending:
                ok1, msg1, _ = compile_cases([c], Compiler(compiler.cxx, compiler.std, False), args, work,
                                             tag + "_" + c.namespace)
                if ok1:
                    still.append(c)
                else:
                    fail(c, "does not compile (%s)" % compiler.name, msg1)
            if len(still) == len(pending):
                for c in pending:
                    fail(c, "does not compile with the others of its batch (%s)" % compiler.name, message)
                return
            pending = still
            if not pending:
                return
            ok, message, binary = compile_cases(pending, compiler, args, work, tag)
        if not ok:
            for c in pending:
                fail(c, "does not compile (%s)" % compiler.name, message)
            return
        if binary:
            ok, message = run_binary(binary, None, args)
            if not ok:
                still = []
                for i, c in enumerate(pending):
                    ok1, msg1 = run_binary(binary, i, args)
                    if ok1:
                        still.append(c)
                    else:
                        fail(c, "fails when run (%s)" % compiler.name, msg1)
                if len(still) == len(pending):
                    for c in pending:
                        fail(c, "fails when run with the others of its batch (%s)" % compiler.name, message)
                    return
                pending = still
            for ext in ("", ".cpp"):
                try:
                    os.remove(binary + ext)
                except OSError:
                    pass
    for c in pending:
        c.outcome = "ran"


# --------------------------------------------------------------------- findings

def regression_text(case):
    """The case as a regression file: the config with what the runner needs in comments."""
    head = ["# borg random-config case: %s\n" % case.label,
            "# namespace: %s\n" % case.namespace,
            "# implementations: %s\n" % " ".join(case.implementations),
            "# roots: %s\n" % " ".join(case.roots)]
    if case.seed is not None:
        head.append("# seed: %d\n" % case.seed)
    extra = [name for name, _ in case.files[1:]]
    if extra:
        head.append("# file: %s\n" % " ".join(extra))
    if case.outcome == "failed":
        head.append("# found: %s\n" % case.detail)
        for line in case.message.splitlines()[:8]:
            head.append("#   %s\n" % line)
    body = case.files[0][1]
    # the comments of an earlier save are replaced
    body = "".join(l for l in body.splitlines(True) if not (l.startswith("# ") and (
        META.match(l.rstrip("\n")) or l.startswith("# found:") or l.startswith("#   ") or
        l.startswith("# borg random-config case:"))))
    return "".join(head) + body


def save_case(case, directory):
    os.makedirs(directory, exist_ok=True)
    stem = "%d" % case.seed if case.seed is not None else os.path.basename(case.source)[:-len(".config")]
    path = os.path.join(directory, stem + ".config")
    with open(path, "w", encoding="utf-8", newline="") as f:
        f.write(regression_text(case))
    for name, text in case.files[1:]:
        with open(os.path.join(directory, stem + "." + name), "w", encoding="utf-8", newline="") as f:
            f.write(text)
    return path


# --------------------------------------------------------------------- main

def find_borg_gen():
    if os.environ.get("BORG_GEN"):
        return os.environ["BORG_GEN"]
    root = os.path.dirname(os.path.dirname(HERE))
    found = sorted(glob.glob(os.path.join(root, "build", "*", "generator", "borg-gen")), key=os.path.getmtime)
    return found[-1] if found else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--seeds", default="", help="seeds to try: 1-40, 7, 100-199 (comma separated)")
    ap.add_argument("--regressions", nargs="?", const=DEFAULT_REGRESSIONS, default=None, metavar="DIR",
                    help="also try every *.config of DIR (default: %s)" % os.path.relpath(DEFAULT_REGRESSIONS))
    ap.add_argument("--config", action="append", default=[], help="also try this config file (a regression case)")
    ap.add_argument("--jobs", type=int, default=2, help="batches compiled at once (default 2)")
    ap.add_argument("--batch", type=int, default=10, help="configs per translation unit (default 10)")
    ap.add_argument("--ticks", type=int, default=300, help="ticks per graph (default 300)")
    ap.add_argument("--borg-gen", default=None, help="borg-gen to test (default $BORG_GEN, or the newest build/*/generator/borg-gen)")
    ap.add_argument("--include", default=os.path.join(os.path.dirname(os.path.dirname(HERE)), "include"),
                    help="borg's include directory")
    ap.add_argument("--gxx", default="g++")
    ap.add_argument("--clangxx", default="clang++")
    ap.add_argument("--modes", default="g++:gnu++20:run,clang++:c++20:run,g++:c++20,clang++:gnu++20",
                    help="compiler:std[:run] list (run: link and run the graph; otherwise -fsyntax-only)")
    ap.add_argument("--sanitize", default="", help="link and run with -fsanitize=... (e.g. address,undefined)")
    ap.add_argument("--work", default=None, help="working directory (default: a fresh one under /tmp)")
    ap.add_argument("--findings", default=None, help="where failing configs are written (default: WORK/findings)")
    ap.add_argument("--save-regressions", action="store_true", help="also add each failing seed to the regressions")
    ap.add_argument("--gen-timeout", type=int, default=30)
    ap.add_argument("--compile-timeout", type=int, default=900)
    ap.add_argument("--run-timeout", type=int, default=120)
    ap.add_argument("--report", default=None, help="also write the summary to this file")
    ap.add_argument("--verbose", action="store_true", help="print every case's outcome")
    args = ap.parse_args()

    try:
        seeds = parse_seeds(args.seeds)
    except ValueError as e:
        ap.error(str(e))
    args.borg_gen = args.borg_gen or find_borg_gen()
    if not args.borg_gen or not os.access(args.borg_gen, os.X_OK):
        ap.error("no borg-gen to test: build the borg-gen target, or pass --borg-gen PATH")
    if args.jobs < 1 or args.batch < 1 or args.ticks < 6:
        ap.error("--jobs and --batch must be at least 1, --ticks at least 6")
    args.compilers = []
    for mode in args.modes.split(","):
        parts = mode.split(":")
        if len(parts) not in (2, 3) or (len(parts) == 3 and parts[2] != "run"):
            ap.error("a mode is compiler:std or compiler:std:run, not %r" % mode)
        cxx = {"g++": args.gxx, "clang++": args.clangxx}.get(parts[0], parts[0])
        if not shutil.which(cxx):
            ap.error("compiler %s is not found" % cxx)
        args.compilers.append(Compiler(cxx, parts[1], len(parts) == 3))
    args.sanitize_flags = (["-fsanitize=" + args.sanitize, "-fno-omit-frame-pointer", "-fno-sanitize-recover=all"]
                           if args.sanitize else [])
    work = args.work or os.path.join("/tmp", "borg_random_run_%d" % os.getpid())
    os.makedirs(work, exist_ok=True)
    work = os.path.abspath(work)
    findings = os.path.abspath(args.findings or os.path.join(work, "findings"))

    cases = []
    try:
        if args.regressions:
            # <case>.config, and the further files of a case beside it as <case>.<file>
            cases += [case_of_file(p) for p in sorted(glob.glob(os.path.join(args.regressions, "*.config")))
                      if os.path.basename(p).count(".") == 1]
        cases += [case_of_file(p) for p in args.config]
    except (OSError, ValueError) as e:
        ap.error(str(e))
    cases += [case_of_seed(s) for s in seeds]
    if not cases:
        ap.error("nothing to run: give --seeds, --regressions or --config")
    # two cases of one namespace cannot share a translation unit: the seeds' namespaces are unique,
    # a regression case saved from a seed is run in its own batch
    started = time.time()
    print("random configs: %d cases, borg-gen %s, %s" % (len(cases), args.borg_gen,
                                                         ", ".join(c.name + (" (run)" if c.link else "") for c in args.compilers)),
          flush=True)

    lock = threading.Lock()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        list(pool.map(lambda c: run_borg_gen(c, args, os.path.join(work, "gen_%s" % re.sub(r"\W", "_", c.label))), cases))
        accepted = [c for c in cases if c.outcome == "accepted"]
        batches, current, names = [], [], set()
        for c in accepted:
            if c.namespace in names or len(current) == args.batch:
                batches.append(current)
                current, names = [], set()
            current.append(c)
            names.add(c.namespace)
        if current:
            batches.append(current)
        done = [0]

        def check(i_batch):
            i, batch = i_batch
            check_batch(batch, args, work, "b%d" % i)
            with lock:
                done[0] += len(batch)
                failed = [c for c in batch if c.outcome == "failed"]
                print("  compiled and ran %d/%d accepted configs (%.0f s)%s" % (
                    done[0], len(accepted), time.time() - started,
                    "".join("\n  FAILED %s: %s" % (c.label, c.detail) for c in failed)), flush=True)

        list(pool.map(check, enumerate(batches)))

    failed = [c for c in cases if c.outcome == "failed"]
    for c in failed:
        c.message = c.message.replace(work + os.sep, "")  # the case's files are named without the work directory
        path = save_case(c, findings)
        if args.save_regressions and c.seed is not None and c.source is None:
            save_case(c, args.regressions or DEFAULT_REGRESSIONS)
        print("\nFAILED %s (namespace %s): %s\n  the config: %s\n%s" % (
            c.label, c.namespace, c.detail, path, "\n".join("  | " + l for l in c.message.splitlines()[:10])))
        if len(failed) <= 3:
            print("  ---- %s\n%s" % (c.files[0][0], "".join("  " + l for l in c.files[0][1].splitlines(True))))
    if args.verbose:
        for c in cases:
            print("%-30s %-8s %s" % (c.label, c.outcome, c.detail))
    summary = summarize(cases, time.time() - started)
    print(summary)
    if args.report:
        with open(args.report, "w", encoding="utf-8") as f:
            f.write(summary)
    if not args.work:
        shutil.rmtree(work, ignore_errors=True) if not failed else None
    return 1 if failed else 0


def summarize(cases, seconds):
    count = collections.Counter(c.outcome for c in cases)
    refused = collections.Counter(c.detail for c in cases if c.outcome == "refused")
    failed = collections.Counter(c.detail for c in cases if c.outcome == "failed")
    accepted = sum(1 for c in cases if c.accepted)
    lines = ["", "random configs: %d generated, %d accepted by borg-gen, %d refused at a config line, "
                 "%d compiled and ticked, %d failed (%.0f s)" % (
                     len(cases), accepted, count["refused"], count["ran"], count["failed"], seconds)]
    for name, runs in sorted(STATS.items()):
        n = sum(k for k, _ in runs)
        t = sum(x for _, x in runs)
        lines.append("  %-28s %4d compiles of %4d configs, %7.1f s (%.2f s per config)" % (name, len(runs), n, t, t / max(n, 1)))
    if refused:
        lines.append("refused, by the first error that is not a consequence of another:")
        lines += ["  %5d  %s" % (n, d) for d, n in refused.most_common()]
    if failed:
        lines.append("failed:")
        lines += ["  %5d  %s" % (n, d) for d, n in failed.most_common()]
        lines.append("failing: " + " ".join(c.label.replace("seed ", "") for c in cases if c.outcome == "failed"))
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())
