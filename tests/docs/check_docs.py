#!/usr/bin/env python3
"""Checks every code block of the documentation against the code.

Every fenced ```cpp, ```c++ and ```toml block of README.md, docs/**/*.md and
benchmarks/README.md (or of the files named on the command line) must have a
directive in an HTML comment on the line right above its fence, and is
checked as that directive says:

  <!-- check: excerpt PATH -->
      The block's code appears in PATH (relative to the project root), which
      other tests compile and run: line by line, comments (// in C++, # in
      TOML), blank lines and spacing aside. A line `...` (or `// ...`,
      `# ...`) in the block stands for any number of lines of PATH; the
      parts around it appear in that order.

  <!-- check: compile [config=PATH]... [namespace=NS] [header=NAME]
                      [prelude=PATH] [main-from=TEXT] [main-to=TEXT] -->
      The block is compiled as a translation unit (-fsyntax-only, with the
      project's warnings). config= runs borg-gen on those configs (read as
      one) into NAME (behaviors.hpp by default), which the block may
      #include. prelude= is a file put before the block (declarations the
      snippet takes for granted). main-from= and main-to= move the lines of
      the block from the first line that starts with main-from (up to the
      first later line that starts with main-to, or the end) into the body
      of `int main()`, for snippets that show statements.

  <!-- check: compile-fail line=TEXT message=TEXT [the options of compile] -->
      As compile, but the block must fail to compile with an error that
      contains message; without the lines that start with TEXT it must
      compile (so the block fails for the reason it shows, and only there).

  <!-- check: config [with=PATH]... [append-to=PATH] -->
      The TOML block is run through borg-gen: alone, read together with the
      with= configs, or appended to the text of the append-to= config; it
      must be accepted, and the header it makes must compile.

Values with spaces are quoted: main-from="borg::executive<". A block
without a directive, a directive without a block, and an unknown directive
or option are errors. Every problem is reported as FILE:LINE: error: ...
and the exit status is 1.

Usage: check_docs.py --root DIR --borg-gen EXE --work DIR --cxx COMPILER
                     [--cxxflag=FLAG]... [FILE.md...]
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import pathlib
import re
import shlex
import subprocess
import sys

CHECKED_LANGUAGES = {"cpp": "cpp", "c++": "cpp", "toml": "toml"}
FENCE = re.compile(r"^(?P<indent>[ \t]*)(?P<fence>`{3,}|~{3,})(?P<info>.*)$")
DIRECTIVE_START = "<!-- check:"
ELISION = {"...", "// ...", "# ..."}


@dataclasses.dataclass
class Block:
    doc: pathlib.Path       # the markdown file
    line: int               # 1-based line of the opening fence
    language: str           # "cpp" or "toml"
    lines: list[str]        # the block's text, the fence's indentation removed
    directive: str | None   # the text after "check:", None if there is none
    directive_line: int     # where the directive starts

    @property
    def first_line(self) -> int:
        """The document line of the block's first line of code."""
        return self.line + 1


class Problems:
    def __init__(self, root: pathlib.Path) -> None:
        self.root = root
        self.count = 0

    def where(self, doc: pathlib.Path, line: int) -> str:
        try:
            name = doc.resolve().relative_to(self.root)
        except ValueError:
            name = doc
        return f"{name}:{line}"

    def report(self, doc: pathlib.Path, line: int, message: str, details: str = "") -> None:
        self.count += 1
        print(f"{self.where(doc, line)}: error: {message}")
        if details:
            print(details.rstrip("\n"))


# ---------------------------------------------------------------- reading


