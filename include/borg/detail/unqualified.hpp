// borg/detail/unqualified.hpp - T without const, volatile or reference, for borg's
// compile-time machinery.
//
// What std::remove_cvref_t does, as one borg class per type: libstdc++'s
// instantiates three classes of the standard library per type asked about
// (remove_cvref, remove_reference, remove_cv), and a graph of a thousand
// behaviors asks about many thousands of types.
#pragma once

namespace borg::detail {

template <class T>
struct unqualified {
    using type = T;
};
template <class T>
struct unqualified<const T> {
    using type = T;
};
template <class T>
struct unqualified<volatile T> {
    using type = T;
};
template <class T>
struct unqualified<const volatile T> {
    using type = T;
};
template <class T>
struct unqualified<T&> : unqualified<T> {};
template <class T>
struct unqualified<T&&> : unqualified<T> {};

/// T without const, volatile or reference: std::remove_cvref_t<T>.
template <class T>
using unqualified_t = typename unqualified<T>::type;

}  // namespace borg::detail
