// borg/detail/in_order.hpp - evaluate one expression per element of a pack, in order,
// without a fold expression.
//
//   detail::in_order{(child<K>().tick(rt), 0)...};
//
// A fold nests once per element, and clang allows 256 levels of nesting
// (-fbracket-depth): an implementation with a thousand children would not
// compile. The elements of a braced initializer are evaluated in order,
// each completely before the next ([dcl.init.list]), and at -O1 and above
// nothing of the object is left in the code.
#pragma once

namespace borg::detail {

struct in_order {
    template <class... T>
    constexpr in_order(const T&...) noexcept {}
};

}  // namespace borg::detail