def read_blocks(doc: pathlib.Path, problems: Problems) -> list[Block]:
    """The checked blocks of one markdown file, each with its directive."""
    text = doc.read_text(encoding="utf-8").split("\n")
    blocks: list[Block] = []
    pending: tuple[str, int] | None = None  # a directive waiting for its block
    i = 0
    while i < len(text):
        line = text[i]
        stripped = line.strip()
        if stripped.startswith(DIRECTIVE_START):
            start = i
            body = stripped
            while "-->" not in body and i + 1 < len(text):
                i += 1
                body += " " + text[i].strip()
            if "-->" not in body:
                problems.report(doc, start + 1, "a check directive without its closing '-->'")
                return blocks
            if pending:
                problems.report(doc, pending[1], "a check directive that no ```cpp or ```toml block follows")
            pending = (body[len(DIRECTIVE_START):body.index("-->")].strip(), start + 1)
            i += 1
            continue
        match = FENCE.match(line)
        if match:
            indent, fence, info = match["indent"], match["fence"], match["info"].strip()
            language = CHECKED_LANGUAGES.get(info.split()[0].lower()) if info else None
            opening = i
            body_lines: list[str] = []
            i += 1
            while i < len(text):
                close = FENCE.match(text[i])
                if close and close["fence"].startswith(fence[0]) and len(close["fence"]) >= len(fence) \
                        and not close["info"].strip():
                    break
                body_lines.append(text[i][len(indent):] if text[i].startswith(indent) else text[i].lstrip())
                i += 1
            else:
                problems.report(doc, opening + 1, f"a code block ({fence}{info}) that is never closed")
            i += 1
            if language is None:
                if pending:
                    problems.report(doc, pending[1], f"a check directive above a block that is not checked ({fence}{info or 'without a language'}); "
                                    "only cpp, c++ and toml blocks are")
                    pending = None
                continue
            directive, directive_line = (None, 0)
            if pending:
                directive, directive_line = pending
                pending = None
            blocks.append(Block(doc, opening + 1, language, body_lines, directive, directive_line))
            continue
        if stripped and pending:
            problems.report(doc, pending[1], "a check directive must be right above its block "
                            f"(line {i + 1} comes between them)")
            pending = None
        i += 1
    if pending:
        problems.report(doc, pending[1], "a check directive that no ```cpp or ```toml block follows")
    return blocks


@dataclasses.dataclass
class Directive:
    kind: str
    paths: list[str]
    options: dict[str, list[str]]

    def one(self, key: str) -> str | None:
        values = self.options.get(key)
        return values[-1] if values else None


KINDS = {
    "excerpt": {"paths": 1, "options": set()},
    "compile": {"paths": 0, "options": {"config", "namespace", "header", "prelude", "main-from", "main-to"}},
    "compile-fail": {"paths": 0, "options": {"config", "namespace", "header", "prelude", "main-from", "main-to",
                                             "line", "message"}},
    "config": {"paths": 0, "options": {"with", "append-to"}},
}
REPEATABLE = {"config", "with"}


def parse_directive(block: Block, problems: Problems) -> Directive | None:
    try:
        words = shlex.split(block.directive or "")
    except ValueError as e:
        problems.report(block.doc, block.directive_line, f"the check directive cannot be read: {e}")
        return None
    if not words or words[0] not in KINDS:
        problems.report(block.doc, block.directive_line,
                        f"unknown check '{words[0] if words else ''}'; one of: {', '.join(KINDS)}")
        return None
    kind, spec = words[0], KINDS[words[0]]
    paths: list[str] = []
    options: dict[str, list[str]] = {}
    for word in words[1:]:
        key, eq, value = word.partition("=")
        if not eq:
            paths.append(word)
            continue
        if key not in spec["options"]:
            known = ", ".join(sorted(spec["options"])) or "none"
            problems.report(block.doc, block.directive_line, f"'check: {kind}' has no option '{key}' (options: {known})")
            return None
        if key in options and key not in REPEATABLE:
            problems.report(block.doc, block.directive_line, f"option '{key}' given twice")
            return None
        options.setdefault(key, []).append(value)
    if len(paths) != spec["paths"]:
        wanted = "a path" if spec["paths"] == 1 else "no path"
        problems.report(block.doc, block.directive_line, f"'check: {kind}' takes {wanted}, got {len(paths)}: {' '.join(paths)}")
        return None
    if kind == "compile-fail" and not (options.get("line") and options.get("message")):
        problems.report(block.doc, block.directive_line, "'check: compile-fail' needs line=TEXT and message=TEXT")
        return None
    return Directive(kind, paths, options)


# ---------------------------------------------------------------- excerpts


def code_of(line: str, comment: str) -> str:
    """The line without its comment (outside quotes) and with its spacing
    collapsed: what an excerpt is compared by."""
    quote = None
    n = 0
    while n < len(line):
        c = line[n]
        if quote:
            if c == "\\":
                n += 1
            elif c == quote:
                quote = None
        elif c in "\"'":
            quote = c
        elif line.startswith(comment, n):
            line = line[:n]
            break
        n += 1
    return " ".join(line.split())


