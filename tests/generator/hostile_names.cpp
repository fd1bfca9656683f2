// The header of hostile_names.config: names next to macros, keywords,
// namespaces and the header's own names, and descriptions with every awkward
// character, compile warning-free after the headers that define those
// macros, and mean what the config says. hostile_names.cmake builds this
// with g++ and clang in several -std modes and runs it.
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cwchar>
#include <netdb.h>
#include <sys/stat.h>

#include "hostile_names.hpp"

#include <borg/executive.hpp>

#include <string_view>
#include <type_traits>

// Implementations that do nothing: the graph is only started and ticked.
struct hostile::std_impl {
    void update(auto&) {}
};
struct hostile::EOF_ {
    void update(auto&) {}
};
struct hostile::linux_1 {
    void update(auto&) {}
};
struct hostile::boost_impl {
    void update(auto&) {}
};
struct hostile::linux_x_1 {
    void update(auto&) {}
};
struct hostile::errno__1 {};
struct hostile::main_1 {};

namespace {

// Enumeration members: keywords and macros get a trailing '_', the others
// keep their names; the names as written are kept for reflection.
static_assert(static_cast<int>(hostile::color::NULL_) == 0);
static_assert(static_cast<int>(hostile::color::linux_) == 1);
static_assert(static_cast<int>(hostile::color::class_) == 2);
static_assert(static_cast<int>(hostile::color::living_room) == 3);
static_assert(static_cast<int>(hostile::color::_1st) == 4);
static_assert(static_cast<int>(hostile::color::typeof_) == 5);
static_assert(static_cast<int>(hostile::color::EOF_) == 6);
static_assert(static_cast<int>(hostile::color::std) == 7);
static_assert(static_cast<int>(hostile::color::i386_) == 11);
static_assert(static_cast<int>(hostile::color::na_ve) == 13);
static_assert(static_cast<int>(hostile::color::say_hi_) == 14);
static_assert(static_cast<int>(hostile::color::north_east) == 15);
static_assert(static_cast<int>(hostile::color::Up) == 16);
static_assert(borg::enumeration_traits<hostile::color>::names[13] == "na\xC3\xAFve");
static_assert(borg::enumeration_traits<hostile::color>::names[0] == "NULL");
static_assert(borg::enumeration_traits<hostile::color>::names[1] == "linux");
static_assert(borg::enumeration_traits<hostile::timeout>::names[0] == "short");

// Memory keys named like a behavior's keys, and a bare dotted key.
static_assert(hostile::keys::timeout::name == "timeout");
static_assert(std::is_same_v<hostile::keys::timeout::type, double>);
static_assert(hostile::keys::robot_type::name == "robot.type");
static_assert(std::is_same_v<hostile::keys::robot_type::type, std::int64_t>);
static_assert(hostile::keys::std_::freshness == 0.5);
static_assert(hostile::keys::params::freshness == 2.0);

// Free text keeps every byte, a NUL and a direction control among them.
constexpr std::string_view type_description = hostile::type_::description;
static_assert(type_description.find(std::string_view("a NUL \0 inside", 14)) != std::string_view::npos);
static_assert(type_description.find("a lone \r return") != std::string_view::npos);
static_assert(type_description.find("C:\\\n") != std::string_view::npos);
static_assert(type_description.find("\xE2\x80\xAE here") != std::string_view::npos);
static_assert(type_description.find("caf\xC3\xA9 \xE2\x98\x95") != std::string_view::npos);
static_assert(hostile::std_::description == "ends in a backslash\\");
static_assert(hostile::boost_impl_declaration::description == "line one\r\nline two\\");
static_assert(hostile::linux_x::description == "\n\nleading and trailing blank lines\n\n");
static_assert(hostile::type__params{}.params.size() == 6);  // "a\0b??/"
static_assert(hostile::type__params{}.name.view() == "C:\\");
static_assert(hostile::std__params{}.type_.view() == "\xE2\x80\xAE\?\?=");
static_assert(hostile::type__params{}.index == hostile::color::NULL_);

// The children as values.
static_assert(std::is_same_v<std::remove_const_t<decltype(hostile::children::boost_impl::grab)>,
                             borg::expr::child_ref<"grab">>);
static_assert(std::is_same_v<std::remove_const_t<decltype(hostile::children::boost_impl::index)>,
                             borg::expr::child_ref<"index">>);
static_assert(std::is_same_v<decltype(hostile::children::boost_impl::name.finished()),
                             decltype(borg::child<"name">.finished())>);

struct body {};

}  // namespace

int main() {
    body b;
    static borg::executive<hostile::std_, body> exec{b};
    exec.start();
    auto& m = exec.memory();
    m.write<hostile::keys::linux_x>(hostile::unix_flavor::gnu, 0.0);
    m.write<hostile::keys::robot_type>(3, 0.0);
    for (int i = 0; i != 5; ++i) exec.tick(0.1 * i);
    // grab (type_) runs until its postcondition holds; name started after it
    // only if grab finished, which it cannot have: a.name was never written.
    const auto grab = exec.find("std_/grab");
    const auto name = exec.find("std_/name");
    if (!grab || !name) return 1;
    if (grab->status != borg::status::running) return 2;
    if (name->status != borg::status::idle) return 3;
    if (exec.status() != borg::status::running) return 4;
    std::puts("hostile_names: the header compiles and its graph runs");
    return 0;
}
