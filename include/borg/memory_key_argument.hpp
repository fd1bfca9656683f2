// borg/memory_key_argument.hpp - a memory key named by an object, so that a
// call needs no `.template`:
//
//   m.write(robot::mem::cup_holding, true, now);   // the key's condition constant
//   m.value(robot::keys::cup_holding{});           // an object of its declaration
//
// Inside `update(auto& ctx)` the memory's type depends on a template
// parameter, and `m.write<robot::keys::cup_holding>(true, now)` must be
// spelled `m.template write<...>`. Passed as an argument, the key is part of
// the argument's type instead: the call is the same function, with the same
// checks, and compiles to the same code.
#pragma once

#include "borg/detail/unqualified.hpp"
#include "borg/expr/terminals.hpp"
#include "borg/memory_schema.hpp"

namespace borg {

namespace detail {
template <class Arg>
struct key_of_argument {
    using type = Arg;  // keys::cup_holding{}: the declaration itself
};
template <class Key>
struct key_of_argument<expr::memory_key<Key>> {
    using type = Key;  // mem::cup_holding, borg::key<keys::cup_holding>
};
}  // namespace detail

/// The key declaration an argument names: Key for `mem::<key>` (an
/// expr::memory_key<Key>) and for `keys::<key>{}` (a Key).
template <class Arg>
using key_of_argument_t = typename detail::key_of_argument<detail::unqualified_t<Arg>>::type;

/// An argument that names a memory key: `mem::<key>` or `keys::<key>{}`.
template <class Arg>
concept memory_key_argument = memory_key_declaration<key_of_argument_t<Arg>>;

}  // namespace borg