def code_lines(lines: list[str], first: int, comment: str) -> list[tuple[int, str]]:
    """(line number, code) of the lines that have code."""
    out = []
    for n, line in enumerate(lines):
        code = code_of(line, comment)
        if code:
            out.append((first + n, code))
    return out


def check_excerpt(block: Block, directive: Directive, root: pathlib.Path, problems: Problems) -> None:
    name = directive.paths[0]
    path = root / name
    if not path.is_file():
        problems.report(block.doc, block.directive_line, f"excerpt of {name}, which does not exist")
        return
    comment = "#" if block.language == "toml" else "//"
    source = code_lines(path.read_text(encoding="utf-8").split("\n"), 1, comment)
    # The block's parts between elisions: (document line, code) of each line.
    parts: list[list[tuple[int, str]]] = [[]]
    for n, line in enumerate(block.lines):
        if line.strip() in ELISION:
            parts.append([])
        else:
            parts[-1].extend(code_lines([line], block.first_line + n, comment))
    parts = [p for p in parts if p]
    if not parts:
        problems.report(block.doc, block.line, "an excerpt block with no code")
        return
    position = 0
    for part in parts:
        wanted = [code for _, code in part]
        found = next((at for at in range(position, len(source) - len(wanted) + 1)
                      if [code for _, code in source[at:at + len(wanted)]] == wanted), None)
        if found is not None:
            position = found + len(wanted)
            continue
        # Say where it stops matching: the longest prefix of the part found from here.
        best_len, best_at = 0, None
        for at in range(position, len(source)):
            n = 0
            while n < len(wanted) and at + n < len(source) and source[at + n][1] == wanted[n]:
                n += 1
            if n > best_len:
                best_len, best_at = n, at
        after = " after the lines matched above" if position else ""
        if best_at is None:
            problems.report(block.doc, part[0][0], f"this line of the excerpt is not in {name}{after}", f"  {wanted[0]}")
        elif best_at + best_len < len(source):
            theirs_line, theirs = source[best_at + best_len]
            problems.report(block.doc, part[best_len][0], f"the excerpt differs from {name}:{theirs_line}",
                            f"  the document: {wanted[best_len]}\n  the file:     {theirs}")
        else:
            problems.report(block.doc, part[best_len][0], f"the excerpt goes on where {name} ends", f"  {wanted[best_len]}")
        return


# ---------------------------------------------------------------- compiling


