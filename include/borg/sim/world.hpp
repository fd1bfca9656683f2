// borg/sim/world.hpp - the simulator's world: walls, named places, objects
// and where the robot starts, read from a small text format.
//
//   borg::sim::world w;
//   if (const auto err = borg::sim::load_world_file("apartment.world", w)) {
//       std::fprintf(stderr, "apartment.world:%zu: %.*s\n", err.line, int(err.message.size()), err.message.data());
//   }
//
// The world file format. One statement a line; `#` starts a comment that
// runs to the end of the line (outside quotes); blank lines are ignored;
// words are separated by spaces or tabs. Lengths are metres, angles
// degrees (counter-clockwise), in one fixed world frame (x east, y north):
//
//   name NAME                  the world's name (optional, at most once)
//   start X Y [TH]             where the robot starts and its heading
//                              (optional, at most once; default 0 0 0)
//   wall X1 Y1 X2 Y2           a wall: the segment from (X1, Y1) to (X2, Y2)
//   box X1 Y1 X2 Y2            four walls around the axis-aligned rectangle
//                              with corners (X1, Y1) and (X2, Y2) (furniture)
//   location NAME X Y          a named place (a room, a spot to drive to)
//   object NAME X Y            a small object on the floor that the gripper
//                              can take (a cup); objects are not obstacles
//
// A NAME is one word, several words (`location living room 2.0 3.5`: every
// word between the keyword and the numbers, joined by single spaces), or
// text in double quotes (`object "red cup" 1 2`). Names are at most 31
// characters; location names and object names must each be unique.
// Numbers are decimal (`1`, `-0.25`, `3.5e-1`). Anything else is an error
// that names its line: an unknown keyword, a missing or extra number, a bad
// number, a name too long or repeated, a full table.
//
// Everything is stored inline (no allocation): at most max_walls walls
// (a box counts four), max_locations locations and max_objects objects.
// Nothing throws.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string_view>
#include <system_error>

#include "borg/sim/geometry.hpp"

namespace borg::sim {

/// A short name stored inline.
class name_text {
public:
    static constexpr std::size_t capacity = 31;

    constexpr name_text() noexcept = default;
    /// False (and the name left empty) if `s` is longer than capacity.
    constexpr bool assign(std::string_view s) noexcept {
        size_ = 0;
        if (s.size() > capacity) return false;
        for (const char c : s) chars_[size_++] = c;
        return true;
    }
    /// Appends; false (and nothing appended) if it would not fit.
    constexpr bool append(std::string_view s) noexcept {
        if (size_ + s.size() > capacity) return false;
        for (const char c : s) chars_[size_++] = c;
        return true;
    }
    [[nodiscard]] constexpr std::string_view view() const noexcept { return {chars_.data(), size_}; }
    [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
    constexpr operator std::string_view() const noexcept { return view(); }

private:
    std::array<char, capacity> chars_{};
    std::size_t size_ = 0;
};

struct location {
    name_text name;
    vec2 position{};
};

struct world_object {
    name_text name;
    vec2 position{};
};

class world {
public:
    static constexpr std::size_t max_walls = 512;
    static constexpr std::size_t max_locations = 64;
    static constexpr std::size_t max_objects = 64;

    [[nodiscard]] std::span<const segment> walls() const noexcept { return {walls_.data(), wall_count_}; }
    [[nodiscard]] std::span<const location> locations() const noexcept { return {locations_.data(), location_count_}; }
    [[nodiscard]] std::span<const world_object> objects() const noexcept { return {objects_.data(), object_count_}; }

    /// False if the table is full.
    bool add_wall(segment s) noexcept {
        if (wall_count_ == max_walls) return false;
        walls_[wall_count_++] = s;
        return true;
    }
    /// Four walls around the rectangle with corners a and b; false (and
    /// nothing added) if they do not fit.
    bool add_box(vec2 a, vec2 b) noexcept {
        if (max_walls - wall_count_ < 4) return false;
        add_wall({{a.x, a.y}, {b.x, a.y}});
        add_wall({{b.x, a.y}, {b.x, b.y}});
        add_wall({{b.x, b.y}, {a.x, b.y}});
        add_wall({{a.x, b.y}, {a.x, a.y}});
        return true;
    }
    /// False if the table is full, the name is too long or already taken.
    bool add_location(std::string_view name, vec2 p) noexcept {
        if (location_count_ == max_locations || find_location(name)) return false;
        location l;
        if (!l.name.assign(name)) return false;
        l.position = p;
        locations_[location_count_++] = l;
        return true;
    }
    bool add_object(std::string_view name, vec2 p) noexcept {
        if (object_count_ == max_objects || find_object(name)) return false;
        world_object o;
        if (!o.name.assign(name)) return false;
        o.position = p;
        objects_[object_count_++] = o;
        return true;
    }

