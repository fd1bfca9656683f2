// borg/body/arcos/packet.hpp - one ARCOS packet: framing, checksum, writer, reader.
//
//   auto p = borg::body::arcos::packet_writer{0x0B}.arg_int(250).finish();  // VEL 250
//   // p->wire() == FA FB 06 0B 3B FA 00 05 3B
//
// A packet, in either direction, is
//   0xFA 0xFB | N | type | data ... | checksum (high byte, low byte)
// where N is the number of bytes after itself: the type byte, the data and
// the two checksum bytes. So N >= 3, and a packet is N + 3 <= 258 bytes.
// Fields are little-endian; the checksum is the one big-endian field. It is
// computed over the type and data bytes: each pair (a, b) is the word
// a * 256 + b, words are summed modulo 2^16, and a last unpaired byte is
// XORed into the low byte of the sum.
//
// - `packet`: the bytes of one packet, stored inline (no allocation);
//   packet::make(type, data) builds one from its data bytes.
// - `packet_view`: a complete, checked packet in bytes owned elsewhere.
// - `packet_writer`: builds a packet field by field and refuses (ok() turns
//   false, finish() gives nothing) any field that would take N past its
//   limit; the limit is 200 by default, what every known peer accepts.
// - `packet_reader`: reads the fields of a packet's data in order; `has(n)`
//   tells whether n more bytes remain, for the optional fields at the end of
//   a packet. A read past the end gives 0 and sets overrun().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace borg::body::arcos {

using byte_span = std::span<const std::uint8_t>;

inline constexpr std::uint8_t header_byte1 = 0xFA;
inline constexpr std::uint8_t header_byte2 = 0xFB;
/// 0xFA 0xFB and the count byte.
inline constexpr std::size_t header_size = 3;
/// The smallest count: a type byte and the checksum.
inline constexpr std::size_t min_count = 3;
/// The count is one byte.
inline constexpr std::size_t max_count = 255;
inline constexpr std::size_t max_packet_size = header_size + max_count;  // 258
/// The largest count this library writes unless told otherwise (ARIA's
/// buffers and AMRISim both assume packets of about 200 bytes).
inline constexpr std::size_t safe_count = 200;

/// The type byte in front of a client command's argument.
inline constexpr std::uint8_t arg_type_positive = 0x3B;  // an integer >= 0: its value follows
inline constexpr std::uint8_t arg_type_negative = 0x1B;  // an integer < 0: its magnitude follows
inline constexpr std::uint8_t arg_type_string = 0x2B;    // a length byte and characters follow

/// The three bytes of a client command's integer argument in
/// -65535..65535: 0x3B and the value, or 0x1B and the magnitude; 2 bytes,
/// little-endian.
[[nodiscard]] constexpr std::array<std::uint8_t, 3> int_arg_bytes(std::int32_t v) noexcept {
    const auto magnitude = static_cast<std::uint16_t>(v < 0 ? -v : v);
    return {v < 0 ? arg_type_negative : arg_type_positive, static_cast<std::uint8_t>(magnitude & 0xFF),
            static_cast<std::uint8_t>(magnitude >> 8)};
}

/// The checksum of a packet's type and data bytes (everything between the
/// count byte and the checksum).
[[nodiscard]] constexpr std::uint16_t checksum(byte_span body) noexcept {
    std::uint16_t sum = 0;
    std::size_t i = 0;
    for (; i + 1 < body.size(); i += 2) {
        sum = static_cast<std::uint16_t>(sum + ((body[i] << 8) | body[i + 1]));
    }
    if (i < body.size()) sum = static_cast<std::uint16_t>(sum ^ body[i]);
    return sum;
}

/// A complete packet with a good checksum, in bytes owned by someone else.
class packet_view {
public:
    constexpr packet_view() noexcept = default;

