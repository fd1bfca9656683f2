// The C++ implementations of tests/selection/behaviors.config and the body
// they share: the test's lab, which holds the seeded random numbers that
// decide whether a coin implementation fails, and the switches the tests
// flip to make a student fail or its teacher stop it.
#pragma once

#include "behaviors.hpp"

#include <cstdint>
#include <string>
#include <vector>

#include <borg/context.hpp>
#include <borg/executive.hpp>
#include <borg/fixed_string.hpp>
#include <borg/select/random.hpp>

namespace selt {

/// The body of every executive of these tests.
struct lab {
    borg::select::splitmix64 rng{42};
    /// The coins: the chance in percent that implementation 0 / 1 fails.
    unsigned fail_percent[2] = {60, 10};
    /// What the coins did: runs that succeeded, failed through set_failed, through the exception.
    unsigned successes = 0, set_failed = 0, exceptions = 0;
    /// The student: set_failed in its next update.
    bool student_fail = false;
    /// The teacher: stop / restart the student in its next update.
    bool stop_student = false, restart_student = false;
    /// The retriers: bit k set: implementation k calls set_failed in its first
    /// update; in `hangs`: it neither finishes nor fails (until its timeout).
    unsigned fails = 0, hangs = 0;
    /// The implementations started, in order (their on_start).
    std::vector<std::string> started;
};

/// A coin: at its start it draws whether it fails (fail_percent[K]) and how
/// (set_failed or its exception, half and half); after three ticks it
/// finishes (done) or fails.
template <int K>
struct coin {
    bool fail = false, by_exception = false;
    int ticks = 0;
    template <class Ctx>
    void on_start(Ctx& ctx) {
        lab& l = ctx.body();
        fail = l.rng.below(100) < l.fail_percent[K];
        by_exception = l.rng.below(2) == 0;
    }
    template <class Ctx>
    void update(Ctx& ctx) {
        if (++ticks != 3) return;
        lab& l = ctx.body();
        if (!fail) {
            ++l.successes;
            ctx.memory().write(sel::mem::done, true, ctx.now());
        } else if (by_exception) {
            ++l.exceptions;
            ctx.memory().write(sel::mem::boom, true, ctx.now());
        } else {
            ++l.set_failed;
            ctx.set_failed("the coin came up tails");
        }
    }
};

/// A student: fails when its lab says so.
template <borg::fixed_string Name>
struct student {
    template <class Ctx>
    void on_start(Ctx& ctx) {
        ctx.body().started.emplace_back(Name.view());
    }
    template <class Ctx>
    void update(Ctx& ctx) {
        lab& l = ctx.body();
        if (l.student_fail) {
            l.student_fail = false;
            ctx.set_failed("told to fail");
        }
    }
};

/// A retrier's implementation K: fails, hangs or finishes as its lab says.
template <borg::fixed_string Name, int K>
struct retrier {
    bool first = true;
    template <class Ctx>
    void on_start(Ctx& ctx) {
        ctx.body().started.emplace_back(Name.view());
    }
    template <class Ctx>
    void update(Ctx& ctx) {
        lab& l = ctx.body();
        if (!first) return;
        first = false;
        if ((l.fails >> K) & 1u)
            ctx.set_failed("fails");
        else if (((l.hangs >> K) & 1u) == 0)
            ctx.memory().write(sel::mem::done, true, ctx.now());
    }
};

}  // namespace selt

struct sel::ucb1_often_fails : selt::coin<0> {};
struct sel::ucb1_rarely_fails : selt::coin<1> {};
struct sel::thompson_often_fails : selt::coin<0> {};
struct sel::thompson_rarely_fails : selt::coin<1> {};
struct sel::ie_often_fails : selt::coin<0> {};
struct sel::ie_rarely_fails : selt::coin<1> {};
struct sel::eps_often_fails : selt::coin<0> {};
struct sel::eps_rarely_fails : selt::coin<1> {};

struct sel::student_a : selt::student<"student_a"> {};
struct sel::student_b : selt::student<"student_b"> {};
struct sel::teacher_1 {
    template <class Ctx>
    void update(Ctx& ctx) {
        selt::lab& l = ctx.body();
        if (l.stop_student) {
            l.stop_student = false;
            ctx.stop("student");
        }
        if (l.restart_student) {
            l.restart_student = false;
            ctx.restart("student");
        }
    }
};

struct sel::retry_a : selt::retrier<"retry_a", 0> {};
struct sel::retry_b : selt::retrier<"retry_b", 1> {};
struct sel::retry_c : selt::retrier<"retry_c", 2> {};
struct sel::once_a : selt::retrier<"once_a", 0> {};
struct sel::once_b : selt::retrier<"once_b", 1> {};
struct sel::once_c : selt::retrier<"once_c", 2> {};
struct sel::no_retry_a : selt::retrier<"no_retry_a", 0> {};
struct sel::no_retry_b : selt::retrier<"no_retry_b", 1> {};

struct sel::p_root_1 {};
struct sel::p_a_one {};
struct sel::p_a_two {};
struct sel::p_b_one {};
struct sel::p_b_two {};
struct sel::p_b_three {};
struct sel::checksum_one {};
struct sel::checksum_two {};
