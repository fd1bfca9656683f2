// What the selectors learned, saved and loaded: the round trip through
// borg::save / borg::load restores every arm exactly, writing is atomic, a
// storage need not be a file, records merge by name, and every bad file is
// reported (what, which file, which line) while the selectors keep what they
// had.
#include "implementations.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cfloat>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <borg/executive.hpp>
#include <borg/select/file_storage.hpp>
#include <borg/select/persistence.hpp>

#include <doctest/doctest.h>

namespace bs = borg::select;
namespace fs = std::filesystem;

namespace {

using graph = borg::executive<sel::p_root>;  // p_root, p_a (2), p_b (3), checksum (2): 8 arms
constexpr std::size_t graph_arms = 8;

// ---------------------------------------------------------------- files

/// A directory of its own for each test, removed at the end.
struct scratch {
    fs::path dir;
    scratch() {
        static int n = 0;
        dir = fs::temp_directory_path() /
              ("borg_selection_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~scratch() {
        std::error_code ec;
        for (const auto& e : fs::recursive_directory_iterator(dir, ec))
            fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(dir, ec);
    }
    scratch(const scratch&) = delete;
    scratch& operator=(const scratch&) = delete;
    [[nodiscard]] std::string path(const std::string& name) const { return (dir / name).string(); }
    [[nodiscard]] std::vector<std::string> entries() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file(const std::string& path, std::string_view content) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
}

// ---------------------------------------------------------------- the format, written by hand

/// FNV-1a 32, computed here independently of the library.
std::uint32_t fnv1a(std::string_view s) {
    std::uint32_t h = 2166136261u;
    for (unsigned char c : s) {
        h ^= c;
        h *= 16777619u;
    }
    return h;
}

std::string checksum_line(std::string_view before) {
    char line[32];
    std::snprintf(line, sizeof line, "checksum %08x\n", static_cast<unsigned>(fnv1a(before)));
    return line;
}

/// A file with the header, these lines, and the right checksum.
std::string valid_file(const std::vector<std::string>& records, std::string_view header = "borg-selection-stats 1") {
    std::string s{header};
    s += '\n';
    for (const auto& r : records) s += r + '\n';
    return s + checksum_line(s);
}

std::vector<std::string> lines_of(std::string_view s) {
    std::vector<std::string> out;
    while (!s.empty()) {
        const std::size_t nl = s.find('\n');
        out.emplace_back(s.substr(0, nl));
        if (nl == std::string_view::npos) break;
        s.remove_prefix(nl + 1);
    }
    return out;
}

// ---------------------------------------------------------------- stats

struct named_stats {
    std::string behavior, implementation;
    bs::arm_stats s;
};

bool same(const bs::arm_stats& a, const bs::arm_stats& b) {
    // bitwise for the doubles: -0 and 0 differ, NaN equals itself
    auto bits = [](double d) {
        std::uint64_t u;
        std::memcpy(&u, &d, sizeof u);
        return u;
    };
    return a.plays == b.plays && a.successes == b.successes && bits(a.reward_sum) == bits(b.reward_sum) &&
           a.durations.count == b.durations.count && bits(a.durations.mean) == bits(b.durations.mean) &&
           bits(a.durations.m2) == bits(b.durations.m2);
}

template <class Table>
std::vector<named_stats> snapshot(Table& t) {
    std::vector<named_stats> out;
    t.for_each_selector([&](std::string_view b, const auto& names, const auto& sel) {
        for (std::size_t i = 0; i != names.size(); ++i)
            out.push_back({std::string{b}, std::string{names[i]}, sel.stats(i)});
    });
    return out;
}

bool same(const std::vector<named_stats>& a, const std::vector<named_stats>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i != a.size(); ++i)
        if (a[i].behavior != b[i].behavior || a[i].implementation != b[i].implementation || !same(a[i].s, b[i].s))
            return false;
    return true;
}

bool all_priors(const std::vector<named_stats>& v) {
    return std::all_of(v.begin(), v.end(), [](const named_stats& n) { return same(n.s, bs::arm_stats{}); });
}

/// Varied outcomes for every arm of the table (durations with many digits).
template <class Table>
void train(Table& t, std::uint64_t seed) {
    bs::splitmix64 rng{seed};
    t.for_each_selector([&](std::string_view, const auto& names, auto& sel) {
        for (std::size_t i = 0; i != names.size(); ++i)
            for (std::uint64_t k = 0, n = 3 + rng.below(20); k != n; ++k)
                sel.record(i, {rng.uniform() < 0.7, 0.1 + 5 * rng.uniform()});
    });
}

// ---------------------------------------------------------------- a storage that is not a file

/// Stats kept in a string; reads come in small chunks so that lines cross them.
struct memory_storage {
    std::string content;
    bool exists = false;
    std::size_t chunk = 7;
    int fail_write_at = -1;  // the write that fails (0: the first)
    bool fail_commit = false;
    long fail_read_at = -1;  // the byte at which a read fails
    int opens = 0, aborts = 0, commits = 0;