    /// `wire` as a packet, if it is exactly one well-formed packet: the two
    /// header bytes, a count of at least 3 that matches the size, and a
    /// checksum that matches the bytes.
    [[nodiscard]] static constexpr std::optional<packet_view> from_wire(byte_span wire) noexcept {
        if (wire.size() < header_size + min_count || wire.size() > max_packet_size) return std::nullopt;
        if (wire[0] != header_byte1 || wire[1] != header_byte2) return std::nullopt;
        if (std::size_t{wire[2]} + header_size != wire.size()) return std::nullopt;
        const std::size_t n = wire.size();
        const auto stored = static_cast<std::uint16_t>((wire[n - 2] << 8) | wire[n - 1]);
        if (checksum(wire.subspan(header_size, n - header_size - 2)) != stored) return std::nullopt;
        packet_view v;
        v.wire_ = wire;
        return v;
    }

    /// All the bytes, 0xFA to the checksum.
    [[nodiscard]] constexpr byte_span wire() const noexcept { return wire_; }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return wire_.size(); }
    /// The count byte N.
    [[nodiscard]] constexpr std::uint8_t count() const noexcept { return wire_[2]; }
    /// The packet type (robot to client) or command number (client to robot).
    [[nodiscard]] constexpr std::uint8_t type() const noexcept { return wire_[3]; }
    /// The data bytes after the type byte, without the checksum.
    [[nodiscard]] constexpr byte_span data() const noexcept {
        return wire_.subspan(header_size + 1, wire_.size() - header_size - 3);
    }
    /// The type and data bytes: what the checksum covers.
    [[nodiscard]] constexpr byte_span body() const noexcept {
        return wire_.subspan(header_size, wire_.size() - header_size - 2);
    }

private:
    byte_span wire_{};
};

/// The bytes of one packet, at most 258, stored inline.
class packet {
public:
    constexpr packet() noexcept = default;

    /// A copy of a checked packet.
    constexpr explicit packet(packet_view v) noexcept {
        for (std::size_t i = 0; i != v.size(); ++i) bytes_[i] = v.wire()[i];
        size_ = v.size();
    }

    /// The packet of a type and its data bytes, count and checksum filled
    /// in (what packet_writer builds, without its field checks); empty if
    /// the data pass the count's limit (more than max_count - 3 bytes).
    [[nodiscard]] static constexpr packet make(std::uint8_t type, byte_span data) noexcept {
        packet p;
        if (data.size() > max_count - min_count) return p;
        const std::size_t n = data.size() + min_count;
        p.bytes_[0] = header_byte1;
        p.bytes_[1] = header_byte2;
        p.bytes_[2] = static_cast<std::uint8_t>(n);
        p.bytes_[3] = type;
        for (std::size_t i = 0; i != data.size(); ++i) p.bytes_[header_size + 1 + i] = data[i];
        const std::uint16_t sum = checksum(byte_span{p.bytes_.data() + header_size, n - 2});
        p.bytes_[n + 1] = static_cast<std::uint8_t>(sum >> 8);
        p.bytes_[n + 2] = static_cast<std::uint8_t>(sum & 0xFF);
        p.size_ = n + header_size;
        return p;
    }

    [[nodiscard]] constexpr byte_span wire() const noexcept { return {bytes_.data(), size_}; }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
    [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
    /// The packet as a view (empty() must be false).
    [[nodiscard]] constexpr packet_view view() const noexcept { return *packet_view::from_wire(wire()); }
    [[nodiscard]] constexpr std::uint8_t type() const noexcept { return bytes_[3]; }
    [[nodiscard]] constexpr byte_span data() const noexcept { return view().data(); }

    friend constexpr bool operator==(const packet& a, const packet& b) noexcept {
        if (a.size_ != b.size_) return false;
        for (std::size_t i = 0; i != a.size_; ++i) {
            if (a.bytes_[i] != b.bytes_[i]) return false;
        }
        return true;
    }

private:
    friend class packet_writer;
    std::array<std::uint8_t, max_packet_size> bytes_{};
    std::size_t size_ = 0;
};

/// Builds one packet: the type byte, then fields in order, then finish().
/// A field that does not fit (or is out of range) is refused: nothing of it
/// is written, ok() is false from then on and finish() gives nothing.
class packet_writer {
public:
    /// `limit` is the largest count N the packet may reach (at most 255).
    constexpr explicit packet_writer(std::uint8_t type, std::size_t limit = safe_count) noexcept
        : limit_(limit < min_count ? min_count : (limit > max_count ? max_count : limit)) {
        p_.bytes_[0] = header_byte1;
        p_.bytes_[1] = header_byte2;
        p_.bytes_[3] = type;
        p_.size_ = header_size + 1;
    }

