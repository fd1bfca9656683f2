// Prints the behaviors that borg-gen made of config/behaviors.config, then
// evaluates goto_location's postcondition over a scripted memory, to show
// what m.isnow means: the fact holds and was observed recently enough.
#include "behaviors.hpp"

#include <array>
#include <optional>
#include <string_view>
#include <type_traits>

#include <fmt/core.h>

namespace {

template <class Behavior>
void print_behavior() {
    fmt::print("{}\n", Behavior::name);
    if (!Behavior::description.empty()) fmt::print("  {}\n", Behavior::description);
    fmt::print("  postcondition  {}\n", Behavior::postcondition.text);
    Behavior::exceptions.for_each([](const auto& e) { fmt::print("  exception      {}\n", e.text); });
    if (Behavior::timeout != borg::no_timeout) fmt::print("  timeout        {} s\n", Behavior::timeout);
    [&]<class... Impl>(borg::type_list<Impl...>) {
        (
            [] {
                fmt::print("  implementation {}\n", Impl::name);
                Impl::children.for_each([](const auto& c) {
                    fmt::print("    child {:<16} {:<16} when {}{}\n", c.name, std::remove_cvref_t<decltype(c)>::behavior::name,
                               c.precondition.text, c.stop_on_exception ? "  (stops on exception)" : "");
                });
            }(),
            ...);
    }(typename Behavior::implementations{});
}

// A scripted memory: where the robot is, and when that was last observed.
struct scripted_memory {
    double now = 0;
    std::optional<robot::location> where;
    double written_at = 0;
    robot::goto_location_params parameters{};

    template <class Key>
    borg::maybe<borg::expr::condition_value_t<typename Key::type>> read() const {
        if constexpr (std::is_same_v<Key, robot::keys::locations>) {
            if (where) return borg::expr::known(*where);
        }
        return {};
    }
    template <class Key>
    bool fresh() const {
        return now - written_at <= Key::freshness;
    }
    const robot::goto_location_params& params() const { return parameters; }
};

}  // namespace

int main() {
    fmt::print("borg: the behaviors of config/behaviors.config\n\n");
    [&]<class... B>(borg::type_list<B...>) { ((print_behavior<B>(), fmt::print("\n")), ...); }(robot::behavior_list{});

    fmt::print("goto_location({{.location = kitchen}}): {}\n", robot::goto_location::postcondition.text);
    scripted_memory m;
    m.parameters = robot::ab.goto_location({.location = robot::location::kitchen}).params;
    struct step {
        double t;
        std::optional<robot::location> observed;
    };
    constexpr std::array<step, 5> script{{{0.0, std::nullopt},
                                          {1.0, robot::location::hallway},
                                          {2.0, robot::location::living_room},
                                          {3.0, robot::location::kitchen},
                                          {9.0, std::nullopt}}};
    bool reached = false;
    for (const auto& s : script) {
        m.now = s.t;
        if (s.observed) {
            m.where = s.observed;
            m.written_at = s.t;
        }
        const bool holds = robot::goto_location::postcondition.holds(m);
        fmt::print("  t={:.1f} s  locations={:<12} holds={}\n", s.t,
                   m.where ? borg::enum_name(*m.where) : std::string_view{"(never)"}, holds);
        if (holds && !reached) {
            reached = true;
            fmt::print("  goto_location reached the kitchen at t={:.1f} s\n", s.t);
        }
    }
    fmt::print("  (at t=9.0 s the last observation is older than the key's freshness of {} s: no longer 'now')\n",
               robot::keys::locations::freshness);
    return reached ? 0 : 1;
}