    bool begin() {
        pending_.clear();
        writes_ = 0;
        return true;
    }
    bool write(std::string_view s) {
        if (writes_++ == fail_write_at) return false;
        pending_ += s;
        return true;
    }
    bool commit() {
        if (fail_commit) return false;
        content = pending_;
        exists = true;
        ++commits;
        return true;
    }
    void abort() {
        pending_.clear();
        ++aborts;
    }
    bs::storage_status open() {
        if (!exists) return bs::storage_status::missing;
        ++opens;
        pos_ = 0;
        return bs::storage_status::ok;
    }
    long read(char* buf, std::size_t n) {
        if (fail_read_at >= 0 && pos_ >= static_cast<std::size_t>(fail_read_at)) return -1;
        const std::size_t k = std::min({n, chunk, content.size() - pos_});
        std::memcpy(buf, content.data() + pos_, k);
        pos_ += k;
        return static_cast<long>(k);
    }
    void close() {}

private:
    std::string pending_;
    int writes_ = 0;
    std::size_t pos_ = 0;
};
static_assert(bs::stats_writer<memory_storage>);
static_assert(bs::stats_reader<memory_storage>);
static_assert(bs::stats_writer<bs::file_storage>);
static_assert(bs::stats_reader<bs::file_storage>);

/// A table of one selector with names of the test's choosing.
template <class Policy, std::size_t N>
struct one_behavior {
    std::string behavior;
    std::array<std::string, N> names;
    bs::selector<Policy, N> sel{};
    [[nodiscard]] std::array<std::string_view, N> views() const {
        std::array<std::string_view, N> v;
        for (std::size_t i = 0; i != N; ++i) v[i] = names[i];
        return v;
    }
    template <class F>
    void for_each_selector(F&& f) {
        f(std::string_view{behavior}, views(), sel);
    }
    template <class F>
    void for_each_selector(F&& f) const {
        f(std::string_view{behavior}, views(), sel);
    }
};

bool contains(std::string_view text, std::string_view part) { return text.find(part) != std::string_view::npos; }

}  // namespace

// ================================================================ round trip

TEST_CASE("save then load restores every arm's stats exactly") {
    scratch dir;
    const std::string path = dir.path("stats.txt");
    graph learned;
    train(learned, 1);
    // a few extreme values that text must carry exactly
    learned.selector<sel::p_b>().set_stats(2, bs::arm_stats{std::numeric_limits<std::uint64_t>::max(),
                                                            std::numeric_limits<std::uint64_t>::max() - 1,
                                                            0.1 + 0.2,
                                                            {12345, 5e-324, DBL_MAX}});
    learned.selector<sel::checksum>().set_stats(1, bs::arm_stats{3, 0, 0.0, {3, 1.0 / 3, 2.0 / 3}});
    const auto before = snapshot(learned);
    REQUIRE(before.size() == graph_arms);
    REQUIRE_FALSE(all_priors(before));

    REQUIRE(borg::save(learned, path.c_str()));
    const std::string text = read_file(path);
    CHECK(text.rfind("borg-selection-stats 1\n", 0) == 0);
    CHECK(lines_of(text).size() == 1 + graph_arms + 1);
    // a record of the behavior named "checksum" is a record, not the checksum line
    CHECK(contains(text, "\nchecksum checksum_one "));

    graph fresh;
    const bs::load_report r = borg::load(fresh, path.c_str());
    CHECK(r.status == bs::load_report::loaded);
    CHECK(r.ok());
    CHECK(r.merged == graph_arms);
    CHECK(r.ignored == 0);
    CHECK(r.new_entries == 0);
    CHECK(contains(r.text(), path));
    CHECK(same(snapshot(fresh), before));

    // and what was loaded saves to the same bytes
    const std::string again = dir.path("again.txt");
    REQUIRE(borg::save(fresh, again.c_str()));
    CHECK(read_file(again) == text);

    // loading twice changes nothing more
    CHECK(borg::load(fresh, path.c_str()).status == bs::load_report::loaded);
    CHECK(same(snapshot(fresh), before));
}