class Checker:
    def __init__(self, args: argparse.Namespace, problems: Problems) -> None:
        self.root = pathlib.Path(args.root).resolve()
        self.borg_gen = args.borg_gen
        self.work = pathlib.Path(args.work).resolve()
        self.cxx = args.cxx
        self.cxxflags = args.cxxflag
        self.problems = problems
        self.generated: dict[tuple, pathlib.Path | None] = {}
        self.work.mkdir(parents=True, exist_ok=True)

    def run(self, command: list[str]) -> subprocess.CompletedProcess:
        return subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=self.root)

    def block_dir(self, block: Block) -> pathlib.Path:
        name = re.sub(r"[^A-Za-z0-9]+", "_", self.problems.where(block.doc, block.line))
        d = self.work / name
        d.mkdir(parents=True, exist_ok=True)
        return d

    def generate(self, block: Block, configs: list[str], namespace: str | None, header: str) -> pathlib.Path | None:
        """Runs borg-gen once per (configs, namespace, header); the directory of the header."""
        key = (tuple(configs), namespace, header)
        if key in self.generated:
            return self.generated[key]
        for c in configs:
            if not (self.root / c).is_file():
                self.problems.report(block.doc, block.directive_line, f"config={c}: no such file")
                self.generated[key] = None
                return None
        digest = hashlib.sha1(repr(key).encode()).hexdigest()[:12]
        out_dir = self.work / "generated" / digest
        out_dir.mkdir(parents=True, exist_ok=True)
        command = [self.borg_gen, *[str(self.root / c) for c in configs], "-o", str(out_dir / header)]
        if namespace:
            command += ["--namespace", namespace]
        result = self.run(command)
        if result.returncode != 0:
            self.problems.report(block.doc, block.directive_line, f"borg-gen refuses {' '.join(configs)}", result.stdout)
            out_dir = None
        self.generated[key] = out_dir
        return out_dir

    def translation_unit(self, block: Block, directive: Directive, leave_out: str | None) -> str | None:
        """The text of the translation unit: prelude, then the block, with
        #line directives so that the compiler names the document's lines."""
        doc_name = self.problems.where(block.doc, 0).rsplit(":", 1)[0]
        out: list[str] = []
        prelude = directive.one("prelude")
        if prelude:
            path = self.root / prelude
            if not path.is_file():
                self.problems.report(block.doc, block.directive_line, f"prelude={prelude}: no such file")
                return None
            out.append(f'#line 1 "{prelude}"')
            out.extend(path.read_text(encoding="utf-8").split("\n"))
        main_from, main_to = directive.one("main-from"), directive.one("main-to")
        lines = block.lines
        begin = end = None
        if main_from is not None:
            begin = next((n for n, l in enumerate(lines) if l.strip().startswith(main_from)), None)
            if begin is None:
                self.problems.report(block.doc, block.directive_line, f"main-from=\"{main_from}\": no line of the block starts with it")
                return None
            end = len(lines)
            if main_to is not None:
                end = next((n for n in range(begin + 1, len(lines)) if lines[n].strip().startswith(main_to)), None)
                if end is None:
                    self.problems.report(block.doc, block.directive_line,
                                         f"main-to=\"{main_to}\": no line of the block after main-from's starts with it")
                    return None
        elif main_to is not None:
            self.problems.report(block.doc, block.directive_line, "main-to= without main-from=")
            return None

        def emit(first: int, last: int) -> None:
            out.append(f'#line {block.first_line + first} "{doc_name}"')
            for n in range(first, last):
                keep = leave_out is None or not lines[n].strip().startswith(leave_out)
                out.append(lines[n] if keep else "")

        if begin is None:
            emit(0, len(lines))
        else:
            emit(0, begin)
            out.append("int main() {")
            emit(begin, end)
            out.append("}")
            emit(end, len(lines))
        return "\n".join(out) + "\n"

    def compile(self, block: Block, text: str, include_dir: pathlib.Path | None, suffix: str) -> subprocess.CompletedProcess:
        d = self.block_dir(block)
        source = d / f"block{suffix}.cpp"
        source.write_text(text, encoding="utf-8")
        command = [self.cxx, "-fsyntax-only", *self.cxxflags]
        if include_dir:
            command.append(f"-I{include_dir}")
        return self.run(command + [str(source)])

    def check_compile(self, block: Block, directive: Directive) -> None:
        if block.language != "cpp":
            self.problems.report(block.doc, block.directive_line, f"'check: {directive.kind}' is for C++ blocks; this is {block.language}")
            return
        include_dir = None
        configs = directive.options.get("config", [])
        if configs:
            include_dir = self.generate(block, configs, directive.one("namespace"), directive.one("header") or "behaviors.hpp")
            if include_dir is None:
                return
        elif directive.one("namespace") or directive.one("header"):
            self.problems.report(block.doc, block.directive_line, "namespace= and header= need config=")
            return
        if directive.kind == "compile":
            text = self.translation_unit(block, directive, None)
            if text is None:
                return
            result = self.compile(block, text, include_dir, "")
            if result.returncode != 0:
                self.problems.report(block.doc, block.line, "the block does not compile", result.stdout)
            return
        line, message = directive.one("line"), directive.one("message")
        if not any(l.strip().startswith(line) for l in block.lines):
            self.problems.report(block.doc, block.directive_line, f"line=\"{line}\": no line of the block starts with it")
            return
        text = self.translation_unit(block, directive, None)
        control = self.translation_unit(block, directive, line)
        if text is None or control is None:
            return
        result = self.compile(block, text, include_dir, "")
        if result.returncode == 0:
            self.problems.report(block.doc, block.line, f"the block compiles, but is shown failing with: {message}")
        elif message not in result.stdout:
            self.problems.report(block.doc, block.line, f"the block fails to compile, but not with: {message}", result.stdout)
        result = self.compile(block, control, include_dir, ".control")
        if result.returncode != 0:
            self.problems.report(block.doc, block.line, f"without the lines that start with \"{line}\" the block still does not compile",
                                 result.stdout)

    def check_config(self, block: Block, directive: Directive) -> None:
        if block.language != "toml":
            self.problems.report(block.doc, block.directive_line, f"'check: config' is for TOML blocks; this is {block.language}")
            return
        d = self.block_dir(block)
        config = d / "block.config"
        text = "\n".join(block.lines) + "\n"
        append_to = directive.one("append-to")
        first_line = block.first_line
        if append_to:
            base = self.root / append_to
            if not base.is_file():
                self.problems.report(block.doc, block.directive_line, f"append-to={append_to}: no such file")
                return
            base_text = base.read_text(encoding="utf-8")
            if not base_text.endswith("\n"):
                base_text += "\n"
            first_line -= base_text.count("\n")  # borg-gen's line L of the file is the document's L + this
            text = base_text + text
        config.write_text(text, encoding="utf-8")
        withs = directive.options.get("with", [])
        for w in withs:
            if not (self.root / w).is_file():
                self.problems.report(block.doc, block.directive_line, f"with={w}: no such file")
                return
        header = d / "behaviors.hpp"
        result = self.run([self.borg_gen, str(config), *[str(self.root / w) for w in withs], "-o", str(header),
                           "--namespace", "docs"])
        if result.returncode != 0:
            # borg-gen names the temporary file: name the document's lines instead.
            def to_doc(m: re.Match) -> str:
                n = int(m["line"]) + first_line - 1
                if n < block.first_line:
                    return f"{append_to}:{m['line']}:"
                return f"{self.problems.where(block.doc, n)}:"
            output = re.sub(re.escape(str(config)) + r":(?P<line>\d+):", to_doc, result.stdout)
            output = output.replace(str(config), self.problems.where(block.doc, block.line).rsplit(":", 1)[0])
            self.problems.report(block.doc, block.line, "borg-gen refuses the block" + (f" appended to {append_to}" if append_to else ""),
                                 output)
            return
        source = d / "header.cpp"
        source.write_text('#include "behaviors.hpp"\n', encoding="utf-8")
        result = self.run([self.cxx, "-fsyntax-only", *self.cxxflags, f"-I{d}", str(source)])
        if result.returncode != 0:
            self.problems.report(block.doc, block.line, "borg-gen accepts the block, but the header it writes does not compile",
                                 result.stdout)


