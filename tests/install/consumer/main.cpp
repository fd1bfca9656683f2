// The install test's consumer: a project outside borg's tree that found the
// installed package with find_package(borg) and generated behaviors.hpp
// with borg_generate(). It prints one line that install_consumer.cmake checks:
//   consumer: <n> behaviors: <name> <name> ...; paint(green, front)
#include <cstdio>
#include <string_view>
#include <type_traits>

#include "behaviors.hpp"

namespace cb = consumer_behaviors;

// The catalog and the parameter structs, used as constant expressions.
constexpr auto paint_green = cb::ab.paint({.color = cb::color::green, .label = "front"});
constexpr auto switch_on_dim = cb::ab.switch_on({.brightness = 0.25});
constexpr cb::paint_params blue_params{.color = cb::color::blue};

static_assert(std::is_same_v<std::remove_const_t<decltype(paint_green)>, borg::behavior_spec<cb::paint>>);
static_assert(std::is_same_v<decltype(paint_green)::behavior::params_type, cb::paint_params>);
static_assert(std::is_same_v<decltype(cb::paint_params::color), cb::color>);
static_assert(std::is_same_v<decltype(cb::switch_on_params::brightness), double>);
static_assert(std::is_same_v<cb::keys::lamp_on::type, bool>);
static_assert(cb::keys::lamp_brightness::name == "lamp.brightness");
static_assert(cb::keys::lamp_brightness::freshness == 2.0);
static_assert(paint_green.params.color == cb::color::green);
static_assert(paint_green.params.label == std::string_view{"front"});
static_assert(switch_on_dim.params.brightness == 0.25);
static_assert(blue_params.label.size() == 0);
static_assert(cb::paint::timeout == 5.0);
static_assert(cb::paint::implementations::size == 1);
static_assert(borg::enum_name(cb::color::blue) == "blue");
static_assert(cb::behavior_list::size >= 2);

template <class... Behaviors>
void print_behaviors(borg::type_list<Behaviors...>) {
    std::printf("consumer: %zu behaviors:", sizeof...(Behaviors));
    ((std::printf(" %.*s", static_cast<int>(Behaviors::name.size()), Behaviors::name.data())), ...);
}

int main() {
    print_behaviors(cb::behavior_list{});
    const std::string_view color = borg::enum_name(paint_green.params.color);
    const std::string_view label = paint_green.params.label.view();
    std::printf("; paint(%.*s, %.*s)\n", static_cast<int>(color.size()), color.data(),
                static_cast<int>(label.size()), label.data());
    return 0;
}
