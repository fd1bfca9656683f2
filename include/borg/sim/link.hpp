// borg/sim/link.hpp - an in-process byte link between an ARCOS client and
// the simulated robot: two fixed byte queues, no sockets.
//
//   borg::sim::world w;  borg::sim::robot bot{w};  borg::sim::arcos_server srv{bot};
//   borg::sim::in_process sim{srv};
//   auto& port = sim.client();                 // what a client transport talks to
//   port.write(sync0.data(), sync0.size());    // client -> robot
//   sim.step(0.1);                             // deliver, let 100 ms pass, deliver back
//   std::size_t n = port.read(buf, sizeof buf);// robot -> client
//
// The client side is anything with
//   std::size_t write(const std::uint8_t* data, std::size_t n);  // bytes taken (maybe fewer)
//   std::size_t read(std::uint8_t* out, std::size_t n);          // bytes given (0: none now)
// (the byte_transport concept), so a client written against that shape
// runs unchanged over this link, a serial port or a socket. Neither call
// blocks. The client's end also offers close(), describe(), is_open() and
// last_error(), the rest of a client transport's shape; closing it is a
// hang-up (the session ends) and reconnect() opens the link again.
//
// byte_queue is a single-producer single-consumer ring: one thread may
// write while another reads (a client thread and a simulator thread).
// link_endpoint::write and read are safe the same way. Nothing allocates.
#pragma once

#include <array>
#include <atomic>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "borg/sim/server.hpp"
#include "borg/time.hpp"

namespace borg::sim {

/// What a byte transport offers: non-blocking write and read that say how
/// many bytes they moved.
template <class T>
concept byte_transport = requires(T& t, const std::uint8_t* in, std::uint8_t* out, std::size_t n) {
    { t.write(in, n) } -> std::convertible_to<std::size_t>;
    { t.read(out, n) } -> std::convertible_to<std::size_t>;
};

/// A fixed ring of bytes: one writer, one reader.
template <std::size_t Capacity>
class byte_queue {
    static_assert(Capacity > 0);

public:
    static constexpr std::size_t capacity = Capacity;

    /// Appends as many of the n bytes as fit; returns how many.
    std::size_t write(const std::uint8_t* data, std::size_t n) noexcept {
        const std::size_t head = head_.load(std::memory_order_acquire);
        const std::size_t tail = tail_.load(std::memory_order_relaxed);
        const std::size_t room = Capacity - (tail - head);
        if (n > room) n = room;
        for (std::size_t i = 0; i != n; ++i) buf_[(tail + i) % Capacity] = data[i];
        tail_.store(tail + n, std::memory_order_release);
        return n;
    }
    /// Takes up to n bytes; returns how many.
    std::size_t read(std::uint8_t* out, std::size_t n) noexcept {
        const std::size_t tail = tail_.load(std::memory_order_acquire);
        const std::size_t head = head_.load(std::memory_order_relaxed);
        const std::size_t have = tail - head;
        if (n > have) n = have;
        for (std::size_t i = 0; i != n; ++i) out[i] = buf_[(head + i) % Capacity];
        head_.store(head + n, std::memory_order_release);
        return n;
    }
    [[nodiscard]] std::size_t size() const noexcept {
        return tail_.load(std::memory_order_acquire) - head_.load(std::memory_order_acquire);
    }
    [[nodiscard]] std::size_t space() const noexcept { return Capacity - size(); }
    [[nodiscard]] bool empty() const noexcept { return size() == 0; }
    /// Forgets everything (not while another thread uses the queue).
    void clear() noexcept {
        head_.store(0, std::memory_order_relaxed);
        tail_.store(0, std::memory_order_relaxed);
    }

private:
    // Free-running counters (they wrap modulo 2^64, which a size_t
    // difference handles); the index is counter % Capacity.
    std::atomic<std::size_t> head_{0};
    std::atomic<std::size_t> tail_{0};
    std::array<std::uint8_t, Capacity> buf_{};
};

/// One end of a link: writes go into one queue, reads come from the other.
/// It also has the rest of a client transport's shape: close(),
/// describe(), is_open(), last_error(). Closing either end closes the
/// link: both ends then read and write nothing, and the robot's side
/// (basic_in_process) ends the session.
template <std::size_t Capacity>
class link_endpoint {
public:
    link_endpoint(byte_queue<Capacity>& out, byte_queue<Capacity>& in, std::atomic<bool>& open) noexcept
        : out_(&out), in_(&in), open_(&open) {}
    std::size_t write(const std::uint8_t* data, std::size_t n) noexcept {
        return is_open() ? out_->write(data, n) : 0;
    }
    std::size_t read(std::uint8_t* out, std::size_t n) noexcept { return is_open() ? in_->read(out, n) : 0; }
    /// Bytes waiting to be read here.
    [[nodiscard]] std::size_t available() const noexcept { return in_->size(); }
    void close() noexcept { open_->store(false, std::memory_order_release); }
    [[nodiscard]] bool is_open() const noexcept { return open_->load(std::memory_order_acquire); }
    [[nodiscard]] std::string_view describe() const noexcept { return "in-process"; }
    [[nodiscard]] std::string_view last_error() const noexcept { return is_open() ? "" : "the link was closed"; }

private:
    byte_queue<Capacity>* out_;
    byte_queue<Capacity>* in_;
    std::atomic<bool>* open_;
};

/// Two queues and their two ends.
template <std::size_t Capacity = 8192>
class link {
public:
    link() noexcept = default;
    link(const link&) = delete;
    link& operator=(const link&) = delete;

