// borg/detail/similar_hook_name_check.hpp - whether an implementation has a
// member named like a hook misspelt, and the build error naming it.
//
// The names are the lists of borg/detail/similar_hook_names.hpp (and, with
// BORG_CHECK_EVERY_ONE_EDIT_HOOK_NAME defined, every other name one edit
// away: borg/detail/one_edit_hook_names.hpp). They are asked as
// borg/detail/implementation_hooks.hpp asks for the hooks: a class deriving
// from T and from a class declaring every such name (an enumerator) finds the
// name ambiguous exactly when T declares a member of that name, of any
// kind. Only the names near a hook that T does not declare are asked: a
// type with update may have a counter named updates. All the names near
// one hook are asked in one requires-expression (one substitution per
// implementation type, about 2 k instructions of g++ and 9 k of clang per name); which one
// T declares is asked only when one is.
#pragma once

#include "borg/concepts/allow_similar_hook_names.hpp"
#include "borg/detail/implementation_hooks.hpp"
#include "borg/detail/similar_hook_names.hpp"
#include "borg/fixed_string.hpp"
#ifdef BORG_CHECK_EVERY_ONE_EDIT_HOOK_NAME
#include "borg/detail/one_edit_hook_names.hpp"
#define BORG_DETAIL_NAMES_LIKE_UPDATE(X) \
    BORG_DETAIL_NAMES_SIMILAR_TO_UPDATE(X) BORG_DETAIL_NAMES_SIMILAR_TO_UPDATE_OTHER(X)
#define BORG_DETAIL_NAMES_LIKE_ON_START(X) \
    BORG_DETAIL_NAMES_SIMILAR_TO_ON_START(X) BORG_DETAIL_NAMES_SIMILAR_TO_ON_START_OTHER(X)
#define BORG_DETAIL_NAMES_LIKE_ON_STOP(X) \
    BORG_DETAIL_NAMES_SIMILAR_TO_ON_STOP(X) BORG_DETAIL_NAMES_SIMILAR_TO_ON_STOP_OTHER(X)
#else
#define BORG_DETAIL_NAMES_LIKE_UPDATE(X) BORG_DETAIL_NAMES_SIMILAR_TO_UPDATE(X)
#define BORG_DETAIL_NAMES_LIKE_ON_START(X) BORG_DETAIL_NAMES_SIMILAR_TO_ON_START(X)
#define BORG_DETAIL_NAMES_LIKE_ON_STOP(X) BORG_DETAIL_NAMES_SIMILAR_TO_ON_STOP(X)
#endif

