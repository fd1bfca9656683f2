#include "diagnostics.hpp"

#include <algorithm>
#include <cctype>

namespace borg::gen {

namespace {

bool is_continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

source_file::source_file(std::string name, std::string text, std::uint16_t index)
    : name_(std::move(name)), text_(std::move(text)), index_(index) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i != text_.size(); ++i)
        if (text_[i] == '\n') line_starts_.push_back(i + 1);
}

position source_file::position_of(std::size_t offset) const noexcept {
    offset = std::min(offset, text_.size());
    auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    const std::size_t line_index = static_cast<std::size_t>(it - line_starts_.begin()) - 1;
    std::uint32_t column = 1;
    for (std::size_t i = line_starts_[line_index]; i < offset; ++i)
        if (!is_continuation_byte(text_[i])) ++column;
    return {static_cast<std::uint32_t>(line_index + 1), column, index_};
}

std::size_t source_file::offset_of(position p) const noexcept {
    if (p.line == 0 || p.line > line_starts_.size()) return text_.size();
    std::size_t i = line_starts_[p.line - 1];
    for (std::uint32_t column = 1; column < p.column && i < text_.size() && text_[i] != '\n'; ++column) {
        ++i;
        while (i < text_.size() && is_continuation_byte(text_[i])) ++i;
    }
    return i;
}

std::string_view source_file::line_text(std::uint32_t line) const noexcept {
    if (line == 0 || line > line_starts_.size()) return {};
    const std::size_t begin = line_starts_[line - 1];
    std::size_t end = text_.find('\n', begin);
    if (end == std::string::npos) end = text_.size();
    if (end > begin && text_[end - 1] == '\r') --end;
    return std::string_view{text_}.substr(begin, end - begin);
}

std::string source_file::format(const diagnostic& d) const {
    std::string out = name_;
    if (d.where.line != 0) {
        out += ':' + std::to_string(d.where.line) + ':' + std::to_string(d.where.column);
    }
    out += ": error: " + d.message + '\n';
    if (d.where.line != 0) {
        const std::string_view line = line_text(d.where.line);
        std::string caret;
        std::uint32_t column = 1;
        for (std::size_t i = 0; i < line.size() && column < d.where.column; ++i) {
            if (is_continuation_byte(line[i])) continue;
            caret += line[i] == '\t' ? '\t' : ' ';
            ++column;
        }
        out += std::string(line) + '\n' + caret + "^\n";
    }
    return out;
}

void diagnostics::sort() {
    std::stable_sort(list_.begin(), list_.end(), [](const diagnostic& a, const diagnostic& b) {
        if (a.where.file != b.where.file) return a.where.file < b.where.file;
        return a.where.line != b.where.line ? a.where.line < b.where.line : a.where.column < b.where.column;
    });
    list_.erase(std::unique(list_.begin(), list_.end(),
                            [](const diagnostic& a, const diagnostic& b) {
                                return a.where == b.where && a.message == b.message;
                            }),
                list_.end());
}

namespace {

std::string folded(std::string_view s) {
    std::string out;
    for (char c : s)
        if (c != '_' && c != ' ' && c != '.') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

}  // namespace

std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
    const std::string key = folded(name);
    std::string best;
    std::size_t best_distance = std::string::npos;
    for (const auto& c : candidates) {
        if (c == name) continue;
        const std::size_t d = folded(c) == key ? 0 : edit_distance(name, c);
        if (d < best_distance) {
            best_distance = d;
            best = c;
        }
    }
    const std::size_t limit = std::max<std::size_t>(1, (name.size() + 2) / 3);
    return best_distance <= limit ? best : std::string{};
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
    const std::string n = nearest_name(name, candidates);
    return n.empty() ? std::string{} : "; did you mean '" + n + "'?";
}

}  // namespace borg::gen
