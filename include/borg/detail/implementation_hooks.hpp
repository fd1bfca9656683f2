// borg/detail/implementation_hooks.hpp - whether an implementation type may have
// update, on_start or on_stop, asked without instantiating anything.
//
// The executive calls ctx-taking hooks only where the type has them; to ask
// "can T.update(ctx) be called" it must build the context type, which costs
// compile time in every behavior of a graph. Most implementations have no
// hooks at all (composites whose children do the work), so this asks first
// whether T declares a member of that name: a class deriving from T and
// from one that declares all three names finds the name ambiguous exactly
// when T (or a base of T) declares it too.
#pragma once

#include <type_traits>

namespace borg {

namespace detail {
struct hook_names {
    void update();
    void on_start();
    void on_stop();
};
template <class T>
struct hook_probe : T, hook_names {};
template <class T>
concept derivable_class = __is_class(T) && !__is_final(T);  // (builtins: no std class per T)
}  // namespace detail

namespace detail {
template <class T>
consteval bool may_have_update() {
    if constexpr (!derivable_class<T>) return true;
    else return !requires { &hook_probe<T>::update; };
}
template <class T>
consteval bool may_have_on_start() {
    if constexpr (!derivable_class<T>) return true;
    else return !requires { &hook_probe<T>::on_start; };
}
template <class T>
consteval bool may_have_on_stop() {
    if constexpr (!derivable_class<T>) return true;
    else return !requires { &hook_probe<T>::on_stop; };
}
/// False only when T certainly has no member named update (then no context
/// is built for it); a final T is assumed to have one.
template <class T>
inline constexpr bool may_have_update_v = detail::may_have_update<T>();
template <class T>
inline constexpr bool may_have_on_start_v = detail::may_have_on_start<T>();
template <class T>
inline constexpr bool may_have_on_stop_v = detail::may_have_on_stop<T>();

}  // namespace detail

}  // namespace borg
