// borg/trace.hpp - what the executive reports, to an observer chosen at
// compile time. borg::no_observer costs nothing; borg::trace_recorder<N>
// keeps the last N events in a ring buffer and writes them as Chrome
// trace-event JSON (open it in Perfetto or chrome://tracing).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string_view>

#include "borg/time.hpp"

namespace borg {

/// One thing that happened to a behavior instance.
struct trace_event {
    enum kind_t {
        start,            // implementation: the one chosen
        finish,           // the postcondition held
        failure,          // the failed flag was set; detail: timeout or set_failed's reason
        exception,        // an exception held; detail: its source text
        stop,             // stopped; detail: why
        time_regression,  // tick(now) with now earlier than the last tick: counted as no time passing
        selection_refused // no implementation could be chosen
    } kind = start;
    seconds at = 0;
    std::uint32_t instance = 0;     // a number for this instance, unique while the executive lives
    std::string_view name;          // the instance's name: the child's name, or the root behavior's
    std::string_view behavior;
    std::string_view implementation;
    std::string_view detail;
};

[[nodiscard]] constexpr std::string_view to_string(trace_event::kind_t k) noexcept {
    switch (k) {
        case trace_event::start: return "start";
        case trace_event::finish: return "finish";
        case trace_event::failure: return "failure";
        case trace_event::exception: return "exception";
        case trace_event::stop: return "stop";
        case trace_event::time_regression: return "time_regression";
        case trace_event::selection_refused: return "selection_refused";
    }
    return "?";
}

/// An observer: anything with `void on_event(const trace_event&)`.
template <class O>
concept trace_observer = requires(O& o, const trace_event& e) { o.on_event(e); };

/// The observer that observes nothing; the executive skips every report.
struct no_observer {};

/// Keeps the last N events. Allocation-free.
template <std::size_t N>
class trace_recorder {
    static_assert(N > 0, "borg::trace_recorder needs room for at least one event");

public:
    constexpr void on_event(const trace_event& e) noexcept {
        events_[(first_ + size_) % N] = e;
        if (size_ < N) {
            ++size_;
        } else {
            first_ = (first_ + 1) % N;
            ++dropped_;
        }
    }

    [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
    /// Events overwritten because the buffer was full.
    [[nodiscard]] constexpr std::size_t dropped() const noexcept { return dropped_; }
    /// The i-th oldest event kept.
    [[nodiscard]] constexpr const trace_event& operator[](std::size_t i) const noexcept {
        return events_[(first_ + i) % N];
    }
    constexpr void clear() noexcept { size_ = first_ = dropped_ = 0; }

    /// Writes the events as Chrome trace-event JSON to `sink`, a callable
    /// taking std::string_view pieces: a start opens a slice on the
    /// instance's track, a finish or stop closes it, the rest are instants.
    template <class Sink>
    void write_chrome_trace(Sink&& sink) const {
        sink(std::string_view{"{\"displayTimeUnit\":\"ms\",\"traceEvents\":[\n"});
        for (std::size_t i = 0; i != size_; ++i) {
            const trace_event& e = (*this)[i];
            char head[160];
            const char* phase = e.kind == trace_event::start ? "B"
                                : (e.kind == trace_event::finish || e.kind == trace_event::stop) ? "E"
                                                                                               : "i";
            const long long us = static_cast<long long>(e.at * 1e6);
            std::snprintf(head, sizeof head, "%s{\"ph\":\"%s\",\"ts\":%lld,\"pid\":1,\"tid\":%u,", i ? ",\n" : "",
                          phase, us, static_cast<unsigned>(e.instance));
            sink(std::string_view{head});
            if (phase[0] == 'i') sink(std::string_view{"\"s\":\"t\","});
            sink(std::string_view{"\"name\":\""});
            if (e.kind == trace_event::start || e.kind == trace_event::finish || e.kind == trace_event::stop) {
                json_text(sink, e.name);
                sink(std::string_view{" ("});
                json_text(sink, e.behavior);
                sink(std::string_view{")"});
            } else {
                json_text(sink, to_string(e.kind));
            }
            sink(std::string_view{"\",\"args\":{\"behavior\":\""});
            json_text(sink, e.behavior);
            sink(std::string_view{"\",\"implementation\":\""});
            json_text(sink, e.implementation);
            sink(std::string_view{"\",\"event\":\""});
            json_text(sink, to_string(e.kind));
            sink(std::string_view{"\",\"detail\":\""});
            json_text(sink, e.detail);
            sink(std::string_view{"\"}}"});
        }
        sink(std::string_view{"\n]}\n"});
    }

    /// Writes the Chrome trace JSON to a C stream; false if writing failed.
    bool write_chrome_trace(std::FILE* out) const {
        bool ok = true;
        write_chrome_trace([&](std::string_view s) {
            // an empty piece may have a null data(): fwrite's pointer must not be null
            if (ok && !s.empty() && std::fwrite(s.data(), 1, s.size(), out) != s.size()) ok = false;
        });
        return ok && std::fflush(out) == 0;
    }

private:
    template <class Sink>
    static void json_text(Sink& sink, std::string_view s) {
        std::size_t run = 0;
        for (std::size_t i = 0; i != s.size(); ++i) {
            const unsigned char c = static_cast<unsigned char>(s[i]);
            if (c == '"' || c == '\\' || c < 0x20) {
                sink(s.substr(run, i - run));
                char esc[8];
                if (c == '"' || c == '\\') {
                    esc[0] = '\\';
                    esc[1] = static_cast<char>(c);
                    esc[2] = 0;
                } else {
                    std::snprintf(esc, sizeof esc, "\\u%04x", c);
                }
                sink(std::string_view{esc});
                run = i + 1;
            }
        }
        sink(s.substr(run));
    }

    std::array<trace_event, N> events_{};
    std::size_t first_ = 0;
    std::size_t size_ = 0;
    std::size_t dropped_ = 0;
};

}  // namespace borg
