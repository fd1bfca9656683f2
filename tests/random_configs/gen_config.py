#!/usr/bin/env python3
"""Random valid behaviors.config files, one per seed.

    gen_config.py SEED [-o FILE]        print (or write) the config of SEED

generate(seed) returns the same config for the same seed on every machine
(random.Random(seed), no other source of randomness). A config is valid in the
language's own sense -- every name is an identifier, every type matches, every
condition type-checks, children form no cycle -- and uses names a C++ header
may find hostile: keywords, std/boost/borg, the generated header's own member
names, macros of the standard and borg headers, reserved identifiers, near
duplicates. Whether borg-gen accepts such a name is what the runner tests;
what it accepts must compile and run.
"""

import argparse
import random
import sys

# --------------------------------------------------------------------- names

ORDINARY_WORDS = [
    "grab", "goto", "cup", "kitchen", "arm", "lift", "scan", "dock", "wheel", "lamp", "door", "path",
    "sonar", "gripper", "beam", "battery", "pose", "drive", "turn", "wait", "seek", "fetch", "open",
    "close", "left", "right", "front", "back", "slow", "fast", "retry", "home", "table", "chair",
    "light", "x", "y", "th", "vel", "a", "b", "e", "z9", "Robot", "SPEED", "camelCase", "n",
]

# C++ keywords, alternative tokens, identifiers with special meaning, and the
# GNU keywords of gnu++ modes: borg-gen refuses the keywords it knows.
KEYWORDS = [
    "class", "struct", "int", "float", "bool", "double", "auto", "template", "typename", "namespace",
    "return", "if", "else", "while", "for", "do", "switch", "case", "default", "delete", "new", "this",
    "operator", "friend", "virtual", "static", "const", "constexpr", "consteval", "constinit",
    "concept", "requires", "co_await", "co_yield", "co_return", "char8_t", "char16_t", "wchar_t",
    "nullptr", "true", "false", "and", "or", "not", "xor", "bitand", "compl", "and_eq", "not_eq",
    "final", "override", "import", "module", "export", "asm", "typeof", "restrict", "register",
    "alignas", "decltype", "noexcept", "static_assert", "thread_local", "union", "enum", "goto",
    "volatile", "mutable", "explicit", "inline", "sizeof", "typeid", "throw", "try", "catch",
]

# Namespaces the generated header and borg's headers name.
NAMESPACES = ["std", "boost", "borg", "hana", "detail", "expr", "select", "body", "sim", "arcos",
              "chrono", "literals", "ranges", "views", "pmr", "placeholders", "rel_ops", "numbers"]

# Names the generated header uses as members, helper namespaces and types, and
# names of borg's and the standard library's API an unqualified lookup may find.
HEADER_NAMES = [
    "name", "type", "index", "freshness", "description", "timeout", "params", "params_type",
    "implementations", "children", "children_declared", "keys", "mem", "self", "postcondition",
    "exceptions", "exception", "selector", "reward", "retry_next", "memory_schema", "default_freshness",
    "all_behaviors", "ab", "behavior_list", "enumeration_list", "names", "value", "update", "on_start",
    "on_stop", "lit", "param", "child", "when", "always", "isnow", "wasever", "string", "status",
    "tick", "start", "stop", "memory", "executive", "type_list", "declare_child", "named_condition",
    "behavior_spec", "selector_kind", "reward_kind", "no_timeout", "enumeration_traits", "size",
    "begin", "end", "data", "get", "first", "second", "npos", "int64_t", "uint8_t", "size_t",
    "string_view", "array", "optional", "tuple", "make_tuple", "seconds", "capacity", "success",
    "success_per_second", "fixed", "ucb1", "thompson", "round_robin", "interval_estimation",
    "epsilon_greedy", "finished", "failed", "running", "is_finished", "idle", "main", "exit", "abort",
    "printf", "malloc", "free", "time", "clock", "isnan", "signbit", "fpclassify", "memory_key",
    "behavior_instance", "no_body", "no_observer", "instance", "context", "key_named_t", "operator_",
    "condition", "graph", "trace", "observer", "schema", "Root", "Body", "T", "V", "Key", "N",
]

# Macros of the standard and borg headers (g++ 12 and clang 14, c++20 and
# gnu++20) and a few of Boost.Hana's.
MACROS = [
    "NULL", "EOF", "errno", "SIZE_MAX", "INT64_MAX", "INT64_MIN", "UINT8_C", "INT64_C", "UINT64_C",
    "INT8_MAX", "UINT8_MAX", "INT32_MAX", "INTMAX_MAX", "PTRDIFF_MAX", "WCHAR_MAX", "WEOF", "WINT_MAX",
    "NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF", "MAXFLOAT", "SNAN", "math_errhandling", "MATH_ERRNO",
    "MATH_ERREXCEPT", "FP_NAN", "FP_ZERO", "FP_NORMAL", "FP_ILOGB0", "M_PI", "M_E", "M_SQRT2",
    "linux", "unix", "BORG_ENTRY", "BORG_COLD", "BORG_INLINE", "assert", "offsetof", "alloca",
    "stdin", "stdout", "stderr", "BUFSIZ", "FILENAME_MAX", "FOPEN_MAX", "TMP_MAX", "L_tmpnam",
    "P_tmpdir", "SEEK_SET", "SEEK_END", "RAND_MAX", "EXIT_SUCCESS", "EXIT_FAILURE", "MB_CUR_MAX",
    "EDOM", "ERANGE", "EILSEQ", "EINTR", "EAGAIN", "ENOMEM", "EINVAL", "ENOENT", "ETIME",
    "LC_ALL", "LC_CTYPE", "LC_NAME", "BYTE_ORDER", "LITTLE_ENDIAN", "BIG_ENDIAN", "PDP_ENDIAN",
    "FD_SET", "FD_ZERO", "FD_SETSIZE", "NFDBITS", "WNOHANG", "WEXITSTATUS", "WIFEXITED",
    "htobe16", "be64toh", "le32toh", "issubnormal", "va_start", "va_arg", "va_end", "va_copy",
    "SIG_ATOMIC_MAX", "RENAME_NOREPLACE", "BOOST_HANA_CONSTEXPR_LAMBDA", "BOOST_HANA_CONFIG_GCC",
    "BOOST_HANA_CONFIG_CLANG", "BOOST_HANA_CONFIG_VERSION", "BOOST_HANA_AT_HPP",
]

