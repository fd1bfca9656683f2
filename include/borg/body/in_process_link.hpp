// borg/body/in_process_link.hpp - the client end of an in-process byte link
// (the simulator's byte queues) as a transport.
//
//   borg::sim::in_process sim{server};
//   borg::body::in_process_link link{sim.client()};
//   borg::body::pioneer_connection robot{link};
//
// Wraps anything with non-blocking `write(const uint8_t*, n)` and
// `read(uint8_t*, n)` that return the bytes moved (borg::sim's
// link_endpoint, or a test's own queue), and adds close() and describe().
// It holds a pointer to the endpoint, which must outlive it. Time in the
// simulator passes when its owner steps it, so a blocking connect over this
// link needs an idle callable that steps the simulator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "borg/body/transport.hpp"

namespace borg::body {

template <class Endpoint>
class in_process_link {
public:
    explicit in_process_link(Endpoint& end, std::string_view description = "in-process simulator") noexcept
        : end_(&end), description_(description) {}

    std::size_t read(std::uint8_t* out, std::size_t n) noexcept {
        if (!open_) return 0;
        return static_cast<std::size_t>(end_->read(out, n));
    }
    std::size_t write(const std::uint8_t* data, std::size_t n) noexcept {
        if (!open_ || !writable_) return 0;
        return static_cast<std::size_t>(end_->write(data, n));
    }
    void close() noexcept { open_ = false; }

    [[nodiscard]] std::string_view describe() const noexcept { return description_; }
    [[nodiscard]] bool is_open() const noexcept { return open_; }
    [[nodiscard]] std::string_view last_error() const noexcept { return open_ ? std::string_view{} : "closed"; }

    /// For tests: a link that no longer takes writes (a cable pulled one way).
    void set_writable(bool on) noexcept { writable_ = on; }
    [[nodiscard]] Endpoint& endpoint() noexcept { return *end_; }

private:
    Endpoint* end_;
    text<63> description_;
    bool open_ = true;
    bool writable_ = true;
};

template <class Endpoint>
in_process_link(Endpoint&) -> in_process_link<Endpoint>;
template <class Endpoint>
in_process_link(Endpoint&, std::string_view) -> in_process_link<Endpoint>;

}  // namespace borg::body
