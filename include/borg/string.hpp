// borg/string.hpp - a string of fixed capacity that never allocates.
#pragma once

#include <cstddef>
#include <string_view>

namespace borg {

/// Text of at most Capacity characters, stored inline. The type of
/// `string` parameters and memory keys. Built from a literal, an over-long
/// text is a build error; assigned at run time, it is refused (`assign`
/// returns false and the old text stays) rather than cut short.
template <std::size_t Capacity>
class string {
public:
    constexpr string() noexcept = default;

    template <std::size_t M>
    constexpr string(const char (&literal)[M]) noexcept {
        static_assert(M - 1 <= Capacity,
                      "borg::string: the literal is longer than the string's capacity");
        assign(std::string_view{literal, M - 1});
    }

    /// Replaces the text; false (and nothing changed) if it does not fit.
    constexpr bool assign(std::string_view text) noexcept {
        if (text.size() > Capacity) return false;
        for (std::size_t i = 0; i != text.size(); ++i) chars_[i] = text[i];
        for (std::size_t i = text.size(); i != Capacity + 1; ++i) chars_[i] = '\0';
        size_ = text.size();
        return true;
    }

    [[nodiscard]] static constexpr std::size_t capacity() noexcept { return Capacity; }
    [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
    [[nodiscard]] constexpr std::string_view view() const noexcept { return {chars_, size_}; }
    [[nodiscard]] constexpr const char* c_str() const noexcept { return chars_; }
    constexpr operator std::string_view() const noexcept { return view(); }

    // A template for strings of any capacity, so that `s == "cup"` (one
    // user conversion, to std::string_view) and `s == other` (none) are
    // never ambiguous.
    template <std::size_t M>
    friend constexpr bool operator==(const string& a, const string<M>& b) noexcept {
        return a.view() == b.view();
    }
    friend constexpr bool operator==(const string& a, std::string_view b) noexcept {
        return a.view() == b;
    }

private:
    char chars_[Capacity + 1]{};
    std::size_t size_ = 0;
};

template <class T>
inline constexpr bool is_borg_string_v = false;
template <std::size_t N>
inline constexpr bool is_borg_string_v<string<N>> = true;

}  // namespace borg
