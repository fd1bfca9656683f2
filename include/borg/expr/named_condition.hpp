// borg/expr/named_condition.hpp - a condition with the text it was written as.
#pragma once

#include <string_view>

#include "borg/attributes.hpp"
#include "borg/expr/node.hpp"

namespace borg::expr {

/// A checked boolean condition and its source text. The text is what a
/// trace or a failure reason shows ("m.isnow(emptytable == true)");
/// `where` is its place in behaviors.config ("behaviors.config:12:13"), or
/// empty for a condition written in C++.
template <condition_node E>
struct named_condition {
    static_assert(__is_same(value_type_of_t<E>, bool),
                  "borg condition: a precondition, postcondition or exception must be a bool "
                  "condition; compare the value first, e.g. (x > 0)");
    using expression_type = E;

    std::string_view text;
    E expression;
    std::string_view where{};

    /// True when the condition holds in env (an unknown value counts as false).
    template <class Env>
    BORG_INLINE constexpr bool holds(const Env& env) const noexcept {
        return expr::truth(expression, env);
    }
};

template <condition_node E>
named_condition(std::string_view, E) -> named_condition<E>;
template <condition_node E>
named_condition(std::string_view, E, std::string_view) -> named_condition<E>;

}  // namespace borg::expr
