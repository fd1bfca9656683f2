// borg/concepts/behavior_declaration.hpp - borg::behavior_declaration<B>:
// what borg-gen writes for each behavior (robot::walk_and_grab; its members
// are listed in borg/behavior_declaration.hpp), what borg::executive<Root>
// runs and what a child is an instance of. An implementation declaration
// (robot::walk_and_grab_1_declaration), a parameter struct or the catalog
// `ab` are not.
#pragma once

#include <concepts>
#include <string_view>

#include "borg/behavior_declaration.hpp"
#include "borg/concepts/implementation_declaration.hpp"
#include "borg/memory_schema.hpp"
#include "borg/type_list.hpp"

namespace borg {

namespace detail {
template <class List>
inline constexpr bool is_implementation_declaration_list = false;
template <class... I>
inline constexpr bool is_implementation_declaration_list<type_list<I...>> =
    sizeof...(I) != 0 && (implementation_declaration<I> && ...);
}  // namespace detail

template <class B>
concept behavior_declaration = requires {
    { B::name } -> std::convertible_to<std::string_view>;
    typename B::params_type;
    typename B::memory_schema;
    B::postcondition.expression;
    B::exceptions;
    { B::timeout } -> std::convertible_to<double>;
    { B::selector } -> std::convertible_to<selector_kind>;
    { B::reward } -> std::convertible_to<reward_kind>;
    { B::retry_next } -> std::convertible_to<unsigned>;
    typename B::implementations;
} && __is_class(typename B::params_type) && memory_schema<typename B::memory_schema> &&
    detail::is_implementation_declaration_list<typename B::implementations>;

}  // namespace borg