# ---------------------------------------------------------------- main


def default_documents(root: pathlib.Path) -> list[pathlib.Path]:
    docs = [root / "README.md", *sorted((root / "docs").rglob("*.md")), root / "benchmarks" / "README.md"]
    return [d for d in docs if d.is_file()]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", required=True, help="the project's source directory")
    parser.add_argument("--borg-gen", required=True, help="the borg-gen executable")
    parser.add_argument("--work", required=True, help="a directory for generated headers and translation units")
    parser.add_argument("--cxx", required=True, help="the C++ compiler")
    parser.add_argument("--cxxflag", action="append", default=[], help="a compiler flag (repeat for more)")
    parser.add_argument("documents", nargs="*", help="markdown files (default: README.md, docs/**/*.md, benchmarks/README.md)")
    args = parser.parse_args()
    root = pathlib.Path(args.root).resolve()
    problems = Problems(root)
    documents = [pathlib.Path(d) for d in args.documents] or default_documents(root)
    checker = Checker(args, problems)
    checked = 0
    for doc in documents:
        if not doc.is_file():
            problems.report(doc, 0, "no such document")
            continue
        for block in read_blocks(doc, problems):
            if block.directive is None:
                problems.report(doc, block.line, f"a ```{block.language} block without a check directive; put one on the line above it, "
                                "e.g. <!-- check: excerpt examples/fetch_cup/main.cpp --> or <!-- check: compile -->")
                continue
            directive = parse_directive(block, problems)
            if directive is None:
                continue
            if directive.kind == "excerpt":
                check_excerpt(block, directive, root, problems)
            elif directive.kind in ("compile", "compile-fail"):
                checker.check_compile(block, directive)
            else:
                checker.check_config(block, directive)
            checked += 1
    names = ", ".join(problems.where(d, 0).rsplit(":", 1)[0] for d in documents)
    if problems.count:
        print(f"{problems.count} problem{'s' if problems.count != 1 else ''} in the code blocks of {names}")
        return 1
    print(f"{checked} code blocks of {names} checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
