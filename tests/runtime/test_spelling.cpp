// The spelling without `.template` and the one with it do the same:
//   ctx.child(rt::children::param_parent_1::reach)   ctx.template child<"reach">()
//   ctx.child(borg::child<"reach">)                  (the constant's type, spelt out)
//   ctx.set_params(rt::children::param_parent_1::reach, p)
//                                                    ctx.template set_params<"reach">(p)
//   m.write(rt::mem::level, v, t)              m.template write<rt::keys::level>(v, t)
//   m.value(rt::mem::level)                    m.template value<rt::keys::level>()
//   m.written_at(rt::mem::level)               m.template written_at<rt::keys::level>()
//   exec.selector(rt::learner{})               exec.template selector<rt::learner>()
// Every call here is in a template (a generic lambda or an implementation's
// update(Ctx&)), where the old spelling needs `.template`.
#include "implementations.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

#include <doctest/doctest.h>

namespace {

using memory_type = typename rtt::logged_executive<rt::fresh_wait>::memory_type;

/// What one memory holds of the keys the writers below write.
struct memory_view {
    std::optional<std::int64_t> level;
    std::optional<double> speed;
    std::optional<bool> bump;
    std::optional<rt::location> locations;
    double level_at = 0, speed_at = 0, bump_at = 0, locations_at = 0;
    std::size_t refused = 0;
    borg::write_status nan_write = borg::write_status::ok;
    friend bool operator==(const memory_view&, const memory_view&) = default;
};

// The same writes, in each spelling (templates, as an update(auto& ctx) is).
constexpr auto write_new = [](auto& m) {
    m.set_now(3.0);
    CHECK(m.write(rt::mem::level, 7, 1.0) == borg::write_status::ok);
    CHECK(m.write(rt::keys::speed{}, 0.5, 2.0) == borg::write_status::ok);  // a declaration's object
    CHECK(m.write(borg::key<rt::keys::bump>, true) == borg::write_status::ok);  // at now()
    CHECK(m.write(rt::mem::locations, rt::location::hallway) == borg::write_status::ok);
    return m.write(rt::mem::speed, std::numeric_limits<double>::quiet_NaN(), 4.0);
};
constexpr auto write_old = [](auto& m) {
    m.set_now(3.0);
    CHECK(m.template write<rt::keys::level>(7, 1.0) == borg::write_status::ok);
    CHECK(m.template write<"speed">(0.5, 2.0) == borg::write_status::ok);
    CHECK(m.template write<rt::keys::bump>(true) == borg::write_status::ok);
    CHECK(m.template write<rt::keys::locations>(rt::location::hallway) == borg::write_status::ok);
    return m.template write<rt::keys::speed>(std::numeric_limits<double>::quiet_NaN(), 4.0);
};

constexpr auto read_new = [](const auto& m) {
    return memory_view{m.value(rt::mem::level),          m.value(rt::keys::speed{}),
                       m.value(borg::key<rt::keys::bump>), m.value(rt::mem::locations),
                       m.written_at(rt::mem::level),     m.written_at(rt::keys::speed{}),
                       m.written_at(rt::mem::bump),      m.written_at(rt::mem::locations),
                       m.refused_writes(),               m.last_refusal()};
};
constexpr auto read_old = [](const auto& m) {
    return memory_view{m.template value<rt::keys::level>(),        m.template value<"speed">(),
                       m.template value<rt::keys::bump>(),         m.template value<rt::keys::locations>(),
                       m.template written_at<rt::keys::level>(),   m.template written_at<"speed">(),
                       m.template written_at<rt::keys::bump>(),    m.template written_at<rt::keys::locations>(),
                       m.refused_writes(),                         m.last_refusal()};
};

}  // namespace

TEST_CASE("memory: write, value and written_at by the key's constant are the calls by template argument") {
    memory_type by_new, by_old;
    const borg::write_status refused_new = write_new(by_new);
    const borg::write_status refused_old = write_old(by_old);
    CHECK(refused_new == borg::write_status::refused_nan);  // a NaN is refused in both spellings
    CHECK(refused_old == borg::write_status::refused_nan);

    const memory_view expected{7, 0.5, true, rt::location::hallway, 1.0, 2.0, 3.0, 3.0, 1,
                               borg::write_status::refused_nan};
    // each memory read in each spelling: all four agree, and hold what was written
    CHECK(read_new(by_new) == expected);
    CHECK(read_old(by_new) == expected);
    CHECK(read_new(by_old) == expected);
    CHECK(read_old(by_old) == expected);

    // a key never written: nothing, at borg::never, in both spellings
    const memory_type fresh;
    CHECK_FALSE(fresh.value(rt::mem::count).has_value());
    CHECK(fresh.written_at(rt::mem::count) == borg::never);
    CHECK(fresh.written_at<"count">() == borg::never);

    // the same types and the same guarantees
    static_assert(std::is_same_v<decltype(by_new.value(rt::mem::level)), decltype(by_new.value<rt::keys::level>())>);
    static_assert(std::is_same_v<decltype(by_new.value(rt::keys::seen{})), std::optional<bool>>);
    static_assert(noexcept(by_new.write(rt::mem::level, 1, 0.0)) && noexcept(by_new.write(rt::mem::level, 1)));
    static_assert(noexcept(by_new.value(rt::mem::level)) && noexcept(by_new.written_at(rt::mem::level)));
    static_assert(borg::memory_key_argument<decltype(rt::mem::level)>);
    static_assert(borg::memory_key_argument<rt::keys::level>);
    static_assert(!borg::memory_key_argument<int> && !borg::memory_key_argument<decltype(borg::child<"reach">)>);
    static_assert(std::is_same_v<borg::key_of_argument_t<decltype(rt::mem::level)>, rt::keys::level>);
}

