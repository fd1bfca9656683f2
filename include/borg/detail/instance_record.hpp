// borg/detail/instance_record.hpp - what an instance keeps out of its tick's way.
//
// A running tick reads an instance's status and flags, its deadline, its
// parameters and its running implementation (instance_core and
// behavior_instance). What it does not read (the instance's name, number,
// start time and behavior's names, and its failure reasons) is its record,
// kept apart: the records of a graph form a tree of their own
// (borg/detail/behavior_record.hpp), beside the tree of instances, so that
// the state a tick walks is dense (24 bytes of an instance's own on a 64-bit
// target, 20 on a 32-bit one, instead of 192 for a leaf with the records
// inside). The instance reaches its record by a pointer, set when its parent
// builds it (or, for the root, by the executive).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "borg/status.hpp"
#include "borg/time.hpp"

namespace borg::detail {

struct instance_record;

/// What an instance knows of its behavior without being a template (one
/// per behavior, static, see behavior_facts_v in
/// borg/detail/behavior_record.hpp): the behavior's name, its
/// implementations' names, the texts of its failure reasons other than
/// set_failed's ("timeout", then each exception's), and where a record of
/// it keeps its reasons. The code shared by all behaviors records a
/// failure through them, so that no function per behavior does.
struct behavior_facts {
    std::string_view behavior;
    const std::string_view* implementations = nullptr;
    std::size_t implementation_count = 0;
    const std::string_view* failure_table = nullptr;
    std::size_t failure_table_size = 0;
    /// The reasons of a record of this behavior, to add to (one function
    /// per number of reasons kept, shared by the behaviors keeping as many).
    failure_sink (*reasons)(instance_record&) noexcept = nullptr;
};

template <class List>
struct implementation_names_of;
template <template <class...> class L, class... I>
struct implementation_names_of<L<I...>> {
    static constexpr std::array<std::string_view, sizeof...(I)> value{I::name...};
};

/// The names of behavior B's implementations, in declared order.
template <class B>
inline constexpr const auto& implementation_names_v = implementation_names_of<typename B::implementations>::value;

/// The part of an instance's record that is the same for every behavior:
/// read when the instance is named, reported, asked about, or when a run
/// ends (the start time, for the selector's duration), never in a steady tick.
struct instance_record {
    const behavior_facts* facts;
    std::string_view name;  // the child's name; the behavior's for the root
    seconds started_at = 0;
    std::uint32_t id = 0;

    explicit constexpr instance_record(const behavior_facts& f) noexcept : facts(&f), name(f.behavior) {}
};

}  // namespace borg::detail
