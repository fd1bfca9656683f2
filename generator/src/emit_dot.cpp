#include "emit.hpp"

namespace borg::gen {

namespace {

/// Text in a quoted Graphviz label: quotes and backslashes escaped, a line
/// break as \n, other control characters (a NUL, a lone \r) as spaces.
std::string dot_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        const auto u = static_cast<unsigned char>(c);
        out += u < 0x20 || u == 0x7f ? ' ' : c;
    }
    return out;
}

}  // namespace

std::string emit_dot(const config& cfg) {
    std::string out = "digraph behaviors {\n    rankdir=LR;\n    node [fontname=\"Helvetica\", fontsize=10];\n"
                      "    edge [fontname=\"Helvetica\", fontsize=9];\n";
    for (auto& b : cfg.behaviors) {
        std::string label = b.name + "\\n";
        label += "post: " + dot_escape(b.postcondition.text);
        for (auto& e : b.exceptions) label += "\\nexception: " + dot_escape(e.text);
        if (b.timeout) label += "\\ntimeout: " + std::to_string(*b.timeout).substr(0, std::to_string(*b.timeout).find('.') + 2) + " s";
        out += "    \"behavior:" + b.name + "\" [shape=box, style=\"rounded,filled\", fillcolor=\"#dde8f5\", label=\"" + label + "\"];\n";
        for (auto& i : b.implementations) {
            out += "    \"implementation:" + i.name + "\" [shape=ellipse, label=\"" + i.name + "\"];\n";
            out += "    \"behavior:" + b.name + "\" -> \"implementation:" + i.name + "\" [style=dashed, arrowhead=none];\n";
            for (auto& c : i.children) {
                std::string edge = c.name + "\\nwhen: " + dot_escape(c.precondition.text);
                if (c.stop_on_exception) edge += "\\nstops on exception";
                out += "    \"implementation:" + i.name + "\" -> \"behavior:" + c.behavior + "\" [label=\"" + edge + "\"];\n";
            }
        }
    }
    return out + "}\n";
}

}  // namespace borg::gen
