// borg/body/arcos/decoder.hpp - finds ARCOS packets in a stream of bytes.
//
//   borg::body::arcos::decoder d;                       // or decoder{known_types, timeout}
//   d.feed(bytes_read, now, [&](borg::body::arcos::packet_view p) { ... });
//   d.poll(now, on_packet);                              // no bytes, but time passed
//
// Bytes go in as they arrive, one at a time or any number at once, each
// batch with the caller's time of arrival (borg never reads a clock). A
// packet is handed to the callback as soon as its last byte is in, as a
// view into the decoder's buffer that is valid during the call only (the
// callback must not feed this decoder). Everything else is dropped and
// counted in stats():
// - bytes before a header (junk: a modem string, the tail of a packet whose
//   start was missed) are skipped; a 0xFA not followed by 0xFB is junk too;
// - a header with a count under 3 (bad_length);
// - a packet whose checksum is wrong (bad_checksum);
// - a packet whose bytes stop, after its header, for longer than the
//   timeout (truncated), noticed at the next feed or poll;
// - a good packet of a type the caller did not list as known (unknown_type).
// After a bad length, a bad checksum or a truncation the decoder looks for
// the next header from the byte after the failed header, through the bytes
// it already holds, so a false header in junk (whose count swallowed a real
// packet) costs nothing but the junk. Bytes inside a packet are never taken
// for headers, so a 0xFA in a packet's data is only data.
// The buffer holds one packet (258 bytes) and is never read or written
// beyond; nothing allocates.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "borg/body/arcos/packet.hpp"
#include "borg/time.hpp"

namespace borg::body::arcos {

/// A set of packet types (or command numbers), 0-255.
class type_set {
public:
    constexpr type_set() noexcept = default;

    [[nodiscard]] static constexpr type_set all() noexcept {
        type_set s;
        for (auto& w : s.bits_) w = ~std::uint64_t{0};
        return s;
    }
    constexpr type_set& add(std::uint8_t t) noexcept {
        bits_[t >> 6] |= std::uint64_t{1} << (t & 63);
        return *this;
    }
    /// first..last, both included.
    constexpr type_set& add_range(std::uint8_t first, std::uint8_t last) noexcept {
        for (unsigned t = first; t <= last; ++t) add(static_cast<std::uint8_t>(t));
        return *this;
    }
    constexpr type_set& remove(std::uint8_t t) noexcept {
        bits_[t >> 6] &= ~(std::uint64_t{1} << (t & 63));
        return *this;
    }
    [[nodiscard]] constexpr bool contains(std::uint8_t t) const noexcept {
        return (bits_[t >> 6] >> (t & 63)) & 1u;
    }

private:
    std::array<std::uint64_t, 4> bits_{};
};

/// The robot-to-client types a client of an ARCOS robot or of AMRISim
/// handles: the SYNC echoes 0-2, CONFIG 0x20, the SIPs 0x30-0x3F,
/// AMRISim's laser 0x60-0x61, SIMSTAT 0x62, SIMINFO 0x63 and map-changed
/// 0x66, ENCODER 0x90, GYRO 0x98, the aux serial 0xB0 and 0xB8, GRIPPER
/// 0xE0, IO 0xF0.
[[nodiscard]] constexpr type_set client_packet_types() noexcept {
    type_set s;
    s.add_range(0x00, 0x02).add(0x20).add_range(0x30, 0x3F).add_range(0x60, 0x63).add(0x66);
    s.add(0x90).add(0x98).add(0xB0).add(0xB8).add(0xE0).add(0xF0);
    return s;
}

/// What a decoder has seen.
struct decoder_stats {
    std::uint64_t packets = 0;        // delivered to the callback
    std::uint64_t bad_checksum = 0;   // dropped: checksum did not match
    std::uint64_t bad_length = 0;     // dropped: count byte under 3
    std::uint64_t truncated = 0;      // dropped: bytes stopped before the packet was complete
    std::uint64_t unknown_type = 0;   // dropped: good packet, type not known
    std::uint64_t skipped_bytes = 0;  // junk outside any packet

    /// Packets dropped for any reason.
    [[nodiscard]] constexpr std::uint64_t dropped() const noexcept {
        return bad_checksum + bad_length + truncated + unknown_type;
    }
    friend constexpr bool operator==(const decoder_stats&, const decoder_stats&) noexcept = default;
};

class decoder {
public:
    /// The longest pause inside a packet before it is given up (ARIA's rule).
    static constexpr seconds default_timeout = 0.1;

    constexpr explicit decoder(type_set known = type_set::all(), seconds timeout = default_timeout) noexcept
        : known_(known), timeout_(timeout) {}

