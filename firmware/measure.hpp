// firmware/measure.hpp - what a control cycle of the firmware costs, in
// counts of the board's core clock (board::cycles()), for the benchmark
// benchmarks/firmware_measure.py.
//
//   firmware::cycle_meter<BORG_FIRMWARE_MEASURE> meter;
//   meter.start();                                          // before the loop
//   for (;;) {
//       board::wait_for_interrupt();
//       std::size_t sips = 0;
//       meter.time_update([&] { return sips = ctl.update(memory); });
//       if (!time_to_tick) continue;
//       meter.time(firmware::part::perceive, [&] { perceive(memory, t); });
//       meter.time(firmware::part::tick, [&] { exec.tick(t); });  // the printer's on_event: part::trace
//   }
//   meter.report(say);                                      // "measure: ..." lines
//
// A control cycle is one tick and the body's work before it, with one SIP
// at most: it ends after each tick, and before an update that decodes a
// SIP when it holds one already (the loop ticked less often than SIPs
// came). So whatever the tick rate, a cycle holds at most one SIP's
// decode, the commands sent after the tick before, and one tick. Its
// parts, each kept as count, mean and maximum per cycle:
// - protocol: the body's updates that decoded a SIP, and the update right
//   after each, which sends the commands of the tick between them
//   (body_controller sends them in the update after the SIP's);
// - polls: the body's other updates (bytes that came apart from the SIP's,
//   the link's timers: the loop updates only when bytes came or
//   body_controller::next_due() is due);
// - perceive; tick (exec.tick, with the trace lines its printer writes);
//   trace (the printer's on_event inside the tick: formatting and the
//   console); user (the implementations' update and on_start, which the
//   firmware wraps in meter.time(part::user, ...): the application's code
//   inside the tick); graph = tick - trace - user, borg's graph alone; control =
//   graph + protocol + polls: all that borg did in the cycle;
// - busy: the cycle's core clock not spent waiting for an interrupt (all of
//   the above, the loop, the interrupt handlers that ran outside the wait,
//   the meter's own clock reads: about 30 instructions each).
// The stack borg uses is measured per call: each update and each tick
// paints 4 KiB below the caller's frame first (board::paint_stack_below,
// outside the counted time) and scans it after; the handshake (connect()),
// the deepest update, the
// deepest tick whose observer printed nothing, and borg's frames above the
// observer when it is called (the printer's vsnprintf below them is the
// application's) are reported; the whole program's high-water mark too.
// An interrupt that comes during a part is counted in that part (and its
// stack frame in the call's depth). The meter
// also keeps the largest single update that decoded a SIP and the largest
// other one, and counts the times the clock went back (board::now() must
// be monotonic: anything but 0 is a fault of the board).
//
// The counts come from SysTick (the current value plus the milliseconds), so
// their resolution is one count of the core clock: on QEMU's mps2-an386
// under -icount shift=0 (1 ns of emulated time per instruction) a count of
// the 25 MHz clock is 40 instructions. cycle_meter<false> is empty and
// costs nothing: the firmware's ordinary build.
//
// Nothing allocates; the meter is a few hundred bytes of counters.
#pragma once

#include <cstddef>
#include <cstdint>

#include "board/board.hpp"

#ifndef BORG_FIRMWARE_MEASURE
#define BORG_FIRMWARE_MEASURE 0
#endif