    [[nodiscard]] const location* find_location(std::string_view name) const noexcept {
        for (const auto& l : locations()) {
            if (l.name.view() == name) return &l;
        }
        return nullptr;
    }
    [[nodiscard]] const world_object* find_object(std::string_view name) const noexcept {
        for (const auto& o : objects()) {
            if (o.name.view() == name) return &o;
        }
        return nullptr;
    }
    /// The index of an object in objects(), or -1.
    [[nodiscard]] int object_index(std::string_view name) const noexcept {
        for (std::size_t i = 0; i != object_count_; ++i) {
            if (objects_[i].name.view() == name) return static_cast<int>(i);
        }
        return -1;
    }

    /// Where the robot starts.
    pose2 start{};
    bool has_start = false;
    /// The world's name ("" if the file gives none).
    name_text name;

    void clear() noexcept { *this = world{}; }

private:
    std::array<segment, max_walls> walls_{};
    std::array<location, max_locations> locations_{};
    std::array<world_object, max_objects> objects_{};
    std::size_t wall_count_ = 0;
    std::size_t location_count_ = 0;
    std::size_t object_count_ = 0;
};

/// What went wrong reading a world: the line (1-based) and a fixed message.
/// Converts to true when there is an error.
struct world_error {
    std::size_t line = 0;
    std::string_view message{};