    /// Bytes that arrived at `now`. Calls on_packet(packet_view) for each
    /// packet they complete.
    template <class OnPacket>
    constexpr void feed(byte_span bytes, seconds now, OnPacket&& on_packet) {
        expire(now, on_packet);
        if (bytes.empty()) return;
        last_byte_ = now;
        // As many bytes as the buffer takes, then every decision they allow:
        // the same packets and counts as one byte at a time (drain() decides
        // on the bytes held, whatever follows them), for far fewer passes.
        std::size_t i = 0;
        while (i != bytes.size()) {
            const std::size_t room = buf_.size() - len_;  // >= 1: drain() leaves at most max_packet_size - 1 bytes
            const std::size_t n = room < bytes.size() - i ? room : bytes.size() - i;
            for (std::size_t k = 0; k != n; ++k) buf_[len_ + k] = bytes[i + k];
            len_ += n;
            i += n;
            drain(on_packet);
        }
    }
    template <class OnPacket>
    constexpr void feed(std::uint8_t byte, seconds now, OnPacket&& on_packet) {
        const std::uint8_t one[1] = {byte};
        feed(byte_span{one}, now, on_packet);
    }
    /// No bytes, but the time is `now`: gives up a packet whose bytes stopped
    /// too long ago (which may deliver packets found in its bytes).
    template <class OnPacket>
    constexpr void poll(seconds now, OnPacket&& on_packet) {
        expire(now, on_packet);
    }

    /// Forgets the bytes held (statistics stay).
    constexpr void reset() noexcept {
        len_ = 0;
        replay_ = 0;
    }
    constexpr void reset_stats() noexcept { stats_ = {}; }

    [[nodiscard]] constexpr const decoder_stats& stats() const noexcept { return stats_; }
    /// Bytes held for a packet not yet complete (never more than 257 between calls).
    [[nodiscard]] constexpr std::size_t buffered() const noexcept { return len_; }
    /// Whether a packet has begun (its two header bytes are in).
    [[nodiscard]] constexpr bool receiving() const noexcept { return len_ >= 2; }
    [[nodiscard]] constexpr const type_set& known_types() const noexcept { return known_; }
    constexpr void set_known_types(type_set known) noexcept { known_ = known; }
    [[nodiscard]] constexpr seconds timeout() const noexcept { return timeout_; }
    /// When the last byte came (the time given to feed()); a packet begun
    /// is given up once more than timeout() passed since.
    [[nodiscard]] constexpr seconds last_byte() const noexcept { return last_byte_; }

private:
    template <class OnPacket>
    constexpr void expire(seconds now, OnPacket& on_packet) {
        while (len_ != 0 && now - last_byte_ > timeout_) {
            if (len_ == 1) {
                skip(1);  // a lone 0xFA long ago: not a packet
            } else {
                ++stats_.truncated;
                fail(len_);
                drain(on_packet);
            }
        }
    }

    /// Takes every decision the held bytes allow. Afterwards the buffer is
    /// empty or holds the start of one packet: 0xFA, then 0xFB, then a count
    /// N >= 3 and fewer than N + 3 bytes.
    template <class OnPacket>
    constexpr void drain(OnPacket& on_packet) {
        while (len_ != 0) {
            if (buf_[0] != header_byte1) {
                std::size_t i = 1;
                while (i < len_ && buf_[i] != header_byte1) ++i;
                skip(i);
                continue;
            }
            if (len_ < 2) return;
            if (buf_[1] != header_byte2) {
                skip(1);
                continue;
            }
            if (len_ < header_size) return;
            const std::size_t count = buf_[2];
            if (count < min_count) {
                ++stats_.bad_length;
                fail(header_size);
                continue;
            }
            const std::size_t size = header_size + count;
            if (len_ < size) return;
            const auto p = packet_view::from_wire(byte_span{buf_.data(), size});
            if (!p) {
                ++stats_.bad_checksum;
                fail(size);
                continue;
            }
            if (!known_.contains(p->type())) {
                ++stats_.unknown_type;
            } else {
                ++stats_.packets;
                on_packet(*p);
            }
            consume(size);
        }
    }

    /// Drops n junk bytes from the front.
    constexpr void skip(std::size_t n) noexcept {
        const std::size_t replayed = n < replay_ ? n : replay_;
        stats_.skipped_bytes += n - replayed;
        replay_ -= replayed;
        drop_front(n);
    }
    /// Drops the n bytes of a packet that was handled.
    constexpr void consume(std::size_t n) noexcept {
        replay_ -= n < replay_ ? n : replay_;
        drop_front(n);
    }
    /// A candidate packet of n bytes failed: drop its header bytes and look
    /// again through the rest, which is not counted as junk when skipped.
    constexpr void fail(std::size_t n) noexcept {
        const std::size_t rest = n - 2;
        const std::size_t left = replay_ > 2 ? replay_ - 2 : 0;
        replay_ = left > rest ? left : rest;
        drop_front(2);
    }
    constexpr void drop_front(std::size_t n) noexcept {
        if (n >= len_) {
            len_ = 0;
            replay_ = 0;
            return;
        }
        for (std::size_t i = n; i != len_; ++i) buf_[i - n] = buf_[i];
        len_ -= n;
        if (replay_ > len_) replay_ = len_;
    }

    type_set known_;
    seconds timeout_;
    seconds last_byte_ = 0;
    decoder_stats stats_{};
    std::size_t len_ = 0;
    std::size_t replay_ = 0;  // leading bytes that were inside a failed candidate
    std::array<std::uint8_t, max_packet_size> buf_{};  // last, so an overrun would leave the object
};

}  // namespace borg::body::arcos
