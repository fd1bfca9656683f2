// borg/body/transport.hpp - what a byte transport to a robot offers, and
// the result of opening one.
//
//   auto port = borg::body::serial_port::open("/dev/ttyUSB0", 9600);
//   if (!port) { std::puts(port.error().c_str()); return 1; }   // "cannot open /dev/ttyUSB0: ..."
//   borg::body::pioneer_connection<borg::body::serial_port> robot{std::move(*port)};
//
// A transport (serial_port, tcp_client, in_process_link) is chosen at
// compile time: the connection is a template over it, so there is no
// virtual call. Every transport offers
//   std::size_t read(std::uint8_t* out, std::size_t n);        // never blocks; bytes read (0: none now)
//   std::size_t write(const std::uint8_t* data, std::size_t n); // never blocks; bytes taken
//   void close();
//   std::string_view describe() const;                          // "127.0.0.1:8101", "/dev/ttyUSB0"
//   bool is_open() const;                                       // false once closed or the peer left
//   std::string_view last_error() const;                        // why it is no longer open ("" if it is)
// and may offer `bool wait_readable(seconds)` (bytes arrived within the
// time), which a blocking connect uses instead of sleeping, and
//   reopen_result reopen();                                     // never blocks: dial / open again
// (tcp_client, serial_port), which a connection's reconnect policy uses: a
// call drops what is open, starts opening the same address again and says
// whether it is open; while it says in_progress, call it again later.
//
// A connection keeps what the transport did not take at once in an output
// buffer of output_buffer_size_v<T> bytes (4096), and reads up to
// read_chunk_size_v<T> bytes (512, on the stack) per call. A transport with
// its own buffers (a UART driver with interrupt-driven rings) needs far
// less and says so:
//   static constexpr std::size_t output_buffer_size = 256;
//   static constexpr std::size_t read_chunk_size = 64;
//
// Nothing here allocates or throws; texts are fixed-capacity.
#pragma once

#include <concepts>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string_view>
#include <utility>

#include "borg/time.hpp"

namespace borg::body {

/// Text of at most Capacity characters, stored inline; longer text is cut.
template <std::size_t Capacity>
class text {
public:
    constexpr text() noexcept = default;
    constexpr text(std::string_view s) noexcept { assign(s); }  // NOLINT: implicit from text

    constexpr void assign(std::string_view s) noexcept {
        size_ = 0;
        append(s);
    }
    constexpr void append(std::string_view s) noexcept {
        for (const char c : s) {
            if (size_ == Capacity) break;
            chars_[size_++] = c;
        }
        chars_[size_] = '\0';
    }
    /// printf-style; cut at the capacity.
    __attribute__((format(printf, 2, 3))) void format(const char* fmt, ...) noexcept {
        va_list args;
        va_start(args, fmt);
        size_ = 0;
        append_vformat(fmt, args);
        va_end(args);
    }
    /// printf-style, after what is there; cut at the capacity.
    __attribute__((format(printf, 2, 3))) void append_format(const char* fmt, ...) noexcept {
        va_list args;
        va_start(args, fmt);
        append_vformat(fmt, args);
        va_end(args);
    }
    void append_vformat(const char* fmt, va_list args) noexcept {
        const std::size_t room = Capacity - size_;
        const int n = std::vsnprintf(chars_ + size_, room + 1, fmt, args);
        if (n > 0) size_ += static_cast<std::size_t>(n) > room ? room : static_cast<std::size_t>(n);
        chars_[size_] = '\0';
    }
    /// What `write(char* out, std::size_t room)` puts after what is there:
    /// it writes at most `room` characters and returns how many (text made
    /// in place, with no buffer of its own).
    template <class Write>
    constexpr void append_with(Write&& write) noexcept {
        const std::size_t n = write(chars_ + size_, Capacity - size_);
        size_ += n < Capacity - size_ ? n : Capacity - size_;
        chars_[size_] = '\0';
    }
    constexpr void clear() noexcept {
        size_ = 0;
        chars_[0] = '\0';
    }

    [[nodiscard]] constexpr std::string_view view() const noexcept { return {chars_, size_}; }
    [[nodiscard]] constexpr const char* c_str() const noexcept { return chars_; }
    [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
    constexpr operator std::string_view() const noexcept { return view(); }  // NOLINT

    friend constexpr bool operator==(const text& a, std::string_view b) noexcept { return a.view() == b; }

private:
    char chars_[Capacity + 1]{};
    std::size_t size_ = 0;
};

/// The text of an error (opening, connecting, losing the link).
using error_text = text<255>;

/// A byte transport to a robot (see the top of this file).
template <class T>
concept transport = requires(T& t, const T& ct, std::uint8_t* out, const std::uint8_t* in, std::size_t n) {
    { t.read(out, n) } -> std::same_as<std::size_t>;
    { t.write(in, n) } -> std::same_as<std::size_t>;
    t.close();
    { ct.describe() } -> std::convertible_to<std::string_view>;
    { ct.is_open() } -> std::same_as<bool>;
    { ct.last_error() } -> std::convertible_to<std::string_view>;
};

/// A transport that can wait for bytes to arrive.
template <class T>
concept waitable_transport = transport<T> && requires(T& t, seconds s) {
    { t.wait_readable(s) } -> std::same_as<bool>;
};

namespace detail {
template <class T>
constexpr std::size_t output_buffer_size_of() noexcept {
    if constexpr (requires { T::output_buffer_size; }) {
        return T::output_buffer_size;
    } else {
        return 4096;
    }
}
template <class T>
constexpr std::size_t read_chunk_size_of() noexcept {
    if constexpr (requires { T::read_chunk_size; }) {
        return T::read_chunk_size;
    } else {
        return 512;
    }
}
}  // namespace detail

/// The bytes a connection over T buffers for sending (T::output_buffer_size if T declares it, else 4096).
template <class T>
inline constexpr std::size_t output_buffer_size_v = detail::output_buffer_size_of<T>();
/// The bytes a connection over T reads per call (T::read_chunk_size if T declares it, else 512).
template <class T>
inline constexpr std::size_t read_chunk_size_v = detail::read_chunk_size_of<T>();

/// Where reopening a transport is.
enum class reopen_result : std::uint8_t {
    open,         // open again
    in_progress,  // under way: call reopen() again
    failed,       // this attempt failed: last_error() says why; a later call tries again
};

/// A transport that can be opened again on the same address (see the top of this file).
template <class T>
concept reopenable_transport = transport<T> && requires(T& t) {
    { t.reopen() } -> std::same_as<reopen_result>;
};

/// An opened T, or why it could not be opened.
template <class T>
class open_result {
public:
    explicit open_result(T&& value) noexcept : value_(std::move(value)) {}
    explicit open_result(const error_text& error) noexcept : error_(error) {}

    [[nodiscard]] explicit operator bool() const noexcept { return value_.has_value(); }
    [[nodiscard]] bool ok() const noexcept { return value_.has_value(); }
    [[nodiscard]] T& operator*() noexcept { return *value_; }
    [[nodiscard]] T* operator->() noexcept { return &*value_; }
    [[nodiscard]] T& value() noexcept { return *value_; }
    /// "cannot connect to 127.0.0.1:8101: Connection refused" ("" when opened).
    [[nodiscard]] const error_text& error() const noexcept { return error_; }

private:
    std::optional<T> value_;
    error_text error_;
};

}  // namespace borg::body
