// borg/detail/behavior_record.hpp - the record of one instance of behavior B
// and the records of its running implementation's children.
//
// behavior_record<B> is an instance_record (borg/detail/instance_record.hpp)
// with B's failure reasons, and room for the records of the children of
// whichever implementation of B runs (the implementations share it, as their
// states share the instance's storage). The records of a graph thus form a
// tree shaped like the tree of instances, built in step with it: when an
// instance builds an implementation's state, it builds that
// implementation's records of children and points each child at its own.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <utility>

#include "borg/detail/child_slots.hpp"
#include "borg/detail/implementation_state.hpp"
#include "borg/detail/implementation_storage.hpp"
#include "borg/detail/instance_record.hpp"
#include "borg/detail/type_list_operations.hpp"
#include "borg/detail/unqualified.hpp"
#include "borg/graph.hpp"
#include "borg/status.hpp"
#include "borg/time.hpp"
#include "borg/type_list.hpp"

namespace borg::detail {

template <class B>
struct behavior_record;

/// The records of the children of implementation I, while I runs (an
/// alias, not a class: one instantiation fewer per implementation).
template <class I>
using implementation_record = typename child_slots_for<behavior_record, child_behaviors_t<I>>::type;

/// The slot of the record of the K-th child of implementation I (in
/// implementation_record<I>), reached by a cast as the child's
/// instance is (child_slot_t in borg/detail/implementation_state.hpp).
template <class I, std::size_t K>
using child_record_slot_t = child_slot<K, behavior_record<type_at_t<child_behaviors_t<I>, K>>>;

/// The number of failure reasons an instance of B keeps: the timeout (if B
/// has one), each exception, and four set_failed reasons.
template <class B>
inline constexpr std::size_t failure_capacity_v =
    (B::timeout != no_timeout ? 1 : 0) + unqualified_t<decltype(B::exceptions)>::size + failure_text_slots;

/// The texts of B's failure reasons other than set_failed's: "timeout",
/// then each exception's (a failure record's code indexes it).
template <class B, std::size_t... K>
constexpr std::array<std::string_view, 1 + sizeof...(K)> failure_table_of(std::index_sequence<K...>) noexcept {
    return {std::string_view{"timeout"}, std::string_view{exception_v<B, K>.text}...};
}
template <class B>
inline constexpr std::array<std::string_view, 1 + unqualified_t<decltype(B::exceptions)>::size> failure_table_v =
    failure_table_of<B>(std::make_index_sequence<unqualified_t<decltype(B::exceptions)>::size>{});

/// A record with room for Capacity failure reasons; every behavior_record
/// is one, so that the behaviors keeping as many reasons share the code
/// that reaches them (failure_sink_of).
template <std::size_t Capacity>
struct failure_record : instance_record {
    using instance_record::instance_record;
    failure_list<Capacity> reasons;
};

/// The reasons of `r`, a failure_record<Capacity>, with the texts of its behavior's table.
template <std::size_t Capacity>
failure_sink failure_sink_of(instance_record& r) noexcept {
    return static_cast<failure_record<Capacity>&>(r).reasons.sink(r.facts->failure_table, r.facts->failure_table_size);
}

/// The facts of behavior B.
template <class B>
inline constexpr behavior_facts behavior_facts_v{B::name,
                                                 implementation_names_v<B>.data(),
                                                 implementation_names_v<B>.size(),
                                                 failure_table_v<B>.data(),
                                                 failure_table_v<B>.size(),
                                                 &failure_sink_of<failure_capacity_v<B>>};

/// No room: none of B's implementations has children.
struct no_child_records {};

/// The room for the records of the children of whichever of Implementations
/// runs (none when no implementation has children).
template <class Implementations, bool = any_has_children<Implementations>::value>
struct child_records_storage {
    using type = no_child_records;
};
template <class Implementations>
struct child_records_storage<Implementations, true> {
    using type = typename storage_for<implementation_record, Implementations>::type;
};

template <class B>
struct behavior_record : failure_record<failure_capacity_v<B>> {
    /// The facts of B; no reason; the children's room left alone (a run builds
    /// the records of its children when it starts). User-provided, so that a
    /// parent's `{}` for it does not zero the room first.
    constexpr behavior_record() noexcept : failure_record<failure_capacity_v<B>>(behavior_facts_v<B>) {}
    behavior_record(const behavior_record&) = delete;
    behavior_record& operator=(const behavior_record&) = delete;

    [[no_unique_address]] typename child_records_storage<typename B::implementations>::type children;
};

}  // namespace borg::detail