TEST_CASE("a file that ends without a newline after its checksum, or has no records, is loaded") {
    scratch dir;
    const std::string path = dir.path("stats.txt");
    graph learned;
    train(learned, 2);
    REQUIRE(borg::save(learned, path.c_str()));
    std::string text = read_file(path);
    text.pop_back();
    write_file(path, text);
    graph fresh;
    CHECK(borg::load(fresh, path.c_str()).status == bs::load_report::loaded);
    CHECK(same(snapshot(fresh), snapshot(learned)));

    write_file(path, valid_file({}));
    graph empty;
    const bs::load_report r = borg::load(empty, path.c_str());
    CHECK(r.status == bs::load_report::loaded);
    CHECK(r.merged == 0);
    CHECK(r.new_entries == graph_arms);
    CHECK(all_priors(snapshot(empty)));
}

TEST_CASE("what a selector learned can always be loaded again: an infinite duration is not learned") {
    memory_storage m;
    one_behavior<bs::interval_estimation, 2> t{"b", {"one", "two"}};
    t.sel.record(0, {true, 1.0});
    t.sel.record(0, {true, std::numeric_limits<double>::infinity()});
    t.sel.record(1, {false, std::numeric_limits<double>::infinity()});
    REQUIRE(bs::save_stats(t, m));
    one_behavior<bs::interval_estimation, 2> u{"b", {"one", "two"}};
    const bs::load_report r = bs::load_stats(u, m);
    CAPTURE(r.text());
    CHECK(r.status == bs::load_report::loaded);
    CHECK(same(snapshot(u), snapshot(t)));
    CHECK(u.sel.stats(0).plays == 1);
}

// ================================================================ atomic writes

TEST_CASE("saving is atomic: the old file is replaced whole, no temporary is left, a failed save keeps it") {
    scratch dir;
    const std::string path = dir.path("stats.txt");
    graph learned;
    train(learned, 3);

    SUBCASE("over an existing file") {
        write_file(path, "the old content\n");
        REQUIRE(borg::save(learned, path.c_str()));
        CHECK(dir.entries() == std::vector<std::string>{"stats.txt"});
        CHECK(read_file(path).rfind("borg-selection-stats 1\n", 0) == 0);
        train(learned, 4);
        REQUIRE(borg::save(learned, path.c_str()));
        CHECK(dir.entries() == std::vector<std::string>{"stats.txt"});
        graph fresh;
        CHECK(borg::load(fresh, path.c_str()).status == bs::load_report::loaded);
        CHECK(same(snapshot(fresh), snapshot(learned)));
    }
    SUBCASE("into a directory that does not exist: false, nothing written") {
        const std::string nowhere = dir.path("no/such/dir/stats.txt");
        CHECK_FALSE(borg::save(learned, nowhere.c_str()));
        CHECK(dir.entries().empty());
    }
    SUBCASE("over a directory: false, the directory untouched, no temporary left") {
        fs::create_directory(dir.path("stats.txt"));
        write_file(dir.path("stats.txt/inside"), "x");
        CHECK_FALSE(borg::save(learned, path.c_str()));
        CHECK(fs::is_directory(path));
        CHECK(read_file(dir.path("stats.txt/inside")) == "x");
        CHECK(dir.entries() == std::vector<std::string>{"stats.txt"});
    }
    SUBCASE("a write that fails half way (the file size limit): false, the old file intact, no temporary") {
        REQUIRE(borg::save(learned, path.c_str()));
        const std::string old = read_file(path);
        REQUIRE(old.size() > 100);
        train(learned, 5);
        rlimit saved{};
        REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
        const auto previous = std::signal(SIGXFSZ, SIG_IGN);
        rlimit small = saved;
        small.rlim_cur = 64;
        bool result = true;
        if (::setrlimit(RLIMIT_FSIZE, &small) == 0) {
            result = borg::save(learned, path.c_str());
            ::setrlimit(RLIMIT_FSIZE, &saved);
            std::signal(SIGXFSZ, previous);
            CHECK_FALSE(result);
            CHECK(read_file(path) == old);
            CHECK(dir.entries() == std::vector<std::string>{"stats.txt"});
        } else {
            std::signal(SIGXFSZ, previous);
            MESSAGE("setrlimit(RLIMIT_FSIZE) failed; the half-way failure is not checked");
        }
    }
}

