// borg/concepts/body_type.hpp - borg::body_type<B>: what borg::executive<Root, Body>
// drives, and implementations reach by ctx.body(): any object type of the
// user's (a robot client, a simulated world, borg::no_body). The executive
// holds a pointer to it, or owns one when it is default-constructible. A
// reference or a function is not a body; neither is an observer (the
// executive's third argument) nor a behavior declaration (its first).
#pragma once

#include <type_traits>

#include "borg/concepts/behavior_declaration.hpp"
#include "borg/trace.hpp"

namespace borg {

template <class B>
concept body_type = std::is_object_v<B> && !std::is_array_v<B> && std::is_destructible_v<B> &&
               !trace_observer<B> && !behavior_declaration<B>;

}  // namespace borg
