// The world file format: every statement, names of several words and in
// quotes, comments, the errors and their line numbers, and the shipped
// apartment world.
#include <cmath>
#include <numbers>
#include <cstdio>
#include <string>

#include <doctest/doctest.h>

#include "borg/sim/geometry.hpp"
#include "borg/sim/world.hpp"

namespace sim = borg::sim;

namespace {

sim::world_error parse(std::string_view text) {
    static sim::world w;
    return sim::parse_world(text, w);
}

}  // namespace

TEST_CASE("world: every statement") {
    sim::world w;
    const auto err = sim::parse_world(R"(# a test world
name test flat
start 1.5 -2 90      # facing north

wall 0 0 4 0
box 1 1 2 3
location kitchen 3.0 1.5
location living room 2 +2.5e0
location "front door" 0 0.5
object cup 1.2 0.4
object "red cup" -1 -1
)",
                                      w);
    REQUIRE_MESSAGE(err.ok(), err.line, ": ", err.message);
    CHECK(w.name.view() == "test flat");
    CHECK(w.has_start);
    CHECK(w.start.x == 1.5);
    CHECK(w.start.y == -2);
    CHECK(w.start.th == doctest::Approx(std::numbers::pi / 2));
    REQUIRE(w.walls().size() == 5);
    CHECK(w.walls()[0] == sim::segment{{0, 0}, {4, 0}});
    // The box: four walls around it.
    CHECK(w.walls()[1] == sim::segment{{1, 1}, {2, 1}});
    CHECK(w.walls()[3] == sim::segment{{2, 3}, {1, 3}});
    REQUIRE(w.locations().size() == 3);
    CHECK(w.find_location("kitchen")->position == sim::vec2{3.0, 1.5});
    CHECK(w.find_location("living room")->position == sim::vec2{2, 2.5});
    CHECK(w.find_location("front door")->position == sim::vec2{0, 0.5});
    CHECK(w.find_location("bathroom") == nullptr);
    REQUIRE(w.objects().size() == 2);
    CHECK(w.find_object("cup")->position == sim::vec2{1.2, 0.4});
    CHECK(w.object_index("red cup") == 1);
    CHECK(w.object_index("plate") == -1);
}

TEST_CASE("world: defaults, blank lines, comments, CRLF") {
    sim::world w;
    REQUIRE(sim::parse_world("\r\n   \n# only a comment\nwall 0 0 1 1\r\n\twall 1 1 2 2 # tail\n", w).ok());
    CHECK(w.walls().size() == 2);
    CHECK_FALSE(w.has_start);
    CHECK(w.start == sim::pose2{});
    CHECK(w.name.empty());
    CHECK(sim::parse_world("", w).ok());
    CHECK(w.walls().empty());
    CHECK(sim::parse_world("start 1 2", w).ok());
    CHECK(w.start == sim::pose2{1, 2, 0});
    // A heading is kept in (-pi, pi].
    CHECK(sim::parse_world("start 0 0 270", w).ok());
    CHECK(w.start.th == doctest::Approx(-std::numbers::pi / 2));
}