// ================================================================ storages that are not files

TEST_CASE("a storage that is not a file: in memory, read in small chunks, failing where told") {
    graph learned;
    train(learned, 6);
    memory_storage m;

    // nothing yet: priors
    graph fresh;
    CHECK(fresh.load_stats(m, "memory").status == bs::load_report::missing);

    REQUIRE(learned.save_stats(m));
    CHECK(m.commits == 1);
    for (std::size_t chunk : {1u, 2u, 7u, 255u, 256u, 4096u}) {
        CAPTURE(chunk);
        m.chunk = chunk;
        graph g;
        const bs::load_report r = g.load_stats(m, "memory");
        CHECK(r.status == bs::load_report::loaded);
        CHECK(r.merged == graph_arms);
        CHECK(contains(r.text(), "memory: loaded"));
        CHECK(same(snapshot(g), snapshot(learned)));
    }

    // a write that fails: aborted, the old content stays
    const std::string old = m.content;
    train(learned, 7);
    for (int at : {0, 1, 4, static_cast<int>(graph_arms) + 1}) {
        CAPTURE(at);
        m.fail_write_at = at;
        const int aborts = m.aborts;
        CHECK_FALSE(learned.save_stats(m));
        CHECK(m.aborts == aborts + 1);
        CHECK(m.content == old);
    }
    m.fail_write_at = -1;
    m.fail_commit = true;
    CHECK_FALSE(learned.save_stats(m));
    CHECK(m.content == old);
    m.fail_commit = false;

    // a read that fails half way: nothing loaded, the storage reported as unreadable
    graph partial;
    train(partial, 8);
    const auto before = snapshot(partial);
    m.fail_read_at = 100;
    const bs::load_report r = partial.load_stats(m, "memory");
    CHECK(r.status == bs::load_report::unreadable);
    CHECK_FALSE(r.ok());
    CHECK(contains(r.text(), "memory"));
    CHECK(same(snapshot(partial), before));
}

TEST_CASE("names: a behavior named checksum, names as long as a line allows, and longer ones refused") {
    memory_storage m;
    one_behavior<bs::ucb1, 2> t{"checksum", {"checksum", "b"}};
    t.sel.record(0, {true, 1.0});
    t.sel.record(1, {false, 2.0});
    REQUIRE(bs::save_stats(t, m));
    one_behavior<bs::ucb1, 2> u{"checksum", {"checksum", "b"}};
    CHECK(bs::load_stats(u, m).status == bs::load_report::loaded);
    CHECK(same(snapshot(u), snapshot(t)));

    // long names: the longest record that fits a line round-trips
    one_behavior<bs::thompson, 1> wide{std::string(200, 'b'), {std::string(200, 'i')}};
    wide.sel.record(0, {true, 0.123456789});
    REQUIRE(bs::save_stats(wide, m));
    one_behavior<bs::thompson, 1> wide2{std::string(200, 'b'), {std::string(200, 'i')}};
    CHECK(bs::load_stats(wide2, m).status == bs::load_report::loaded);
    CHECK(same(snapshot(wide2), snapshot(wide)));

    // a record longer than a line: refused when saving, not written cut short
    const std::string old = m.content;
    one_behavior<bs::thompson, 1> huge{std::string(300, 'b'), {std::string(300, 'i')}};
    huge.sel.record(0, {true, 1.0});
    CHECK_FALSE(bs::save_stats(huge, m));
    CHECK(m.content == old);
}

// ================================================================ merge by name