# Reserved identifiers ('__' anywhere, '_' and a capital), and legal names
# close to them.
RESERVED = ["_X", "_Upper", "__x", "a__b", "x__", "__", "_Bool", "_Complex", "_Alignas", "__int128",
            "__cplusplus", "__GNUC__", "__linux__", "__attribute__", "__restrict", "__func__"]
UNDERSCORED = ["_", "_x", "x_", "_1", "_lower", "a_", "_a_b", "____"[:1]]

# The classes and how often each is drawn: the names borg-gen refuses
# (keywords, reserved identifiers) less often than those it should accept or
# refuse depending on where they stand.
HOSTILE_CLASSES = [
    ("keyword", KEYWORDS, 1), ("namespace", NAMESPACES, 2), ("header", HEADER_NAMES, 4), ("macro", MACROS, 4),
    ("reserved", RESERVED, 1), ("underscore", UNDERSCORED, 1),
]

# Reserved by the config language for a behavior (these are tables of their own).
NOT_A_BEHAVIOR = {"borg", "types", "memory"}
BUILTIN_TYPES = {"bool", "int", "float", "string"}
CONDITION_WORDS = {"m", "self", "and", "or", "not", "True", "False", "true", "false"}
DECLARATION_WORDS = {"type", "freshness", "capacity", "description"}  # the keys of { type = ..., ... }
STATUS_WORDS = ["finished", "is_finished", "failed", "is_failed", "running", "is_running"]
SELECTORS = ["interval_estimation", "ucb1", "thompson", "epsilon_greedy", "round_robin", "fixed"]

# Enumeration members: any text; borg-gen makes a C++ name of each.
AWKWARD_MEMBERS = [
    "living room", "9lives", "NULL", "linux", "unix", "class", "int", "std", "name", "index", "type",
    "size", "EOF", "errno", "True", "none", "_", "__", "a-b", "a b", "a.b", "x y z", "caf\u00e9",
    "na\u00efve", "\u65e5\u672c", "\u00fcber", "it's", "say \"hi\"", "back\\slash", "tab\there", "  padded ",
    "UPPER", "lower", "MiXeD", "0", "1st", "$dollar", "@", "%", "??=", "*/", "/*", "//", "M_PI",
    "BORG_ENTRY", "INT64_MAX", "assert", "e", "E", "names", "value", "\u2603", "emoji \U0001F600",
]

# Free text for descriptions: everything a comment or a string literal may trip on.
AWKWARD_TEXT = [
    "Drive to a named location.", "line one\nline two", "carriage\rreturn", "trailing backslash \\",
    "C:\\", "C:\\\\", "ends with a quote \"", "quotes \"inside\" and 'single'", "caf\u00e9 \u00fcber \u65e5\u672c",
    "*/ closes a comment", "/* opens one", "// a comment", "??/ trigraph", "tab\tseparated", "\\n is not a newline",
    "", " ", "\n", "\r\n", "\\", "\\\\\\", "#include <cstdio>", "\u2028 line separator", "\x7f delete",
    "form\ffeed", "bell\x07", "escape\x1b[0m", "${x} %s {}", "\U0001F916 robot", "\t\t", "end\\\n",
]

SAFE_TEXT_CHARS = "abcdefghijklmnopqrstuvwxyz ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.,:;!?()[]{}<>=+*/&|^~@#$%"


# --------------------------------------------------------------------- TOML text

def toml_basic(s):
    """s as a TOML basic string "..." (every control character escaped)."""
    out = ['"']
    for ch in s:
        o = ord(ch)
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\r":
            out.append("\\r")
        elif ch == "\t":
            out.append("\\t")
        elif o < 0x20 or o == 0x7F:
            out.append("\\u%04X" % o)
        else:
            out.append(ch)
    out.append('"')
    return "".join(out)


def toml_string(rng, s, multiline_ok=True):
    """s as one of TOML's string forms, chosen at random among those that can hold it."""
    forms = ["basic"]
    controls = any(ord(c) < 0x20 and c != "\t" or ord(c) == 0x7F for c in s)
    if "'" not in s and not controls:
        forms.append("literal")
    if multiline_ok:
        # A multi-line literal string holds anything but ''' and control
        # characters other than tab and newline (a lone CR is not allowed).
        if "'''" not in s and not s.endswith("'") and not any(
                (ord(c) < 0x20 and c not in "\t\n") or ord(c) == 0x7F for c in s):
            forms.append("ml_literal")
        forms.append("ml_basic")
    form = rng.choice(forms)
    if form == "basic":
        return toml_basic(s)
    if form == "literal":
        return "'" + s + "'"
    if form == "ml_literal":
        # A newline right after the opening delimiter is trimmed: add one
        # when the text starts with a newline, so that it is kept.
        return "'''" + ("\n" if s.startswith("\n") or rng.random() < 0.3 else "") + s + "'''"
    # Multi-line basic: real newlines, every quote and backslash escaped (a
    # backslash at the end of a line would join the lines), controls as \uXXXX.
    body = "".join("\n" if ch == "\n" else toml_basic(ch)[1:-1] for ch in s)
    return '"""' + ("\n" if s.startswith("\n") or rng.random() < 0.3 else "") + body + '"""'