    constexpr packet_writer& u8(std::uint8_t v) noexcept {
        if (reserve(1)) put(v);
        return *this;
    }
    constexpr packet_writer& i8(std::int8_t v) noexcept { return u8(static_cast<std::uint8_t>(v)); }
    constexpr packet_writer& u16(std::uint16_t v) noexcept {
        if (reserve(2)) {
            put(static_cast<std::uint8_t>(v & 0xFF));
            put(static_cast<std::uint8_t>(v >> 8));
        }
        return *this;
    }
    constexpr packet_writer& i16(std::int16_t v) noexcept { return u16(static_cast<std::uint16_t>(v)); }
    constexpr packet_writer& u32(std::uint32_t v) noexcept {
        if (reserve(4)) {
            for (int shift = 0; shift != 32; shift += 8) put(static_cast<std::uint8_t>((v >> shift) & 0xFF));
        }
        return *this;
    }
    constexpr packet_writer& i32(std::int32_t v) noexcept { return u32(static_cast<std::uint32_t>(v)); }

    /// Raw bytes.
    constexpr packet_writer& bytes(byte_span b) noexcept {
        if (reserve(b.size())) {
            for (const std::uint8_t c : b) put(c);
        }
        return *this;
    }
    /// Raw characters, no terminator.
    constexpr packet_writer& chars(std::string_view s) noexcept {
        if (reserve(s.size())) {
            for (const char c : s) put(static_cast<std::uint8_t>(c));
        }
        return *this;
    }
    /// Characters and a NUL (the strings of robot-to-client packets). A text
    /// that holds a NUL itself is refused: it could not be read back.
    constexpr packet_writer& cstring(std::string_view s) noexcept {
        if (s.find('\0') != std::string_view::npos) return fail();
        if (reserve(s.size() + 1)) {
            for (const char c : s) put(static_cast<std::uint8_t>(c));
            put(0);
        }
        return *this;
    }

    /// A client command's integer argument: 0x3B and the value, or 0x1B and
    /// the magnitude for a negative value; then 2 bytes, little-endian. Values
    /// in -65535..65535 can be written; others are refused.
    constexpr packet_writer& arg_int(std::int32_t v) noexcept {
        if (v > 0xFFFF || v < -0xFFFF) return fail();
        return bytes(int_arg_bytes(v));
    }
    /// A client command's string argument: 0x2B, the length, the characters;
    /// with `nul`, a NUL after them that the length does not count (as
    /// ARIA's comStr sends). At most 255 characters.
    constexpr packet_writer& arg_string(std::string_view s, bool nul = false) noexcept {
        if (s.size() > 255) return fail();
        if (reserve(2 + s.size() + (nul ? 1 : 0))) {
            put(arg_type_string);
            put(static_cast<std::uint8_t>(s.size()));
            for (const char c : s) put(static_cast<std::uint8_t>(c));
            if (nul) put(0);
        }
        return *this;
    }

    /// False once a field was refused.
    [[nodiscard]] constexpr bool ok() const noexcept { return ok_; }
    /// The count N the packet has so far (checksum included).
    [[nodiscard]] constexpr std::size_t count() const noexcept { return p_.size_ - header_size + 2; }
    /// How many more data bytes fit.
    [[nodiscard]] constexpr std::size_t room() const noexcept { return limit_ - count(); }

    /// The finished packet: count and checksum filled in; nothing if a field was refused.
    [[nodiscard]] constexpr std::optional<packet> finish() const noexcept {
        if (!ok_) return std::nullopt;
        packet out = p_;
        const std::size_t n = count();
        out.bytes_[2] = static_cast<std::uint8_t>(n);
        const std::uint16_t sum = checksum(byte_span{out.bytes_.data() + header_size, n - 2});
        out.bytes_[out.size_++] = static_cast<std::uint8_t>(sum >> 8);
        out.bytes_[out.size_++] = static_cast<std::uint8_t>(sum & 0xFF);
        return out;
    }

private:
    constexpr bool reserve(std::size_t n) noexcept {
        if (!ok_) return false;
        if (n > room()) {
            ok_ = false;
            return false;
        }
        return true;
    }
    constexpr packet_writer& fail() noexcept {
        ok_ = false;
        return *this;
    }
    constexpr void put(std::uint8_t b) noexcept { p_.bytes_[p_.size_++] = b; }