TEST_CASE("records merge by name: those the graph no longer has are ignored, new implementations keep priors") {
    scratch dir;
    const std::string path = dir.path("stats.txt");

    SUBCASE("a file of a larger graph, loaded into a smaller one") {
        graph big;
        train(big, 9);
        REQUIRE(borg::save(big, path.c_str()));
        borg::executive<sel::p_a> small;
        const bs::load_report r = borg::load(small, path.c_str());
        CHECK(r.status == bs::load_report::loaded);
        CHECK(r.merged == 2);
        CHECK(r.ignored == graph_arms - 2);
        CHECK(r.new_entries == 0);
        CHECK(contains(r.text(), "6 of behaviors or implementations no longer declared were ignored"));
        CHECK(same(small.selector<sel::p_a>().stats(0), big.selector<sel::p_a>().stats(0)));
        CHECK(same(small.selector<sel::p_a>().stats(1), big.selector<sel::p_a>().stats(1)));
    }
    SUBCASE("a file of a smaller graph, loaded into a larger one") {
        borg::executive<sel::p_a> small;
        train(small, 10);
        REQUIRE(borg::save(small, path.c_str()));
        graph big;
        const bs::load_report r = borg::load(big, path.c_str());
        CHECK(r.status == bs::load_report::loaded);
        CHECK(r.merged == 2);
        CHECK(r.ignored == 0);
        CHECK(r.new_entries == graph_arms - 2);
        CHECK(same(big.selector<sel::p_a>().stats(1), small.selector<sel::p_a>().stats(1)));
        for (std::size_t i = 0; i != 3; ++i) CHECK(same(big.selector<sel::p_b>().stats(i), bs::arm_stats{}));
        CHECK(same(big.selector<sel::p_root>().stats(0), bs::arm_stats{}));
    }
    SUBCASE("a retired implementation and a retired behavior, written by hand") {
        write_file(path, valid_file({
                             "p_a p_a_one 4 3 3 4 1.5 0.25",
                             "p_a p_a_retired 9 9 9 9 1 0",
                             "gone gone_1 2 1 1 2 3 4",
                             "p_b p_b_three 1 1 0.5 1 1 0",
                         }));
        graph g;
        const bs::load_report r = borg::load(g, path.c_str());
        CHECK(r.status == bs::load_report::loaded);
        CHECK(r.merged == 2);
        CHECK(r.ignored == 2);
        CHECK(r.new_entries == graph_arms - 2);
        const bs::arm_stats& a = g.selector<sel::p_a>().stats(0);
        CHECK(a.plays == 4);
        CHECK(a.successes == 3);
        CHECK(a.reward_sum == 3.0);
        CHECK(a.durations.count == 4);
        CHECK(a.durations.mean == 1.5);
        CHECK(a.durations.m2 == 0.25);
        CHECK(same(g.selector<sel::p_a>().stats(1), bs::arm_stats{}));
        CHECK(g.selector<sel::p_b>().stats(2).reward_sum == 0.5);
    }
    SUBCASE("the same record twice") {
        write_file(path, valid_file({
                             "p_a p_a_one 4 3 3 4 1.5 0.25",
                             "p_a p_a_one 4 3 3 4 1.5 0.25",
                         }));
        graph g;
        train(g, 11);
        const auto before = snapshot(g);
        const bs::load_report r = borg::load(g, path.c_str());
        MESSAGE(r.text());
        CHECK(r.status == bs::load_report::rejected);
        CHECK(contains(r.text(), path + ":3:"));
        CHECK(contains(r.text(), "duplicate"));
        CHECK(same(snapshot(g), before));
    }
}

// ================================================================ bad files

namespace {

/// Loads `content` from a file into a graph that has learned something and
/// checks the report and that nothing changed.
void expect_bad(const std::string& content, bs::load_report::status_t status, std::size_t line,
                std::string_view words) {
    scratch dir;
    const std::string path = dir.path("stats.txt");
    write_file(path, content);
    graph g;
    train(g, 12);
    const auto before = snapshot(g);
    const bs::load_report r = borg::load(g, path.c_str());
    CAPTURE(r.text());
    CHECK(r.status == status);
    CHECK_FALSE(r.ok());
    CHECK(r.merged == 0);
    CHECK(r.ignored == 0);
    CHECK(r.new_entries == 0);
    CHECK(contains(r.text(), line ? path + ":" + std::to_string(line) + ": " : path + ": "));
    CHECK(contains(r.text(), words));
    CHECK(contains(r.text(), "priors"));
    CHECK(same(snapshot(g), before));
}

void expect_rejected(const std::string& content, std::size_t line, std::string_view words) {
    expect_bad(content, bs::load_report::rejected, line, words);
}

/// The file a trained graph saves.
std::string good_file() {
    scratch dir;
    const std::string path = dir.path("stats.txt");
    graph g;
    train(g, 13);
    REQUIRE(borg::save(g, path.c_str()));
    return read_file(path);
}

}  // namespace

