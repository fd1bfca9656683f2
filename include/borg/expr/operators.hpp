// borg/expr/operators.hpp - `== != < <= > >=`, `+ - * /`, unary `-`, and
// `and or not` (`&& || !`) on conditions, each checked for types at
// compile time.
//
// Type rules (the same ones borg-gen applies to behaviors.config):
//   ==  !=         number with number, or two values of one type
//                  (bool, string, or one enumeration)
//   <  <= >  >=    number with number
//   +  -  *  /     number with number: integer if both are, else float
//   unary -        number
//   and or not     bool
// An integer and a float compare by value, exactly (the integer is not
// rounded to double first). Unknown values (a memory key never written,
// integer overflow, division by zero, an array element outside its array)
// make a comparison false and count as false in `and or not`. A whole array
// key (mem::robot_sonar without an index) is refused beside any operator.
#pragma once

#include <compare>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "borg/attributes.hpp"
#include "borg/detail/type_list_operations.hpp"
#include "borg/expr/node.hpp"
#include "borg/expr/terminals.hpp"

namespace borg::expr {

// ---------------------------------------------------------------- operators

struct op_equal {
    static constexpr std::string_view symbol = "==";
};
struct op_not_equal {
    static constexpr std::string_view symbol = "!=";
};
struct op_less {
    static constexpr std::string_view symbol = "<";
};
struct op_less_equal {
    static constexpr std::string_view symbol = "<=";
};
struct op_greater {
    static constexpr std::string_view symbol = ">";
};
struct op_greater_equal {
    static constexpr std::string_view symbol = ">=";
};
struct op_plus {
    static constexpr std::string_view symbol = "+";
};
struct op_minus {
    static constexpr std::string_view symbol = "-";
};
struct op_times {
    static constexpr std::string_view symbol = "*";
};
struct op_divide {
    static constexpr std::string_view symbol = "/";
};
struct op_and {
    static constexpr std::string_view symbol = "and";
};
struct op_or {
    static constexpr std::string_view symbol = "or";
};

template <class Op>
inline constexpr bool is_equality_v = std::is_same_v<Op, op_equal> || std::is_same_v<Op, op_not_equal>;
template <class Op>
inline constexpr bool is_ordering_v = std::is_same_v<Op, op_less> || std::is_same_v<Op, op_less_equal> ||
                                      std::is_same_v<Op, op_greater> || std::is_same_v<Op, op_greater_equal>;
template <class Op>
inline constexpr bool is_arithmetic_v = std::is_same_v<Op, op_plus> || std::is_same_v<Op, op_minus> ||
                                        std::is_same_v<Op, op_times> || std::is_same_v<Op, op_divide>;
template <class Op>
inline constexpr bool is_logical_v = std::is_same_v<Op, op_and> || std::is_same_v<Op, op_or>;

// ---------------------------------------------------------------- type rules

/// Two value types that `==` and `!=` accept.
template <class L, class R>
inline constexpr bool equality_comparable_v =
    (number_type<L> && number_type<R>) || std::is_same_v<L, R>;

/// The value type of `L op R` for an arithmetic operator.
template <class L, class R>
using arithmetic_result_t =
    std::conditional_t<std::is_same_v<L, std::int64_t> && std::is_same_v<R, std::int64_t>,
                       std::int64_t, double>;

// ---------------------------------------------------------------- evaluation

namespace detail {

template <class T>
constexpr double as_double(T v) noexcept {
    return static_cast<double>(v);
}

/// An integer against a float, exactly: converting the integer to double
/// would round it (2^53 + 1 would equal 2^53 as a float). NaN is unordered.
constexpr std::partial_ordering compare_int_float(std::int64_t i, double d) noexcept {
    if (!(d == d)) return std::partial_ordering::unordered;
    constexpr double two_to_63 = 9223372036854775808.0;
    if (d >= two_to_63) return std::partial_ordering::less;
    if (d < -two_to_63) return std::partial_ordering::greater;
    const auto whole = static_cast<std::int64_t>(d);  // exact: |d| < 2^63, toward zero
    if (i != whole) return i <=> whole;
    return 0.0 <=> (d - static_cast<double>(whole));  // the fraction, exact
}

template <class Op>
constexpr bool apply_ordering(std::partial_ordering c) noexcept {
    if constexpr (std::is_same_v<Op, op_equal>) return c == 0;
    else if constexpr (std::is_same_v<Op, op_not_equal>) return c != 0;
    else if constexpr (std::is_same_v<Op, op_less>) return c < 0;
    else if constexpr (std::is_same_v<Op, op_less_equal>) return c <= 0;
    else if constexpr (std::is_same_v<Op, op_greater>) return c > 0;
    else return c >= 0;
}

template <class Op, class L, class R>
constexpr bool compare(L a, R b) noexcept {
    if constexpr (std::is_same_v<L, std::int64_t> && std::is_same_v<R, double>) {
        return apply_ordering<Op>(compare_int_float(a, b));
    } else if constexpr (std::is_same_v<L, double> && std::is_same_v<R, std::int64_t>) {
        return apply_ordering<Op>(0 <=> compare_int_float(b, a));
    } else if constexpr (std::is_same_v<Op, op_equal>) {
        return a == b;
    } else if constexpr (std::is_same_v<Op, op_not_equal>) {
        return a != b;
    } else if constexpr (std::is_same_v<Op, op_less>) {
        return a < b;
    } else if constexpr (std::is_same_v<Op, op_less_equal>) {
        return a <= b;
    } else if constexpr (std::is_same_v<Op, op_greater>) {
        return a > b;
    } else {
        return a >= b;
    }
}

template <class Op>
constexpr maybe<std::int64_t> integer_arithmetic(std::int64_t a, std::int64_t b) noexcept {
    std::int64_t r = 0;
    bool overflow = false;
    if constexpr (std::is_same_v<Op, op_plus>) {
        overflow = __builtin_add_overflow(a, b, &r);
    } else if constexpr (std::is_same_v<Op, op_minus>) {
        overflow = __builtin_sub_overflow(a, b, &r);
    } else if constexpr (std::is_same_v<Op, op_times>) {
        overflow = __builtin_mul_overflow(a, b, &r);
    } else {
        if (b == 0 || (a == INT64_MIN && b == -1)) return {};
        r = a / b;
    }
    if (overflow) return {};
    return known(r);
}

template <class Op>
constexpr maybe<double> float_arithmetic(double a, double b) noexcept {
    if constexpr (std::is_same_v<Op, op_plus>) return known(a + b);
    else if constexpr (std::is_same_v<Op, op_minus>) return known(a - b);
    else if constexpr (std::is_same_v<Op, op_times>) return known(a * b);
    else {
        if (b == 0.0) return {};
        return known(a / b);
    }
}

}  // namespace detail

/// `lhs Op rhs`.
template <class Op, condition_node L, condition_node R>
struct binary {
    static constexpr bool is_condition_node = true;
    using lhs_value = value_type_of_t<L>;
    using rhs_value = value_type_of_t<R>;
    using value_type =
        std::conditional_t<is_arithmetic_v<Op>, arithmetic_result_t<lhs_value, rhs_value>, bool>;
    using keys_read = borg::detail::list_union_t<keys_read_t<L>, keys_read_t<R>>;
    using elements_read = borg::detail::list_union_t<elements_read_t<L>, elements_read_t<R>>;
    static constexpr bool reads_child_status = reads_child_status_v<L> || reads_child_status_v<R>;
    static constexpr bool has_memory_query = has_memory_query_v<L> || has_memory_query_v<R>;