    packet p_{};
    std::size_t limit_;
    bool ok_ = true;
};

/// Reads fields in order from a packet's data bytes (after the type byte).
class packet_reader {
public:
    constexpr explicit packet_reader(byte_span data) noexcept : data_(data) {}
    constexpr explicit packet_reader(packet_view p) noexcept : data_(p.data()) {}

    [[nodiscard]] constexpr std::size_t remaining() const noexcept { return data_.size() - pos_; }
    [[nodiscard]] constexpr bool has(std::size_t n) const noexcept { return remaining() >= n; }
    [[nodiscard]] constexpr bool empty() const noexcept { return remaining() == 0; }
    [[nodiscard]] constexpr std::size_t position() const noexcept { return pos_; }
    /// True once a read asked for more bytes than remained.
    [[nodiscard]] constexpr bool overrun() const noexcept { return overrun_; }

    constexpr std::uint8_t u8() noexcept {
        if (pos_ >= data_.size()) return static_cast<std::uint8_t>(take(1));  // overrun
        return data_[pos_++];
    }
    constexpr std::int8_t i8() noexcept { return static_cast<std::int8_t>(u8()); }
    constexpr std::uint16_t u16() noexcept {
        if (data_.size() - pos_ < 2) return static_cast<std::uint16_t>(take(2));  // overrun
        const auto v = static_cast<std::uint16_t>(data_[pos_] | (data_[pos_ + 1] << 8));
        pos_ += 2;
        return v;
    }
    constexpr std::int16_t i16() noexcept { return static_cast<std::int16_t>(u16()); }
    constexpr std::uint32_t u32() noexcept { return take(4); }
    constexpr std::int32_t i32() noexcept { return static_cast<std::int32_t>(take(4)); }

    /// The next n bytes (fewer, and overrun(), if fewer remain).
    constexpr byte_span bytes(std::size_t n) noexcept {
        if (n > remaining()) {
            overrun_ = true;
            n = remaining();
        }
        const byte_span out = data_.subspan(pos_, n);
        pos_ += n;
        return out;
    }
    constexpr void skip(std::size_t n) noexcept { (void)bytes(n); }

    /// The bytes up to the next NUL, which is consumed too. Without a NUL:
    /// the rest of the data, and overrun().
    constexpr byte_span cstring_bytes() noexcept {
        std::size_t end = pos_;
        while (end < data_.size() && data_[end] != 0) ++end;
        const byte_span out = data_.subspan(pos_, end - pos_);
        if (end < data_.size()) {
            pos_ = end + 1;
        } else {
            pos_ = end;
            overrun_ = true;
        }
        return out;
    }
    /// cstring_bytes() as text (a view into the packet's bytes).
    std::string_view cstring() noexcept { return as_text(cstring_bytes()); }

    /// Bytes seen as characters.
    [[nodiscard]] static std::string_view as_text(byte_span b) noexcept {
        return {reinterpret_cast<const char*>(b.data()), b.size()};
    }

private:
    constexpr std::uint32_t take(std::size_t n) noexcept {
        if (n > remaining()) {
            overrun_ = true;
            pos_ = data_.size();
            return 0;
        }
        std::uint32_t v = 0;
        for (std::size_t i = 0; i != n; ++i) v |= std::uint32_t{data_[pos_ + i]} << (8 * i);
        pos_ += n;
        return v;
    }

    byte_span data_;
    std::size_t pos_ = 0;
    bool overrun_ = false;
};

/// Whether bytes spell a text (for constant-evaluated comparisons).
[[nodiscard]] constexpr bool bytes_equal(byte_span b, std::string_view s) noexcept {
    if (b.size() != s.size()) return false;
    for (std::size_t i = 0; i != b.size(); ++i) {
        if (b[i] != static_cast<std::uint8_t>(s[i])) return false;
    }
    return true;
}

}  // namespace borg::body::arcos
