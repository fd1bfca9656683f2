// The typed model of behaviors.config that borg-gen checks and emits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "condition_ast.hpp"
#include "diagnostics.hpp"

namespace borg::gen {

enum class base_type { boolean, integer, floating, string, enumeration };

/// The largest number of elements an array memory key may declare.
inline constexpr std::size_t max_array_extent = 256;

/// The type of a memory key, parameter or condition value.
struct value_type {
    base_type base = base_type::boolean;
    int enumeration = -1;        // index into config::enumerations
    std::size_t capacity = 0;    // strings: characters
    std::size_t extent = 0;      // array memory keys ("float[16]"): the number of elements; 0 for one value
    friend bool operator==(const value_type& a, const value_type& b) {
        return a.base == b.base && a.enumeration == b.enumeration;
    }
};

struct enumeration {
    std::string name;
    std::vector<std::string> members;       // as written ("living room")
    std::vector<std::string> cpp_members;   // as C++ names (living_room)
    position where;
};

/// A constant: a parameter default or a child's parameter value.
struct constant {
    value_type type;
    bool bool_value = false;
    std::int64_t int_value = 0;
    double float_value = 0;
    std::string string_value;
    int enum_member = -1;
};

/// A condition as written, with the position of each of its characters.
struct condition {
    std::string text;
    std::vector<position> char_positions;  // one per byte of text, plus one past the end
    condition_tree tree;
    bool valid = false;                    // parsed and checked
    std::vector<value_type> node_types;    // per tree node, after checking
    std::vector<int> node_refs;            // per path node: index of key/param (resolved by the checker)
    std::vector<int> node_ref_kind;        // 0 memory key, 1 parameter, 2 child status

    [[nodiscard]] position at(std::size_t offset) const {
        if (char_positions.empty()) return {};
        return char_positions[offset < char_positions.size() ? offset : char_positions.size() - 1];
    }
};

struct memory_key {
    std::string name;       // cup.holding
    std::string cpp_name;   // cup_holding
    value_type type;
    double freshness = 5.0;
    position where;
};

struct parameter {
    std::string name;
    value_type type;
    std::optional<constant> default_value;
    position where;
};

/// A value as written in TOML, typed later against a declaration.
struct raw_value {
    enum kind_t { other, boolean, integer, floating, string } kind = other;
    bool bool_value = false;
    std::int64_t int_value = 0;
    double float_value = 0;
    std::string string_value;
    position where;
};

struct raw_param {
    std::string name;
    position name_where;
    raw_value value;
};

struct child {
    std::string name;
    std::string behavior;
    int behavior_index = -1;
    std::vector<raw_param> raw_params;                      // as written
    std::vector<std::pair<std::string, constant>> params;  // typed by the checker
    condition precondition;
    bool stop_on_exception = false;
    position where;
    position behavior_where;
};

struct implementation {
    std::string name;
    std::string description;
    bool children_declared = false;
    std::vector<child> children;
    position where;
};

struct behavior {
    std::string name;
    std::string description;
    std::vector<parameter> params;
    condition postcondition;
    std::vector<condition> exceptions;
    std::optional<double> timeout;
    std::vector<implementation> implementations;
    std::string selector = "interval_estimation";
    std::string reward = "success";
    std::int64_t retry_next = 0;
    position where;
};

struct config {
    std::vector<enumeration> enumerations;
    std::vector<memory_key> memory;
    double default_freshness = 5.0;
    std::size_t string_capacity = 32;
    std::vector<behavior> behaviors;  // in the order of the file
};

/// The selectors behaviors.config may name.
inline const std::vector<std::string>& selector_names() {
    static const std::vector<std::string> names{"interval_estimation", "ucb1", "thompson",
                                                "epsilon_greedy", "round_robin", "fixed"};
    return names;
}

[[nodiscard]] std::string type_name(const config& cfg, const value_type& t);

/// `raw` as a constant of `type`, or an error at its position naming `what`.
std::optional<constant> typed_constant(const config& cfg, diagnostics& diag, const raw_value& raw,
                                       const value_type& type, const std::string& what);

}  // namespace borg::gen
