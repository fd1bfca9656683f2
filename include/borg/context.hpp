// borg/context.hpp - what an implementation's update(ctx) may see and do.
//
//   void update(auto& ctx) {
//       if (ctx.failed_behaviors().contains("grab")) ctx.set_failed("could not grab");
//       ctx.child(robot::children::walk_and_grab_1::walk_to_kitchen).set_params({.location = robot::location::hallway});
//       ctx.body() ...; ctx.memory() ...;
//   }
//
// A child is named by its constant: the generated
// `<ns>::children::<implementation>::<child>`, or `borg::child<"name">`
// (the same type). `ctx.template child<"name">()` is the same call, spelled
// with `.template` because ctx's type depends on a template parameter.
//
// Everything returns at once; nothing here allocates.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <utility>

#include "borg/graph.hpp"
#include "borg/instance.hpp"
#include "borg/status.hpp"

namespace borg {

/// A failed child and its reasons (the seed's get_all_exceptions_behaviors()).
struct failed_child {
    std::string_view name;
    failure_view reasons;  // an exception's text, "timeout", or set_failed's reason
    friend constexpr bool operator==(const failed_child& a, const failed_child& b) noexcept {
        return a.name == b.name;
    }
};

namespace detail {
/// What ctx.child(c) gives for a child the implementation does not have,
/// after implementation_has_child has failed the build: a handle that
/// accepts every call, so that the mistake is reported once.
struct missing_child {
    [[nodiscard]] constexpr borg::status status() const noexcept { return borg::status::idle; }
    [[nodiscard]] constexpr bool finished() const noexcept { return false; }
    [[nodiscard]] constexpr bool running() const noexcept { return false; }
    [[nodiscard]] constexpr bool failed() const noexcept { return false; }
    [[nodiscard]] constexpr failure_view reasons() const noexcept { return {}; }
    [[nodiscard]] constexpr no_child_params params() const noexcept { return {}; }
    [[nodiscard]] constexpr std::string_view implementation_name() const noexcept { return {}; }
    constexpr void set_params(const auto&) noexcept {}
    constexpr void stop_in_case_of_exception(bool) noexcept {}
    void restart() {}
    void stop() {}
};
}  // namespace detail

/// One child of the running implementation, by its declared name.
template <class Child, class RT>
class child_handle {
public:
    using params_type = typename Child::params_type;

    constexpr child_handle(behavior_instance<Child>& instance, RT& rt) noexcept : instance_(instance), rt_(rt) {}

    [[nodiscard]] constexpr borg::status status() const noexcept { return instance_.status(); }
    [[nodiscard]] constexpr bool finished() const noexcept { return instance_.status() == status::finished; }
    [[nodiscard]] constexpr bool running() const noexcept { return instance_.status() == status::running; }
    [[nodiscard]] constexpr bool failed() const noexcept { return instance_.failed(); }
    [[nodiscard]] constexpr failure_view reasons() const noexcept { return instance_.reasons(); }
    [[nodiscard]] constexpr const params_type& params() const noexcept { return instance_.params(); }
    [[nodiscard]] constexpr std::string_view implementation_name() const noexcept {
        return instance_.implementation_name();
    }
    /// New parameters; its conditions see them from its next tick on (the seed's setParams).
    /// (Each change here ends a quiet tick: see borg/executive.hpp.)
    constexpr void set_params(const params_type& p) noexcept {
        instance_.set_params(p);
        rt_.note_change();
    }
    /// Whether an exception of the child stops it (the seed's stop_in_case_of_exception).
    constexpr void stop_in_case_of_exception(bool on) noexcept {
        instance_.set_stop_on_exception(on);
        rt_.note_change();
    }
    /// Back to idle: it starts again when its precondition holds.
    void restart() { instance_.restart(rt_); }
    /// Stops it (with its children); it stays stopped until restarted.
    void stop() { instance_.stop(rt_, "stopped by its parent"); }

private:
    behavior_instance<Child>& instance_;
    RT& rt_;
};

/// The context of implementation I of behavior B.
template <class B, class I, class RT>
class implementation_context {
public:
    using behavior = B;
    using params_type = typename B::params_type;
    static constexpr std::size_t child_count = child_count_v<I>;

    constexpr implementation_context(behavior_instance<B>& self, detail::implementation_state<I>& state, RT& rt) noexcept
        : self_(self), state_(state), rt_(rt) {}

    // ------------------------------------------------------------ this behavior