TEST_CASE("a missing file means priors, and is no error") {
    scratch dir;
    const std::string path = dir.path("never_written.txt");
    graph g;
    const bs::load_report r = borg::load(g, path.c_str());
    CHECK(r.status == bs::load_report::missing);
    CHECK(r.ok());
    CHECK(contains(r.text(), path + ": no stats yet"));
    CHECK(all_priors(snapshot(g)));
}

TEST_CASE("files that are not stats files are rejected, and the selectors keep what they had") {
    SUBCASE("empty") { expect_rejected("", 0, "empty file"); }
    SUBCASE("one empty line") { expect_rejected("\n", 1, "not a borg selection stats file"); }
    SUBCASE("a TOML file") {
        expect_rejected("[memory]\ndone = \"bool\"\n\n[coin]\npostcondition = \"m.isnow(done == true)\"\n", 1,
                        "not a borg selection stats file");
    }
    SUBCASE("random bytes") {
        bs::splitmix64 rng{21};
        std::string junk;
        for (int k = 0; k != 300; ++k) junk += static_cast<char>(1 + rng.below(255));
        expect_rejected(junk, 1, "not a borg selection stats file");
    }
    SUBCASE("binary with NUL bytes") {
        std::string junk(64, '\0');
        junk += "borg-selection-stats 1\n";
        junk += std::string(5, '\0') + "\n";
        expect_rejected(junk, 1, "not a borg selection stats file");
        std::string header_with_nul = "borg-selection-stats";
        header_with_nul += '\0';
        header_with_nul += " 1\n";
        expect_rejected(header_with_nul, 1, "not a borg selection stats file");
        expect_rejected(std::string(5000, '\0'), 1, "line too long");
    }
    SUBCASE("another format version") {
        expect_rejected(valid_file({}, "borg-selection-stats 2"), 1, "unsupported format version");
        expect_rejected(valid_file({}, "borg-selection-stats 0"), 1, "unsupported format version");
        expect_rejected(valid_file({}, "borg-selection-stats one"), 1, "unsupported format version");
        expect_rejected(valid_file({}, "borg-selection-stats"), 1, "not a borg selection stats file");
        expect_rejected(valid_file({}, "borg-selection-stats 1 1"), 1, "not a borg selection stats file");
        expect_rejected(valid_file({}, "borg-stats 1"), 1, "not a borg selection stats file");
    }
    SUBCASE("CRLF line ends") {
        std::string crlf;
        for (char c : good_file()) {
            if (c == '\n') crlf += '\r';
            crlf += c;
        }
        expect_rejected(crlf, 1, "unsupported format version");
    }
}

TEST_CASE("a truncated file is rejected, wherever it was cut") {
    const std::string good = good_file();
    expect_rejected(good.substr(0, good.rfind("checksum")), 0, "truncated (no checksum line)");
    // cut in the middle of a record line
    const std::size_t third = good.find('\n', good.find('\n', good.find('\n') + 1) + 1);
    expect_rejected(good.substr(0, third - 3), 0, "truncated");
    // every cut but the one that drops only the last newline (in memory: thousands of files are slow)
    memory_storage m;
    m.exists = true;
    m.chunk = 64;
    graph g;
    train(g, 14);
    const auto before = snapshot(g);
    std::size_t rejected = 0;
    for (std::size_t n = 0; n + 1 < good.size(); ++n) {
        m.content = good.substr(0, n);
        const bs::load_report r = g.load_stats(m, "cut");
        CAPTURE(n);
        CAPTURE(r.text());
        rejected += r.status == bs::load_report::rejected;
        CHECK(r.status == bs::load_report::rejected);
    }
    CHECK(rejected == good.size() - 1);
    CHECK(same(snapshot(g), before));
}

