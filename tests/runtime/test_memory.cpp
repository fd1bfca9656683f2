// The memory as conditions see it through the executive: m.isnow's
// freshness, m.wasever's latch, keys never written, NaN refused.
#include "implementations.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include <doctest/doctest.h>

TEST_CASE("m.isnow: every key in it written within its freshness (a stale key makes it false)") {
    rtt::reset();
    using exec_type = rtt::logged_executive<rt::fresh_wait>;  // m.isnow(seen == true and level > 0)
    static_assert(rt::keys::seen::freshness == 0.5);
    static_assert(rt::keys::level::freshness == 5.0);

    SUBCASE("seen is stale: false, though its value is still true") {
        exec_type exec;
        exec.start();
        exec.tick(0.0);
        exec.memory().write<rt::keys::seen>(true, 0.0);
        exec.memory().write<rt::keys::level>(1, 0.0);
        exec.tick(0.6);
        CHECK(exec.status() == borg::status::running);
        CHECK(exec.memory().holds(rt::mem::seen == true));
        CHECK_FALSE(exec.memory().holds(borg::isnow(rt::mem::seen == true)));
        CHECK(exec.memory().holds(borg::isnow(rt::mem::level > 0)));

        exec.memory().write<rt::keys::seen>(true, 0.6);
        exec.tick(0.7);
        CHECK(exec.status() == borg::status::finished);
    }
    SUBCASE("seen is fresh, level is stale: false") {
        exec_type exec;
        exec.start();
        exec.memory().write<rt::keys::level>(1, 0.0);
        exec.tick(0.0);
        exec.memory().write<rt::keys::seen>(true, 6.0);
        exec.tick(6.0);
        CHECK(exec.status() == borg::status::running);
        exec.memory().write<rt::keys::level>(2, 6.0);
        exec.tick(6.1);
        CHECK(exec.status() == borg::status::finished);
    }
    SUBCASE("a write without a time stamp is stamped with the time of the last tick") {
        exec_type exec;
        exec.start();
        exec.tick(3.0);
        exec.memory().write<rt::keys::seen>(true);
        exec.memory().write<"level">(1);
        CHECK(exec.memory().written_at<rt::keys::seen>() == 3.0);
        CHECK(exec.memory().written_at<rt::keys::level>() == 3.0);
        exec.tick(3.4);
        CHECK(exec.status() == borg::status::finished);
    }
    SUBCASE("both fresh: true at once") {
        exec_type exec;
        exec.start();
        exec.memory().write<rt::keys::seen>(true, 0.0);
        exec.memory().write<rt::keys::level>(1, 0.0);
        exec.tick(0.4);
        CHECK(exec.status() == borg::status::finished);
    }
}

TEST_CASE("m.wasever: a fact true only between two ticks still counts") {
    rtt::reset();
    SUBCASE("true at 0.03, false again at 0.06, ticks at 0 and 0.1") {
        rtt::logged_executive<rt::latch_wait> exec;  // m.wasever(bump == true)
        exec.start();
        exec.tick(0.0);
        CHECK(exec.status() == borg::status::running);
        exec.memory().write<rt::keys::bump>(true, 0.03);
        exec.memory().write<rt::keys::bump>(false, 0.06);
        exec.tick(0.1);
        CHECK_FALSE(exec.memory().holds(borg::isnow(rt::mem::bump == true)));
        CHECK(exec.status() == borg::status::finished);
    }
    SUBCASE("never true: the latch stays open") {
        rtt::logged_executive<rt::latch_wait> exec;
        exec.start();
        exec.tick(0.0);
        exec.memory().write<rt::keys::bump>(false, 0.03);
        exec.memory().write<rt::keys::bump>(false, 0.06);
        exec.tick(0.1);
        exec.tick(10.0);
        CHECK(exec.status() == borg::status::running);
    }
}

TEST_CASE("a key never written makes comparisons false") {
    rtt::reset();
    rtt::logged_executive<rt::unknown_wait> exec;  // count < 100 or count >= 100 or count != 5
    exec.start();
    for (double t = 0.0; t < 5.0; t += 1.0) exec.tick(t);
    CHECK(exec.status() == borg::status::running);
    const auto& m = exec.memory();
    CHECK_FALSE(m.value<rt::keys::count>().has_value());
    CHECK(m.written_at<rt::keys::count>() == borg::never);
    CHECK_FALSE(m.holds(rt::mem::count < 100));
    CHECK_FALSE(m.holds(rt::mem::count >= 100));
    CHECK_FALSE(m.holds(rt::mem::count == 5));
    CHECK_FALSE(m.holds(rt::mem::count != 5));
    CHECK_FALSE(m.holds(borg::isnow(rt::mem::count != 5)));

    exec.memory().write<rt::keys::count>(7, 5.0);
    exec.tick(5.0);
    CHECK(exec.status() == borg::status::finished);
}