    L lhs;
    R rhs;

    /// `and` / `or` and the comparisons as plain bools (an unknown side
    /// counts as false): no maybe<bool> is built for the result, which g++
    /// would pass through the stack. eval is known(truth(env)).
    template <class Env>
        requires(!is_arithmetic_v<Op>)
    BORG_INLINE constexpr bool truth(const Env& env) const noexcept {
        if constexpr (std::is_same_v<Op, op_and>) {
            return expr::truth(lhs, env) && expr::truth(rhs, env);
        } else if constexpr (std::is_same_v<Op, op_or>) {
            return expr::truth(lhs, env) || expr::truth(rhs, env);
        } else {
            const auto a = lhs.eval(env);
            if (!a.known) return false;
            const auto b = rhs.eval(env);
            if (!b.known) return false;
            return detail::compare<Op>(a.value, b.value);
        }
    }

    /// A logical or comparison node's value is its truth, always known (an
    /// unknown side counts as false; the right side of `and` / `or` is
    /// evaluated only when it decides); arithmetic is unknown when a side is.
    template <class Env>
    BORG_INLINE constexpr maybe<value_type> eval(const Env& env) const noexcept {
        if constexpr (is_arithmetic_v<Op>) {
            const auto a = lhs.eval(env);
            const auto b = rhs.eval(env);
            if (!a.known || !b.known) return {};
            if constexpr (std::is_same_v<value_type, std::int64_t>)
                return detail::integer_arithmetic<Op>(a.value, b.value);
            else
                return detail::float_arithmetic<Op>(detail::as_double(a.value), detail::as_double(b.value));
        } else {
            return known(truth(env));
        }
    }
};

struct op_not {
    static constexpr std::string_view symbol = "not";
};
struct op_negate {
    static constexpr std::string_view symbol = "-";
};

/// `not e` or `-e`.
template <class Op, condition_node E>
struct unary {
    static constexpr bool is_condition_node = true;
    using value_type = std::conditional_t<std::is_same_v<Op, op_not>, bool, value_type_of_t<E>>;
    using keys_read = keys_read_t<E>;
    using elements_read = elements_read_t<E>;
    static constexpr bool reads_child_status = reads_child_status_v<E>;
    static constexpr bool has_memory_query = has_memory_query_v<E>;

