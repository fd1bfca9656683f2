// A hand-written memory schema, parameter struct and evaluation environment
// for the condition DSL tests: what borg-gen would emit, written out so the
// tests do not depend on the generator.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "borg/condition.hpp"
#include "borg/enumeration.hpp"
#include "borg/memory_schema.hpp"
#include "borg/string.hpp"

namespace test {

enum class location : std::uint8_t { kitchen, living_room, hallway };

/// An enumeration without enumeration_traits.
enum class undeclared_colour { red, green };

}  // namespace test

template <>
struct borg::enumeration_traits<test::location> {
    static constexpr std::string_view name = "location";
    static constexpr std::array<std::string_view, 3> names{"kitchen", "living room", "hallway"};
};

namespace test {

/// One key of each value type, a second bool and a key declared as `int`.
namespace keys {
struct holding {
    static constexpr std::string_view name = "cup.holding";
    using type = bool;
    static constexpr double freshness = 5.0;
    static constexpr std::size_t index = 0;
};
struct count {
    static constexpr std::string_view name = "cup.count";
    using type = std::int64_t;
    static constexpr double freshness = 1.0;
    static constexpr std::size_t index = 1;
};
struct battery {
    static constexpr std::string_view name = "robot.battery";
    using type = double;
    static constexpr double freshness = 2.0;
    static constexpr std::size_t index = 2;
};
struct label {
    static constexpr std::string_view name = "cup.label";
    using type = borg::string<16>;
    static constexpr double freshness = 0.5;
    static constexpr std::size_t index = 3;
};
struct place {
    static constexpr std::string_view name = "robot.place";
    using type = location;
    static constexpr double freshness = 3.0;
    static constexpr std::size_t index = 4;
};
struct visible {
    static constexpr std::string_view name = "cup.visible";
    using type = bool;
    static constexpr double freshness = 0.3;
    static constexpr std::size_t index = 5;
};
struct joints {
    static constexpr std::string_view name = "arm.joints";
    using type = int;
    static constexpr double freshness = 1.0;
    static constexpr std::size_t index = 6;
};
}  // namespace keys

struct schema {
    using keys = borg::type_list<keys::holding, keys::count, keys::battery, keys::label, keys::place,
                                 keys::visible, keys::joints>;
};

/// The keys as conditions, as borg-gen's `mem::` namespace has them.
namespace mem {
inline constexpr auto holding = borg::key<keys::holding>;
inline constexpr auto count = borg::key<keys::count>;
inline constexpr auto battery = borg::key<keys::battery>;
inline constexpr auto label = borg::key<keys::label>;
inline constexpr auto place = borg::key<keys::place>;
inline constexpr auto visible = borg::key<keys::visible>;
inline constexpr auto joints = borg::key<keys::joints>;
}  // namespace mem

/// A behavior's parameter struct: one member of each parameter type.
struct params {
    bool urgent{};
    std::int64_t retries{};
    double speed{};
    borg::string<16> object{};
    location target{};
    int attempts{};
};

/// The parameters as conditions, as borg-gen's `self` struct has them.
namespace self {
inline constexpr auto urgent = borg::param<"urgent", &params::urgent>;
inline constexpr auto retries = borg::param<"retries", &params::retries>;
inline constexpr auto speed = borg::param<"speed", &params::speed>;
inline constexpr auto object = borg::param<"object", &params::object>;
inline constexpr auto target = borg::param<"target", &params::target>;
inline constexpr auto attempts = borg::param<"attempts", &params::attempts>;
}  // namespace self

template <class Key>
using value_t = borg::expr::condition_value_t<typename Key::type>;

/// An evaluation environment that is a literal type, so conditions can be
/// evaluated in constant expressions. A key never written is unknown and
/// not fresh; `write` makes it known and fresh, `make_stale` keeps the
/// value but lets its freshness window pass.
struct environment {
    std::tuple<borg::maybe<bool>, borg::maybe<std::int64_t>, borg::maybe<double>,
               borg::maybe<std::string_view>, borg::maybe<location>, borg::maybe<bool>,
               borg::maybe<std::int64_t>>
        values{};
    std::array<bool, schema::keys::size> is_fresh{};
    test::params parameters{};
    struct child_entry {
        std::string_view name;
        borg::child_state state;
    };
    std::array<child_entry, 3> children{};
    bool latch = false;

    template <class Key>
    constexpr borg::maybe<value_t<Key>> read() const noexcept {
        return std::get<Key::index>(values);
    }
    template <class Key>
    constexpr bool fresh() const noexcept {
        return is_fresh[Key::index];
    }
    constexpr const test::params& params() const noexcept { return parameters; }
    template <borg::fixed_string Name>
    constexpr borg::child_state child() const noexcept {
        for (const child_entry& c : children)
            if (c.name == Name.view()) return c.state;
        return {};
    }
    template <class Query>
    constexpr bool wasever(const Query&) const noexcept {
        return latch;
    }

    template <class Key>
    constexpr environment& write(value_t<Key> v) noexcept {
        std::get<Key::index>(values) = borg::expr::known(v);
        is_fresh[Key::index] = true;
        return *this;
    }
    template <class Key>
    constexpr environment& make_stale() noexcept {
        is_fresh[Key::index] = false;
        return *this;
    }
    constexpr environment& with_child(std::size_t slot, std::string_view name, borg::child_state s) noexcept {
        children[slot] = {name, s};
        return *this;
    }
};

/// The value of a condition in env; `.known` false for an unknown.
template <class E>
constexpr auto eval(const E& e, const environment& env) noexcept {
    return e.eval(env);
}

/// True when a (bool) condition holds: known and true. This is the
/// library's test (borg::expr::truth, what the executive and the memory
/// use); test_unknown.cpp checks that it agrees with eval.
template <class E>
constexpr bool holds(const E& e, const environment& env) noexcept {
    return borg::expr::truth(e, env);
}

/// The value type of a condition.
template <class E>
using vt = borg::expr::value_type_of_t<E>;

}  // namespace test