TEST_CASE("a damaged file fails its checksum: one digit edited, or any byte changed before the checksum line") {
    const std::string good = good_file();
    const std::vector<std::string> lines = lines_of(good);
    const std::size_t checksum_line_number = lines.size();
    // one digit of the second record
    std::string edited = good;
    const std::size_t second = good.find('\n', good.find('\n') + 1) + 1;
    const std::size_t digit = good.find_first_of("0123456789", good.find(' ', second));
    edited[digit] = edited[digit] == '9' ? '8' : static_cast<char>(edited[digit] + 1);
    expect_rejected(edited, checksum_line_number, "checksum mismatch");

    // every byte before the checksum line, changed to one of a few others: rejected, nothing changes
    memory_storage m;
    m.exists = true;
    m.chunk = 64;
    graph g;
    train(g, 15);
    const auto before = snapshot(g);
    const std::size_t end = good.rfind("checksum ");
    std::size_t rejected = 0, tried = 0;
    for (std::size_t i = 0; i != end; ++i) {
        for (char c : {'7', ' ', '\n', 'x', '\0', '-'}) {
            if (good[i] == c) continue;
            std::string damaged = good;
            damaged[i] = c;
            m.content = damaged;
            const bs::load_report r = g.load_stats(m, "damaged");
            ++tried;
            rejected += r.status == bs::load_report::rejected;
            if (r.status != bs::load_report::rejected) {
                CAPTURE(i);
                CAPTURE(c);
                CHECK(r.status == bs::load_report::rejected);
            }
        }
    }
    CHECK(rejected == tried);
    CHECK(same(snapshot(g), before));

    // the checksum line itself: another value, not hex, missing, extra fields
    const std::string body = good.substr(0, end);
    expect_rejected(body + "checksum 00000000\n", checksum_line_number, "checksum mismatch");
    expect_rejected(body + "checksum xyz\n", checksum_line_number, "malformed checksum line");
    expect_rejected(body + "checksum\n", checksum_line_number, "malformed checksum line");
    expect_rejected(body + "checksum 1 2\n", checksum_line_number, "malformed");
    expect_rejected(body + "checksum -1\n", checksum_line_number, "malformed checksum line");
    // the right value, but not in the 8 hex digits of the format
    char sum[32];
    std::snprintf(sum, sizeof sum, "checksum 0%08x\n", static_cast<unsigned>(fnv1a(body)));
    expect_rejected(body + sum, checksum_line_number, "malformed checksum line");
    std::snprintf(sum, sizeof sum, "checksum %08X\n", static_cast<unsigned>(fnv1a(body)));
    scratch dir2;
    write_file(dir2.path("upper"), body + sum);
    graph upper;
    CHECK(borg::load(upper, dir2.path("upper").c_str()).status == bs::load_report::loaded);  // hex in capitals is hex
}

TEST_CASE("malformed and impossible records are rejected at their line, even with the right checksum") {
    const std::string ok = "p_a p_a_one 4 3 3 4 1.5 0.25";
    {
        scratch dir;
        write_file(dir.path("s"), valid_file({ok}));
        graph g;
        REQUIRE(borg::load(g, dir.path("s").c_str()).status == bs::load_report::loaded);
    }
    struct bad_record {
        const char* record;
        const char* words;
    };
    const bad_record cases[] = {
        {"p_a p_a_one 4 3 3 4 1.5", "malformed record"},                 // too few fields
        {"p_a p_a_one", "malformed record"},
        {"p_a", "malformed record"},
        {"p_a p_a_one 4 3 3 4 1.5 0.25 9", "malformed record"},          // too many
        {"p_a p_a_one 4 3 3 4 1.5 0.25 9 9 9", "malformed record"},
        {"p_a p_a_one four 3 3 4 1.5 0.25", "malformed record"},         // not numbers
        {"p_a p_a_one 4 3x 3 4 1.5 0.25", "malformed record"},
        {"p_a p_a_one 4 3 3 4 1.5 0.25x", "malformed record"},
        {"p_a p_a_one 0x4 3 3 4 1.5 0.25", "malformed record"},
        {"p_a p_a_one +4 3 3 4 1.5 0.25", "malformed record"},
        {"p_a p_a_one 4.0 3 3 4 1.5 0.25", "malformed record"},
        {"p_a p_a_one -4 3 3 4 1.5 0.25", "malformed record"},           // negative
        {"p_a p_a_one 4 3 3 -4 1.5 0.25", "malformed record"},
        {"p_a p_a_one 99999999999999999999 3 3 4 1.5 0.25", "malformed record"},  // out of range
        {"p_a p_a_one 4 3 nan 4 1.5 0.25", "malformed record"},          // not finite
        {"p_a p_a_one 4 3 3 4 inf 0.25", "malformed record"},
        {"p_a p_a_one 4 3 3 4 1.5 -inf", "malformed record"},
        {"p_a p_a_one 4 3 3 4 1e999 0.25", "malformed record"},
        {"p_a p_a_one 4 3 -3 4 1.5 0.25", "impossible numbers"},         // negative reals
        {"p_a p_a_one 4 3 3 4 -1.5 0.25", "impossible numbers"},
        {"p_a p_a_one 4 3 3 4 1.5 -0.25", "impossible numbers"},
        {"p_a p_a_one 4 5 3 4 1.5 0.25", "impossible numbers"},          // successes > plays
        {"p_a p_a_one 4 3 3 5 1.5 0.25", "impossible numbers"},          // durations > plays
        {"p_a p_a_one 4 3 4.5 4 1.5 0.25", "impossible numbers"},        // reward > plays
        {"p_a p_a_one 4 3 3.5 4 1.5 0.25", "impossible numbers"},        // reward > successes
        {"p_a p_a_one 4 0 1 4 1.5 0.25", "impossible numbers"},
    };
    for (const bad_record& c : cases) {
        const std::string record = c.record;
        CAPTURE(record);
        expect_rejected(valid_file({ok, c.record}), 3, c.words);
    }
    // an unknown behavior does not excuse a malformed record
    expect_rejected(valid_file({"gone gone_1 1 2 1 1 1 0"}), 2, "impossible numbers");
}

