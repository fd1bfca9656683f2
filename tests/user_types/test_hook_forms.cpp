// Every form of hook users write is called: on_start, update and on_stop
// declared as a template, with auto&, const auto&, by value, auto&&, static,
// inherited, overloaded (with a form that takes no context beside it), in a
// final class, as a const member.
#include <doctest/doctest.h>

#include "hook_forms.hpp"

#include <string>
#include <vector>

#include <borg/executive.hpp>

namespace {
std::vector<std::string> calls;
void log(const char* form, const char* hook) { calls.push_back(std::string{form} + " " + hook); }
}  // namespace

struct hf::template_parameter_1 {
    template <class Ctx>
    void on_start(Ctx&) { log("template_parameter", "on_start"); }
    template <class Ctx>
    void update(Ctx&) { log("template_parameter", "update"); }
    template <class Ctx>
    void on_stop(Ctx&) { log("template_parameter", "on_stop"); }
};
struct hf::auto_reference_1 {
    void on_start(auto&) { log("auto_reference", "on_start"); }
    void update(auto&) { log("auto_reference", "update"); }
    void on_stop(auto&) { log("auto_reference", "on_stop"); }
};
struct hf::const_reference_1 {
    void on_start(const auto&) { log("const_reference", "on_start"); }
    void update(const auto& ctx) { log("const_reference", ctx.failed() ? "update failed" : "update"); }
    void on_stop(const auto&) { log("const_reference", "on_stop"); }
};
struct hf::by_value_1 {
    void on_start(auto) { log("by_value", "on_start"); }
    void update(auto ctx) { log("by_value", ctx.now() >= 0 ? "update" : "update before 0"); }
    void on_stop(auto) { log("by_value", "on_stop"); }
};
struct hf::forwarding_1 {
    void on_start(auto&&) { log("forwarding", "on_start"); }
    void update(auto&&) { log("forwarding", "update"); }
    void on_stop(auto&&) { log("forwarding", "on_stop"); }
};
struct hf::static_member_1 {
    static void on_start(auto&) { log("static_member", "on_start"); }
    static void update(auto&) { log("static_member", "update"); }
    static void on_stop(auto&) { log("static_member", "on_stop"); }
};
struct inherited_hooks {
    void on_start(auto&) { log("inherited", "on_start"); }
    void update(auto&) { log("inherited", "update"); }
    void on_stop(auto&) { log("inherited", "on_stop"); }
};
struct hf::inherited_1 : inherited_hooks {};
struct hf::overloaded_1 {
    void on_start() { log("overloaded", "on_start()"); }
    void on_start(auto&) { log("overloaded", "on_start"); }
    void update(int) { log("overloaded", "update(int)"); }
    void update(auto&) { log("overloaded", "update"); }
    void on_stop(auto&) { log("overloaded", "on_stop"); }
};
struct hf::final_class_1 final {
    void on_start(auto&) { log("final_class", "on_start"); }
    void update(auto&) { log("final_class", "update"); }
    void on_stop(auto&) { log("final_class", "on_stop"); }
};
struct hf::const_member_1 {
    void on_start(auto&) const { log("const_member", "on_start"); }
    void update(auto&) const { log("const_member", "update"); }
    void on_stop(auto&) const { log("const_member", "on_stop"); }
};

template <class B>
std::vector<std::string> run(const char* form) {
    calls.clear();
    borg::executive<B> exec;
    exec.start();
    exec.tick(0.0);
    exec.tick(0.1);
    exec.stop();
    const std::string f{form};
    return {f + " on_start", f + " update", f + " update", f + " on_stop"};
}

TEST_CASE("hook forms: each form users write is called, in order") {
    {
        const auto expected = run<hf::template_parameter>("template_parameter");
        CHECK(calls == expected);
    }
    {
        const auto expected = run<hf::auto_reference>("auto_reference");
        CHECK(calls == expected);
    }
    {
        const auto expected = run<hf::const_reference>("const_reference");
        CHECK(calls == expected);
    }
    {
        const auto expected = run<hf::by_value>("by_value");
        CHECK(calls == expected);
    }
    {
        const auto expected = run<hf::forwarding>("forwarding");
        CHECK(calls == expected);
    }
    {
        const auto expected = run<hf::static_member>("static_member");
        CHECK(calls == expected);
    }
    {
        const auto expected = run<hf::inherited>("inherited");
        CHECK(calls == expected);
    }
    {
        const auto expected = run<hf::overloaded>("overloaded");
        CHECK(calls == expected);
    }
    {
        const auto expected = run<hf::final_class>("final_class");
        CHECK(calls == expected);
    }
    {
        const auto expected = run<hf::const_member>("const_member");
        CHECK(calls == expected);
    }
}
