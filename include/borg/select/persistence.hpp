// borg/select/persistence.hpp - what the selectors learned, saved and loaded
// as text, through a storage the caller chooses (a file: file_storage.hpp).
//
// The format, one record per line:
//   borg-selection-stats 1
//   <behavior> <implementation> <plays> <successes> <reward_sum> <durations> <mean> <m2>
//   ...
//   checksum <FNV-1a 32 of every byte before this line, 8 hex digits>
// Loading checks the first line, every record and the checksum before it
// changes anything. A missing file means priors; a file that is not a borg
// stats file, has another format version, is truncated, damaged or
// malformed, or has two records of one implementation of the graph, is
// reported (load_report) and priors are kept. Records are merged by name:
// implementations added since the file was written start from priors,
// records of implementations that no longer exist are ignored.
// Nothing here allocates: lines are read into a fixed buffer.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <system_error>

#include "borg/select/arm_stats.hpp"

namespace borg::select {

inline constexpr std::string_view stats_header = "borg-selection-stats";
inline constexpr int stats_format_version = 1;
/// The longest line a stats file may have.
inline constexpr std::size_t max_stats_line = 512;

/// Where stats are kept. A writer has `bool begin()`, `bool write(std::string_view)`,
/// `bool commit()` (all or nothing: the old content stays until commit succeeds) and
/// `void abort()`; a reader has `storage_status open()`, `long read(char*, std::size_t)`
/// (bytes read, 0 at the end, -1 on error) and `void close()`.
enum class storage_status { ok, missing, error };

template <class W>
concept stats_writer = requires(W& w, std::string_view s) {
    { w.begin() } -> std::same_as<bool>;
    { w.write(s) } -> std::same_as<bool>;
    { w.commit() } -> std::same_as<bool>;
    w.abort();
};

template <class R>
concept stats_reader = requires(R& r, char* buf, std::size_t n) {
    { r.open() } -> std::same_as<storage_status>;
    { r.read(buf, n) } -> std::convertible_to<long>;
    r.close();
};

/// What load_stats did.
struct load_report {
    enum status_t { loaded, missing, rejected, unreadable } status = missing;
    std::size_t merged = 0;          // records applied
    std::size_t ignored = 0;         // records of behaviors or implementations not in the graph
    std::size_t new_entries = 0;     // implementations of the graph the file did not have (priors)
    char message[512] = "no stats loaded";

    [[nodiscard]] constexpr bool ok() const noexcept { return status == loaded || status == missing; }
    [[nodiscard]] std::string_view text() const noexcept { return message; }
};

namespace detail {

class fnv1a {
public:
    constexpr void add(std::string_view s) noexcept {
        for (char c : s) {
            hash_ ^= static_cast<unsigned char>(c);
            hash_ *= 16777619u;
        }
    }
    [[nodiscard]] constexpr std::uint32_t value() const noexcept { return hash_; }

private:
    std::uint32_t hash_ = 2166136261u;
};

/// Splits a line into at most N space-separated fields.
template <std::size_t N>
struct fields {
    std::string_view f[N];
    std::size_t count = 0;
    bool too_many = false;
    explicit fields(std::string_view line) noexcept {
        while (!line.empty()) {
            const std::size_t start = line.find_first_not_of(' ');
            if (start == std::string_view::npos) break;
            line.remove_prefix(start);
            const std::size_t end = line.find(' ');
            if (count == N) {
                too_many = true;
                break;
            }
            f[count++] = line.substr(0, end);
            if (end == std::string_view::npos) break;
            line.remove_prefix(end);
        }
    }
};

/// The checksum line: "checksum" and one more field. A record has 8 fields, so
/// a behavior named checksum has records, not checksum lines.
template <std::size_t N>
constexpr bool is_checksum_line(const fields<N>& f) noexcept {
    return f.count >= 1 && f.count != 8 && f.f[0] == "checksum";
}

inline bool parse(std::string_view s, std::uint64_t& v) noexcept {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc{} && r.ptr == s.data() + s.size();
}
inline bool parse(std::string_view s, double& v) noexcept {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc{} && r.ptr == s.data() + s.size() && std::isfinite(v);
}

/// Reads a storage line by line into a fixed buffer.
template <class Reader>
class line_reader {
public:
    static constexpr std::size_t max_line = max_stats_line;
    explicit line_reader(Reader& r) noexcept : r_(r) {}

    enum result { line, end, too_long, error };