TEST_CASE("text after the checksum line, and lines longer than the limit, are rejected") {
    const std::string good = good_file();
    const std::size_t n = lines_of(good).size();
    expect_rejected(good + "more\n", n + 1, "text after the checksum line");
    expect_rejected(good + "\n", n + 1, "text after the checksum line");
    expect_rejected(good + good, n + 1, "text after the checksum line");

    // a line of max_stats_line characters is read; one more is too long
    auto record_of = [&](std::size_t length) {
        const std::string_view around = "gone  1 1 1 1 1 0";
        std::string r = "gone " + std::string(length - around.size(), 'x') + " 1 1 1 1 1 0";
        REQUIRE(r.size() == length);
        return r;
    };
    {
        scratch dir;
        write_file(dir.path("s"), valid_file({record_of(bs::max_stats_line)}));
        graph g;
        const bs::load_report r = borg::load(g, dir.path("s").c_str());
        CHECK(r.status == bs::load_report::loaded);
        CHECK(r.ignored == 1);
    }
    expect_rejected(valid_file({record_of(bs::max_stats_line + 1)}), 2, "line too long");
    expect_rejected(valid_file({"p_a p_a_one 4 3 3 4 1.5 0.25", record_of(3000)}), 3, "line too long");
    expect_rejected(std::string(100000, 'x'), 1, "line too long");
}

TEST_CASE("a directory or an unreadable file instead of a stats file: reported, priors kept") {
    scratch dir;
    {
        const std::string path = dir.path("a_directory");
        fs::create_directory(path);
        graph g;
        train(g, 16);
        const auto before = snapshot(g);
        const bs::load_report r = borg::load(g, path.c_str());
        CAPTURE(r.text());
        CHECK(r.status == bs::load_report::unreadable);
        CHECK(contains(r.text(), path + ": "));
        CHECK(contains(r.text(), "cannot be read"));
        CHECK(same(snapshot(g), before));
    }
    {
        // a FIFO: not waited on (nobody writes it), not read
        const std::string path = dir.path("a_fifo");
        REQUIRE(::mkfifo(path.c_str(), 0644) == 0);
        graph g;
        const bs::load_report r = borg::load(g, path.c_str());
        CHECK(r.status == bs::load_report::unreadable);
        CHECK(contains(r.text(), path + ": cannot be read"));
        CHECK(all_priors(snapshot(g)));
    }
    {
        const std::string path = dir.path("locked.txt");
        graph learned;
        train(learned, 17);
        REQUIRE(borg::save(learned, path.c_str()));
        REQUIRE(::chmod(path.c_str(), 0) == 0);
        const int fd = ::open(path.c_str(), O_RDONLY);
        if (fd >= 0) {
            ::close(fd);
            MESSAGE("chmod 000 is not enforced here (running as root?): the unreadable file is not checked");
        } else {
            graph g;
            train(g, 18);
            const auto before = snapshot(g);
            const bs::load_report r = borg::load(g, path.c_str());
            CHECK(r.status == bs::load_report::unreadable);
            CHECK(contains(r.text(), path + ": cannot be read"));
            CHECK(same(snapshot(g), before));
        }
        ::chmod(path.c_str(), 0644);
    }
}
