// borg/status.hpp - the status of a behavior instance and why it failed.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "borg/time.hpp"

namespace borg {

/// Each behavior instance is idle (not started, or restarted), running,
/// finished (its postcondition held) or stopped (by its parent, by an
/// exception it was asked to stop on, or by the executive).
enum class status : std::uint8_t { idle, running, finished, stopped };

[[nodiscard]] constexpr std::string_view to_string(status s) noexcept {
    switch (s) {
        case status::idle: return "idle";
        case status::running: return "running";
        case status::finished: return "finished";
        case status::stopped: return "stopped";
    }
    return "?";
}

/// Why the failed flag of an instance is set: what reasons() gives, one
/// value per reason (the instance keeps a compact record of it, see
/// failure_list).
struct failure_reason {
    enum kind_t { timeout, exception, set_failed } kind = set_failed;
    std::string_view text;  // the exception's source text; "timeout"; or set_failed's reason
    seconds at = 0;

    friend constexpr bool operator==(const failure_reason& a, const failure_reason& b) noexcept {
        return a.kind == b.kind && a.text == b.text;
    }
};

[[nodiscard]] constexpr std::string_view to_string(failure_reason::kind_t k) noexcept {
    switch (k) {
        case failure_reason::timeout: return "timeout";
        case failure_reason::exception: return "exception";
        case failure_reason::set_failed: return "set_failed";
    }
    return "?";
}

namespace detail {
/// A failure record's code: below the behavior's table size, an index into
/// its static table of texts (0 "timeout", 1 + k the k-th exception's
/// text); from text_code on, one of the instance's text slots (low two
/// bits) with its kind (the next two), for set_failed's reasons.
inline constexpr std::uint8_t text_code = 0xF0;
inline constexpr std::size_t failure_text_slots = 4;
/// The largest table (the timeout and the exceptions) a code can index.
inline constexpr std::size_t max_failure_table = text_code;
}  // namespace detail

/// The reasons of one instance as reasons() gives them, each once, in the
/// order they happened: size(), empty(), dropped(), r[i], contains(kind),
/// and iteration, each item a failure_reason (by value). A view: it reads
/// the instance's records, and sees what the instance sees, while the
/// instance lives.
class failure_view {
public:
    class iterator {
    public:
        using value_type = failure_reason;
        using difference_type = std::ptrdiff_t;
        using reference = failure_reason;
        constexpr iterator() noexcept = default;
        constexpr iterator(const failure_view* v, std::size_t i) noexcept : view_(v), i_(i) {}
        [[nodiscard]] constexpr failure_reason operator*() const noexcept { return (*view_)[i_]; }
        constexpr iterator& operator++() noexcept {
            ++i_;
            return *this;
        }
        constexpr iterator operator++(int) noexcept {
            iterator was = *this;
            ++i_;
            return was;
        }
        friend constexpr bool operator==(const iterator& a, const iterator& b) noexcept { return a.i_ == b.i_; }

    private:
        const failure_view* view_ = nullptr;
        std::size_t i_ = 0;
    };

    constexpr failure_view() noexcept = default;
    constexpr failure_view(const seconds* at, const std::uint8_t* codes, const std::string_view* texts,
                           const std::string_view* table, std::size_t size, std::size_t dropped) noexcept
        : at_(at), codes_(codes), texts_(texts), table_(table), size_(size), dropped_(dropped) {}

    /// Distinct reasons that did not fit.
    [[nodiscard]] constexpr std::size_t dropped() const noexcept { return dropped_; }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
    [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
    /// The i-th reason (i < size()).
    [[nodiscard]] constexpr failure_reason operator[](std::size_t i) const noexcept {
        const std::uint8_t c = codes_[i];
        if (c >= detail::text_code)
            return {static_cast<failure_reason::kind_t>((c >> 2) & 3u), texts_[c & 3u], at_[i]};
        return {c == 0 ? failure_reason::timeout : failure_reason::exception, table_[c], at_[i]};
    }
    [[nodiscard]] constexpr iterator begin() const noexcept { return {this, 0}; }
    [[nodiscard]] constexpr iterator end() const noexcept { return {this, size_}; }
    [[nodiscard]] constexpr bool contains(failure_reason::kind_t k) const noexcept {
        for (std::size_t i = 0; i != size_; ++i)
            if ((*this)[i].kind == k) return true;
        return false;
    }

private:
    const seconds* at_ = nullptr;
    const std::uint8_t* codes_ = nullptr;
    const std::string_view* texts_ = nullptr;
    const std::string_view* table_ = nullptr;
    std::size_t size_ = 0;
    std::size_t dropped_ = 0;
};

/// A failure_list<N> as the code shared by all N sees it: its records, its
/// capacity, its counts and the behavior's table of texts. Adding a reason
/// is the same for every N, so the instances of a graph's behaviors (each
/// with its own N) share it.
struct failure_sink {
    seconds* at;
    std::uint8_t* codes;
    std::string_view* texts;
    const std::string_view* table;  // 0: "timeout"; 1 + k: the k-th exception's text
    std::size_t table_size;
    std::size_t capacity;
    std::uint8_t& size;
    std::uint32_t& dropped;

