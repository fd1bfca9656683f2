// The types conditions are built on: borg::string, borg::fixed_string,
// enumeration names, and looking a memory key up by name.
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include <doctest/doctest.h>

#include "test_schema.hpp"

using namespace test;

// ---------------------------------------------------------------- borg::string

TEST_CASE("borg::string: capacity, size, text") {
    using s16 = borg::string<16>;
    static_assert(s16::capacity() == 16);
    static_assert(borg::string<0>::capacity() == 0);
    static_assert(borg::is_borg_string_v<s16>);
    static_assert(!borg::is_borg_string_v<std::string_view>);
    static_assert(!borg::is_borg_string_v<std::string>);

    constexpr s16 empty;
    static_assert(empty.size() == 0);
    static_assert(empty.view().empty());
    static_assert(empty == "");

    constexpr s16 cup = "cup";
    static_assert(cup.size() == 3);
    static_assert(cup.view() == "cup");
    static_assert(cup == "cup");
    static_assert(cup != "cups");
    static_assert("cup" == cup);
    static_assert(cup == std::string_view{"cup"});
    static_assert(std::string_view{cup} == "cup");

    constexpr borg::string<3> full = "abc";  // exactly the capacity
    static_assert(full.size() == 3);
    static_assert(full == "abc");

    CHECK(std::string_view{cup.c_str()} == "cup");
    CHECK(cup.c_str()[3] == '\0');
    CHECK(std::string{cup.view()} == "cup");
}

TEST_CASE("borg::string: equality across capacities and with other strings") {
    const borg::string<4> a = "cup";
    const borg::string<16> b = "cup";
    const borg::string<16> c = "mug";
    CHECK(a == b);
    CHECK(b == a);
    CHECK(b != c);
    CHECK(a != c);
    CHECK(b == b);
    CHECK(a == "cup");
    CHECK("cup" == a);
    CHECK(a == std::string{"cup"});
    CHECK(a != std::string_view{"cu"});
}

TEST_CASE("borg::string: assign refuses an over-long text and keeps the old one") {
    borg::string<5> s = "abc";
    CHECK(s.assign("hello"));  // exactly fits
    CHECK(s == "hello");
    CHECK(s.size() == 5);

    CHECK_FALSE(s.assign("hello!"));
    CHECK(s == "hello");
    CHECK(s.size() == 5);
    CHECK(std::string_view{s.c_str()} == "hello");

    CHECK(s.assign("hi"));
    CHECK(s == "hi");
    CHECK(std::string_view{s.c_str()} == "hi");  // nothing of "hello" left after the NUL
    CHECK(s.c_str()[2] == '\0');

    const std::string long_text(100, 'x');
    CHECK_FALSE(s.assign(long_text));
    CHECK(s == "hi");

    CHECK(s.assign(""));
    CHECK(s.size() == 0);

    borg::string<0> none;
    CHECK(none.assign(""));
    CHECK_FALSE(none.assign("a"));
    CHECK(none.size() == 0);

    // assign is constexpr.
    constexpr auto refused = [] {
        borg::string<3> t = "abc";
        const bool ok = t.assign("abcd");
        return !ok && t == "abc";
    }();
    static_assert(refused);
}

TEST_CASE("borg::string as a memory value is a string in conditions") {
    environment env;
    borg::string<16> observed = "bottle";
    env.write<keys::label>(observed.view());
    CHECK(holds(mem::label == "bottle", env));
    CHECK(holds(mem::label != "cup", env));
}

// ---------------------------------------------------------------- fixed_string

TEST_CASE("borg::fixed_string") {
    constexpr borg::fixed_string grab{"grab"};
    static_assert(std::is_same_v<std::remove_const_t<decltype(grab)>, borg::fixed_string<4>>);
    static_assert(grab.size() == 4);
    static_assert(grab.view() == "grab");
    static_assert(grab == borg::fixed_string{"grab"});
    static_assert(!(grab == borg::fixed_string{"grabs"}));
    static_assert(!(grab == borg::fixed_string{"gram"}));
    static_assert(std::string_view{grab} == "grab");
    static_assert(borg::fixed_string{""}.size() == 0);
    CHECK(grab.chars[4] == '\0');
}

