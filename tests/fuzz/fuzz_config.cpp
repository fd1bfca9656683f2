// libFuzzer target for borg-gen's front end: the TOML loader, the condition
// parser, the checker and the emitters.
//
// Every input is used three ways (four with NUL bytes):
//   1. as a whole behaviors.config, given to borg::gen::generate();
//      with NUL bytes, also as several files split at them, read as one;
//   2. as one condition, given to borg::gen::parse_condition() directly;
//   3. as that condition again, placed into a small config (a memory schema
//      with every type, parameters and children) as a postcondition, an
//      exception and a precondition, so the checker and the header emitter
//      see it in every scope.
// It must never crash, hang, leak or trip a sanitizer; the invariants below
// abort (and so report the input) when borg-gen's results do not add up.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "condition_ast.hpp"
#include "generate.hpp"

namespace {

[[noreturn]] void invariant_failed(const char* what) {
    std::fprintf(stderr, "fuzz_config: invariant failed: %s\n", what);
    std::abort();
}

void expect(bool ok, const char* what) {
    if (!ok) invariant_failed(what);
}

std::size_t count_of(const std::string& s, const std::string& word) {
    std::size_t n = 0;
    for (std::size_t at = s.find(word); at != std::string::npos; at = s.find(word, at + word.size())) ++n;
    return n;
}

/// What generate()'s result promises.
void check_result(const borg::gen::generate_result& r) {
    if (r.ok()) {
        expect(r.errors.empty(), "no error counted, but error text");
        expect(!r.header.empty(), "no error, but no header");
        expect(!r.dot.empty(), "no error, but no graph");
        expect(r.header.find("#pragma once") != std::string::npos, "header without #pragma once");
    } else {
        expect(!r.errors.empty(), "errors counted, but no error text");
        expect(r.header.empty() && r.dot.empty(), "errors, but output anyway");
        // the first max_errors (by default) in full, then a note counting the rest
        const std::size_t shown = std::min(r.error_count, borg::gen::generate_options{}.max_errors);
        expect(count_of(r.errors, "error: ") >= shown, "fewer error lines than errors shown");
        if (r.error_count > shown) {
            const std::string note = borg::gen::errors_not_shown_note(r.error_count - shown);
            expect(r.errors.size() >= note.size() && r.errors.compare(r.errors.size() - note.size(), note.size(), note) == 0,
                   "errors not shown, but no note at the end that counts them");
        }
    }
}

void check_generate(const std::string& name, const std::string& text) {
    check_result(borg::gen::generate(name, text));
}

/// Text with NUL bytes (never valid TOML) as several files read as one
/// config, split at the NULs: a fragment's [memory] and the behaviors using it.
void check_generate_files(const std::string& text) {
    if (text.find('\0') == std::string::npos) return;
    std::vector<borg::gen::input_file> files;
    std::size_t start = 0;
    while (true) {
        const std::size_t nul = text.find('\0', start);
        files.push_back({"fuzz/part" + std::to_string(files.size()) + ".config",
                         text.substr(start, nul == std::string::npos ? std::string::npos : nul - start)});
        if (nul == std::string::npos) break;
        start = nul + 1;
    }
    check_result(borg::gen::generate(files));
}

/// parse_condition() and the shape of the tree it returns.
void check_parse(const std::string& text) {
    borg::gen::condition_tree tree;
    borg::gen::syntax_error error;
    if (!borg::gen::parse_condition(text, tree, error)) {
        expect(error.offset <= text.size(), "syntax error offset past the end");
        expect(!error.message.empty(), "syntax error without a message");
        return;
    }
    expect(tree.root >= 0 && static_cast<std::size_t>(tree.root) < tree.nodes.size(), "root out of range");
    for (std::size_t i = 0; i != tree.nodes.size(); ++i) {
        const borg::gen::ast_node& n = tree.nodes[i];
        expect(n.begin <= n.end && n.end <= text.size(), "node range outside the text");
        // Children are added before their parent: the tree has no cycles.
        expect(n.lhs < static_cast<int>(i) && n.rhs < static_cast<int>(i), "child index not before its parent");
        const bool needs_lhs = n.kind == borg::gen::node_kind::unary || n.kind == borg::gen::node_kind::binary ||
                               n.kind == borg::gen::node_kind::memory_query;
        expect(!needs_lhs || n.lhs >= 0, "operator without an operand");
        expect(n.kind != borg::gen::node_kind::binary || n.rhs >= 0, "binary operator without a right operand");
        expect(n.kind != borg::gen::node_kind::path || !n.segments.empty(), "path without names");
    }
}

/// `s` as a TOML basic string ("..."): escapes quotes, backslashes and
/// control characters. Bytes that are not UTF-8 stay as they are (toml++
/// rejects them, which is an error path worth exercising too).
std::string toml_string(const std::string& s) {
    static const char hex[] = "0123456789ABCDEF";
    std::string out = "\"";
    for (const char ch : s) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += ch;
        } else if (c < 0x20 || c == 0x7f) {
            out += "\\u00";
            out += hex[c >> 4];
            out += hex[c & 0xF];
        } else {
            out += ch;
        }
    }
    return out + "\"";
}

/// A config whose names cover every kind of reference a condition can make.
std::string wrapped(const std::string& condition) {
    const std::string c = toml_string(condition);
    return "[types]\n"
           "location = [\"kitchen\", \"living room\", \"hallway\"]\n"
           "[memory]\n"
           "flag = \"bool\"\n"
           "count = \"int\"\n"
           "\"arm.angle\" = { type = \"float\", freshness = 0.25 }\n"
           "label = { type = \"string\", capacity = 8 }\n"
           "where = \"location\"\n"
           "\"cup.holding\" = \"bool\"\n"
           "[leaf]\n"
           "params = { limit = { type = \"int\", default = 3 }, name = { type = \"string\", default = \"x\" }, "
           "place = { type = \"location\", default = \"kitchen\" }, gain = { type = \"float\", default = 0.5 }, "
           "on = { type = \"bool\", default = true } }\n"
           "postcondition = " + c + "\n"
           "exception = " + c + "\n"
           "[parent]\n"
           "params = { limit = \"int\", name = \"string\", place = \"location\", gain = \"float\", on = \"bool\" }\n"
           "postcondition = " + c + "\n"
           "[parent.implementations.parent_1]\n"
           "children = [\n"
           "  { name = \"grab\", behavior = \"leaf\" },\n"
           "  { name = \"walk\", behavior = \"leaf\", precondition = " + c + ", stop_on_exception = true },\n"
           "]\n";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    check_generate("fuzz/behaviors.config", text);
    check_generate_files(text);
    check_parse(text);
    check_generate("fuzz/condition.config", wrapped(text));
    return 0;
}