    /// The client's end: writes go to the robot, reads come from it.
    [[nodiscard]] link_endpoint<Capacity>& client() noexcept { return client_; }
    /// The robot's end.
    [[nodiscard]] link_endpoint<Capacity>& robot_side() noexcept { return robot_; }
    [[nodiscard]] bool is_open() const noexcept { return open_.load(std::memory_order_acquire); }
    /// Empties both queues and opens the link again (not while another
    /// thread uses it).
    void reset() noexcept {
        to_robot_.clear();
        to_client_.clear();
        open_.store(true, std::memory_order_release);
    }

private:
    byte_queue<Capacity> to_robot_;
    byte_queue<Capacity> to_client_;
    std::atomic<bool> open_{true};
    link_endpoint<Capacity> client_{to_robot_, to_client_, open_};
    link_endpoint<Capacity> robot_{to_client_, to_robot_, open_};
};

static_assert(byte_transport<link_endpoint<16>>);
static_assert(byte_transport<arcos_server>);

/// Moves bytes between a server and the robot's end of a transport: what
/// the client wrote goes into the server; what the server queued goes out
/// as far as the transport takes it (the rest waits in the server).
template <byte_transport Transport>
void pump(arcos_server& server, Transport& robot_end) noexcept {
    std::array<std::uint8_t, 512> buf{};
    for (;;) {
        const std::size_t n = robot_end.read(buf.data(), buf.size());
        if (n == 0) break;
        server.receive({buf.data(), n});
    }
    while (server.pending() != 0) {
        const auto chunk = server.peek();
        const std::size_t n = robot_end.write(chunk.data(), chunk.size());
        server.consume(n);
        if (n < chunk.size()) break;
    }
}

/// A server behind an in-process link, on simulated time.
template <std::size_t Capacity = 8192>
class basic_in_process {
public:
    explicit basic_in_process(arcos_server& server) noexcept : server_(&server) {}

    /// The client's end of the link.
    [[nodiscard]] link_endpoint<Capacity>& client() noexcept { return link_.client(); }
    /// Delivers what the client wrote, lets dt pass, delivers what the
    /// robot sent. Once the client has closed its end, the session ends
    /// (as when a TCP client hangs up) and time still passes.
    void step(seconds dt) noexcept {
        pump();
        server_->step(dt);
        pump();
    }
    /// Delivers both ways without time passing.
    void pump() noexcept {
        if (!link_.is_open()) {
            if (!hung_up_) {
                hung_up_ = true;
                server_->disconnect();
            }
            return;
        }
        sim::pump(*server_, link_.robot_side());
    }
    /// The client hangs up: the server ends the session, the queues empty;
    /// reconnect() lets a client use the link again.
    void disconnect() noexcept {
        link_.client().close();
        pump();
    }
    /// Opens the link again, empty, for the next client (after a close).
    void reconnect() noexcept {
        if (link_.is_open()) server_->disconnect();
        link_.reset();
        hung_up_ = false;
    }
    [[nodiscard]] bool connected() const noexcept { return link_.is_open(); }
    [[nodiscard]] arcos_server& server() noexcept { return *server_; }

private:
    arcos_server* server_;
    link<Capacity> link_;
    bool hung_up_ = false;
};

using in_process = basic_in_process<>;

}  // namespace borg::sim
