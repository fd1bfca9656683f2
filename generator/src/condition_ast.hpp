// The condition language: syntax tree and parser.
//
// Grammar, loosest first:
//   condition  := or
//   or         := and ('or' and)*
//   and        := not ('and' not)*
//   not        := 'not' not | comparison
//   comparison := sum (('==' | '!=' | '<' | '<=' | '>' | '>=') sum)?
//   sum        := product (('+' | '-') product)*
//   product    := unary (('*' | '/') unary)*
//   unary      := '-' unary | primary
//   primary    := literal | '(' condition ')' | path call? | path index
//   path       := NAME ('.' NAME)*
//   index      := '[' condition ']'     (one; the checker allows an integer literal,
//                                       an int parameter or an int memory key)
//   call       := '(' condition? ')'
//   literal    := True | False | true | false | INTEGER | FLOAT | 'text' | "text"
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace borg::gen {

enum class node_kind {
    bool_literal,
    int_literal,
    float_literal,
    string_literal,
    path,           // a dotted name, resolved by the checker: memory key, self.param, child status
    child_status,   // path + () : grab.finished()
    memory_query,   // m.isnow(e) / m.wasever(e)
    index,          // path[e]: an element of an array memory key (lhs the path, rhs the index)
    unary,
    binary,
};

enum class op { none, equal, not_equal, less, less_equal, greater, greater_equal, plus, minus, times, divide, logical_and, logical_or, logical_not, negate };

[[nodiscard]] const char* op_symbol(op o) noexcept;

/// One node. Offsets are byte offsets into the condition text.
struct ast_node {
    node_kind kind{};
    op oper = op::none;
    std::size_t begin = 0, end = 0;
    std::vector<std::string> segments;  // path: the dotted names; child_status: path without the status word
    std::string text;                   // string literal value; child_status: status word; memory_query: isnow/wasever
    std::int64_t int_value = 0;
    double float_value = 0;
    bool bool_value = false;
    int lhs = -1, rhs = -1;             // children: indices into condition_tree::nodes
};

struct condition_tree {
    std::vector<ast_node> nodes;
    int root = -1;
};

struct syntax_error {
    std::size_t offset = 0;
    std::string message;
};

/// Parses a condition; on failure returns false and the first error.
bool parse_condition(const std::string& text, condition_tree& out, syntax_error& error);

/// "finished", "is_finished", ... : the status words of a child.
[[nodiscard]] bool is_status_word(const std::string& word) noexcept;
/// The canonical status ("finished", "failed", "running") of a status word.
[[nodiscard]] std::string canonical_status(const std::string& word);

}  // namespace borg::gen
