// borg/concepts/implementation_declaration.hpp - borg::implementation_declaration<I>:
// what borg-gen writes for each implementation of a behavior
// (robot::walk_and_grab_1_declaration): its name, the C++ type that
// implements it, and its children when behaviors.config lists them. It is
// not a behavior: borg::executive<Root> takes the behavior it implements.
#pragma once

#include <concepts>
#include <string_view>

namespace borg {

template <class I>
concept implementation_declaration = requires {
    { I::name } -> std::convertible_to<std::string_view>;
    typename I::type;
    { I::children_declared } -> std::convertible_to<bool>;
    I::children;
};

}  // namespace borg