TEST_CASE("writing a NaN into a float key is refused: the old value stays") {
    rtt::reset();
    rtt::logged_executive<rt::speed_wait> exec;  // m.isnow(speed > 1.0)
    auto& m = exec.memory();
    CHECK(m.write<rt::keys::speed>(2.0, 0.0) == borg::write_status::ok);
    CHECK(m.write<rt::keys::speed>(std::numeric_limits<double>::quiet_NaN(), 0.1) == borg::write_status::refused_nan);
    CHECK(m.write<"speed">(std::nan(""), 0.15) == borg::write_status::refused_nan);
    REQUIRE(m.value<rt::keys::speed>().has_value());
    CHECK(*m.value<rt::keys::speed>() == 2.0);
    CHECK(m.written_at<rt::keys::speed>() == 0.0);
    CHECK(m.refused_writes() == 2);
    CHECK(m.last_refusal() == borg::write_status::refused_nan);

    exec.start();
    exec.tick(0.2);
    CHECK(exec.status() == borg::status::finished);  // 2.0 > 1.0: a NaN would have made it false
}

// A run's deadline is the last moment within its timeout, computed at the
// start (borg/detail/time_bound.hpp), so that the tick tests it with one
// comparison. That must be the documented test, now - start <= timeout in
// double arithmetic, for every now: checked around the boundary and at the
// edges.
TEST_CASE("time bound: now <= last_within(stamp, f) exactly when now - stamp <= f") {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double stamps[] = {0.0, -0.0, 0.1, 0.3, 1.0 / 3.0, 1e-300, -1e-300, 4.9e-324, 1e6 + 0.1, -7.25,
                             123456789.123, 1e15 + 0.5, 9.007199254740993e15, -1e300, 1e300,
                             std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), inf, -inf, nan};
    const double windows[] = {0.5, 0.3, 0.1, 5.0, 1e-9, 4.9e-324, 1e300, std::numeric_limits<double>::max()};
    std::size_t checked = 0;
    for (const double at : stamps) {
        for (const double f : windows) {
            const double until = borg::detail::last_within(at, f);
            const double near[] = {at + f, at, at - f, 0.0, inf, -inf, nan, until};
            for (double centre : near) {
                // centre and the 8 doubles either side of it
                double t = centre;
                for (int k = 0; k < 8 && std::isfinite(t); ++k) t = borg::detail::next_down(t);
                for (int k = 0; k < 17; ++k) {
                    INFO("stamp " << at << ", freshness " << f << ", now " << t);
                    CHECK((t <= until) == (t - at <= f));
                    ++checked;
                    if (!std::isfinite(t)) break;
                    t = borg::detail::next_up(t);
                }
            }
        }
    }
    CHECK(checked > 10000);
}

// Stamps from 0 to the span (a clock that starts at 0) take the stepping
// path (last_within_near): checked on many of them, each span from tiny to huge.
TEST_CASE("time bound: stamps from 0 to the span, the stepping path") {
    std::uint64_t state = 0x9e3779b97f4a7c15ull;
    const auto next = [&state] {  // splitmix64: a fixed sequence
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    };
    std::size_t checked = 0;
    for (int i = 0; i < 4000; ++i) {
        const double span = std::ldexp(1.0 + static_cast<double>(next() >> 11) * 0x1p-53, static_cast<int>(next() % 120) - 60);
        const double stamp = span * (static_cast<double>(next() >> 11) * 0x1p-53);  // in [0, span)
        const double until = borg::detail::last_within(stamp, span);
        double t = until;
        for (int k = 0; k < 3; ++k) t = borg::detail::next_down(t);
        for (int k = 0; k < 7; ++k, t = borg::detail::next_up(t)) {
            INFO("stamp " << stamp << ", span " << span << ", now " << t);
            CHECK((t <= until) == (t - stamp <= span));
            ++checked;
        }
    }
    CHECK(checked == 4000 * 7);
}

TEST_CASE("m.isnow at the freshness boundary: a key stamped at s is fresh while now - s <= freshness") {
    rtt::reset();
    rtt::logged_executive<rt::fresh_wait> exec;  // m.isnow(seen == true and level > 0), seen: 0.5 s
    auto& m = exec.memory();
    const auto seen_is_fresh = borg::isnow(rt::mem::seen == true);
    for (const double stamp : {0.1, 0.7, 1.0 / 3.0, 1000.3}) {
        m.write<rt::keys::seen>(true, stamp);
        for (double now = stamp + 0.5 - 4e-16 * (1 + stamp); now < stamp + 0.5 + 4e-16 * (1 + stamp);
             now = borg::detail::next_up(now)) {
            m.set_now(now);
            INFO("stamp " << stamp << ", now " << now);
            CHECK(m.holds(seen_is_fresh) == (now - stamp <= 0.5));
        }
    }
    m.set_now(0.0);
    m.write<rt::keys::seen>(true, 1.0);  // a stamp after now: fresh (now - stamp < 0)
    CHECK(m.holds(seen_is_fresh));
    m.write<rt::keys::seen>(true, -std::numeric_limits<double>::infinity());  // never: stale whatever now is
    CHECK_FALSE(m.holds(seen_is_fresh));
    m.set_now(-std::numeric_limits<double>::infinity());
    CHECK_FALSE(m.holds(seen_is_fresh));
}
