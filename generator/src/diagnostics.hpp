// Diagnostics of borg-gen: `FILE:LINE:COL: error: MESSAGE`, the line, a caret.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace borg::gen {

/// A place in the source: which input file (0 for the first), 1-based line
/// and column (columns count characters).
struct position {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    std::uint16_t file = 0;
    friend bool operator==(const position&, const position&) = default;
};

struct diagnostic {
    position where;
    std::string message;
};

/// The text of behaviors.config with its line table: turns byte offsets into
/// positions and back, and prints diagnostics the way a compiler does.
class source_file {
public:
    source_file(std::string name, std::string text, std::uint16_t index = 0);

    [[nodiscard]] const std::string& name() const noexcept { return name_; }
    [[nodiscard]] const std::string& text() const noexcept { return text_; }
    /// Which input file this is (the `file` of its positions).
    [[nodiscard]] std::uint16_t index() const noexcept { return index_; }

    [[nodiscard]] position position_of(std::size_t offset) const noexcept;
    [[nodiscard]] std::size_t offset_of(position p) const noexcept;
    [[nodiscard]] std::string_view line_text(std::uint32_t line) const noexcept;

    /// `name:line:col: error: message`, the line, and a caret under the column.
    [[nodiscard]] std::string format(const diagnostic& d) const;

private:
    std::string name_;
    std::string text_;
    std::uint16_t index_ = 0;
    std::vector<std::size_t> line_starts_;
};

/// Errors collected while reading one file.
class diagnostics {
public:
    void error(position where, std::string message) { list_.push_back({where, std::move(message)}); }
    [[nodiscard]] bool empty() const noexcept { return list_.empty(); }
    [[nodiscard]] std::size_t size() const noexcept { return list_.size(); }
    [[nodiscard]] const std::vector<diagnostic>& list() const noexcept { return list_; }
    /// Sorted by position, duplicates removed.
    void sort();

private:
    std::vector<diagnostic> list_;
};

/// The declared name nearest to `name`, or empty if none is close enough.
[[nodiscard]] std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates);

/// "; did you mean 'x'?" or empty.
[[nodiscard]] std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace borg::gen