namespace borg::detail {

/// Every name near a hook, declared as an enumerator (looked up as an
/// expression, the name is ambiguous whatever kind of member T declares by
/// that name; looked up as a type, g++ would skip T's functions).
struct names_near_hooks {
#define BORG_DETAIL_DECLARE_NAME(name) name,
    enum names {
        BORG_DETAIL_NAMES_LIKE_UPDATE(BORG_DETAIL_DECLARE_NAME)
        BORG_DETAIL_NAMES_LIKE_ON_START(BORG_DETAIL_DECLARE_NAME)
        BORG_DETAIL_NAMES_LIKE_ON_STOP(BORG_DETAIL_DECLARE_NAME)
    };
#undef BORG_DETAIL_DECLARE_NAME
};
template <class T>
struct near_name_probe : T, names_near_hooks {};

/// True when T (Probe: near_name_probe<T>) declares no name near update, ...
#define BORG_DETAIL_LOOK_UP(name) Probe::name;
template <class Probe>
inline constexpr bool declares_no_name_near_update = requires { BORG_DETAIL_NAMES_LIKE_UPDATE(BORG_DETAIL_LOOK_UP) };
template <class Probe>
inline constexpr bool declares_no_name_near_on_start = requires { BORG_DETAIL_NAMES_LIKE_ON_START(BORG_DETAIL_LOOK_UP) };
template <class Probe>
inline constexpr bool declares_no_name_near_on_stop = requires { BORG_DETAIL_NAMES_LIKE_ON_STOP(BORG_DETAIL_LOOK_UP) };
#undef BORG_DETAIL_LOOK_UP

template <class T>
inline constexpr bool near_name_always_false = false;

/// The build errors: Implementation declares Member, one edit from a hook it lacks.
template <class Implementation, fixed_string Member>
struct member_named_like_update {
    static_assert(near_name_always_false<Implementation>,
                  "borg implementation: a member is named one edit away from the hook update, which the "
                  "implementation does not have, so borg would never call it; did you mean update? (the "
                  "template arguments name the implementation and the member; if the name is meant, add "
                  "static constexpr bool borg_allow_similar_names = true; to the implementation)");
    static constexpr bool value = false;
};
template <class Implementation, fixed_string Member>
struct member_named_like_on_start {
    static_assert(near_name_always_false<Implementation>,
                  "borg implementation: a member is named one edit away from the hook on_start, which the "
                  "implementation does not have, so borg would never call it; did you mean on_start? (the "
                  "template arguments name the implementation and the member; if the name is meant, add "
                  "static constexpr bool borg_allow_similar_names = true; to the implementation)");
    static constexpr bool value = false;
};
template <class Implementation, fixed_string Member>
struct member_named_like_on_stop {
    static_assert(near_name_always_false<Implementation>,
                  "borg implementation: a member is named one edit away from the hook on_stop, which the "
                  "implementation does not have, so borg would never call it; did you mean on_stop? (the "
                  "template arguments name the implementation and the member; if the name is meant, add "
                  "static constexpr bool borg_allow_similar_names = true; to the implementation)");
    static constexpr bool value = false;
};

/// Which names near each hook T declares, asked only when T declares
/// one: instantiating report_names_near_update<T, Probe> is one build error
/// per such member (a static_assert per name, each instantiating the error
/// above only for a name T declares; class templates rather than consteval
/// functions, since clang takes a function whose instantiation failed for
/// one that is not constant, which would be a second error).
struct no_near_name {};
template <bool Declared, class Error>
struct near_name_error {
    using type = no_near_name;
};
template <class Error>
struct near_name_error<true, Error> {
    using type = Error;
};
#define BORG_DETAIL_REPORT(hook, name) \
    static_assert(sizeof(typename near_name_error<!requires { Probe::name; }, hook<T, #name>>::type) != 0);
template <class T, class Probe>
struct report_names_near_update {
#define BORG_DETAIL_REPORT_UPDATE(name) BORG_DETAIL_REPORT(member_named_like_update, name)
    BORG_DETAIL_NAMES_LIKE_UPDATE(BORG_DETAIL_REPORT_UPDATE)
#undef BORG_DETAIL_REPORT_UPDATE
};
template <class T, class Probe>
struct report_names_near_on_start {
#define BORG_DETAIL_REPORT_ON_START(name) BORG_DETAIL_REPORT(member_named_like_on_start, name)
    BORG_DETAIL_NAMES_LIKE_ON_START(BORG_DETAIL_REPORT_ON_START)
#undef BORG_DETAIL_REPORT_ON_START
};
template <class T, class Probe>
struct report_names_near_on_stop {
#define BORG_DETAIL_REPORT_ON_STOP(name) BORG_DETAIL_REPORT(member_named_like_on_stop, name)
    BORG_DETAIL_NAMES_LIKE_ON_STOP(BORG_DETAIL_REPORT_ON_STOP)
#undef BORG_DETAIL_REPORT_ON_STOP
};
#undef BORG_DETAIL_REPORT

/// For an implementation type T: `near_update` and the others say whether
/// T declares a name near that hook without declaring the hook, unless T
/// allows it (borg::allow_similar_hook_names); `none` that it declares none.
/// A type that cannot be derived from (final, or not a class) is not asked.
template <class T, bool Probed = derivable_class<T> && !allow_similar_hook_names<T>::value>
struct hook_name_neighbours {
    static constexpr bool near_update = !may_have_update<T>() && !declares_no_name_near_update<near_name_probe<T>>;
    static constexpr bool near_on_start =
        !may_have_on_start<T>() && !declares_no_name_near_on_start<near_name_probe<T>>;
    static constexpr bool near_on_stop = !may_have_on_stop<T>() && !declares_no_name_near_on_stop<near_name_probe<T>>;
    static constexpr bool none = !near_update && !near_on_start && !near_on_stop;
};
template <class T>
struct hook_name_neighbours<T, false> {
    static constexpr bool near_update = false, near_on_start = false, near_on_stop = false, none = true;
};

/// `ok` is true; instantiating it is a build error for each member of T
/// named near a hook T lacks (see above). What the instance code asserts
/// of each implementation.
template <class T, class Names = hook_name_neighbours<T>>
struct names_near_hooks_checked {
    static constexpr bool ok = true;
};
template <class T, class Names>
    requires(!Names::none)
struct names_near_hooks_checked<T, Names> {
    static_assert(sizeof(typename near_name_error<Names::near_update,
                                                  report_names_near_update<T, near_name_probe<T>>>::type) != 0);
    static_assert(sizeof(typename near_name_error<Names::near_on_start,
                                                  report_names_near_on_start<T, near_name_probe<T>>>::type) != 0);
    static_assert(sizeof(typename near_name_error<Names::near_on_stop,
                                                  report_names_near_on_stop<T, near_name_probe<T>>>::type) != 0);
    static constexpr bool ok = true;
};

}  // namespace borg::detail