    [[nodiscard]] constexpr bool ok() const noexcept { return message.empty(); }
    constexpr explicit operator bool() const noexcept { return !message.empty(); }
};

namespace detail {

/// The words of one line, quotes and comments resolved.
struct world_words {
    static constexpr std::size_t capacity = 24;
    std::array<std::string_view, capacity> word{};
    std::array<bool, capacity> quoted{};
    std::size_t count = 0;
};

/// Splits a line; the message of what is wrong, or empty.
[[nodiscard]] constexpr std::string_view split_world_line(std::string_view line, world_words& out) noexcept {
    out.count = 0;
    std::size_t i = 0;
    const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
    while (i < line.size()) {
        const char c = line[i];
        if (space(c)) {
            ++i;
            continue;
        }
        if (c == '#') break;
        if (out.count == world_words::capacity) return "too many words on the line";
        if (c == '"') {
            const std::size_t end = line.find('"', i + 1);
            if (end == std::string_view::npos) return "a quote is not closed";
            out.word[out.count] = line.substr(i + 1, end - i - 1);
            out.quoted[out.count] = true;
            ++out.count;
            i = end + 1;
            if (i < line.size() && !space(line[i]) && line[i] != '#') return "a quote must be followed by a space";
            continue;
        }
        std::size_t end = i;
        while (end < line.size() && !space(line[end]) && line[end] != '#' && line[end] != '"') ++end;
        out.word[out.count] = line.substr(i, end - i);
        out.quoted[out.count] = false;
        ++out.count;
        i = end;
    }
    return {};
}

[[nodiscard]] inline bool parse_number(std::string_view s, double& out) noexcept {
    if (s.empty()) return false;
    const char* first = s.data();
    const char* last = s.data() + s.size();
    if (*first == '+') ++first;  // from_chars refuses a leading '+'
    if (first == last) return false;
    double v = 0;
    const auto [ptr, ec] = std::from_chars(first, last, v, std::chars_format::general);
    if (ec != std::errc{} || ptr != last || !std::isfinite(v)) return false;
    out = v;
    return true;
}

/// The numbers in words[first, first + n).
[[nodiscard]] inline bool parse_numbers(const world_words& w, std::size_t first, std::size_t n, double* out) noexcept {
    for (std::size_t i = 0; i != n; ++i) {
        if (w.quoted[first + i] || !parse_number(w.word[first + i], out[i])) return false;
    }
    return true;
}

/// A NAME made of words[1, end): one quoted word, or plain words joined by spaces.
[[nodiscard]] constexpr std::string_view join_name(const world_words& w, std::size_t end, name_text& out) noexcept {
    if (end <= 1) return "a name is missing";
    if (w.quoted[1]) {
        if (end != 2) return "a quoted name must be the only name word";
        if (w.word[1].empty()) return "a name is empty";
        if (!out.assign(w.word[1])) return "a name is longer than 31 characters";
        return {};
    }
    out.assign({});
    for (std::size_t i = 1; i != end; ++i) {
        if (w.quoted[i]) return "a quoted name must be the only name word";
        if (i != 1 && !out.append(" ")) return "a name is longer than 31 characters";
        if (!out.append(w.word[i])) return "a name is longer than 31 characters";
    }
    return {};
}

}  // namespace detail

/// Reads one line of a world file into `w`; `line` is its number, for the error.
[[nodiscard]] inline world_error parse_world_line(world& w, std::string_view text, std::size_t line) noexcept {
    detail::world_words words;
    if (const auto m = detail::split_world_line(text, words); !m.empty()) return {line, m};
    if (words.count == 0) return {};
    const auto fail = [line](std::string_view m) { return world_error{line, m}; };
    if (words.quoted[0]) return fail("a line must start with a keyword, not a quote");
    const std::string_view key = words.word[0];
    double n[4]{};

    if (key == "wall" || key == "box") {
        if (words.count != 5) return fail(key == "wall" ? "'wall' takes 4 numbers: X1 Y1 X2 Y2"
                                                        : "'box' takes 4 numbers: X1 Y1 X2 Y2");
        if (!detail::parse_numbers(words, 1, 4, n)) return fail("a coordinate is not a number");
        if (key == "wall") {
            if (n[0] == n[2] && n[1] == n[3]) return fail("a wall has no length");
            if (!w.add_wall({{n[0], n[1]}, {n[2], n[3]}})) return fail("too many walls");
        } else {
            if (n[0] == n[2] || n[1] == n[3]) return fail("a box has no area");
            if (!w.add_box({n[0], n[1]}, {n[2], n[3]})) return fail("too many walls");
        }
        return {};
    }
    if (key == "start") {
        if (words.count != 3 && words.count != 4) return fail("'start' takes X Y and an optional heading TH (degrees)");
        if (!detail::parse_numbers(words, 1, words.count - 1, n)) return fail("a coordinate is not a number");
        if (w.has_start) return fail("'start' is given twice");
        w.start = {n[0], n[1], words.count == 4 ? normalize_angle(n[2] * deg_to_rad) : 0.0};
        w.has_start = true;
        return {};
    }
    if (key == "location" || key == "object") {
        if (words.count < 4) return fail(key == "location" ? "'location' takes NAME X Y" : "'object' takes NAME X Y");
        if (!detail::parse_numbers(words, words.count - 2, 2, n)) return fail("a coordinate is not a number");
        name_text name;
        if (const auto m = detail::join_name(words, words.count - 2, name); !m.empty()) return fail(m);
        if (key == "location") {
            if (w.find_location(name)) return fail("a location of that name exists already");
            if (!w.add_location(name, {n[0], n[1]})) return fail("too many locations");
        } else {
            if (w.find_object(name)) return fail("an object of that name exists already");
            if (!w.add_object(name, {n[0], n[1]})) return fail("too many objects");
        }
        return {};
    }
    if (key == "name") {
        if (words.count < 2) return fail("'name' takes a NAME");
        if (!w.name.empty()) return fail("'name' is given twice");
        name_text name;
        if (const auto m = detail::join_name(words, words.count, name); !m.empty()) return fail(m);
        w.name = name;
        return {};
    }
    return fail("unknown keyword (expected name, start, wall, box, location or object)");
}

/// Reads a whole world file's text into `w` (which is cleared first).
[[nodiscard]] inline world_error parse_world(std::string_view text, world& w) noexcept {
    w.clear();
    std::size_t line = 1;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        const std::string_view one = text.substr(0, end);
        if (const auto e = parse_world_line(w, one, line)) return e;
        if (end == std::string_view::npos) break;
        text.remove_prefix(end + 1);
        ++line;
    }
    return {};
}

/// Reads a world file into `w` (cleared first). Lines may be at most 1000
/// characters. Line 0 in the error means the file could not be opened.
[[nodiscard]] inline world_error load_world_file(const char* path, world& w) noexcept {
    w.clear();
    std::FILE* f = std::fopen(path, "rb");
    if (!f) return {0, "cannot open the file"};
    constexpr std::size_t max_line = 1000;
    std::array<char, max_line> buf{};
    std::size_t len = 0;
    std::size_t line = 1;
    world_error result{};
    bool too_long = false;
    for (;;) {
        const int c = std::fgetc(f);
        if (c == EOF || c == '\n') {
            if (too_long) {
                result = {line, "the line is longer than 1000 characters"};
                break;
            }
            if (const auto e = parse_world_line(w, {buf.data(), len}, line)) {
                result = e;
                break;
            }
            if (c == EOF) break;
            len = 0;
            ++line;
            continue;
        }
        if (c == 0) {
            result = {line, "the line holds a NUL byte"};
            break;
        }
        if (len == max_line) {
            too_long = true;
        } else {
            buf[len++] = static_cast<char>(c);
        }
    }
    if (result.ok() && std::ferror(f)) result = {line, "error reading the file"};
    std::fclose(f);
    return result;
}

}  // namespace borg::sim