    /// Adds a reason of the table (code < table_size) unless it is there; true if added.
    constexpr bool add(std::uint8_t code, seconds when) const noexcept {
        for (std::size_t i = 0; i != size; ++i)
            if (codes[i] == code) return false;
        return append(code, when);
    }
    /// Adds `r` unless the same reason (kind and text) is there; true if
    /// added. The timeout and the exceptions of the table take no text
    /// slot; any other reason takes one of the four.
    constexpr bool add(const failure_reason& r) const noexcept {
        if (r.kind != failure_reason::set_failed) {
            const std::size_t from = r.kind == failure_reason::timeout ? 0 : 1;
            const std::size_t to = r.kind == failure_reason::timeout ? 1 : table_size;
            for (std::size_t k = from; k < to && k < table_size; ++k)
                if (table[k] == r.text) return add(static_cast<std::uint8_t>(k), r.at);
        }
        std::size_t used = 0;
        for (std::size_t i = 0; i != size; ++i) {
            if (codes[i] < detail::text_code) continue;
            ++used;
            if (((codes[i] >> 2) & 3u) == static_cast<unsigned>(r.kind) && texts[codes[i] & 3u] == r.text) return false;
        }
        if (used == detail::failure_text_slots) return drop();
        texts[used] = r.text;  // a slot no record names yet: harmless if append() drops the reason
        return append(static_cast<std::uint8_t>(detail::text_code | (static_cast<unsigned>(r.kind) << 2) | used), r.at);
    }

private:
    constexpr bool append(std::uint8_t code, seconds when) const noexcept {
        if (size == capacity) return drop();
        at[size] = when;
        codes[size] = code;
        ++size;
        return true;
    }
    constexpr bool drop() const noexcept {
        if (dropped != UINT32_MAX) ++dropped;
        return false;
    }
};

/// The reasons an instance failed, each once, in the order they happened,
/// as compact records: a time stamp (exact) and a one-byte code each, the
/// code of the timeout or of an exception an index into the behavior's
/// static table of texts, and four text slots for set_failed's reasons.
/// Capacity N holds the timeout (if the behavior has one), every exception
/// and four set_failed reasons; reasons beyond them are counted in dropped.
/// The instance reads it through a failure_view (with its table).
template <std::size_t N>
class failure_list {
    static_assert(N <= 0xFF, "borg: an instance keeps at most 255 failure reasons");

public:
    /// Empty. User-provided, so that a value-initialized list (an instance's
    /// reasons_{}, built at each start of its parent) writes its two counts
    /// and does not first zero the records, which are read only up to size_.
    constexpr failure_list() noexcept {}

    constexpr void clear() noexcept {
        size_ = 0;
        dropped_ = 0;
    }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
    /// These records, with the behavior's table of texts.
    [[nodiscard]] constexpr failure_view view(const std::string_view* table) const noexcept {
        return {at_, codes_, texts_, table, size_, dropped_};
    }
    /// This list for the code shared by all capacities.
    [[nodiscard]] constexpr failure_sink sink(const std::string_view* table, std::size_t table_size) noexcept {
        return {at_, codes_, texts_, table, table_size, N, size_, dropped_};
    }

private:
    // No initializer for the records: only the first size_ are read.
    seconds at_[N];
    std::string_view texts_[detail::failure_text_slots];
    std::uint32_t dropped_ = 0;
    std::uint8_t codes_[N];
    std::uint8_t size_ = 0;
};

/// A short list of at most N items, without allocation (the children lists
/// an implementation's context gives).
template <class T, std::size_t N>
class fixed_list {
public:
    constexpr void push_back(const T& v) noexcept {
        if (size_ < N) items_[size_++] = v;
    }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
    [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
    [[nodiscard]] constexpr const T& operator[](std::size_t i) const noexcept { return items_[i]; }
    [[nodiscard]] constexpr const T* begin() const noexcept { return items_.data(); }
    [[nodiscard]] constexpr const T* end() const noexcept { return items_.data() + size_; }
    [[nodiscard]] constexpr bool contains(const T& v) const noexcept {
        for (std::size_t i = 0; i != size_; ++i)
            if (items_[i] == v) return true;
        return false;
    }

private:
    std::array<T, N == 0 ? 1 : N> items_{};
    std::size_t size_ = 0;
};

}  // namespace borg