TEST_CASE("memory: a write by the key's constant updates m.wasever's latches as one by template argument") {
    for (const bool old_spelling : {false, true}) {
        CAPTURE(old_spelling);
        rtt::reset();
        rtt::logged_executive<rt::latch_wait> exec;  // m.wasever(bump == true)
        exec.start();
        exec.tick(0.0);
        auto write = [&](auto& m, bool v, double t) {
            if (old_spelling) m.template write<rt::keys::bump>(v, t);
            else m.write(rt::mem::bump, v, t);
        };
        write(exec.memory(), true, 0.1);
        write(exec.memory(), false, 0.2);  // true only between two ticks: the latch still counts it
        exec.tick(0.3);
        CHECK(exec.status() == borg::status::finished);
    }
}

TEST_CASE("ctx.child(children::impl::name) and ctx.set_params(child, params) as the .template spellings") {
    for (const bool old_spelling : {false, true}) {
        CAPTURE(old_spelling);
        SUBCASE("set_params through the handle and through the context") {
            rtt::reset();
            rtt::ctl.old_spelling = old_spelling;
            rtt::logged_executive<rt::param_parent> exec;
            exec.memory().write(rt::mem::level, 5, 0.0);
            exec.start();
            exec.tick(0.0);
            CHECK(rtt::ctl.target_seen == 10);
            rtt::ctl.new_target = 7;
            exec.tick(0.1);
            CHECK(rtt::ctl.target_seen == 7);
            rtt::ctl.new_target_by_name = 4;  // ctx.set_params(rt::children::param_parent_1::reach, {.target = 4})
            exec.tick(0.2);
            CHECK(rtt::ctl.target_seen == 4);
            CHECK(exec.find("param_parent/reach")->status == borg::status::running);
            exec.tick(0.3);
            CHECK(exec.find("param_parent/reach")->status == borg::status::finished);  // 5 >= 4
        }
        SUBCASE("two children of one behavior: each handle reaches its own") {
            rtt::reset();
            rtt::ctl.old_spelling = old_spelling;
            rtt::logged_executive<rt::pair_parent> exec;
            exec.start();
            exec.tick(0.0);
            CHECK(rtt::ctl.low_target == 3);
            CHECK(rtt::ctl.high_target == 8);
            exec.memory().write(rt::mem::level, 5, 1.0);
            exec.tick(1.0);
            CHECK(rtt::ctl.low_status == borg::status::finished);
            CHECK(rtt::ctl.high_status == borg::status::running);
        }
        SUBCASE("restart() and stop_in_case_of_exception(true) through the handle") {
            rtt::reset();
            rtt::ctl.old_spelling = old_spelling;
            rtt::logged_executive<rt::once_parent> exec;
            exec.start();
            exec.tick(0.0);
            rtt::ctl.restart_by_handle = true;
            exec.tick(1.0);
            CHECK(rtt::count("stop once (restarted)") == 1);
            CHECK(exec.find("once_parent/once")->status == borg::status::idle);

            rtt::logged_executive<rt::exc_parent> exc;
            rtt::ctl.ask_stop = true;
            exc.start();
            exc.tick(0.0);
            exc.memory().write(rt::mem::boom, true, 1.0);
            exc.tick(1.0);
            CHECK(exc.find("exc_parent/asked")->status == borg::status::stopped);
        }
    }
}

TEST_CASE("the generated child constants are borg::child<name>") {
    static_assert(std::is_same_v<decltype(rt::children::param_parent_1::reach), const borg::expr::child_ref<"reach">>);
    static_assert(std::is_same_v<decltype(rt::children::pair_parent_1::low), decltype(borg::child<"low">)>);
    CHECK(std::is_empty_v<borg::expr::child_ref<"reach">>);
}

TEST_CASE("exec.selector(behavior{}) is exec.selector<behavior>()") {
    rtt::logged_executive<rt::learn_parent> exec;
    auto by_object = [](auto& e) -> auto& { return e.selector(rt::learner{}); };
    auto by_template = [](auto& e) -> auto& { return e.template selector<rt::learner>(); };
    CHECK(&by_object(exec) == &by_template(exec));
    const auto& const_exec = exec;
    CHECK(&const_exec.selector(rt::learner{}) == &by_template(exec));
}