    [[nodiscard]] constexpr const params_type& params() const noexcept { return self_.params(); }
    [[nodiscard]] constexpr seconds now() const noexcept { return rt_.now(); }
    /// Seconds since this behavior started.
    [[nodiscard]] constexpr seconds elapsed() const noexcept { return rt_.now() - self_.started_at(); }
    [[nodiscard]] constexpr bool failed() const noexcept { return self_.failed(); }
    /// Sets this behavior's failed flag; its caller decides what that means.
    void set_failed(std::string_view reason = "set_failed") {
        self_.set_failed(rt_, failure_reason::set_failed, reason);
    }
    [[nodiscard]] constexpr auto& memory() const noexcept { return rt_.memory(); }
    [[nodiscard]] constexpr auto& body() const noexcept { return rt_.body(); }

    // ------------------------------------------------------------ children

    /// The names of the children that finished / are running / have the failed flag.
    [[nodiscard]] constexpr auto finished_behaviors() const noexcept {
        return names_where([](const auto& c) { return c.status() == status::finished; });
    }
    [[nodiscard]] constexpr auto running_behaviors() const noexcept {
        return names_where([](const auto& c) { return c.status() == status::running; });
    }
    [[nodiscard]] constexpr auto failed_behaviors() const noexcept {
        return names_where([](const auto& c) { return c.failed(); });
    }
    /// Each failed child with its reasons: an exception's text, "timeout", or set_failed's reason.
    [[nodiscard]] constexpr auto get_all_exceptions_behaviors() const noexcept {
        fixed_list<failed_child, child_count> out;
        state_.children.apply([&](const auto&... c) {
            ((c.failed() ? out.push_back({c.name(), c.reasons()}) : void()), ...);
        });
        return out;
    }

    /// The child declared with name Name: `ctx.child(borg::child<"grab">)`,
    /// or by its generated constant, `ctx.child(robot::children::walk_and_grab_1::grab)`.
    template <fixed_string Name>
    [[nodiscard]] constexpr auto child(expr::child_ref<Name>) noexcept {
        return child<Name>();
    }
    /// The same, as `ctx.template child<"grab">()`.
    template <fixed_string Name>
    [[nodiscard]] constexpr auto child() noexcept {
        static_assert(implementation_has_child<B, I, Name>::value);
        constexpr std::size_t k = child_index<I, Name>();
        if constexpr (k == no_such_child) {
            return detail::missing_child{};  // not reached: the build fails above, with that one error
        } else {
            auto& instance = detail::child_at<k>(state_.children);
            using C = typename std::remove_reference_t<decltype(instance)>::behavior;
            return child_handle<C, RT>{instance, rt_};
        }
    }
    /// New parameters for the child: `ctx.set_params(borg::child<"reach">, {.target = 2})`;
    /// its conditions see them from its next tick on.
    template <fixed_string Name>
    constexpr void set_params(expr::child_ref<Name>,
                              const typename detail::named_child<B, I, Name>::params_type& params) noexcept {
        child<Name>().set_params(params);
    }
    /// The same, as `ctx.template set_params<"reach">(params)`.
    template <fixed_string Name>
    constexpr void set_params(const auto& params) noexcept {
        child<Name>().set_params(params);
    }

    /// By run-time name: false if there is no such child.
    constexpr bool stop_in_case_of_exception(std::string_view child, bool on) noexcept {
        return with_child(child, [&](auto& c) {
            c.set_stop_on_exception(on);
            rt_.note_change();  // ends a quiet tick (borg/executive.hpp)
        });
    }
    bool restart(std::string_view child) {
        return with_child(child, [&](auto& c) { c.restart(rt_); });
    }
    bool stop(std::string_view child) {
        return with_child(child, [&](auto& c) { c.stop(rt_, "stopped by its parent"); });
    }

    /// The implementation object itself.
    [[nodiscard]] constexpr auto& implementation() noexcept { return state_.implementation; }

private:
    template <class Pred>
    constexpr auto names_where(Pred pred) const noexcept {
        fixed_list<std::string_view, child_count> out;
        state_.children.apply([&](const auto&... c) { ((pred(c) ? out.push_back(c.name()) : void()), ...); });
        return out;
    }

    template <class F>
    constexpr bool with_child(std::string_view name, F&& f) {
        return state_.children.apply(
            [&](auto&... c) { return ((c.name() == name ? (f(c), true) : false) || ...); });
    }

    behavior_instance<B>& self_;
    detail::implementation_state<I>& state_;
    RT& rt_;
};

}  // namespace borg
