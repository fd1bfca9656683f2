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

/// Why the failed flag of an instance is set.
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

/// A failure_list<N> as the code shared by all N sees it: its items, its
/// capacity and its counts. Adding a reason is the same for every N, so
/// the instances of a graph's behaviors (each with its own N) share it.
struct failure_sink {
    failure_reason* items;
    std::size_t capacity;
    std::size_t& size;
    std::size_t& dropped;

    /// Adds `r` unless the same reason is already there; true if added.
    constexpr bool add(const failure_reason& r) const noexcept {
        for (std::size_t i = 0; i != size; ++i)
            if (items[i] == r) return false;
        if (size == capacity) {
            ++dropped;
            return false;
        }
        items[size++] = r;
        return true;
    }
};

/// The reasons an instance failed, each once, in the order they happened.
/// Capacity N holds the timeout, every exception and a few set_failed
/// reasons; reasons beyond it are counted in dropped().
template <std::size_t N>
class failure_list {
public:
    /// Adds `r` unless the same reason is already there; true if added.
    constexpr bool add(const failure_reason& r) noexcept { return sink().add(r); }
    constexpr void clear() noexcept { size_ = dropped_ = 0; }
    /// Distinct reasons that did not fit.
    [[nodiscard]] constexpr std::size_t dropped() const noexcept { return dropped_; }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
    [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
    [[nodiscard]] constexpr const failure_reason& operator[](std::size_t i) const noexcept { return items_[i]; }
    [[nodiscard]] constexpr const failure_reason* begin() const noexcept { return items_.data(); }
    [[nodiscard]] constexpr const failure_reason* end() const noexcept { return items_.data() + size_; }
    [[nodiscard]] constexpr bool contains(failure_reason::kind_t k) const noexcept {
        for (std::size_t i = 0; i != size_; ++i)
            if (items_[i].kind == k) return true;
        return false;
    }
    /// This list for the code shared by all capacities.
    [[nodiscard]] constexpr failure_sink sink() noexcept { return {items_.data(), N, size_, dropped_}; }

private:
    std::array<failure_reason, N> items_{};
    std::size_t size_ = 0;
    std::size_t dropped_ = 0;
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