    E operand;

    /// `not e` as a plain bool: true when e does not hold (unknown included, as in eval).
    template <class Env>
        requires std::is_same_v<Op, op_not>
    BORG_INLINE constexpr bool truth(const Env& env) const noexcept {
        return !expr::truth(operand, env);
    }

    template <class Env>
    BORG_INLINE constexpr maybe<value_type> eval(const Env& env) const noexcept {
        if constexpr (std::is_same_v<Op, op_not>) {
            return known(truth(env));
        } else {
            const auto a = operand.eval(env);
            if (!a.known) return {};
            if constexpr (std::is_same_v<value_type, std::int64_t>) {
                if (a.value == INT64_MIN) return {};
            }
            return known(static_cast<value_type>(-a.value));
        }
    }
};

// ---------------------------------------------------------------- building

/// A C++ value that may stand beside a condition node and becomes a literal.
template <class T>
concept literal_operand = !condition_node<T> && condition_value_type<std::remove_cvref_t<T>> &&
                          (!string_value<std::remove_cvref_t<T>> ||
                           std::is_same_v<std::remove_cvref_t<T>, std::string_view> ||
                           std::is_array_v<std::remove_cvref_t<T>> ||
                           std::is_same_v<std::decay_t<T>, const char*>);

/// The constant of an array key (mem::robot_sonar), which is no value: it
/// stands beside an operator only to be refused with a message.
template <class T>
inline constexpr bool is_array_key_constant_v = false;
template <array_key K>
inline constexpr bool is_array_key_constant_v<memory_key<K>> = true;

template <class T>
concept array_key_constant = is_array_key_constant_v<std::remove_cvref_t<T>>;

template <class T>
concept operand = condition_node<T> || literal_operand<T> || array_key_constant<T>;

/// A literal condition: `borg::lit(5)`, `borg::lit(location::kitchen)`.
template <class T>
    requires literal_operand<T>
constexpr auto lit(const T& v) noexcept {
    using V = condition_value_t<std::remove_cvref_t<T>>;
    return literal<V>{static_cast<V>(v)};
}

/// A node as it is, a value as a literal.
template <operand T>
constexpr auto as_node(const T& v) noexcept {
    if constexpr (condition_node<T>) return v;
    else return lit(v);
}

template <class T>
using node_t = decltype(as_node(std::declval<const T&>()));

template <class L, class R>
concept operand_pair = operand<L> && operand<R> && (condition_node<L> || condition_node<R> ||
                                                    array_key_constant<L> || array_key_constant<R>);

/// False, with the message, when an operand is a whole array key.
template <class L, class R>
constexpr bool no_array_key_operand() noexcept {
    constexpr bool whole_array = array_key_constant<L> || array_key_constant<R>;
    static_assert(!whole_array,
                  "borg condition: an array memory key is not a value; compare one element of it, "
                  "mem::<key>[borg::index<I>] or mem::<key>[<int parameter or key>]");
    return !whole_array;
}

template <class Op, class L, class R>
constexpr auto make_comparison(const L& l, const R& r) noexcept {
    if constexpr (!no_array_key_operand<L, R>()) {
        return literal<bool>{false};  // not reached: the build fails above, with that one error
    } else {
        using LN = node_t<L>;
        using RN = node_t<R>;
        using LV = value_type_of_t<LN>;
        using RV = value_type_of_t<RN>;
        if constexpr (is_ordering_v<Op>) {
            static_assert(number_type<LV> && number_type<RV>,
                          "borg condition: '<', '<=', '>' and '>=' compare numbers only (int or float)");
        } else {
            static_assert(equality_comparable_v<LV, RV>,
                          "borg condition: '==' and '!=' compare a number with a number, or two values "
                          "of one type (bool with bool, string with string, one enumeration with itself)");
        }
        return binary<Op, LN, RN>{as_node(l), as_node(r)};
    }
}

template <class Op, class L, class R>
constexpr auto make_arithmetic(const L& l, const R& r) noexcept {
    if constexpr (!no_array_key_operand<L, R>()) {
        return literal<bool>{false};  // not reached: the build fails above, with that one error
    } else {
        using LN = node_t<L>;
        using RN = node_t<R>;
        static_assert(number_type<value_type_of_t<LN>> && number_type<value_type_of_t<RN>>,
                      "borg condition: '+', '-', '*' and '/' need numbers (int or float) on both sides");
        return binary<Op, LN, RN>{as_node(l), as_node(r)};
    }
}

template <class Op, class L, class R>
constexpr auto make_logical(const L& l, const R& r) noexcept {
    if constexpr (!no_array_key_operand<L, R>()) {
        return literal<bool>{false};  // not reached: the build fails above, with that one error
    } else {
        using LN = node_t<L>;
        using RN = node_t<R>;
        static_assert(std::is_same_v<value_type_of_t<LN>, bool> && std::is_same_v<value_type_of_t<RN>, bool>,
                      "borg condition: 'and' / 'or' (&&, ||) need bool on both sides; compare a number "
                      "or string first, e.g. (x > 0)");
        return binary<Op, LN, RN>{as_node(l), as_node(r)};
    }
}

template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator==(const L& l, const R& r) noexcept {
    return make_comparison<op_equal>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator!=(const L& l, const R& r) noexcept {
    return make_comparison<op_not_equal>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator<(const L& l, const R& r) noexcept {
    return make_comparison<op_less>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator<=(const L& l, const R& r) noexcept {
    return make_comparison<op_less_equal>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator>(const L& l, const R& r) noexcept {
    return make_comparison<op_greater>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator>=(const L& l, const R& r) noexcept {
    return make_comparison<op_greater_equal>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator+(const L& l, const R& r) noexcept {
    return make_arithmetic<op_plus>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator-(const L& l, const R& r) noexcept {
    return make_arithmetic<op_minus>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator*(const L& l, const R& r) noexcept {
    return make_arithmetic<op_times>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator/(const L& l, const R& r) noexcept {
    return make_arithmetic<op_divide>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator&&(const L& l, const R& r) noexcept {
    return make_logical<op_and>(l, r);
}
template <class L, class R>
    requires operand_pair<L, R>
constexpr auto operator||(const L& l, const R& r) noexcept {
    return make_logical<op_or>(l, r);
}
template <condition_node E>
constexpr auto operator!(const E& e) noexcept {
    static_assert(std::is_same_v<value_type_of_t<E>, bool>,
                  "borg condition: 'not' (!) needs a bool; compare a number or string first");
    return unary<op_not, E>{e};
}
template <condition_node E>
constexpr auto operator-(const E& e) noexcept {
    static_assert(number_type<value_type_of_t<E>>, "borg condition: unary '-' needs a number");
    return unary<op_negate, E>{e};
}

}  // namespace borg::expr
