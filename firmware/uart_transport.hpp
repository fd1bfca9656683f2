// firmware/uart_transport.hpp - the board's serial port as a borg transport,
// and the board's time as a connection clock: what the Pioneer client of
// borg/body runs on in the firmware.
//
//   board::init();
//   borg::body::pioneer_connection<firmware::uart_transport, firmware::board_clock> robot{
//       firmware::uart_transport{}, firmware::board_clock{}, {.enable_motors = true}};
//   if (!robot.connect()) fail(robot.error());   // waits in wait_readable(): sleeps until an interrupt
//   borg::body::body_controller body{robot};
//
// read() and write() never block (board::serial_read/serial_write over the
// board's fixed rings, which is why the connection's own output buffer and
// read chunk are small: output_buffer_size, read_chunk_size). A UART cannot tell that the robot went away: it is
// always open, and a lost robot shows as lost SIPs (the connection's
// sip_lost: STOP, VEL 0 and RVEL 0 sent). wait_readable(s) sleeps with
// wait-for-interrupt until a byte came or s passed, so a blocking connect()
// idles the core instead of spinning.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include <borg/body/connection_clock.hpp>
#include <borg/body/transport.hpp>
#include <borg/time.hpp>

#include "board/board.hpp"

namespace firmware {

class uart_transport {
public:
    // The board's rings hold what the link has not sent or read yet (1 KiB
    // each), so the connection needs only a little of its own.
    static constexpr std::size_t output_buffer_size = 256;
    static constexpr std::size_t read_chunk_size = 64;

    std::size_t read(std::uint8_t* out, std::size_t n) noexcept { return board::serial_read(out, n); }
    std::size_t write(const std::uint8_t* data, std::size_t n) noexcept { return board::serial_write(data, n); }
    void close() noexcept {}  // a UART stays wired
    [[nodiscard]] std::string_view describe() const noexcept { return board::serial_name(); }
    [[nodiscard]] bool is_open() const noexcept { return true; }
    [[nodiscard]] std::string_view last_error() const noexcept { return ""; }
    /// Sleeps until a byte is there or `s` passed; true if one is there.
    bool wait_readable(borg::seconds s) noexcept {
        const double until = board::now() + s;
        while (!board::serial_readable() && board::now() < until) board::wait_for_interrupt();
        return board::serial_readable();
    }
};

/// The board's time in seconds since board::init().
struct board_clock {
    [[nodiscard]] borg::seconds operator()() const noexcept { return board::now(); }
};

static_assert(borg::body::waitable_transport<uart_transport>);
static_assert(borg::body::connection_clock<board_clock>);

}  // namespace firmware