namespace firmware {

enum class part : std::uint8_t { protocol, polls, perceive, tick, trace, user, graph, control };
inline constexpr std::size_t parts = 8;

/// Count, sum and maximum of a series of clock counts, and when the maximum came.
struct series {
    std::uint64_t n = 0, sum = 0, max = 0;
    double max_at = 0;  // board seconds
    void add(std::uint64_t v, double at) {
        ++n;
        sum += v;
        if (v > max) {
            max = v;
            max_at = at;
        }
    }
    [[nodiscard]] double mean() const { return n != 0 ? static_cast<double>(sum) / static_cast<double>(n) : 0.0; }
};

template <bool On>
class cycle_meter;

/// The ordinary build: nothing measured, nothing kept.
template <>
class cycle_meter<false> {
public:
    void start() {}
    template <class F>
    void time(part, F&& f) {
        f();
    }
    template <class F>
    void time_update(F&& f) {
        f();
    }
    template <class F>
    auto time_connect(F&& f) {
        return f();
    }
    template <class Say>
    void report(Say&&) const {}
};

template <>
class cycle_meter<true> {
public:
    void start() {
        last_busy_ = busy_now();
        for (auto& c : current_) c = 0;
    }
    template <class F>
    void time(part p, F&& f) {
        if (p == part::trace) {  // the observer, called from inside the tick: borg's frames above it
            const std::uintptr_t sp = board::stack_pointer();
            if (tick_mark_ > sp && tick_mark_ - sp > stack_observer_) stack_observer_ = tick_mark_ - sp;
        }
        const std::uint64_t trace_before = current_[index(part::trace)];
        const std::uintptr_t mark = p == part::tick ? board::paint_stack_below(stack_window) : 0;
        if (p == part::tick) tick_mark_ = mark;
        const std::uint64_t before = board::cycles();
        f();
        current_[index(p)] += since(before);
        if (p == part::tick) {
            const std::size_t depth = board::stack_depth_since(mark, stack_window);
            // A tick whose observer printed went through vsnprintf: kept apart from borg's own.
            std::size_t& high = current_[index(part::trace)] != trace_before ? stack_tick_printing_ : stack_tick_;
            if (depth > high) high = depth;
            tick_mark_ = 0;
            close_cycle(board::now(), busy_now());  // a tick ends its control cycle
        }
    }
    /// f() is the handshake (the connection's connect()): only its stack is measured.
    template <class F>
    auto time_connect(F&& f) {
        const std::uintptr_t mark = board::paint_stack_below(stack_window);
        const auto r = f();
        stack_connect_ = board::stack_depth_since(mark, stack_window);
        return r;
    }
    /// f() is the body's update and returns the SIPs it decoded. An update
    /// that decodes a SIP while the cycle already holds one ends that cycle
    /// first (no tick came between the two SIPs).
    template <class F>
    void time_update(F&& f) {
        const std::uintptr_t mark = board::paint_stack_below(stack_window);
        const std::uint64_t busy_before = busy_now();
        const std::uint64_t before = board::cycles();
        const std::size_t sips = f();
        const std::uint64_t spent = since(before);
        const std::size_t depth = board::stack_depth_since(mark, stack_window);
        if (depth > stack_update_) stack_update_ = depth;
        const double at = board::now();
        if (sips != 0) {
            if (cycle_has_sip_) close_cycle(at, busy_before);
            cycle_has_sip_ = true;
        }
        const bool protocol = sips != 0 || after_sip_;
        current_[index(protocol ? part::protocol : part::polls)] += spent;
        (sips != 0 ? sip_update_ : other_update_).add(spent, at);
        after_sip_ = sips != 0;
    }
    /// Closes the control cycle at time t (board seconds); busy_end: the busy count at its end.
    void close_cycle(double t, std::uint64_t busy_end) {
        cycle_has_sip_ = false;
        current_[index(part::graph)] =
            current_[index(part::tick)] - current_[index(part::trace)] - current_[index(part::user)];
        current_[index(part::control)] =
            current_[index(part::graph)] + current_[index(part::protocol)] + current_[index(part::polls)];
        for (std::size_t i = 0; i != parts; ++i) {
            per_cycle_[i].add(current_[i], t);
            current_[i] = 0;
        }
        const std::uint64_t b = busy_end;
        if (b < last_busy_) ++backwards_;
        busy_.add(b >= last_busy_ ? b - last_busy_ : 0, t);
        last_busy_ = b;
    }
    /// One line per figure, each starting "measure: ", in counts of the core clock.
    template <class Say>
    void report(Say&& say) const {
        say("measure: %llu control cycles, counts of the %lu Hz core clock (board::cycles)\n",
            static_cast<unsigned long long>(busy_.n), static_cast<unsigned long>(board::core_clock_hz()));
        constexpr const char* names[parts] = {"protocol", "polls",  "perceive", "tick",
                                              "trace",    "user",   "graph",    "control"};
        for (std::size_t i = 0; i != parts; ++i) line(say, "cycle", names[i], per_cycle_[i]);
        line(say, "cycle", "busy", busy_);
        line(say, "call", "sip_update", sip_update_);
        line(say, "call", "other_update", other_update_);
        say("measure: clock backwards %lu\n", static_cast<unsigned long>(backwards_));
        say("measure: stack high_water %lu capacity %lu bytes\n", static_cast<unsigned long>(board::stack_high_water()),
            static_cast<unsigned long>(board::stack_capacity()));
        say("measure: stack borg connect %lu update %lu tick %lu observer_entry %lu tick_printing %lu window %lu "
            "bytes\n",
            static_cast<unsigned long>(stack_connect_), static_cast<unsigned long>(stack_update_),
            static_cast<unsigned long>(stack_tick_),
            static_cast<unsigned long>(stack_observer_), static_cast<unsigned long>(stack_tick_printing_),
            static_cast<unsigned long>(stack_window));
    }

private:
    static std::size_t index(part p) { return static_cast<std::size_t>(p); }
    static std::uint64_t busy_now() { return board::cycles() - board::idle_cycles(); }
    /// Counts since `before`; a clock that went back is counted (and gives 0), not a huge count.
    std::uint64_t since(std::uint64_t before) {
        const std::uint64_t now = board::cycles();
        if (now >= before) return now - before;
        ++backwards_;
        return 0;
    }
    template <class Say>
    static void line(Say& say, const char* per, const char* name, const series& s) {
        say("measure: %s %s n %llu mean %.1f max %llu at %.2f s\n", per, name, static_cast<unsigned long long>(s.n),
            s.mean(), static_cast<unsigned long long>(s.max), s.max_at);
    }

    static constexpr std::size_t stack_window = 4096;  // painted below each measured call
    std::uintptr_t tick_mark_ = 0;                     // the running tick's mark (0: none)
    std::size_t stack_connect_ = 0, stack_update_ = 0, stack_tick_ = 0, stack_observer_ = 0, stack_tick_printing_ = 0;
    series per_cycle_[parts];
    series busy_, sip_update_, other_update_;
    std::uint64_t current_[parts] = {};
    std::uint64_t last_busy_ = 0;
    std::uint32_t backwards_ = 0;  // board::cycles() or the busy count went back (the board's clock is wrong)
    bool after_sip_ = false;
    bool cycle_has_sip_ = false;  // the cycle holds an update that decoded a SIP
};

}  // namespace firmware
