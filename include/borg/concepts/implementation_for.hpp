// borg/concepts/implementation_for.hpp - borg::implementation_for<T, Context>:
// an implementation (borg/concepts/implementation.hpp) each of whose hooks
// that it has can be called with Context, its behavior's
// borg::implementation_context, and returns nothing:
//
//   void update(auto& ctx);  void on_start(auto& ctx);  void on_stop(auto& ctx);
//
// A member named like a hook that cannot be called so (`void update()`,
// `void update(int)`, `bool update(auto&)`, a private update, a data member
// named update) is a build error where the executive would call it
// (borg/detail/implementation_hook_forms.hpp).
#pragma once

#include "borg/concepts/implementation.hpp"
#include "borg/detail/implementation_hook_forms.hpp"

namespace borg {

template <class T, class Context>
concept implementation_for =
    implementation<T> &&
    (detail::update_form<T, Context>() == detail::hook_form::absent ||
     detail::update_form<T, Context>() == detail::hook_form::callable) &&
    (detail::on_start_form<T, Context>() == detail::hook_form::absent ||
     detail::on_start_form<T, Context>() == detail::hook_form::callable) &&
    (detail::on_stop_form<T, Context>() == detail::hook_form::absent ||
     detail::on_stop_form<T, Context>() == detail::hook_form::callable);

}  // namespace borg
