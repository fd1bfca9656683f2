// The compact failure records (borg/status.hpp): what a failure_list keeps
// and what its failure_view gives back, reason by reason.
#include <doctest/doctest.h>

#include <array>
#include <string>
#include <string_view>

#include "borg/status.hpp"

namespace {

using borg::failure_reason;

// A behavior's table: "timeout", then its exceptions (the second and the
// third have one text, as two exceptions written alike would).
constexpr std::array<std::string_view, 4> table{"timeout", "m.isnow(a == true)", "m.isnow(b == true)",
                                                "m.isnow(b == true)"};

struct list_under_test {
    borg::failure_list<1 + 3 + 4> list;
    borg::failure_sink sink() { return list.sink(table.data(), table.size()); }
    borg::failure_view view() const { return list.view(table.data()); }
};

}  // namespace

TEST_CASE("failure records: each reason once, in order, with its kind, text and exact time") {
    list_under_test l;
    CHECK(l.view().empty());
    CHECK(l.sink().add(2, 0.1));                                            // exception b
    CHECK(l.sink().add(0, 0.30000000000000004));                            // the timeout
    CHECK(l.sink().add(failure_reason{failure_reason::set_failed, "x", 0.5}));
    CHECK_FALSE(l.sink().add(2, 0.7));                                      // b again
    CHECK_FALSE(l.sink().add(failure_reason{failure_reason::set_failed, "x", 0.8}));
    // a reason given by kind and text finds its code in the table
    CHECK_FALSE(l.sink().add(failure_reason{failure_reason::exception, "m.isnow(b == true)", 0.9}));
    CHECK(l.sink().add(failure_reason{failure_reason::exception, "m.isnow(a == true)", 1.0}));
    const borg::failure_view v = l.view();
    REQUIRE(v.size() == 4);
    CHECK(v[0] == failure_reason{failure_reason::exception, "m.isnow(b == true)", 0});
    CHECK(v[0].at == 0.1);
    CHECK(v[1].kind == failure_reason::timeout);
    CHECK(v[1].text == "timeout");
    CHECK(v[1].at == 0.30000000000000004);
    CHECK(v[2] == failure_reason{failure_reason::set_failed, "x", 0});
    CHECK(v[2].at == 0.5);
    CHECK(v[3].text == "m.isnow(a == true)");
    CHECK(v[3].at == 1.0);
    CHECK(v.contains(failure_reason::timeout));
    CHECK(v.contains(failure_reason::set_failed));
    CHECK(v.dropped() == 0);
    std::string seen;
    for (const failure_reason& r : v) seen += std::string(r.text) + ";";
    CHECK(seen == "m.isnow(b == true);timeout;x;m.isnow(a == true);");
    l.list.clear();
    CHECK(l.view().empty());
    CHECK_FALSE(l.view().contains(failure_reason::timeout));
}

TEST_CASE("failure records: four set_failed texts; more are dropped and counted, the table's reasons still fit") {
    list_under_test l;
    for (const char* t : {"one", "two", "three", "four"})
        CHECK(l.sink().add(failure_reason{failure_reason::set_failed, t, 1}));
    CHECK_FALSE(l.sink().add(failure_reason{failure_reason::set_failed, "five", 2}));
    CHECK_FALSE(l.sink().add(failure_reason{failure_reason::set_failed, "six", 2}));
    CHECK(l.view().dropped() == 2);
    CHECK_FALSE(l.sink().add(failure_reason{failure_reason::set_failed, "two", 3}));  // there: not dropped
    CHECK(l.view().dropped() == 2);
    CHECK(l.sink().add(0, 4));
    CHECK(l.sink().add(1, 5));
    CHECK(l.sink().add(3, 6));  // the table's code of a text is the caller's: 3 is b here
    REQUIRE(l.view().size() == 7);
    CHECK(l.view()[3].text == "four");
    CHECK(l.view()[6].text == "m.isnow(b == true)");
    // a kind other than set_failed with a text not in the table takes a text slot, kind kept
    list_under_test m;
    CHECK(m.sink().add(failure_reason{failure_reason::exception, "not declared", 1}));
    CHECK(m.view()[0].kind == failure_reason::exception);
    CHECK(m.view()[0].text == "not declared");
    CHECK_FALSE(m.sink().add(failure_reason{failure_reason::exception, "not declared", 2}));
    CHECK(m.sink().add(failure_reason{failure_reason::set_failed, "not declared", 2}));  // another kind: another reason
    CHECK(m.view().size() == 2);
}

TEST_CASE("failure records: a full list drops, never writes past its capacity") {
    borg::failure_list<2> small;
    auto sink = [&] { return small.sink(table.data(), table.size()); };
    CHECK(sink().add(0, 1));
    CHECK(sink().add(failure_reason{failure_reason::set_failed, "a", 2}));
    CHECK_FALSE(sink().add(1, 3));
    CHECK_FALSE(sink().add(failure_reason{failure_reason::set_failed, "b", 3}));
    CHECK(small.view(table.data()).size() == 2);
    CHECK(small.view(table.data()).dropped() == 2);
}
