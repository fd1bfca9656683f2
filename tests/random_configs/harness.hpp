// The C++ side of the random-config test: runs the graph of a generated
// header with stub implementations. run.py writes one translation unit per
// batch of configs: their generated headers, this file, a stub struct for
// every implementation, and a main that calls borg_random::run<Root> for
// every root behavior.
//
// Everything here is generic over the generated types (the memory keys come
// from Root::memory_schema::keys), so the only names of a config that the
// test spells are the ones a user must: the implementations and the roots.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string_view>
#include <type_traits>

#include <borg/enumeration.hpp>
#include <borg/executive.hpp>
#include <borg/string.hpp>
#include <borg/type_list.hpp>

namespace borg_random {

/// splitmix64: the same values from the same seed on every platform.
struct random_source {
    std::uint64_t state;
    std::uint64_t next() noexcept {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    std::uint64_t below(std::uint64_t n) noexcept { return next() % n; }
};

inline constexpr std::string_view texts[] = {
    "", "a", "kitchen", "living room", "caf\u00e9", "\u65e5\u672c\u8a9e", "quote \" and \\ backslash",
    "line\nbreak", "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx", "NULL", "__", "E",
};

/// Writes a random value of Key's type (sometimes one memory refuses: NaN, a
/// text too long) at time t; to an array key, into one element, whose index
/// is now and then outside the array (refused).
template <class Key, class Memory>
void write_random(Memory& m, random_source& r, borg::seconds t) {
    using T = typename Key::type;
    [[maybe_unused]] const std::int64_t at =
        borg::array_key<Key> ? static_cast<std::int64_t>(r.below(borg::key_extent_v<Key> + 2)) - 1 : 0;
    const auto put = [&](const auto& v) {
        if constexpr (borg::array_key<Key>) (void)m.write(Key{}, at, v, t);
        else (void)m.template write<Key>(v, t);
    };
    if constexpr (std::is_same_v<T, bool>) {
        put(r.below(2) == 0);
    } else if constexpr (std::is_same_v<T, std::int64_t>) {
        constexpr std::int64_t values[] = {0, 1, -1, 2, 3, 7, 10, 100, -300, std::numeric_limits<std::int64_t>::max(),
                                           std::numeric_limits<std::int64_t>::min()};
        const std::int64_t v = r.below(3) == 0 ? static_cast<std::int64_t>(r.below(21)) - 10
                                               : values[r.below(std::size(values))];
        put(v);
    } else if constexpr (std::is_same_v<T, double>) {
        constexpr double inf = std::numeric_limits<double>::infinity();
        const double values[] = {0.0, -0.0, 0.5, 1.5, -3.0, 1e300, -1e300, inf, -inf, 5e-324,
                                 std::numeric_limits<double>::quiet_NaN()};
        const double v = r.below(3) == 0 ? static_cast<double>(r.below(2001)) / 100.0 - 10.0
                                         : values[r.below(std::size(values))];
        put(v);
    } else if constexpr (borg::is_borg_string_v<T>) {
        put(texts[r.below(std::size(texts))]);
    } else {
        static_assert(std::is_enum_v<T>, "borg random configs: a memory key of a type the harness does not know");
        constexpr auto count = borg::enumeration_traits<T>::names.size();
        put(static_cast<T>(r.below(count)));
    }
}

/// Writes about a third of the keys (a schema may have none).
template <class Memory, class... Keys>
void write_some(borg::type_list<Keys...>, [[maybe_unused]] Memory& m, [[maybe_unused]] random_source& r,
                [[maybe_unused]] borg::seconds t) {
    ((r.below(3) == 0 ? write_random<Keys>(m, r, t) : void()), ...);
}

/// Starts Root's graph, ticks it `ticks` times with random memory writes
/// (restarting it once, going back in time once), and checks what the
/// executive reports. Returns the number of problems found (0: all good).
template <class Root>
int run(const char* label, std::uint64_t seed, int ticks) {
    static borg::executive<Root> exec{seed};  // static: big graphs need no stack
    random_source r{seed};
    int problems = 0;
    auto problem = [&](const char* what) {
        std::fprintf(stderr, "%s: %s\n", label, what);
        ++problems;
    };
    borg::seconds t = 0.0;
    exec.start({});
    std::uint64_t expected_ticks = 0;
    for (int i = 0; i != ticks; ++i) {
        write_some(typename Root::memory_schema::keys{}, exec.memory(), r, t);
        exec.tick(t);
        ++expected_ticks;
        if (i == ticks / 2) {
            exec.stop();
            if (exec.status() == borg::status::running) problem("still running after stop()");
            exec.start({});
        }
        if (i == ticks / 3) {
            exec.tick(t - 1.0);  // a time regression: no time passes, reported
            ++expected_ticks;
        }
        t += static_cast<double>(1 + r.below(50)) / 100.0;
    }
    std::size_t instances = 0;
    bool root_seen = false;
    exec.for_each_instance([&](const borg::instance_info& i) {
        ++instances;
        if (i.depth == 0) root_seen = i.behavior == Root::name;
    });
    if (instances == 0 || !root_seen) problem("for_each_instance does not report the root behavior");
    if (!exec.find(Root::name)) problem("find(<root behavior>) finds nothing");
    if (exec.ticks() != expected_ticks) problem("ticks() is not the number of ticks");
    if (exec.time_regressions() != 1) problem("time_regressions() is not 1");
    exec.stop();
    if (exec.status() == borg::status::running) problem("still running after stop()");
    return problems;
}

}  // namespace borg_random
