// borg/detail/graph_walk.hpp - the behaviors below a root, found by a walk
// over positions rather than by templates that recurse through the graph.
//
// A graph's behaviors are all among a known list, its universe: for a
// generated header, every behavior of its config (B::config_behaviors).
// Each behavior's children become positions in that list (one small table
// per behavior, built without recursion), and a constexpr depth-first walk
// from the root finds, in one pass, the behaviors it reaches (first seen
// first: the order of the executive's selectors), the same behaviors with
// every one after those below it (the order in which their instance types
// are completed, so that a chain of a thousand behaviors nests no template
// instantiation inside another), and a cycle if there is one. Templates
// that recursed once per level of the graph exceeded the compilers'
// instantiation depth (900 on g++) at a depth of about a hundred.
#pragma once

#include <array>
#include <cstddef>

#include "borg/detail/type_list_operations.hpp"
#include "borg/type_list.hpp"

namespace borg::detail {

/// A child of one of a behavior's implementations: which implementation
/// (its position in the behavior's list) and the child's behavior (its
/// position in the universe, or absent).
struct graph_edge {
    std::size_t implementation = 0;
    std::size_t target = 0;
};

// The universe is named by a tag (UniverseTag::type is the list), never
// spelt out as a template argument of what is compiled once per behavior:
// a compiler mangles each such symbol's name with the whole list, and
// g++'s mangler searches its substitutions linearly, which at a thousand
// behaviors cost g++ about ten seconds for the graph walk alone.

template <class UniverseTag, class... C>
constexpr std::array<std::size_t, sizeof...(C)> positions_of(type_list<C...>) noexcept {
    return {position_in<typename UniverseTag::type, C>::value...};
}

/// Every child of every implementation of behavior B, in declared order.
/// ChildBehaviors<I> is the list of behaviors of implementation I's children.
template <class UniverseTag, class B, template <class> class ChildBehaviors, class Implementations = typename B::implementations>
struct behavior_edges;
template <class UniverseTag, class B, template <class> class ChildBehaviors, class... I>
struct behavior_edges<UniverseTag, B, ChildBehaviors, type_list<I...>> {
    static constexpr std::size_t count = (ChildBehaviors<I>::size + ... + 0);
    static constexpr std::array<graph_edge, count + 1> value = [] {  // (+ 1: never an empty array)
        std::array<graph_edge, count + 1> edges{};
        std::size_t n = 0, implementation = 0;
        auto add = [&](const auto& targets) {
            for (std::size_t t : targets) edges[n++] = {implementation, t};
            ++implementation;
        };
        (add(positions_of<UniverseTag>(ChildBehaviors<I>{})), ...);  // (one step per implementation: at most 64)
        return edges;
    }();
};

/// What the walk from a root found, as positions in the universe of N behaviors.
template <std::size_t N>
struct graph_walk_result {
    std::array<std::size_t, N> first_seen{};  // the reached behaviors, the root first
    std::array<std::size_t, N> below_first{};  // the same, each after every behavior below it
    std::size_t reached = 0;
    // A behavior that contains itself: cycle[0] is it, cycle[1..] the
    // behaviors on the way, and implementation `through` of the last one
    // has cycle[0] as a child. cycle_length is 0 when there is none.
    std::array<std::size_t, N> cycle{};
    std::size_t cycle_length = 0;
    std::size_t through = 0;
    // A child whose behavior is not in the universe: the parent's position
    // and the child's place among the parent's children (else absent).
    std::size_t stranger_parent = absent;
    std::size_t stranger_child = 0;
};

/// The walk over behaviors Bs (the universe, UniverseTag::type) from the one at `root`.
template <template <class> class ChildBehaviors, class UniverseTag, class Universe = typename UniverseTag::type>
struct graph_walk;
template <template <class> class ChildBehaviors, class UniverseTag, class... Bs>
struct graph_walk<ChildBehaviors, UniverseTag, type_list<Bs...>> {
    using universe = type_list<Bs...>;
    static constexpr std::size_t size = sizeof...(Bs);
    static constexpr std::array<const graph_edge*, size> edges{behavior_edges<UniverseTag, Bs, ChildBehaviors>::value.data()...};
    static constexpr std::array<std::size_t, size> edge_count{behavior_edges<UniverseTag, Bs, ChildBehaviors>::count...};

    static constexpr graph_walk_result<size> from(std::size_t root) noexcept {
        graph_walk_result<size> r{};
        enum mark : unsigned char { unseen, on_the_way, done };
        std::array<mark, size> marks{};
        std::array<std::size_t, size> path{}, next_edge{};  // the walk's stack: behaviors and their next child
        std::size_t depth = 0, below = 0;
        marks[root] = on_the_way;
        r.first_seen[r.reached++] = root;
        path[depth] = root;
        next_edge[depth++] = 0;
        while (depth != 0) {
            const std::size_t at = path[depth - 1];
            if (next_edge[depth - 1] == edge_count[at]) {  // every child seen: done
                marks[at] = done;
                r.below_first[below++] = at;
                --depth;
                continue;
            }
            const std::size_t e = next_edge[depth - 1]++;
            const graph_edge edge = edges[at][e];
            if (edge.target == absent) {
                if (r.stranger_parent == absent) {
                    r.stranger_parent = at;
                    r.stranger_child = e;
                }
                continue;
            }
            if (marks[edge.target] == on_the_way) {  // back on the way: a cycle
                std::size_t from = 0;
                while (path[from] != edge.target) ++from;
                for (std::size_t k = from; k != depth; ++k) r.cycle[r.cycle_length++] = path[k];
                r.through = edge.implementation;
                return r;
            }
            if (marks[edge.target] == done) continue;
            marks[edge.target] = on_the_way;
            r.first_seen[r.reached++] = edge.target;
            path[depth] = edge.target;
            next_edge[depth++] = 0;
        }
        return r;
    }
};

}  // namespace borg::detail
