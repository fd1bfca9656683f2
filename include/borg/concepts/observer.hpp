// borg/concepts/observer.hpp - borg::observer<O>: what borg::executive<Root,
// Body, Observer> reports what happens to: borg::no_observer (nothing is
// reported, and nothing costs), or an object with
// `void on_event(const borg::trace_event&)` that the executive keeps by
// value (borg::trace_recorder<N>). A type without a callable on_event would
// receive nothing, so it is not an observer.
#pragma once

#include <concepts>
#include <type_traits>

#include "borg/trace.hpp"

namespace borg {

template <class O>
concept observer =
    std::is_same_v<O, no_observer> ||
    (std::is_object_v<O> && !std::is_array_v<O> && std::is_destructible_v<O> && trace_observer<O> &&
     requires(O& o, const trace_event& e) {
         { o.on_event(e) } -> std::same_as<void>;
     });

}  // namespace borg
