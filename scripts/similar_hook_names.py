#!/usr/bin/env python3
"""Writes the names borg takes for misspelt implementation hooks.

    similar_hook_names.py               print the header
    similar_hook_names.py --check FILE  exit 1 if FILE differs from it
    similar_hook_names.py --write FILE  write it
    similar_hook_names.py --all         print every one-edit name instead

An implementation's hooks are update, on_start and on_stop. A member whose
name is one edit away from one of them (one letter inserted, deleted or
replaced, or two neighbouring letters swapped, over [A-Za-z0-9_]) is most
likely that hook misspelt, and borg would never call it. Looking each such
name up costs the compiler about 1.3 k instructions per name and
implementation (g++ 12; clang 14 about 10 k), so every one-edit name (2766)
would add several seconds to a graph of 1000 behaviors. The header
include/borg/detail/similar_hook_names.hpp therefore lists the edits people
make, for each hook (one X-macro per hook):

  - a letter dropped                     updte, on_strt, onstart
  - a letter doubled                     uppdate, on_sttop
  - two neighbouring letters swapped     udpate, no_start
  - one letter's case changed            Update, on_Stop
  - a letter replaced by a key next to it on a QWERTY keyboard
                                         updare, in_stop
  - an underscore added inside the name  up_date, on__stop is not (reserved)
  - the spellings of other conventions   onStart, OnStart, On_Start
    (more than one edit, listed anyway)

and not: a trailing underscore or 's' (update_, updates: a data member's
usual names), digits, other letters, nor all capitals (UPDATE, ON_STOP: a
macro's names; a user's macro of that name would break the header). include/borg/detail/one_edit_hook_names.hpp
holds the rest of the one-edit names; a build that defines
BORG_CHECK_EVERY_ONE_EDIT_HOOK_NAME checks those too.

Names with a double underscore (reserved) or a leading digit are left out.
"""
import argparse
import string
import sys

HOOKS = ["update", "on_start", "on_stop"]
ALPHABET = string.ascii_letters + string.digits + "_"

QWERTY_ROWS = ["qwertyuiop", "asdfghjkl", "zxcvbnm"]


def qwerty_neighbours(c):
    """The letters next to c on a QWERTY keyboard (same row and the rows above and below)."""
    for r, row in enumerate(QWERTY_ROWS):
        i = row.find(c)
        if i < 0:
            continue
        out = set()
        for dr in (-1, 0, 1):
            if 0 <= r + dr < len(QWERTY_ROWS):
                other = QWERTY_ROWS[r + dr]
                for j in (i - 1, i, i + 1) if dr else (i - 1, i + 1):
                    if 0 <= j < len(other):
                        out.add(other[j])
        out.discard(c)
        return sorted(out)
    return []


def one_edit(word):
    """Every name one insertion, deletion, substitution or adjacent transposition from word."""
    out = set()
    for i in range(len(word) + 1):
        for c in ALPHABET:
            out.add(word[:i] + c + word[i:])
    for i in range(len(word)):
        out.add(word[:i] + word[i + 1:])
        for c in ALPHABET:
            out.add(word[:i] + c + word[i + 1:])
    for i in range(len(word) - 1):
        out.add(word[:i] + word[i + 1] + word[i] + word[i + 2:])
    return out


def camel(word, upper_first):
    parts = word.split("_")
    head = parts[0].capitalize() if upper_first else parts[0]
    return head + "".join(p.capitalize() for p in parts[1:])


def likely_typos(word):
    """The subset of one_edit(word) people type, plus other conventions' spellings."""
    out = set()
    for i in range(len(word)):
        out.add(word[:i] + word[i + 1:])                      # dropped
        out.add(word[:i] + word[i] + word[i:])                # doubled
        if word[i].isalpha():
            out.add(word[:i] + word[i].swapcase() + word[i + 1:])  # case
            for n in qwerty_neighbours(word[i]):
                out.add(word[:i] + n + word[i + 1:])          # a neighbouring key
    for i in range(len(word) - 1):
        out.add(word[:i] + word[i + 1] + word[i] + word[i + 2:])  # swapped
    for i in range(1, len(word)):
        out.add(word[:i] + "_" + word[i:])                    # an underscore inside
    out |= {word.capitalize(), camel(word, False), camel(word, True),
            "_".join(p.capitalize() for p in word.split("_"))}
    return out


def usable(name):
    return name not in HOOKS and not name[0].isdigit() and "__" not in name and name != "borg_allow_similar_names"


def names(select):
    """{hook: sorted names} for select(hook)."""
    return {h: sorted(n for n in select(h) if usable(n)) for h in HOOKS}


def macro_name(hook):
    return "BORG_DETAIL_NAMES_SIMILAR_TO_" + hook.upper()


def header(kind):
    if kind == "likely":
        table = names(likely_typos)
        guard_comment = "the misspellings people make"
        file = "similar_hook_names.hpp"
    else:
        likely = names(likely_typos)
        table = {h: [n for n in sorted(one_edit(h)) if usable(n) and n not in set(likely[h])] for h in HOOKS}
        guard_comment = "every other name one edit away"
        file = "one_edit_hook_names.hpp"
    suffix = "" if kind == "likely" else "_OTHER"
    lines = [
        f"// borg/detail/{file} - {guard_comment} from each hook",
        "// name (update, on_start, on_stop), as one X-macro per hook: X(name).",
        "// Written by scripts/similar_hook_names.py; do not edit (the test",
        "// similar_hook_names checks that this file is what the script writes).",
        "#pragma once",
        "",
    ]
    for h in HOOKS:
        lines.append(f"// {len(table[h])} names")
        lines.append(f"#define {macro_name(h)}{suffix}(X) \\")
        entries = [f"X({n})" for n in table[h]]
        row = "    "
        for e in entries:
            if len(row) + len(e) + 1 > 110:
                lines.append(row.rstrip() + " \\")
                row = "    "
            row += e + " "
        lines.append(row.rstrip())
        lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--all", action="store_true", help="the names not in the likely set (one_edit_hook_names.hpp)")
    ap.add_argument("--check", metavar="FILE")
    ap.add_argument("--write", metavar="FILE")
    a = ap.parse_args()
    text = header("other" if a.all else "likely")
    if a.check:
        with open(a.check) as f:
            if f.read() != text:
                print(f"{a.check} is not what scripts/similar_hook_names.py{' --all' if a.all else ''} writes; "
                      f"run it with --write {a.check}", file=sys.stderr)
                return 1
        return 0
    if a.write:
        with open(a.write, "w") as f:
            f.write(text)
        return 0
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
