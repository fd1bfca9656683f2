// borg/type_list.hpp - a list of types: what the generated header lists
// (a schema's keys, a behavior's implementations, the enumerations).
//
//   using keys = borg::type_list<keys::cup_holding, keys::cup_visible>;
//
// The operations borg's metaprograms run on such lists are internal
// (borg/detail/type_list_operations.hpp).
#pragma once

#include <cstddef>

namespace borg {

template <class... Ts>
struct type_list {
    static constexpr std::size_t size = sizeof...(Ts);
};

}  // namespace borg
