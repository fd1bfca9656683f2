// The building blocks under the executive that keep a graph of a thousand
// behaviors cheap to compile: flat type-list operations, implementation
// storage (where a running implementation lives), child_slots, the hook probe.
#include <doctest/doctest.h>

#include <cstdint>
#include <type_traits>
#include <utility>

#include <borg/detail/child_slots.hpp>
#include <borg/detail/implementation_hooks.hpp>
#include <borg/detail/implementation_storage.hpp>
#include <borg/detail/type_list_operations.hpp>
#include <borg/type_list.hpp>

namespace {

template <int I>
struct t {};

template <std::size_t... I>
auto many_lists(std::index_sequence<I...>) -> borg::detail::concat_t<borg::type_list<t<static_cast<int>(I)>, t<-1>>...>;

// ---------------------------------------------------------------- type lists

using abc = borg::type_list<t<0>, t<1>, t<2>>;
static_assert(std::is_same_v<borg::detail::type_at_t<abc, 0>, t<0>>);
static_assert(std::is_same_v<borg::detail::type_at_t<abc, 2>, t<2>>);
static_assert(borg::detail::index_of_v<abc, t<1>> == 1);
static_assert(borg::detail::list_contains_v<abc, t<2>> && !borg::detail::list_contains_v<abc, t<3>>);
static_assert(std::is_same_v<borg::detail::concat_t<>, borg::type_list<>>);
static_assert(std::is_same_v<borg::detail::concat_t<abc, borg::type_list<>, borg::type_list<t<0>>>,
                             borg::type_list<t<0>, t<1>, t<2>, t<0>>>);
static_assert(std::is_same_v<borg::detail::list_union_t<borg::type_list<t<1>, t<1>, t<0>>, abc>,
                             borg::type_list<t<1>, t<0>, t<2>>>);
static_assert(std::is_same_v<borg::detail::merge_distinct_t<borg::type_list<t<2>>, abc, borg::type_list<t<3>, t<0>>>,
                             borg::type_list<t<2>, t<0>, t<1>, t<3>>>);
// 300 lists: concatenated by index (a fold would nest 300 deep), order kept.
using joined = decltype(many_lists(std::make_index_sequence<300>{}));
static_assert(joined::size == 600);
static_assert(std::is_same_v<borg::detail::type_at_t<joined, 0>, t<0>> && std::is_same_v<borg::detail::type_at_t<joined, 1>, t<-1>>);
static_assert(std::is_same_v<borg::detail::type_at_t<joined, 598>, t<299>>);
static_assert(borg::detail::list_union_t<joined>::size == 301);

// ---------------------------------------------------------------- hooks

struct no_hooks {};
struct with_update {
    void update(auto&) {}
};
struct with_stop_template {
    template <class C>
    void on_stop(C&);
};
struct base_with_start {
    void on_start();
};
struct inherits_start : base_with_start {};
struct closed final {};
static_assert(!borg::detail::may_have_update_v<no_hooks> && !borg::detail::may_have_on_start_v<no_hooks> &&
              !borg::detail::may_have_on_stop_v<no_hooks>);
static_assert(borg::detail::may_have_update_v<with_update> && !borg::detail::may_have_on_stop_v<with_update>);
static_assert(borg::detail::may_have_on_stop_v<with_stop_template> && !borg::detail::may_have_update_v<with_stop_template>);
static_assert(borg::detail::may_have_on_start_v<inherits_start>);
static_assert(borg::detail::may_have_update_v<closed>);  // cannot be probed: assumed to have one

// ---------------------------------------------------------------- implementation storage

struct counted {
    static inline int alive = 0;
    int value = 7;
    counted() { ++alive; }
    ~counted() { --alive; }
    counted(const counted&) = delete;
    counted& operator=(const counted&) = delete;
};
struct big {
    double d[4]{};
};

}  // namespace

template <class... States>
using storage_of = borg::detail::implementation_storage<(std::is_trivially_destructible_v<States> && ...), States...>;

TEST_CASE("implementation storage: one state at a time, value-initialized, destroyed with its owner") {
    REQUIRE(counted::alive == 0);
    {
        storage_of<counted, big> s;
        counted& c = s.build<0>();
        CHECK(c.value == 7);
        CHECK(counted::alive == 1);
        CHECK(&s.at<0>() == &c);
        s.destroy();
        CHECK(counted::alive == 0);
        big& b = s.build<1>();  // the same bytes, now a big
        CHECK(b.d[3] == 0.0);
        CHECK(static_cast<void*>(&b) == static_cast<void*>(&c));
        s.destroy();  // a big: nothing to run
        CHECK(counted::alive == 0);
        s.build<0>();
        CHECK(counted::alive == 1);
    }
    CHECK(counted::alive == 0);  // the destructor destroyed the one alive
    {
        storage_of<counted> s;  // none built: the destructor destroys nothing
    }
    CHECK(counted::alive == 0);
    static_assert(std::is_trivially_destructible_v<storage_of<big, int>>);
    static_assert(std::is_trivially_default_constructible_v<storage_of<big, int>>);
    static_assert(!std::is_trivially_destructible_v<storage_of<counted>>);
    static_assert(sizeof(storage_of<big, char>) == sizeof(big));
    static_assert(storage_of<big, int>::trivially_destructible && !storage_of<big, counted>::trivially_destructible);
}

TEST_CASE("child_slots: child_at finds each child, apply passes them in order") {
    borg::detail::child_slots<int, double, int> slots;
    borg::detail::child_at<0>(slots) = 1;
    borg::detail::child_at<1>(slots) = 2.5;
    borg::detail::child_at<2>(slots) = 3;
    const double sum = slots.apply([](int a, double b, int c) { return a * 100 + b * 10 + c; });
    CHECK(sum == doctest::Approx(128.0));
    const auto& const_slots = slots;
    CHECK(borg::detail::child_at<2>(const_slots) == 3);
    borg::detail::child_slots<> none;
    CHECK(none.apply([] { return 42; }) == 42);
}