def cond_string_literal(rng, s):
    """s as a string literal of the condition language ('...' or "...")."""
    q = rng.choice(["'", '"'])
    out = [q]
    for ch in s:
        if ch == "\\":
            out.append("\\\\")
        elif ch == q:
            out.append("\\" + q)
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        else:
            out.append(ch)
    out.append(q)
    return "".join(out)


def cpp_member_name(member):
    """The C++ name borg-gen gives an enumeration member (names.cpp), as far
    as the generator needs it: to tell which members would collide."""
    out = "".join(c if c.isascii() and c.isalnum() else "_" for c in member.encode("utf-8").decode("latin-1"))
    if not out or out[0].isdigit():
        out = "_" + out
    return out


def utf8_len(s):
    return len(s.encode("utf-8"))


# --------------------------------------------------------------------- model

class Type:
    def __init__(self, base, enum=None, capacity=None, extent=None):
        self.base = base          # bool int float string enum
        self.enum = enum          # Enumeration, for enum
        self.capacity = capacity  # bytes, for string
        self.extent = extent      # elements, for an array memory key ("float[16]"); None for one value

    def is_number(self):
        return self.base in ("int", "float")

    def same(self, other):
        return self.base == other.base and (self.base != "enum" or self.enum is other.enum)


class Enumeration:
    def __init__(self, name, members):
        self.name = name
        self.members = members


class Key:
    def __init__(self, name, type_, freshness=None, description=None):
        self.name = name          # dotted
        self.type = type_
        self.freshness = freshness
        self.description = description


class Param:
    def __init__(self, name, type_, default=None, has_default=False, form="plain", description=None):
        self.name = name
        self.type = type_
        self.default = default
        self.has_default = has_default
        self.form = form
        self.description = description


class Child:
    def __init__(self, name, behavior):
        self.name = name
        self.behavior = behavior  # Behavior
        self.params = []          # (name, toml value text)
        self.precondition = None
        self.stop_on_exception = None


class Implementation:
    def __init__(self, name):
        self.name = name
        self.description = None
        self.children = None      # None: declared in C++ (none here); a list: declared in the config


class Behavior:
    def __init__(self, name):
        self.name = name
        self.description = None
        self.params = []
        self.postcondition = "False"
        self.exceptions = []
        self.exception_form = "none"
        self.timeout = None
        self.implementations = []
        self.impl_form = "default"  # default, list, tables, inline, dotted, subtable
        self.selector = None
        self.reward = None
        self.retry_next = None
        self.parents = 0


class Config:
    """One generated config: its files and what the runner needs to use it."""

    def __init__(self, seed):
        self.seed = seed
        self.namespace = "rc%d" % seed
        self.files = []              # (file name, text)
        self.implementations = []    # C++ names of every implementation
        self.roots = []              # behaviors no other behavior uses as a child
        self.behaviors = []          # every behavior's name

    @property
    def text(self):
        return "".join(t for _, t in self.files)


# --------------------------------------------------------------------- generator

