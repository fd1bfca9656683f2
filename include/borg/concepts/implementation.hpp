// borg/concepts/implementation.hpp - borg::implementation<T>: what the C++
// type of an implementation (robot::walk_and_grab_1, named like the
// implementation in behaviors.config) must be, whatever its behavior:
//
//   - a class, defined, that the executive can make with `{}` at each start
//     of its behavior and destroy at its end;
//   - no member named one edit away from a hook the type does not have
//     (udpate, Update, on_Stop, onStart), which borg would never call,
//     unless the type allows it (borg/concepts/allow_similar_hook_names.hpp).
//
// Its hooks, all optional, are checked with its context
// (borg/concepts/implementation_for.hpp):
//
//   void on_start(auto& ctx);  // when the behavior starts with it
//   void update(auto& ctx);    // at each tick while it runs, after its children
//   void on_stop(auto& ctx);   // when it stops (finished, failed or stopped)
#pragma once

#include <type_traits>

#include "borg/detail/similar_hook_name_check.hpp"

namespace borg {

template <class T>
concept implementation = __is_class(T) && requires { sizeof(T); } && std::is_default_constructible_v<T> &&
                         std::is_destructible_v<T> && detail::hook_name_neighbours<T>::none;

}  // namespace borg
