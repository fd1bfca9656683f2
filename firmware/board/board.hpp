// firmware/board/board.hpp - what the robot firmware needs from its board,
// and all it knows of it.
//
//   board::init();                                   // clocks, SysTick at 1 kHz, the serial port, the console
//   board::console("robot: starting\n");
//   std::uint8_t b[64];
//   const std::size_t n = board::serial_read(b, sizeof b);   // never blocks
//   board::serial_write(b, n);                               // never blocks: bytes taken
//   while (board::now() < 1.0) board::wait_for_interrupt();  // seconds since init()
//   if (const auto args = board::command_line()) use(*args); // "--tick-hz 5" (QEMU: -append "--tick-hz 5")
//   board::exit(0);                                          // the program's status (on QEMU: its exit status)
//
// A port to another board (an STM32 with a USART, say) implements exactly
// these functions in its own folder beside this one and links that instead
// of mps2_an386.cpp; nothing else in firmware/ names a register, an
// interrupt number or an address. The rules every port keeps:
// - init() runs once, first; it starts a 1 kHz SysTick and the serial port
//   (8N1 at the robot's baud rate) with receive and transmit interrupts.
// - now() is monotonic, in seconds since init(): the SysTick's milliseconds
//   plus the sub-millisecond part from SysTick's current value, so two
//   readings within one millisecond differ. milliseconds() is the SysTick
//   count alone (no arithmetic: cheap enough for every wake-up).
// - serial_read() and serial_write() never block and never allocate: the
//   interrupt handlers move bytes between the UART and two fixed ring
//   buffers (serial_capacity bytes each). serial_write() takes what fits and
//   returns how many it took. A byte received while the receive ring is
//   full is dropped and counted (serial_stats().rx_dropped; rx_bytes counts
//   every byte received, so a loop can tell when the line went quiet).
//   serial_pending() is how many bytes wait in the receive ring.
// - console() writes text for a person (the semihosting console on QEMU;
//   a debug UART or nothing on a board without a debugger). exit(status)
//   ends the program: it first drains the serial port's transmit ring
//   (bounded, 100 ms), so the last commands reach the robot.
// - command_line() gives the program's arguments as the host passed them,
//   without the program's own name (QEMU's -append "..." text, read by
//   semihosting's SYS_GET_CMDLINE; "" when there are none, or on a board
//   without a host). A line of more than command_line_capacity characters
//   is not read: std::nullopt, as when the host refuses the request, so a
//   program never acts on half its arguments. It may be called any time
//   after init(); it reads the host once and keeps the text.
// - cycles() counts the core clock since init() (from SysTick; for
//   measurement only), idle_cycles() the part spent in wait_for_interrupt().
// - The start-up code paints the free stack (the RAM between .bss and the
//   stack pointer) with a pattern; stack_high_water() scans it and says how
//   many bytes of stack were used at most since reset, of stack_capacity().
//   For measuring one call, paint_stack_below() paints below the caller's
//   frame and stack_depth_since() scans that part; stack_pointer() is the
//   current one.
// Semihosting (console and exit on QEMU) halts a real core that has no
// debugger attached: it is behind one switch, BORG_BOARD_SEMIHOSTING
// (CMake option BORG_FIRMWARE_SEMIHOSTING), and only in the board's file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace board {

/// Bytes each serial ring buffer holds.
inline constexpr std::size_t serial_capacity = 1024;

struct serial_counts {
    std::uint32_t rx_bytes = 0;    // bytes received into the ring
    std::uint32_t rx_dropped = 0;  // bytes received while the ring was full (lost)
    std::uint32_t tx_bytes = 0;    // bytes handed to the UART
};

void init() noexcept;

/// Seconds since init(), monotonic, resolution below a microsecond.
[[nodiscard]] double now() noexcept;
/// Whole milliseconds since init() (SysTick's count; wraps after 49 days):
/// cheap enough to test at every wake-up, where now() costs a conversion.
[[nodiscard]] std::uint32_t milliseconds() noexcept;

/// Core clock cycles since init() (from SysTick), and those spent waiting for an interrupt.
[[nodiscard]] std::uint64_t cycles() noexcept;
[[nodiscard]] std::uint64_t idle_cycles() noexcept;
/// The core clock, Hz.
[[nodiscard]] std::uint32_t core_clock_hz() noexcept;

/// The most bytes of stack used since reset (the painted stack scanned), and the bytes the stack may use.
[[nodiscard]] std::size_t stack_high_water() noexcept;
[[nodiscard]] std::size_t stack_capacity() noexcept;
/// For measurement, the stack one call uses: paint_stack_below(bytes) paints
/// `bytes` of the free stack below the caller's frame and returns a mark (the
/// stack pointer); after the call, stack_depth_since(mark, bytes) scans them
/// and says how many bytes below the mark the stack went (bytes + 64 or more:
/// all of the painted area was used). stack_pointer() is the current one.
[[nodiscard]] std::uintptr_t paint_stack_below(std::size_t bytes) noexcept;
[[nodiscard]] std::size_t stack_depth_since(std::uintptr_t mark, std::size_t bytes) noexcept;
[[nodiscard]] std::uintptr_t stack_pointer() noexcept;

/// Takes up to n received bytes out of the receive ring; 0 when none came.
[[nodiscard]] std::size_t serial_read(std::uint8_t* out, std::size_t n) noexcept;
/// Puts up to n bytes into the transmit ring; returns how many fit.
std::size_t serial_write(const std::uint8_t* data, std::size_t n) noexcept;
/// True when bytes wait in the receive ring.
[[nodiscard]] bool serial_readable() noexcept;
/// How many bytes wait in the receive ring.
[[nodiscard]] std::size_t serial_pending() noexcept;
/// "UART0": the port, for messages.
[[nodiscard]] std::string_view serial_name() noexcept;
[[nodiscard]] serial_counts serial_stats() noexcept;

/// The most characters of the command line command_line() reads (the program's name included).
inline constexpr std::size_t command_line_capacity = 255;

/// The program's arguments ("" if none); std::nullopt if the host's command line could not be read (too long).
[[nodiscard]] std::optional<std::string_view> command_line() noexcept;

/// Text for a person (no newline added).
void console(std::string_view text) noexcept;

/// Ends the program with this status (0: the task was done).
[[noreturn]] void exit(int status) noexcept;

/// Sleeps until the next interrupt (SysTick wakes it within 1 ms).
void wait_for_interrupt() noexcept;

}  // namespace board