    /// The next line (without '\n'); the checksum of everything before it is in `before`.
    result next(std::string_view& out) noexcept {
        std::size_t n = 0;
        for (;;) {
            if (pos_ == size_) {
                const long got = r_.read(chunk_, sizeof chunk_);
                if (got < 0) return error;
                if (got == 0) {
                    if (n == 0) return end;
                    break;  // a last line without '\n'
                }
                pos_ = 0;
                size_ = static_cast<std::size_t>(got);
            }
            const char c = chunk_[pos_++];
            if (c == '\n') break;
            if (n == max_line) return too_long;
            line_[n++] = c;
        }
        out = {line_, n};
        before_ = hash_;
        hash_.add(out);
        hash_.add("\n");
        ++number_;
        return line;
    }
    [[nodiscard]] std::uint32_t checksum_before() const noexcept { return before_.value(); }
    [[nodiscard]] std::size_t line_number() const noexcept { return number_; }

private:
    Reader& r_;
    char chunk_[256];
    std::size_t pos_ = 0, size_ = 0;
    char line_[max_line];
    fnv1a hash_{}, before_{};
    std::size_t number_ = 0;
};

template <std::size_t M, class... A>
void say(char (&out)[M], const char* format, A... args) noexcept {
    std::snprintf(out, M, format, args...);
}

}  // namespace detail

/// A table of selectors: `for_each(f)` calls f(behavior_name, implementation_names, selector&)
/// for every behavior; the executive is one.
template <class Table, stats_writer Writer>
bool save_stats(const Table& table, Writer& w) noexcept {
    if (!w.begin()) return false;
    detail::fnv1a hash;
    bool ok = true;
    auto put = [&](std::string_view s) {
        hash.add(s);
        if (ok && !w.write(s)) ok = false;
    };
    char line[max_stats_line];
    std::snprintf(line, sizeof line, "%.*s %d\n", static_cast<int>(stats_header.size()), stats_header.data(),
                  stats_format_version);
    put(line);
    table.for_each_selector([&](std::string_view behavior, const auto& names, const auto& selector) {
        for (std::size_t i = 0; i != names.size(); ++i) {
            const arm_stats& a = selector.stats(i);
            char num[4][32];
            const double values[4] = {a.reward_sum, a.durations.mean, a.durations.m2, 0};
            for (int k = 0; k != 3; ++k) {
                const auto r = std::to_chars(num[k], num[k] + sizeof num[k] - 1, values[k]);
                *r.ptr = '\0';
            }
            const int n = std::snprintf(
                line, sizeof line, "%.*s %.*s %llu %llu %s %llu %s %s\n", static_cast<int>(behavior.size()),
                behavior.data(), static_cast<int>(names[i].size()), names[i].data(),
                static_cast<unsigned long long>(a.plays), static_cast<unsigned long long>(a.successes), num[0],
                static_cast<unsigned long long>(a.durations.count), num[1], num[2]);
            if (n < 0 || static_cast<std::size_t>(n) >= sizeof line) {
                ok = false;  // a record longer than a line: it would be cut short, and the file unreadable
                continue;
            }
            put(line);
        }
    });
    std::snprintf(line, sizeof line, "checksum %08x\n", static_cast<unsigned>(hash.value()));
    if (ok && !w.write(line)) ok = false;
    if (!ok) {
        w.abort();
        return false;
    }
    return w.commit();
}

/// Loads stats into the table's selectors (see the top of this file).
template <class Table, stats_reader Reader>
load_report load_stats(Table& table, Reader& r, std::string_view where = "stats") noexcept {
    load_report report;
    const int wl = static_cast<int>(where.size());
    // Pass 1: check everything, change nothing.
    switch (r.open()) {
        case storage_status::missing:
            report.status = load_report::missing;
            detail::say(report.message, "%.*s: no stats yet; every behavior starts from priors", wl, where.data());
            return report;
        case storage_status::error:
            report.status = load_report::unreadable;
            detail::say(report.message, "%.*s: cannot be read; every behavior starts from priors", wl, where.data());
            return report;
        case storage_status::ok: break;
    }
    auto reject = [&](std::size_t line, const char* why) {
        r.close();
        report.status = load_report::rejected;
        report.merged = report.ignored = report.new_entries = 0;
        if (line)
            detail::say(report.message, "%.*s:%zu: %s; the stats were not loaded, every behavior starts from priors",
                        wl, where.data(), line, why);
        else
            detail::say(report.message, "%.*s: %s; the stats were not loaded, every behavior starts from priors", wl,
                        where.data(), why);
        return report;
    };
    auto unreadable = [&](const char* why) {
        r.close();
        report.status = load_report::unreadable;
        report.merged = report.ignored = report.new_entries = 0;
        detail::say(report.message, "%.*s: cannot be read (%s); every behavior starts from priors", wl, where.data(),
                    why);
        return report;
    };
    {
        detail::line_reader<Reader> lines(r);
        std::string_view line;
        bool saw_checksum = false;
        for (;;) {
            const auto got = lines.next(line);
            if (got == detail::line_reader<Reader>::end) break;
            if (got == detail::line_reader<Reader>::error) return unreadable("read error");
            if (got == detail::line_reader<Reader>::too_long) return reject(lines.line_number() + 1, "line too long");
            if (saw_checksum) return reject(lines.line_number(), "text after the checksum line");
            const detail::fields<9> f(line);
            if (lines.line_number() == 1) {
                if (f.count != 2 || f.f[0] != stats_header) return reject(1, "not a borg selection stats file");
                std::uint64_t version = 0;
                if (!detail::parse(f.f[1], version) || version != stats_format_version)
                    return reject(1, "unsupported format version (this borg reads version 1)");
                continue;
            }
            if (detail::is_checksum_line(f)) {
                std::uint32_t want = 0;
                const auto res = std::from_chars(f.f[1].data(), f.f[1].data() + f.f[1].size(), want, 16);
                if (f.count != 2 || f.f[1].size() != 8 || res.ec != std::errc{} ||
                    res.ptr != f.f[1].data() + f.f[1].size())
                    return reject(lines.line_number(), "malformed checksum line");
                if (want != lines.checksum_before())
                    return reject(lines.line_number(), "checksum mismatch (the file is damaged or was edited)");
                saw_checksum = true;
                continue;
            }
            std::uint64_t plays = 0, successes = 0, count = 0;
            double reward = 0, mean = 0, m2 = 0;
            if (f.count != 8 || f.too_many || !detail::parse(f.f[2], plays) || !detail::parse(f.f[3], successes) ||
                !detail::parse(f.f[4], reward) || !detail::parse(f.f[5], count) || !detail::parse(f.f[6], mean) ||
                !detail::parse(f.f[7], m2))
                return reject(lines.line_number(), "malformed record (expected: behavior implementation plays "
                                                   "successes reward_sum durations mean m2)");
            // a success earns at most 1, a failure 0: the reward is at most the successes
            if (successes > plays || count > plays || reward < 0 || reward > static_cast<double>(successes) + 1e-9 ||
                m2 < 0 || mean < 0)
                return reject(lines.line_number(), "impossible numbers in a record");
        }
        if (lines.line_number() == 0) return reject(0, "empty file");
        if (!saw_checksum) return reject(0, "truncated (no checksum line)");
    }
    r.close();
    // Pass 1b: no implementation of the graph may have two records (which one
    // would count?). One bit per implementation, for 64 behaviors at a time.
    std::size_t behavior_count = 0;
    table.for_each_selector([&](std::string_view, const auto&, auto&) { ++behavior_count; });
    for (std::size_t first = 0; first < behavior_count; first += 64) {
        if (r.open() != storage_status::ok) return unreadable("could not be read again");
        std::uint64_t seen[64] = {};
        detail::line_reader<Reader> lines(r);
        std::string_view line;
        while (lines.next(line) == detail::line_reader<Reader>::line) {
            if (lines.line_number() == 1) continue;
            const detail::fields<9> f(line);
            if (detail::is_checksum_line(f)) break;
            std::size_t b = 0;
            bool twice = false;
            table.for_each_selector([&](std::string_view behavior, const auto& names, auto&) {
                const std::size_t k = b++;
                if (k < first || k - first >= 64 || behavior != f.f[0]) return;
                for (std::size_t i = 0; i != names.size() && i != 64; ++i)
                    if (names[i] == f.f[1]) {
                        const std::uint64_t bit = std::uint64_t{1} << i;
                        twice = twice || (seen[k - first] & bit) != 0;
                        seen[k - first] |= bit;
                    }
            });
            if (twice)
                return reject(lines.line_number(),
                              "duplicate record (an earlier line has the same behavior and implementation)");
        }
        r.close();
    }
    // Pass 2: apply by name.
    if (r.open() != storage_status::ok) return unreadable("could not be read again");
    table.for_each_selector([&](std::string_view, const auto& names, auto&) { report.new_entries += names.size(); });
    {
        detail::line_reader<Reader> lines(r);
        std::string_view line;
        while (lines.next(line) == detail::line_reader<Reader>::line) {
            if (lines.line_number() == 1) continue;
            const detail::fields<9> f(line);
            if (detail::is_checksum_line(f)) break;
            arm_stats a;
            detail::parse(f.f[2], a.plays);
            detail::parse(f.f[3], a.successes);
            detail::parse(f.f[4], a.reward_sum);
            detail::parse(f.f[5], a.durations.count);
            detail::parse(f.f[6], a.durations.mean);
            detail::parse(f.f[7], a.durations.m2);
            bool applied = false;
            table.for_each_selector([&](std::string_view behavior, const auto& names, auto& selector) {
                if (applied || behavior != f.f[0]) return;
                for (std::size_t i = 0; i != names.size(); ++i)
                    if (names[i] == f.f[1]) {
                        selector.set_stats(i, a);
                        applied = true;
                        return;
                    }
            });
            if (applied) {
                ++report.merged;
                --report.new_entries;
            } else {
                ++report.ignored;
            }
        }
    }
    r.close();
    report.status = load_report::loaded;
    detail::say(report.message,
                "%.*s: loaded %zu records (%zu of behaviors or implementations no longer declared were ignored, "
                "%zu implementations are new and start from priors)",
                wl, where.data(), report.merged, report.ignored, report.new_entries);
    return report;
}

}  // namespace borg::select
