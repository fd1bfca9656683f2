// borg::trace_recorder<N> as the executive's observer: the events of a
// small run, the ring buffer, and the Chrome trace JSON.
#include "implementations.hpp"

#include <cstdio>
#include <string>
#include <string_view>

#include <doctest/doctest.h>

namespace {

template <class Exec>
void small_run(Exec& exec) {
    auto& m = exec.memory();
    exec.start();
    m.write(rt::mem::order_go, true, 0.0);
    exec.tick(0.0);
    m.write(rt::mem::order_boom, true, 0.1);
    exec.tick(0.1);
    m.write(rt::mem::order_done, true, 0.2);
    exec.tick(0.2);
}

/// Braces and brackets balance outside strings, and no string is left open.
bool balanced(std::string_view json) {
    int braces = 0, brackets = 0;
    bool in_string = false;
    for (std::size_t i = 0; i != json.size(); ++i) {
        const char c = json[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
            continue;
        }
        if (c == '"') in_string = true;
        else if (c == '{') ++braces;
        else if (c == '}') --braces;
        else if (c == '[') ++brackets;
        else if (c == ']') --brackets;
        if (braces < 0 || brackets < 0) return false;
    }
    return braces == 0 && brackets == 0 && !in_string;
}

std::size_t occurrences(std::string_view text, std::string_view what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string_view::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("trace_recorder: every start, exception, stop and finish of a small run") {
    borg::executive<rt::order_root, borg::no_body, borg::trace_recorder<64>> exec;
    small_run(exec);
    const auto& trace = exec.observer();
    REQUIRE(trace.size() == 7);
    CHECK(trace.dropped() == 0);

    struct expected_event {
        borg::trace_event::kind_t kind;
        double at;
        std::string_view name, behavior, implementation, detail;
    };
    const expected_event expected[] = {
        {borg::trace_event::start, 0.0, "order_root", "order_root", "order_root_1", ""},
        {borg::trace_event::start, 0.0, "first", "order_leaf_a", "order_leaf_a_1", ""},
        {borg::trace_event::start, 0.0, "second", "order_leaf_b", "order_leaf_b_1", ""},
        {borg::trace_event::exception, 0.1, "order_root", "order_root", "order_root_1", "m.isnow(order.boom == true)"},
        {borg::trace_event::stop, 0.2, "first", "order_leaf_a", "order_leaf_a_1", "its parent finished"},
        {borg::trace_event::stop, 0.2, "second", "order_leaf_b", "order_leaf_b_1", "its parent finished"},
        {borg::trace_event::finish, 0.2, "order_root", "order_root", "order_root_1", ""},
    };
    for (std::size_t i = 0; i != trace.size(); ++i) {
        CAPTURE(i);
        const auto& e = trace[i];
        CHECK(e.kind == expected[i].kind);
        CHECK(e.at == expected[i].at);
        CHECK(e.name == expected[i].name);
        CHECK(e.behavior == expected[i].behavior);
        CHECK(e.implementation == expected[i].implementation);
        CHECK(e.detail == expected[i].detail);
        CHECK(e.instance != 0);
    }
    // one instance, one number: the same for its start and its stop, distinct between instances
    CHECK(trace[1].instance == trace[4].instance);
    CHECK(trace[2].instance == trace[5].instance);
    CHECK(trace[0].instance == trace[6].instance);
    CHECK(trace[0].instance != trace[1].instance);
    CHECK(trace[1].instance != trace[2].instance);
}

TEST_CASE("trace_recorder<N> keeps the last N events") {
    borg::executive<rt::order_root, borg::no_body, borg::trace_recorder<4>> exec;
    small_run(exec);
    const auto& trace = exec.observer();
    CHECK(trace.size() == 4);
    CHECK(trace.dropped() == 3);
    CHECK(trace[0].kind == borg::trace_event::exception);
    CHECK(trace[3].kind == borg::trace_event::finish);
}

TEST_CASE("trace_recorder writes Chrome trace JSON") {
    borg::executive<rt::order_root, borg::no_body, borg::trace_recorder<64>> exec;
    small_run(exec);
    std::string json;
    exec.observer().write_chrome_trace([&](std::string_view piece) { json += piece; });
    INFO(json);
    CHECK(std::string_view{json}.substr(0, 17) == "{\"displayTimeUnit");
    CHECK(balanced(json));
    CHECK(occurrences(json, "\"ph\":\"B\"") == 3);  // three starts open slices
    CHECK(occurrences(json, "\"ph\":\"E\"") == 3);  // two stops and a finish close them
    CHECK(occurrences(json, "\"ph\":\"i\"") == 1);  // the exception is an instant
    CHECK(occurrences(json, "\"ts\":100000,") == 1);
    CHECK(json.find("\"name\":\"first (order_leaf_a)\"") != std::string::npos);
    CHECK(json.find("\"detail\":\"m.isnow(order.boom == true)\"") != std::string::npos);

    // the same text through a C stream
    std::FILE* f = std::tmpfile();
    REQUIRE(f != nullptr);
    CHECK(exec.observer().write_chrome_trace(f));
    std::rewind(f);
    std::string from_file;
    char buffer[256];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) != 0;) from_file.append(buffer, n);
    std::fclose(f);
    CHECK(from_file == json);
}

TEST_CASE("Chrome trace JSON escapes quotes, backslashes and control characters") {
    borg::trace_recorder<4> trace;
    trace.on_event({borg::trace_event::failure, 1.5, 7, "a \"quoted\" name", "b", "i", "back\\slash\nnew line"});
    std::string json;
    trace.write_chrome_trace([&](std::string_view piece) { json += piece; });
    INFO(json);
    CHECK(balanced(json));
    CHECK(json.find("\"detail\":\"back\\\\slash\\u000anew line\"") != std::string::npos);
    CHECK(json.find("\"tid\":7,") != std::string::npos);
    CHECK(json.find("\"ts\":1500000,") != std::string::npos);
    CHECK(json.find('\n', json.find("back")) > json.find("new line"));  // no raw newline inside the string
}
