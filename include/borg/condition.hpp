// borg/condition.hpp - the condition DSL: the same expression templates
// borg-gen emits for behaviors.config, for conditions written in C++.
//
//   using namespace borg::conditions;
//   constexpr auto c = isnow(mem::cup_holding == true) && child<"grab">.finished();
//   constexpr auto near = isnow(mem::robot_sonar[index<2>] < 0.4);   // an array key's element
//
// Types are checked at compile time with the rules of borg/expr/operators.hpp;
// a mismatch is a static_assert that says what is wrong. An array key is
// read one element at a time: by a constant index<I> (one outside the array
// is a static_assert naming the key), or by an int parameter or int memory
// key (one outside the array reads as never written).
#pragma once

#include "borg/expr/named_condition.hpp"
#include "borg/expr/node.hpp"
#include "borg/expr/operators.hpp"
#include "borg/expr/queries.hpp"
#include "borg/expr/terminals.hpp"
#include "borg/expr/value.hpp"

namespace borg {

using expr::boolean_condition;
using expr::child_query;
using expr::child_state;
using expr::condition_node;
using expr::isnow;
using expr::keys_read_t;
using expr::lit;
using expr::maybe;
using expr::named_condition;
using expr::has_memory_query_v;
using expr::reads_child_status_v;
using expr::reads_memory_v;
using expr::wasever;

/// The memory key declared by Key, as a condition: `borg::key<keys::cup_holding>`.
template <class Key>
inline constexpr expr::memory_key<Key> key{};

/// A constant index into an array key, checked against its extent at
/// compile time: `mem::robot_sonar[borg::index<2>]`.
template <std::int64_t I>
inline constexpr expr::index_literal<I> index{};

/// The parameter `self.<Name>` held in member Member of the parameter struct:
/// `borg::param<"location", &goto_location_params::location>`.
template <fixed_string Name, auto Member>
inline constexpr expr::parameter<Name, Member> param{};

/// The child named Name of the running implementation:
/// `borg::child<"grab">.finished()`.
template <fixed_string Name>
inline constexpr expr::child_ref<Name> child{};

/// Everything a condition written in C++ needs, for a using-directive.
namespace conditions {
using borg::child;
using borg::index;
using borg::isnow;
using borg::key;
using borg::lit;
using borg::param;
using borg::wasever;
}  // namespace conditions

}  // namespace borg