class Generator:
    def __init__(self, seed):
        self.seed = seed
        self.rng = random.Random(seed)
        r = self.rng
        # How hostile this config is: some are plain, some are all traps.
        self.hostility = r.choice([0.0, 0.0, 0.02, 0.05, 0.1, 0.2])
        self.taken = set()           # the names of the config's namespace scope
        self.all_names = []          # every name given so far, of any scope
        self.string_capacity = r.choice([None, None, 1, 2, 8, 16, 32, 100, 4096])
        self.default_capacity = self.string_capacity or 32

    # ---------------------------------------------------------------- names
    def ordinary_name(self):
        r = self.rng
        parts = [r.choice(ORDINARY_WORDS) for _ in range(r.choice([1, 1, 2, 2, 3]))]
        name = "_".join(parts)
        if r.random() < 0.3:
            name += str(r.randrange(100))
        return name

    def hostile_name(self, exclude=()):
        r = self.rng
        cls, names, _ = r.choices(HOSTILE_CLASSES, weights=[w for _, _, w in HOSTILE_CLASSES])[0]
        choices = [n for n in names if n not in exclude]
        return r.choice(choices) if choices else self.ordinary_name()

    def name(self, scope, exclude=(), hostile_scale=1.0):
        """A name not in `scope` (a set, updated) nor in `exclude`."""
        r = self.rng
        for attempt in range(200):
            if r.random() < self.hostility * hostile_scale:
                n = self.hostile_name(exclude)
            elif self.all_names and r.random() < 0.08:
                # a name of another scope: a key, a parameter or a child named like a behavior
                n = r.choice(self.all_names)
            elif scope and r.random() < 0.03 * (self.hostility > 0):
                # a near duplicate of a name in scope: another case, a suffix
                base = r.choice(sorted(scope))
                n = r.choice([base.upper(), base.capitalize(), base + "_", base + "_params",
                              base + "_declaration", base + "_1", base.swapcase()])
            else:
                n = self.ordinary_name()
            if not n or not (n[0].isalpha() or n[0] == "_") or not all(c.isalnum() or c == "_" for c in n):
                continue
            if n in scope or n in exclude:
                continue
            scope.add(n)
            self.all_names.append(n)
            return n
        n = "fallback_%d" % len(scope)
        scope.add(n)
        return n

    def namespace_name(self, exclude=()):
        """A name of the config's namespace scope (behavior, implementation,
        enumeration); claims the names borg-gen derives from it."""
        n = self.name(self.taken, exclude)
        self.taken.update({n + "_params", n + "_declaration"})
        return n

    # ---------------------------------------------------------------- text
    def awkward_text(self):
        r = self.rng
        if r.random() < 0.5:
            return r.choice(AWKWARD_TEXT)
        pieces = [r.choice(AWKWARD_TEXT) if r.random() < 0.4 else
                  "".join(r.choice(SAFE_TEXT_CHARS) for _ in range(r.randrange(1, 12)))
                  for _ in range(r.randrange(1, 4))]
        return "".join(pieces)

    def string_value(self, capacity):
        """A text that fits `capacity` bytes in UTF-8."""
        r = self.rng
        for _ in range(20):
            if r.random() < 0.5:
                s = r.choice(AWKWARD_TEXT + AWKWARD_MEMBERS)
            else:
                s = "".join(r.choice(SAFE_TEXT_CHARS) for _ in range(r.randrange(0, 10)))
            if r.random() < 0.1:
                s = "x" * capacity  # exactly full
            if utf8_len(s) <= capacity:
                return s
        return ""

    # ---------------------------------------------------------------- values
    def int_text(self, v=None):
        r = self.rng
        if v is None:
            v = r.choice([0, 1, -1, 2, 7, 42, -300, 10 ** 6, 2 ** 31, -(2 ** 31) - 1, 2 ** 63 - 1,
                          -(2 ** 63), r.randrange(-1000, 1000)])
        form = r.random()
        if v >= 0 and form < 0.1:
            return "0x%X" % v
        if v >= 0 and form < 0.15:
            return "0o%o" % v
        if v >= 0 and form < 0.2:
            return "0b" + bin(v)[2:]
        if v >= 0 and form < 0.25:
            return "+%d" % v
        if abs(v) >= 10000 and form < 0.35:
            return "{:_}".format(v)
        return str(v)

    def float_text(self):
        r = self.rng
        return r.choice(["0.0", "-0.0", "1.5", "0.5", "-2.25", "1e10", "6.02E23", "1e-3", "5e-324",
                         "1.7976931348623157e308", "-1e300", "3.141592653589793", "1_000.5", "+0.25",
                         "%r" % round(r.uniform(-100, 100), 3)])

    def value_text(self, t):
        """A TOML value of type t."""
        r = self.rng
        if t.base == "bool":
            return r.choice(["true", "false"])
        if t.base == "int":
            return self.int_text()
        if t.base == "float":
            return self.float_text() if r.random() < 0.8 else self.int_text(r.randrange(-50, 50))
        if t.base == "string":
            return toml_string(r, self.string_value(t.capacity), multiline_ok=False)
        return toml_string(r, r.choice(t.enum.members), multiline_ok=False)

    # ---------------------------------------------------------------- types
    def pick_type(self, enums):
        r = self.rng
        bases = ["bool", "int", "float", "string"] + (["enum"] * 2 if enums else [])
        base = r.choice(bases)
        if base == "enum":
            return Type("enum", enum=r.choice(enums))
        if base == "string":
            return Type("string", capacity=self.default_capacity)
        return Type(base)

    def type_decl(self, t, form_table, capacity=None):
        """The type name of t for a declaration."""
        return t.enum.name if t.base == "enum" else t.base

    # ---------------------------------------------------------------- conditions
    class Scope:
        def __init__(self, keys, params, children):
            self.keys = keys            # Key
            self.params = params        # Param
            self.children = children    # child names

    def ref(self, k, sc, allow_param):
        """(text, reads_param) of key k in a condition: an array key with an
        index (a literal within it, an int parameter, or an int key)."""
        r = self.rng
        if k.type.extent is None:
            return k.name, False
        opts = ["lit", "lit"]
        int_params = [p for p in sc.params if p.type.base == "int"] if allow_param else []
        int_keys = [x for x in sc.keys if x.type.base == "int" and x.type.extent is None]
        if int_params:
            opts.append("param")
        if int_keys:
            opts.append("key")
        o = r.choice(opts)
        if o == "param":
            return "%s[self.%s]" % (k.name, r.choice(int_params).name), True
        if o == "key":
            return "%s[%s]" % (k.name, r.choice(int_keys).name), False
        i = r.choice([0, k.type.extent - 1, r.randrange(k.type.extent)])
        return "%s[%s]" % (k.name, r.choice(["%d", " %d "]) % i), False

    def atom_number(self, sc, allow_param, allow_memory):
        """(text, reads_memory, reads_param, type) of a number."""
        r = self.rng
        opts = ["lit"]
        num_keys = [k for k in sc.keys if k.type.is_number()] if allow_memory else []
        num_params = [p for p in sc.params if p.type.is_number()] if allow_param else []
        if num_keys:
            opts += ["key"] * 3
        if num_params:
            opts += ["param"] * 2
        o = r.choice(opts)
        if o == "key":
            k = r.choice(num_keys)
            text, p = self.ref(k, sc, allow_param)
            return text, True, p, k.type.base
        if o == "param":
            p = r.choice(num_params)
            return "self." + p.name, False, True, p.type.base
        if r.random() < 0.5:
            return r.choice(["0", "1", "2", "10", "100", "9223372036854775807", "3", "7"]), False, False, "int"
        return r.choice(["1.5", ".5", "1e-3", "2.", "1E+2", "0.25", "1e300", "5e-324", "0.0"]), False, False, "float"

    def number_expr(self, sc, depth, allow_param, allow_memory):
        r = self.rng
        if depth <= 0 or r.random() < 0.5:
            return self.atom_number(sc, allow_param, allow_memory)
        o = r.choice(["+", "-", "*", "/", "neg", "paren"])
        if o == "neg":
            t, m, p, ty = self.number_expr(sc, depth - 1, allow_param, allow_memory)
            return "-" + t, m, p, ty
        if o == "paren":
            t, m, p, ty = self.number_expr(sc, depth - 1, allow_param, allow_memory)
            return "(" + t + ")", m, p, ty
        a = self.number_expr(sc, depth - 1, allow_param, allow_memory)
        b = self.number_expr(sc, depth - 1, allow_param, allow_memory)
        ty = "int" if a[3] == "int" and b[3] == "int" else "float"
        return "%s %s %s" % (a[0], o, b[0]), a[1] or b[1], a[2] or b[2], ty

    def bool_expr(self, sc, depth, allow_child=True, allow_param=True, allow_query=True, allow_memory=True):
        """(text, reads_memory, reads_param, reads_child) of a condition."""
        r = self.rng
        opts = ["lit", "compare", "compare"]
        if depth > 0:
            opts += ["and", "or", "not", "paren"]
        if allow_query and any(True for _ in sc.keys):
            opts += ["query"] * 3
        if allow_child and sc.children:
            opts += ["child"] * 2
        if allow_memory and any(k.type.base == "bool" for k in sc.keys):
            opts.append("bare_key")
        if allow_param and any(p.type.base == "bool" for p in sc.params):
            opts.append("bare_param")
        if allow_memory or allow_param:
            opts += ["equal"] * 2
        o = r.choice(opts)
        sub = lambda **kw: self.bool_expr(sc, depth - 1, **{**dict(allow_child=allow_child, allow_param=allow_param,
                                                                     allow_query=allow_query, allow_memory=allow_memory), **kw})
        if o == "lit":
            return r.choice(["True", "False", "true", "false"]), False, False, False
        if o == "compare":
            a = self.number_expr(sc, min(depth, 2), allow_param, allow_memory)
            b = self.number_expr(sc, min(depth, 2), allow_param, allow_memory)
            op = r.choice(["==", "!=", "<", "<=", ">", ">="])
            return "%s %s %s" % (a[0], op, b[0]), a[1] or b[1], a[2] or b[2], False
        if o in ("and", "or"):
            a, b = sub(), sub()
            return "%s %s %s" % (a[0], o, b[0]), a[1] or b[1], a[2] or b[2], a[3] or b[3]
        if o == "not":
            a = sub()
            return "not " + a[0], a[1], a[2], a[3]
        if o == "paren":
            a = sub()
            return "(" + a[0] + ")", a[1], a[2], a[3]
        if o == "query":
            q = r.choice(["isnow", "wasever"])
            inner = self.bool_expr(sc, max(depth - 1, 0), allow_child=False,
                                   allow_param=allow_param and q == "isnow", allow_query=False, allow_memory=True)
            if not inner[1]:
                key = self.memory_atom(sc)
                inner = ("%s and %s" % (key, inner[0]) if r.random() < 0.5 else key), True, inner[2], False
            return "m.%s(%s)" % (q, inner[0]), True, inner[2], False
        if o == "child":
            c = r.choice(sc.children)
            w = r.choice(STATUS_WORDS)
            form = r.choice(["%s.%s()", "%s.%s", "self.%s.%s()", "self.%s.%s"])
            return form % (c, w), False, False, True
        if o == "bare_key":
            text, p = self.ref(r.choice([k for k in sc.keys if k.type.base == "bool"]), sc, allow_param)
            return text, True, p, False
        if o == "bare_param":
            return "self." + r.choice([p for p in sc.params if p.type.base == "bool"]).name, False, True, False
        # equal: two values of one type (bool, string, enumeration)
        vals = []
        if allow_memory:
            for k in sc.keys:
                if not k.type.is_number():
                    text, p = self.ref(k, sc, allow_param)
                    vals.append((text, k.type, True, p))
        if allow_param:
            vals += [("self." + p.name, p.type, False, True) for p in sc.params if not p.type.is_number()]
        if not vals:
            return r.choice(["True", "False"]), False, False, False
        a = r.choice(vals)
        same = [v for v in vals if v[1].same(a[1])]
        op = r.choice(["==", "!="])
        if r.random() < 0.4 and len(same) > 1:
            b = r.choice(same)
        elif a[1].base == "bool":
            b = (r.choice(["True", "False", "true", "false"]), None, False, False)
        elif a[1].base == "enum":
            b = (cond_string_literal(r, r.choice(a[1].enum.members)), None, False, False)
        else:
            text = self.string_value(a[1].capacity + (3 if r.random() < 0.2 else 0))
            b = (cond_string_literal(r, text), None, False, False)
        if r.random() < 0.3:
            a, b = b, a
        return "%s %s %s" % (a[0], op, b[0]), a[2] or b[2], a[3] or b[3], False

    def memory_atom(self, sc):
        r = self.rng
        k = r.choice(sc.keys)
        name = self.ref(k, sc, False)[0]
        if k.type.base == "bool":
            return name if r.random() < 0.5 else "%s == %s" % (name, r.choice(["true", "False"]))
        if k.type.is_number():
            return "%s %s %s" % (name, r.choice(["<", ">=", "==", "!="]), r.choice(["0", "1.5", "-3"]))
        if k.type.base == "enum":
            return "%s == %s" % (name, cond_string_literal(r, r.choice(k.type.enum.members)))
        return "%s != %s" % (name, cond_string_literal(r, self.string_value(k.type.capacity)))

    def condition(self, sc, **kw):
        r = self.rng
        depth = r.choice([0, 1, 2, 2, 3, 3, 4])
        text = self.bool_expr(sc, depth, **kw)[0]
        if r.random() < 0.03:
            # a long chain: deep expression templates
            n = r.randrange(10, 40)
            text = " and ".join(self.bool_expr(sc, 0, **kw)[0] for _ in range(n))
        if r.random() < 0.1:
            text = text.replace(" and ", "\n and ", 1).replace(" or ", " or\r\n", 1)
        if r.random() < 0.1:
            text = "  " + text + "\t"
        return text

    # ---------------------------------------------------------------- the config
    def generate(self):
        r = self.rng
        cfg = Config(self.seed)

        # [types]
        enums = []
        for _ in range(r.choice([0, 0, 1, 1, 2, 3])):
            name = self.namespace_name(exclude=BUILTIN_TYPES | NOT_A_BEHAVIOR - {"borg"})
            members, cpp = [], set()
            for _ in range(r.choice([1, 2, 3, 4, 6, 10]) if r.random() > 0.02 else 200):
                m = r.choice(AWKWARD_MEMBERS) if r.random() < 0.15 + self.hostility else self.ordinary_name()
                # members that become one C++ name ("a b", "a-b") are refused: rarely on purpose
                if m in members or (cpp_member_name(m) in cpp and r.random() < 0.9):
                    continue
                members.append(m)
                cpp.add(cpp_member_name(m))
            if not members:
                members = ["only"]
            enums.append(Enumeration(name, members))

        # [memory]
        keys, key_names = [], set()
        for _ in range(r.choice([0, 1, 3, 5, 8, 12])):
            parts = [self.name(set(), exclude=CONDITION_WORDS, hostile_scale=1.0)
                     for _ in range(r.choice([1, 1, 2, 2, 3]))]
            if parts[0] == "freshness" and len(parts) == 1:
                continue  # the table's default freshness
            name = ".".join(parts)
            cpp = name.replace(".", "_")
            if name in key_names or any(k.name.replace(".", "_") == cpp for k in keys):
                continue
            t = self.pick_type(enums)
            if t.base == "string" and r.random() < 0.3:
                t = Type("string", capacity=r.choice([1, 3, 64, 4096]))
            if t.base != "string" and r.random() < 0.2:
                t = Type(t.base, enum=t.enum, extent=r.choice([1, 2, 3, 16, 16, 256]))
            freshness = r.choice([None, None, 0.5, 0.25, 10, 1e-3, 3600.0])
            desc = self.awkward_text() if r.random() < 0.2 else None
            keys.append(Key(name, t, freshness, desc))
            key_names.add(name)

        # behaviors, in an order where children come later (no cycles)
        behaviors = []
        for _ in range(r.choice([1, 2, 3, 4, 5, 6, 8])):
            b = Behavior(self.namespace_name(exclude=NOT_A_BEHAVIOR))
            behaviors.append(b)
        for b in behaviors:
            pnames = set()
            for _ in range(r.choice([0, 0, 1, 2, 3, 4])):
                t = self.pick_type(enums)
                form = r.choice(["plain", "table", "table"])
                if t.base == "string" and form == "table" and r.random() < 0.4:
                    t = Type("string", capacity=r.choice([1, 5, 40, 300]))
                has_default = form == "table" and r.random() < 0.6
                p = Param(self.name(pnames), t, form=form, has_default=has_default)
                if has_default:
                    p.default = self.value_text(t)
                if form == "table" and r.random() < 0.2:
                    p.description = self.awkward_text()
                b.params.append(p)

        for bi, b in enumerate(behaviors):
            later = behaviors[bi + 1:]
            b.impl_form = r.choice(["default", "list", "tables", "tables", "inline", "dotted", "subtable"])
            if b.impl_form == "default":
                b.implementations = [Implementation(b.name + "_1")]
                self.taken.update({b.name + "_1", b.name + "_1_declaration"})
            else:
                for _ in range(r.choice([1, 1, 2, 3])):
                    b.implementations.append(Implementation(self.namespace_name()))
            for impl in b.implementations:
                if b.impl_form in ("list", "default"):
                    continue
                if r.random() < 0.4:
                    impl.description = self.awkward_text()
                if r.random() < 0.15:
                    continue  # a table without children: declared in C++ (here: none)
                impl.children = []
                cnames = set()
                for _ in range(r.choice([0, 1, 1, 2, 3, 4]) if later else 0):
                    cb = r.choice(later)
                    cb.parents += 1
                    if cb.name not in cnames and r.random() < 0.2:
                        cnames.add(cb.name)  # a child named like its behavior
                        c = Child(cb.name, cb)
                    else:
                        c = Child(self.name(cnames), cb)
                    for p in cb.params:
                        if not p.has_default or r.random() < 0.4:
                            c.params.append((p.name, self.value_text(p.type)))
                    c.stop_on_exception = r.choice([None, True, False])
                    impl.children.append(c)
            # postcondition and exceptions may name a child every implementation has
            common = None
            for impl in b.implementations:
                names = None if impl.children is None else [c.name for c in impl.children]
                if names is None:
                    common = []  # a C++-declared implementation has no children here
                    break
                common = names if common is None else [n for n in common if n in names]
            sc = Generator.Scope(keys, b.params, common or [])
            b.postcondition = "False" if r.random() < 0.15 else self.condition(sc)
            ne = r.choice([0, 0, 1, 1, 2, 3])
            b.exceptions = [self.condition(sc) for _ in range(ne)]
            b.exception_form = "exception" if ne == 1 and r.random() < 0.6 else "exceptions"
            if r.random() < 0.5:
                b.timeout = r.choice(["0.5", "60.0", "1", "1e-3", "3600", "2.5", "1e9"])
            if r.random() < 0.4:
                b.selector = r.choice(SELECTORS)
            if r.random() < 0.3:
                b.reward = r.choice(["success", "success_per_second"])
            if r.random() < 0.3:
                b.retry_next = r.choice([0, 1, 2, 5])
            if r.random() < 0.5:
                b.description = self.awkward_text()
            for impl in b.implementations:
                for c in impl.children or []:
                    if r.random() < 0.6:
                        # preconditions see the siblings and the parent behavior's parameters
                        psc = Generator.Scope(keys, b.params, [x.name for x in impl.children])
                        c.precondition = self.condition(psc)

        cfg.behaviors = [b.name for b in behaviors]
        cfg.roots = [b.name for b in behaviors if b.parents == 0]
        cfg.implementations = [i.name for b in behaviors for i in b.implementations]
        cfg.files = self.write(enums, keys, behaviors)
        return cfg

    # ---------------------------------------------------------------- writing TOML
    def write(self, enums, keys, behaviors):
        r = self.rng
        out = ["# borg random config, seed %d (tests/random_configs/gen_config.py)\n" % self.seed]
        memory_file = []
        split_memory = r.random() < 0.1  # [memory] in a second file, read with the first
        if self.string_capacity is not None:
            out.append("[borg]\nstring_capacity = %d\n\n" % self.string_capacity)
        if enums:
            out.append("[types]\n")
            for e in enums:
                out.append("%s = [%s]\n" % (e.name, ", ".join(toml_string(r, m, multiline_ok=False) for m in e.members)))
            out.append("\n")
        if keys or r.random() < 0.3:
            mem = memory_file if split_memory else out
            mem.append("[memory]\n")
            if r.random() < 0.4:
                mem.append("freshness = %s\n" % r.choice(["5.0", "0.5", "2", "1e-2"]))
            mem.append(self.write_keys(keys))
            mem.append("\n")
        for b in behaviors:
            out.append(self.write_behavior(b))
        files = [("behaviors.config", "".join(out))]
        if split_memory and memory_file:
            files.append(("memory.config", "# the memory fragment of seed %d\n" % self.seed + "".join(memory_file)))
        return files

    def key_value(self, k, table=False):
        r = self.rng
        decl = k.type.enum.name if k.type.base == "enum" else k.type.base
        if k.type.extent is not None:
            decl += r.choice(["[%d]", "[%d]", " [ %d ]"]) % k.type.extent
        needs_table = table or k.freshness is not None or k.description is not None or (
            k.type.base == "string" and k.type.capacity != self.default_capacity)
        if not needs_table and r.random() < 0.8:
            return toml_basic(decl)
        fields = ["type = " + toml_basic(decl)]
        if k.freshness is not None:
            fields.append("freshness = %r" % k.freshness)
        if k.type.base == "string" and (k.type.capacity != self.default_capacity or r.random() < 0.3):
            fields.append("capacity = %d" % k.type.capacity)
        if k.description is not None:
            fields.append("description = " + toml_string(r, k.description, multiline_ok=False))
        r.shuffle(fields)
        return "{ " + ", ".join(fields) + " }"

    def write_keys(self, keys):
        """The keys in the forms of the language: "a.b" = ..., a.b = ..., [memory.a] b = ..., a = { b = ... }."""
        r = self.rng
        groups = {}
        for k in keys:
            groups.setdefault(k.name.split(".")[0], []).append(k)
        top, tables = [], []
        for first, ks in groups.items():
            names = [k.name for k in ks]
            # a key that is a prefix of another can only be written quoted
            prefix_clash = any(a != b and b.startswith(a + ".") for a in names for b in names)
            nested = all("." in k.name for k in ks)
            forms = ["quoted", "dotted"] if not prefix_clash else ["quoted"]
            if nested and not prefix_clash:
                forms += ["subtable", "inline"]
            form = r.choice(forms)
            if any("." not in k.name for k in ks) and form == "dotted" and len(ks) > 1:
                form = "quoted"
            if form == "quoted":
                for k in ks:
                    top.append("%s = %s\n" % (toml_basic(k.name) if "." in k.name or r.random() < 0.3 else k.name,
                                              self.key_value(k)))
            elif form == "dotted":
                for k in ks:
                    top.append("%s = %s\n" % (k.name.replace(".", r.choice([".", " . "])), self.key_value(k)))
            elif form == "subtable":
                lines = ["[memory.%s]\n" % first]
                for k in ks:
                    lines.append("%s = %s\n" % (k.name.split(".", 1)[1], self.key_value(k)))
                tables.append("".join(lines))
            else:
                # first = { rest = decl, ... }: nested inline tables of the remaining parts
                tree = {}
                for k in ks:
                    node = tree
                    parts = k.name.split(".")[1:]
                    for p in parts[:-1]:
                        node = node.setdefault(p, {})
                    node[parts[-1]] = k
                top.append("%s = %s\n" % (first, self.inline_tree(tree)))
        return "".join(top) + ("\n" if tables else "") + "\n".join(tables)

    def inline_tree(self, tree):
        items = []
        for name, v in tree.items():
            if isinstance(v, dict):
                value = self.inline_tree(v)
            elif name in DECLARATION_WORDS:
                # { type = "bool" } would declare the table's own key: the
                # key part 'type' is declared with a table, { type = { type = "bool" } }
                value = self.key_value(v, table=True)
            else:
                value = self.key_value(v)
            items.append("%s = %s" % (name, value))
        return "{ " + ", ".join(items) + " }"

    def param_decl(self, p):
        r = self.rng
        decl = p.type.enum.name if p.type.base == "enum" else p.type.base
        if p.form == "plain":
            return toml_basic(decl)
        fields = ["type = " + toml_basic(decl)]
        if p.has_default:
            fields.append("default = " + p.default)
        if p.type.base == "string" and (p.type.capacity != self.default_capacity or r.random() < 0.3):
            fields.append("capacity = %d" % p.type.capacity)
        if p.description is not None:
            fields.append("description = " + toml_string(r, p.description, multiline_ok=False))
        r.shuffle(fields)
        return "{ " + ", ".join(fields) + " }"

    def child_inline(self, c):
        r = self.rng
        fields = ["name = " + toml_string(r, c.name, multiline_ok=False),
                  "behavior = " + toml_string(r, c.behavior.name, multiline_ok=False)]
        if c.params:
            fields.append("params = { " + ", ".join("%s = %s" % pv for pv in c.params) + " }")
        if c.precondition is not None:
            fields.append("precondition = " + toml_string(r, c.precondition, multiline_ok=False))
        if c.stop_on_exception is not None:
            fields.append("stop_on_exception = " + ("true" if c.stop_on_exception else "false"))
        r.shuffle(fields)
        return "{ " + ", ".join(fields) + " }"

    def impl_fields(self, impl, one_line):
        r = self.rng
        fields = []
        if impl.description is not None:
            fields.append(("description", toml_string(r, impl.description, multiline_ok=not one_line)))
        if impl.children is not None:
            if one_line or not impl.children:
                fields.append(("children", "[" + ", ".join(self.child_inline(c) for c in impl.children) + "]"))
            else:
                fields.append(("children", "[\n" + "".join("  %s,\n" % self.child_inline(c) for c in impl.children) + "]"))
        return fields

    def write_behavior(self, b):
        r = self.rng
        lines = ["[%s]\n" % b.name]
        fields = []
        if b.description is not None:
            fields.append(("description", toml_string(r, b.description)))
        if b.params:
            fields.append(("params", "{ " + ", ".join("%s = %s" % (p.name, self.param_decl(p)) for p in b.params) + " }"))
        fields.append(("postcondition", toml_string(r, b.postcondition)))
        if b.exceptions:
            if b.exception_form == "exception":
                fields.append(("exception", toml_string(r, b.exceptions[0])))
            else:
                fields.append(("exceptions", "[" + ", ".join(toml_string(r, e) for e in b.exceptions) + "]"))
        if b.timeout is not None:
            fields.append(("timeout", b.timeout))
        if b.selector is not None:
            fields.append(("selector", toml_basic(b.selector)))
        if b.reward is not None:
            fields.append(("reward", toml_basic(b.reward)))
        if b.retry_next is not None:
            fields.append(("retry_next", str(b.retry_next)))
        subtables = []
        if b.impl_form == "list":
            fields.append(("implementations", "[" + ", ".join(toml_basic(i.name) for i in b.implementations) + "]"))
        elif b.impl_form == "inline":
            fields.append(("implementations", "{ " + ", ".join(
                "%s = { %s }" % (i.name, ", ".join("%s = %s" % f for f in self.impl_fields(i, True)))
                for i in b.implementations) + " }"))
        elif b.impl_form == "dotted":
            for i in b.implementations:
                fs = self.impl_fields(i, False)
                if not fs:
                    fields.append(("implementations.%s" % i.name, "{}"))
                for k, v in fs:
                    fields.append(("implementations.%s.%s" % (i.name, k), v))
        elif b.impl_form == "subtable":
            sub = ["[%s.implementations]\n" % b.name]
            for i in b.implementations:
                sub.append("%s = { %s }\n" % (i.name, ", ".join("%s = %s" % f for f in self.impl_fields(i, True))))
            subtables.append("".join(sub))
        elif b.impl_form == "tables":
            for i in b.implementations:
                sub = ["[%s.implementations.%s]\n" % (b.name, i.name)]
                for k, v in self.impl_fields(i, False):
                    sub.append("%s = %s\n" % (k, v))
                subtables.append("".join(sub))
        if b.impl_form != "dotted":
            r.shuffle(fields)
        for k, v in fields:
            lines.append("%s = %s\n" % (k, v))
        lines.append("\n")
        for s in subtables:
            lines.append(s + "\n")
        return "".join(lines)


def generate(seed):
    """The config of `seed`: a Config with its files, implementations and roots."""
    return Generator(seed).generate()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("seed", type=int)
    ap.add_argument("-o", "--output", help="write the (first) config file here")
    args = ap.parse_args()
    cfg = generate(args.seed)
    if args.output:
        with open(args.output, "w", encoding="utf-8", newline="") as f:
            f.write(cfg.files[0][1])
    else:
        for name, text in cfg.files:
            sys.stdout.write("# ---- %s\n%s" % (name, text) if len(cfg.files) > 1 else text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