TEST_CASE("world: errors name their line") {
    struct bad {
        const char* text;
        std::size_t line;
        const char* message_part;
    };
    const bad cases[] = {
        {"wall 0 0 1 1\nwal 0 0 1 1\n", 2, "unknown keyword"},
        {"wall 0 0 1\n", 1, "4 numbers"},
        {"wall 0 0 1 1 1\n", 1, "4 numbers"},
        {"wall 0 0 x 1\n", 1, "not a number"},
        {"wall 0 0 1e999 1\n", 1, "not a number"},
        {"wall 0 0 nan 1\n", 1, "not a number"},
        {"wall 1 1 1 1\n", 1, "no length"},
        {"box 0 0 0 1\n", 1, "no area"},
        {"\n\nstart 0 0\nstart 1 1\n", 4, "twice"},
        {"start 0\n", 1, "'start' takes"},
        {"start 0 0 0 0\n", 1, "'start' takes"},
        {"location kitchen 1\n", 1, "'location' takes"},
        {"location 1 2\n", 1, "'location' takes"},
        {"location kitchen 1 2\nlocation kitchen 3 4\n", 2, "exists already"},
        {"object cup 1 2\nobject cup 3 4\n", 2, "exists already"},
        {"location abcdefghijklmnopqrstuvwxyz0123456 1 2\n", 1, "longer than 31"},
        {"location \"living room 1 2\n", 1, "not closed"},
        {"location \"living\" room 1 2\n", 1, "quoted name"},
        {"location \"\" 1 2\n", 1, "empty"},
        {"object cup \"1\" 2\n", 1, "not a number"},
        {"\"wall\" 0 0 1 1\n", 1, "keyword"},
        {"name a\nname b\n", 2, "twice"},
    };
    for (const auto& c : cases) {
        CAPTURE(c.text);
        const auto e = parse(c.text);
        CHECK_FALSE(e.ok());
        CHECK(e.line == c.line);
        CHECK(e.message.find(c.message_part) != std::string_view::npos);
    }
}

TEST_CASE("world: tables are bounded") {
    static sim::world w;
    std::string text;
    for (std::size_t i = 0; i != sim::world::max_walls; ++i) text += "wall 0 0 1 " + std::to_string(i + 1) + "\n";
    REQUIRE(sim::parse_world(text, w).ok());
    CHECK(w.walls().size() == sim::world::max_walls);
    const auto e = sim::parse_world(text + "wall 0 0 2 2\n", w);
    CHECK(e.line == sim::world::max_walls + 1);
    CHECK(e.message == "too many walls");
    text.clear();
    for (std::size_t i = 0; i != sim::world::max_objects + 1; ++i) text += "object o" + std::to_string(i) + " 0 0\n";
    CHECK(sim::parse_world(text, w).message == "too many objects");
}

TEST_CASE("world: a file, and a file that is not there") {
    static sim::world w;
    const std::string path = "test_world_tmp.world";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    REQUIRE(f);
    std::fputs("location hallway 1 1\nobject cup 2 2\nbogus\n", f);
    std::fclose(f);
    const auto e = sim::load_world_file(path.c_str(), w);
    CHECK(e.line == 3);
    CHECK(w.find_location("hallway"));
    f = std::fopen(path.c_str(), "wb");
    REQUIRE(f);
    std::fputs("wall 0 0 1 0\nwall 1 0 1 1", f);  // no newline at the end
    std::fclose(f);
    CHECK(sim::load_world_file(path.c_str(), w).ok());
    CHECK(w.walls().size() == 2);
    f = std::fopen(path.c_str(), "wb");
    REQUIRE(f);
    std::fputs("wall 0 0 1 0\n", f);
    std::fputs(std::string(1200, ' ').c_str(), f);
    std::fclose(f);
    CHECK(sim::load_world_file(path.c_str(), w).message.find("longer") != std::string_view::npos);
    std::remove(path.c_str());

    const auto missing = sim::load_world_file("no/such/file.world", w);
    CHECK(missing.line == 0);
    CHECK_FALSE(missing.ok());
}

TEST_CASE("world: the shipped apartment") {
    static sim::world w;
    const auto e = sim::load_world_file(BORG_SIM_WORLDS_DIR "/apartment.world", w);
    REQUIRE_MESSAGE(e.ok(), e.line, ": ", e.message);
    CHECK(w.name.view() == "apartment");
    for (const char* place : {"kitchen", "living room", "hallway", "table"}) {
        CAPTURE(place);
        const auto* l = w.find_location(place);
        REQUIRE(l);
        // The robot (radius 0.25 m) fits there.
        for (const auto& s : w.walls()) CHECK(sim::distance(s, l->position) > 0.3);
    }
    REQUIRE(w.find_object("cup"));
    CHECK(w.walls().size() >= 10);
    for (const auto& s : w.walls()) CHECK(sim::distance(s, w.start.position()) > 0.3);
}
