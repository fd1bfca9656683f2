// With BORG_CHECK_EVERY_ONE_EDIT_HOOK_NAME, every name one edit from a hook
// (insertion, deletion, substitution, adjacent transposition over
// [A-Za-z0-9_]) is probed, not only the likely misspellings.
#define BORG_CHECK_EVERY_ONE_EDIT_HOOK_NAME
#include <doctest/doctest.h>

#include <borg/concepts/implementation.hpp>

namespace {
struct digit_inserted {  // not in the likely set: update with a digit
    void upd4te(auto&) {}
};
struct trailing_underscore {  // nor this
    bool on_stop_ = false;
};
struct plural {
    int updates = 0;
};
struct unrelated {
    void step(auto&) {}
    int on_pause = 0;
};
static_assert(!borg::implementation<digit_inserted> && !borg::implementation<trailing_underscore>);
static_assert(!borg::implementation<plural> && borg::implementation<unrelated>);
}  // namespace

TEST_CASE("every one-edit name: the full set is probed when asked for") {
    CHECK(!borg::detail::hook_name_neighbours<plural>::none);
    CHECK(borg::detail::hook_name_neighbours<plural>::near_update);
    CHECK(borg::detail::hook_name_neighbours<trailing_underscore>::near_on_stop);
    CHECK(borg::detail::hook_name_neighbours<unrelated>::none);
}
