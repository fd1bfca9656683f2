// borg/detail/implementation_hook_forms.hpp - whether an implementation's
// update, on_start and on_stop can be called as hooks, and the build error
// when one exists but cannot.
//
// The executive calls impl.update(ctx) (and on_start(ctx), on_stop(ctx))
// with the implementation's context, an lvalue of
// borg::implementation_context<Behavior, Declaration, Executive>. A member
// of that name that cannot be called so (`void update()`, `void
// update(int)`, a data member, a private function) or that returns a
// value (which the executive would drop) is a build error: update_hook<T,
// Context> names the implementation and the context in its template
// arguments, and says what to write. A final class cannot be probed for a
// member's name (borg/detail/implementation_hooks.hpp): there a member that
// cannot be called is found only when it can be named (&T::update), i.e.
// when it is not a template nor overloaded.
#pragma once

#include <utility>

#include "borg/detail/implementation_hooks.hpp"

namespace borg::detail {

/// What a hook of an implementation is, asked with its context.
enum class hook_form {
    absent,         // no member of that name: nothing to call
    callable,       // void hook(ctx): the executive calls it
    not_callable,   // a member of that name that cannot be called as hook(ctx)
    returns_value,  // hook(ctx) returns something the executive would drop
};

template <class T>
inline constexpr bool hook_form_always_false = false;

template <class T, class Context>
consteval hook_form update_form() {
    if constexpr (requires(T& t, Context& c) { t.update(c); }) {
        if constexpr (__is_same(decltype(std::declval<T&>().update(std::declval<Context&>())), void))
            return hook_form::callable;
        else
            return hook_form::returns_value;
    } else if constexpr (derivable_class<T>) {
        return may_have_update<T>() ? hook_form::not_callable : hook_form::absent;
    } else {
        return requires { &T::update; } ? hook_form::not_callable : hook_form::absent;
    }
}
template <class T, class Context>
consteval hook_form on_start_form() {
    if constexpr (requires(T& t, Context& c) { t.on_start(c); }) {
        if constexpr (__is_same(decltype(std::declval<T&>().on_start(std::declval<Context&>())), void))
            return hook_form::callable;
        else
            return hook_form::returns_value;
    } else if constexpr (derivable_class<T>) {
        return may_have_on_start<T>() ? hook_form::not_callable : hook_form::absent;
    } else {
        return requires { &T::on_start; } ? hook_form::not_callable : hook_form::absent;
    }
}
template <class T, class Context>
consteval hook_form on_stop_form() {
    if constexpr (requires(T& t, Context& c) { t.on_stop(c); }) {
        if constexpr (__is_same(decltype(std::declval<T&>().on_stop(std::declval<Context&>())), void))
            return hook_form::callable;
        else
            return hook_form::returns_value;
    } else if constexpr (derivable_class<T>) {
        return may_have_on_stop<T>() ? hook_form::not_callable : hook_form::absent;
    } else {
        return requires { &T::on_stop; } ? hook_form::not_callable : hook_form::absent;
    }
}

/// `call` is true when the executive calls Implementation's update(ctx);
/// a build error when update exists but cannot be called so (the error in
/// a class of its own, instantiated by a static_assert: clang takes a class
/// whose static_assert failed, or one deriving from it, for incomplete,
/// which would be a second error where `call` is read).
template <class Implementation, class Context, hook_form Form = update_form<Implementation, Context>()>
struct update_hook {
    static constexpr bool call = Form == hook_form::callable;
};
template <class Implementation, class Context>
struct update_cannot_be_called {
    static_assert(hook_form_always_false<Implementation>,
                  "borg implementation: update exists but cannot be called as update(ctx) with the "
                  "implementation's context (its parameters, its access or its kind; the template arguments "
                  "name the implementation and the context); write void update(auto& ctx)");
};
template <class Implementation, class Context>
struct update_hook<Implementation, Context, hook_form::not_callable> {
    static_assert(sizeof(update_cannot_be_called<Implementation, Context>) != 0);
    static constexpr bool call = false;
};
template <class Implementation, class Context>
struct update_returns_a_value {
    static_assert(hook_form_always_false<Implementation>,
                  "borg implementation: update(ctx) returns a value, which the executive would drop (the "
                  "template arguments name the implementation and the context); write void update(auto& ctx)");
};
template <class Implementation, class Context>
struct update_hook<Implementation, Context, hook_form::returns_value> {
    static_assert(sizeof(update_returns_a_value<Implementation, Context>) != 0);
    static constexpr bool call = false;
};

template <class Implementation, class Context, hook_form Form = on_start_form<Implementation, Context>()>
struct on_start_hook {
    static constexpr bool call = Form == hook_form::callable;
};
template <class Implementation, class Context>
struct on_start_cannot_be_called {
    static_assert(hook_form_always_false<Implementation>,
                  "borg implementation: on_start exists but cannot be called as on_start(ctx) with the "
                  "implementation's context (its parameters, its access or its kind; the template arguments "
                  "name the implementation and the context); write void on_start(auto& ctx)");
};
template <class Implementation, class Context>
struct on_start_hook<Implementation, Context, hook_form::not_callable> {
    static_assert(sizeof(on_start_cannot_be_called<Implementation, Context>) != 0);
    static constexpr bool call = false;
};
template <class Implementation, class Context>
struct on_start_returns_a_value {
    static_assert(hook_form_always_false<Implementation>,
                  "borg implementation: on_start(ctx) returns a value, which the executive would drop (the "
                  "template arguments name the implementation and the context); write void on_start(auto& ctx)");
};
template <class Implementation, class Context>
struct on_start_hook<Implementation, Context, hook_form::returns_value> {
    static_assert(sizeof(on_start_returns_a_value<Implementation, Context>) != 0);
    static constexpr bool call = false;
};

template <class Implementation, class Context, hook_form Form = on_stop_form<Implementation, Context>()>
struct on_stop_hook {
    static constexpr bool call = Form == hook_form::callable;
};
template <class Implementation, class Context>
struct on_stop_cannot_be_called {
    static_assert(hook_form_always_false<Implementation>,
                  "borg implementation: on_stop exists but cannot be called as on_stop(ctx) with the "
                  "implementation's context (its parameters, its access or its kind; the template arguments "
                  "name the implementation and the context); write void on_stop(auto& ctx)");
};
template <class Implementation, class Context>
struct on_stop_hook<Implementation, Context, hook_form::not_callable> {
    static_assert(sizeof(on_stop_cannot_be_called<Implementation, Context>) != 0);
    static constexpr bool call = false;
};
template <class Implementation, class Context>
struct on_stop_returns_a_value {
    static_assert(hook_form_always_false<Implementation>,
                  "borg implementation: on_stop(ctx) returns a value, which the executive would drop (the "
                  "template arguments name the implementation and the context); write void on_stop(auto& ctx)");
};
template <class Implementation, class Context>
struct on_stop_hook<Implementation, Context, hook_form::returns_value> {
    static_assert(sizeof(on_stop_returns_a_value<Implementation, Context>) != 0);
    static constexpr bool call = false;
};

}  // namespace borg::detail