// ---------------------------------------------------------------- enumerations

TEST_CASE("enum_name and enum_from_name use enumeration_traits") {
    static_assert(borg::declared_enumeration<location>);
    static_assert(!borg::declared_enumeration<undeclared_colour>);
    static_assert(!borg::declared_enumeration<int>);
    static_assert(borg::enumeration_traits<location>::name == "location");

    static_assert(borg::enum_name(location::kitchen) == "kitchen");
    static_assert(borg::enum_name(location::living_room) == "living room");
    static_assert(borg::enum_name(location::hallway) == "hallway");
    static_assert(borg::enum_name(static_cast<location>(3)) == "<invalid>");
    static_assert(borg::enum_name(static_cast<location>(255)) == "<invalid>");

    static_assert(borg::enum_from_name<location>("kitchen") == location::kitchen);
    static_assert(borg::enum_from_name<location>("living room") == location::living_room);
    static_assert(borg::enum_from_name<location>("hallway") == location::hallway);
    static_assert(!borg::enum_from_name<location>("garage").has_value());
    static_assert(!borg::enum_from_name<location>("living_room").has_value());  // the name as written
    static_assert(!borg::enum_from_name<location>("").has_value());
    static_assert(!borg::enum_from_name<location>("Kitchen").has_value());

    for (const auto name : borg::enumeration_traits<location>::names) {
        const std::optional<location> e = borg::enum_from_name<location>(name);
        REQUIRE(e.has_value());
        CHECK(borg::enum_name(*e) == name);
    }
}

// ---------------------------------------------------------------- the schema

TEST_CASE("key declarations and the schema") {
    static_assert(borg::memory_key_declaration<keys::holding>);
    static_assert(borg::memory_key_declaration<keys::label>);
    static_assert(borg::memory_key_declaration<keys::place>);
    static_assert(borg::memory_key_declaration<keys::joints>);
    static_assert(!borg::memory_key_declaration<int>);
    static_assert(!borg::memory_key_declaration<params>);
    static_assert(borg::memory_schema<schema>);
    static_assert(!borg::memory_schema<int>);
    static_assert(schema::keys::size == 7);
    CHECK(keys::visible::freshness == 0.3);
}

TEST_CASE("find_key_t and key_named_t look a key up by its name") {
    static_assert(std::is_same_v<borg::find_key_t<schema, "cup.holding">, keys::holding>);
    static_assert(std::is_same_v<borg::find_key_t<schema, "cup.count">, keys::count>);
    static_assert(std::is_same_v<borg::find_key_t<schema, "robot.battery">, keys::battery>);
    static_assert(std::is_same_v<borg::find_key_t<schema, "cup.label">, keys::label>);
    static_assert(std::is_same_v<borg::find_key_t<schema, "robot.place">, keys::place>);
    static_assert(std::is_same_v<borg::find_key_t<schema, "cup.visible">, keys::visible>);
    static_assert(std::is_same_v<borg::find_key_t<schema, "arm.joints">, keys::joints>);
    // Not declared, a prefix, a longer name, the C++ spelling: none.
    static_assert(std::is_void_v<borg::find_key_t<schema, "cup.weight">>);
    static_assert(std::is_void_v<borg::find_key_t<schema, "cup">>);
    static_assert(std::is_void_v<borg::find_key_t<schema, "cup.holdings">>);
    static_assert(std::is_void_v<borg::find_key_t<schema, "cup_holding">>);
    static_assert(std::is_void_v<borg::find_key_t<schema, "">>);

    static_assert(std::is_same_v<borg::key_named_t<schema, "cup.visible">, keys::visible>);
    static_assert(std::is_same_v<borg::key_named_t<schema, "arm.joints">, keys::joints>);

    // The key found is usable in a condition.
    environment env;
    env.write<keys::visible>(true);
    CHECK(holds(borg::key<borg::key_named_t<schema, "cup.visible">> == true, env));
}
